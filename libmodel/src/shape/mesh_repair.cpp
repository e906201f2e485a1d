// CGAL translation unit: polygon-soup and mesh repair (its headers compile slowly: keep them here).
#include "polyp/model/shape/mesh_repair.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <map>
#include <optional>

#include "core/cgal_mesh.h"
#include "polyp/anim/message.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using anim::Vec3;

namespace {
using cgal::Mesh;
using cgal::Point;
namespace PMP = CGAL::Polygon_mesh_processing;

void note(RepairReport* report, std::string line) {
  if (report) report->fixes.push_back(std::move(line));
}

/// Splits polygons into triangles (fans) and drops zero-area ones; throws when nothing is left.
std::vector<std::vector<std::size_t>> triangles(const std::vector<Point>& points,
                                                const std::vector<std::vector<std::size_t>>& polygons,
                                                RepairReport* report) {
  const auto box = CGAL::bbox_3(points.begin(), points.end());
  const double diagonal =
      std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                CGAL::square(box.zmax() - box.zmin()));
  const double tiny = 1e-12 * diagonal * diagonal;
  std::vector<std::vector<std::size_t>> out;
  int split = 0, degenerate = 0;
  for (const auto& polygon : polygons) {
    if (polygon.size() > 3) ++split;
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      const std::vector<std::size_t> t{polygon[0], polygon[k], polygon[k + 1]};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
          std::sqrt(CGAL::squared_area(points[t[0]], points[t[1]], points[t[2]])) <= tiny) {
        ++degenerate;
        continue;
      }
      out.push_back(t);
    }
  }
  if (split > 0) note(report, message("split ", split, " polygons into triangles"));
  if (degenerate > 0) note(report, message("removed ", degenerate, " degenerate (zero-area) triangles"));
  if (out.empty()) throw Error("no surface: every face is degenerate (zero area)");
  return out;
}

/// Edges used by three faces or more: how many, and the first with its count; and border edges.
struct NonManifoldEdges {
  int count = 0;
  int borders = 0;
  std::pair<std::size_t, std::size_t> first;
  int firstUses = 0;
};
NonManifoldEdges nonManifoldEdges(const std::vector<std::vector<std::size_t>>& tris) {
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  }
  NonManifoldEdges found;
  for (const auto& [edge, count] : uses) {
    if (count == 1) ++found.borders;
    if (count <= 2) continue;
    if (found.count++ == 0) {
      found.first = edge;
      found.firstUses = count;
    }
  }
  return found;
}

/// Where the first edge used by three faces or more is, and how many there are.
std::string describe(const std::vector<Point>& points, const NonManifoldEdges& bad) {
  const Point& a = points[bad.first.first];
  const Point& b = points[bad.first.second];
  return message("mesh is non-manifold at edge (", a.x(), ", ", a.y(), ", ", a.z(), ") – (", b.x(), ", ",
                 b.y(), ", ", b.z(), "): it borders ", bad.firstUses, " faces (", bad.count, " such edges)");
}

/// Edges used by three faces or more: a few are split apart (the faces around each become
/// separate manifold sheets, as CGAL's orientation of the soup does); more than a few, or a
/// mesh that is still no solid once split, is refused saying where.
std::string nonManifoldEdgesToSplit(const std::vector<Point>& points,
                                    const std::vector<std::vector<std::size_t>>& tris) {
  const NonManifoldEdges bad = nonManifoldEdges(tris);
  if (bad.count == 0) return {};
  const std::size_t few = std::max<std::size_t>(16, tris.size() / 100);
  if (static_cast<std::size_t>(bad.count) > few) {
    throw Error(describe(points, bad) +
                message("; more than ", few,
                        " such edges is not a surface to repair: Polyp needs one where "
                        "every edge borders two faces"));
  }
  return describe(points, bad);
}

std::vector<TriangleMesh> repairUnchecked(PolygonSoup soup, RepairReport* report,
                                          const RepairOptions& options);
std::vector<TriangleMesh> solidOf(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons,
                                  const std::string& nonManifold, RepairReport* report,
                                  const RepairOptions& options);

}  // namespace

std::vector<TriangleMesh> repairPieces(PolygonSoup soup, RepairReport* report, RepairOptions options) {
  // CGAL checks its own preconditions with exceptions (e.g. an orientation test on four coplanar
  // points of a degenerate piece): a message, never a crash (found by the fuzz_mesh target).
  try {
    options.eachPiece = true;
    return repairUnchecked(std::move(soup), report, options);
  } catch (const CGAL::Failure_exception& e) {
    throw Error(message("the mesh is too degenerate to repair (CGAL: ", e.expression(), ")"));
  }
}

TriangleMesh repairMesh(PolygonSoup soup, RepairReport* report, const RepairOptions& options) {
  try {
    RepairOptions one = options;
    one.eachPiece = false;
    return std::move(repairUnchecked(std::move(soup), report, one).front());
  } catch (const CGAL::Failure_exception& e) {
    throw Error(message("the mesh is too degenerate to repair (CGAL: ", e.expression(), ")"));
  }
}

namespace {

std::vector<TriangleMesh> repairUnchecked(PolygonSoup soup, RepairReport* report,
                                          const RepairOptions& options) {
  if (soup.polygons.empty()) throw Error("no surface: the mesh has no faces");
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const Vec3& p = soup.points[i];
    if (!p.allFinite()) throw Error(message("vertex ", i, " has a NaN or infinite coordinate"));
    points.emplace_back(p.x(), p.y(), p.z());
  }
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    if (soup.polygons[f].size() < 3) throw Error(message("face ", f, " has fewer than 3 vertices"));
    for (const auto v : soup.polygons[f]) {
      if (v >= points.size()) throw Error(message("face ", f, " uses vertex ", v, ", which does not exist"));
    }
  }
  // Weld vertices at the same position, drop repeated and duplicate faces.
  const std::size_t pointsBefore = points.size();
  auto polygons = triangles(points, soup.polygons, report);
  const std::size_t trianglesBefore = polygons.size();
  // A mesh closed and manifold as given is kept as given if welding would break it.
  const NonManifoldEdges given = nonManifoldEdges(polygons);
  std::optional<std::pair<std::vector<Point>, std::vector<std::vector<std::size_t>>>> asGiven;
  if (given.count == 0 && given.borders == 0) asGiven.emplace(points, polygons);
  PMP::repair_polygon_soup(points, polygons);
  if (asGiven && nonManifoldEdges(polygons).count > 0) {
    // Coincident vertices of a mesh that was closed and manifold as given (two sheets touching
    // along an edge, as in libigl's cow): welding them would join four faces at an edge. Keep
    // them apart. (An open mesh is welded: that is how its pieces join.)
    points = std::move(asGiven->first);
    polygons = std::move(asGiven->second);
    note(report, "kept coincident vertices apart (welding them would make edges border four faces)");
  } else if (points.size() < pointsBefore) {
    note(report, message("merged ", pointsBefore - points.size(), " duplicate or unused vertices"));
  }
  if (polygons.size() < trianglesBefore) {
    note(report, message("removed ", trianglesBefore - polygons.size(), " repeated or collapsed faces"));
  }
  if (polygons.empty()) throw Error("no surface: every face is degenerate (zero area)");
  polygons = triangles(points, polygons, nullptr);  // welding may have collapsed more
  const std::string nonManifold = nonManifoldEdgesToSplit(points, polygons);
  try {
    return solidOf(std::move(points), std::move(polygons), nonManifold, report, options);
  } catch (const Error& e) {
    if (nonManifold.empty()) throw;
    throw Error(nonManifold + "; split into manifold sheets, it is still not a solid: " + e.what());
  } catch (const CGAL::Failure_exception& e) {
    // A sheet CGAL's own checks find too degenerate (coplanar pieces), with assertions on.
    if (nonManifold.empty()) throw;
    throw Error(nonManifold +
                "; split into manifold sheets, it is still not a solid: too degenerate (CGAL: " +
                e.expression() + ")");
  }
}

TriangleMesh closedSolid(Mesh mesh, RepairReport* report, const RepairOptions& options);

/// The rest of the repair, from a welded triangle soup: oriented (non-manifold edges and
/// vertices split), one piece (or each piece, largest first), holes closed, outward, enclosing a
/// volume.
std::vector<TriangleMesh> solidOf(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons,
                                  const std::string& nonManifold, RepairReport* report,
                                  const RepairOptions& options) {
  const std::size_t beforeOrient = points.size();
  if (!PMP::orient_polygon_soup(points, polygons)) {
    note(report, nonManifold.empty() ? message("split ", points.size() - beforeOrient,
                                               " pinched vertices (where two sheets touch)")
                                     : message(nonManifold, ": split into manifold sheets (",
                                               points.size() - beforeOrient, " vertices duplicated)"));
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  const std::size_t pinched = PMP::duplicate_non_manifold_vertices(mesh);
  if (pinched > 0) note(report, message("split ", pinched, " non-manifold vertices"));

  // One piece.
  auto faceComponent = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:component", 0).first;
  const std::size_t pieces = PMP::connected_components(mesh, faceComponent);
  if (pieces > 1 && options.eachPiece) {
    std::vector<Mesh> parts;
    PMP::split_connected_components(mesh, parts);
    std::stable_sort(parts.begin(), parts.end(),
                     [](const Mesh& a, const Mesh& b) { return a.number_of_faces() > b.number_of_faces(); });
    note(report, message(parts.size(), " separate pieces: each is a shape of its own"));
    std::vector<TriangleMesh> out;
    std::string first;
    for (std::size_t k = 0; k < parts.size(); ++k) {
      try {
        out.push_back(closedSolid(std::move(parts[k]), report, options));
      } catch (const Error& e) {
        if (first.empty()) first = e.what();
        note(report, message("piece ", k + 1, " of ", parts.size(), " left out: ", e.what()));
      } catch (const CGAL::Failure_exception& e) {
        if (first.empty()) first = message("too degenerate (CGAL: ", e.expression(), ")");
        note(report, message("piece ", k + 1, " of ", parts.size(), " left out: too degenerate"));
      }
    }
    if (out.empty()) throw Error(message("none of the ", parts.size(), " pieces is a solid: ", first));
    return out;
  }
  if (pieces > 1) {
    if (!options.keepLargestComponent) {
      throw Error(message("the mesh has ", pieces, " separate pieces: keep the largest or split them first"));
    }
    const std::size_t faces = mesh.number_of_faces();
    PMP::keep_largest_connected_components(mesh, 1);
    mesh.collect_garbage();
    note(report, message("kept the largest of ", pieces, " pieces (dropped ", faces - mesh.number_of_faces(),
                         " faces)"));
  }
  return {closedSolid(std::move(mesh), report, options)};
}

/// One piece made a solid: its small holes closed, its faces outward, enclosing a volume.
TriangleMesh closedSolid(Mesh mesh, RepairReport* report, const RepairOptions& options) {
  // Close the holes, the small ones only.
  std::vector<Mesh::Halfedge_index> holes;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(holes));
  std::vector<int> sizes;
  for (const auto h : holes) {
    int edges = 0;
    for (const auto e : CGAL::halfedges_around_face(h, mesh)) {
      (void)e;
      ++edges;
    }
    sizes.push_back(edges);
    if (edges > options.maxHoleEdges) {
      throw Error(message("a hole of ", edges, " edges is too large to close (the limit is ",
                          options.maxHoleEdges, "): the surface is open, not a solid"));
    }
  }
  for (const auto h : holes) {
    std::vector<Mesh::Face_index> faces;
    std::vector<Mesh::Vertex_index> vertices;
    PMP::triangulate_refine_and_fair_hole(mesh, h, std::back_inserter(faces), std::back_inserter(vertices));
  }
  if (!holes.empty()) {
    note(report, message("closed ", holes.size(), " holes (largest ",
                         *std::max_element(sizes.begin(), sizes.end()), " edges)"));
  }
  if (!CGAL::is_closed(mesh)) throw Error("the surface could not be closed");
  if (!PMP::is_outward_oriented(mesh)) {
    PMP::reverse_face_orientations(mesh);
    note(report, "turned the faces to face outward");
  }
  mesh.collect_garbage();
  const auto box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double boxVolume = (box.xmax() - box.xmin()) * (box.ymax() - box.ymin()) * (box.zmax() - box.zmin());
  const double volume = PMP::volume(mesh);
  if (!(volume > 1e-4 * boxVolume)) {
    throw Error("the surface encloses almost no volume (a flat or folded sheet): not a solid shape");
  }

  return cgal::fromCgal(mesh);
}

}  // namespace

}  // namespace polyp::model
