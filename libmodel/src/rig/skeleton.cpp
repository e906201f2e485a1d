// CGAL translation unit: mean curvature flow skeleton, simplification, AABB queries.
#include "polyp/model/rig/skeleton.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Mean_curvature_flow_skeletonization.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include "core/cgal_mesh.h"

#include <functional>
#include <set>
#include <unordered_map>
#include "polyp/anim/message.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using anim::Vec3;

namespace {
using cgal::Kernel;
using cgal::Mesh;
using cgal::Point;
using cgal::toCgal;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;
namespace PMP = CGAL::Polygon_mesh_processing;
constexpr double kMedialAttraction = 2.0;  // ω_P of the mean curvature flow
constexpr double kQuality = 0.3;           // ω_H
constexpr int kFewestFaces = 3000;         // coarser meshes are remeshed finer for the flow

Vec3 toVec(const Point& p) {
  return {p.x(), p.y(), p.z()};
}
}  // namespace
}  // namespace polyp::model

/// CGAL 5.5's mean curvature flow collapses short edges in the order of a std::set of edge
/// handles, which compares their addresses: the skeleton then depends on where the allocator put
/// each halfedge, so the same mesh rigged twice in one process (or under address randomization)
/// could give different parts. This is CGAL's own collapse_short_edges for Polyp's mesh type,
/// with one change: the edges are ordered by their place in the mesh's halfedge list when the
/// pass starts (no halfedge is created while collapsing), so the result depends on the mesh only.
template <>
std::size_t CGAL::Mean_curvature_flow_skeletonization<polyp::model::cgal::Mesh>::collapse_short_edges() {
  // Each edge's place: the lower list position of its two halfedges (unique per edge), looked up
  // once per insertion or removal; the sets hold (place, edge) and order by place only.
  std::unordered_map<const void*, std::size_t> position;  // lookups only: its order is never used
  position.reserve(2 * num_edges(m_tmesh));
  for (halfedge_descriptor hd : halfedges(m_tmesh)) position.emplace(&*hd, position.size());
  const auto keyed = [&](edge_descriptor ed) {
    const halfedge_descriptor h = halfedge(ed, m_tmesh);
    return std::pair(std::min(position.at(&*h), position.at(&*opposite(h, m_tmesh))), ed);
  };
  struct Before {
    bool operator()(const std::pair<std::size_t, edge_descriptor>& a,
                    const std::pair<std::size_t, edge_descriptor>& b) const {
      return a.first < b.first;
    }
  };
  struct Edges {
    std::set<std::pair<std::size_t, edge_descriptor>, Before> set;
    std::function<std::pair<std::size_t, edge_descriptor>(edge_descriptor)> keyed;
    bool empty() const { return set.empty(); }
    void insert(edge_descriptor ed) { set.insert(keyed(ed)); }
    void erase(edge_descriptor ed) { set.erase(keyed(ed)); }
    edge_descriptor takeFirst() {
      const edge_descriptor ed = set.begin()->second;
      set.erase(set.begin());
      return ed;
    }
    void swap(Edges& other) { set.swap(other.set); }
  };
  Edges edges_to_collapse{{}, keyed}, non_topologically_valid_collapses{{}, keyed};
  std::size_t cnt = 0, prev_cnt = 0;
  for (edge_descriptor ed : edges(m_tmesh))
    if (edge_should_be_collapsed(ed)) edges_to_collapse.insert(ed);
  do {
    prev_cnt = cnt;
    while (!edges_to_collapse.empty()) {
      edge_descriptor ed = edges_to_collapse.takeFirst();
      if (!edge_should_be_collapsed(ed)) continue;  // it became long enough
      if (!Euler::does_satisfy_link_condition(ed, m_tmesh)) {
        non_topologically_valid_collapses.insert(ed);
        continue;
      }
      halfedge_descriptor h = halfedge(ed, m_tmesh);
      vertex_descriptor vi = source(h, m_tmesh);
      vertex_descriptor vj = target(h, m_tmesh);
      Point p = m_traits.construct_midpoint_3_object()(get(vertex_point, m_tmesh, vi),
                                                       get(vertex_point, m_tmesh, vj));
      // The edges that vanish with this collapse leave both sets.
      for (Edges* set : {&edges_to_collapse, &non_topologically_valid_collapses}) {
        set->erase(ed);
        set->erase(edge(prev(h, m_tmesh), m_tmesh));
        set->erase(edge(prev(opposite(h, m_tmesh), m_tmesh), m_tmesh));
      }
      put(m_tmesh_point_pmap, vj, p);  // the mesh is closed: the target of h is the one kept
      std::vector<Input_vertex_descriptor>& kept = vj->vertices;
      const std::vector<Input_vertex_descriptor>& removed = vi->vertices;
      kept.insert(kept.end(), removed.begin(), removed.end());
      if (vi->is_fixed) vj->is_fixed = true;
      update_pole(vi, vj);
      vertex_descriptor v = Euler::collapse_edge(ed, m_tmesh);
      CGAL_assertion(vj == v);
      for (edge_descriptor oed : out_edges(v, m_tmesh))
        if (edge_should_be_collapsed(oed)) edges_to_collapse.insert(oed);
      ++cnt;
    }
    if (prev_cnt == cnt) break;
    edges_to_collapse.swap(non_topologically_valid_collapses);
  } while (!edges_to_collapse.empty());
  return cnt;
}

namespace polyp::model {

namespace {
CurveSkeleton skeletonUnchecked(const TriangleMesh& input, const Progress& progress, int maxFaces);
}  // namespace

CurveSkeleton curveSkeleton(const TriangleMesh& input, const Progress& progress, int maxFaces) {
  try {
    return skeletonUnchecked(input, progress, maxFaces);
  } catch (const CGAL::Failure_exception& e) {
    throw Error(message("no curve skeleton could be made of this mesh (CGAL: ", e.expression(), ")"));
  }
}

namespace {
CurveSkeleton skeletonUnchecked(const TriangleMesh& input, const Progress& progress, int maxFaces) {
  const MeshTopology t = topology(input);
  if (!t.closedManifold() || t.components != 1 || !(signedVolume(input) > 0.0)) {
    throw Error("the skeleton needs one closed, manifold, outward-oriented surface: repair the mesh first");
  }
  Mesh mesh = toCgal(input);
  if (mesh.number_of_vertices() != input.vertices.size() || !CGAL::is_closed(mesh)) {
    throw Error("the mesh is not a closed manifold surface: repair it first");
  }
  bool onCopy = static_cast<int>(mesh.number_of_faces()) > maxFaces;  // remeshed or simplified
  if (static_cast<int>(mesh.number_of_faces()) < kFewestFaces) {
    // A coarse mesh (a game model's few hundred vertices): the flow needs triangles small beside
    // the thinnest limb, or a leg or a finger collapses into the body. Remeshed on a copy, with
    // edges of equal length for about kFewestFaces faces on the same surface.
    const double edge = std::sqrt(4.0 * PMP::area(mesh) / (std::sqrt(3.0) * kFewestFaces));
    PMP::isotropic_remeshing(faces(mesh), edge, mesh, CGAL::parameters::number_of_iterations(3));
    mesh.collect_garbage();
    onCopy = true;  // the input's vertices map to the copy's nearest
  }
  if (static_cast<int>(mesh.number_of_faces()) > maxFaces) {
    reportProgress(progress, 0.0, 0.1, 0.0, "simplifying");
    namespace SMS = CGAL::Surface_mesh_simplification;
    SMS::Count_stop_predicate<Mesh> stop(static_cast<std::size_t>(maxFaces / 2 * 3));  // edges ≈ 1.5 faces
    SMS::edge_collapse(mesh, stop);
    mesh.collect_garbage();
  }
  reportProgress(progress, 0.1, 0.9, 0.0, "skeleton");
  Skeletonization mcs(mesh);
  // Stronger medial attraction and mesh quality than CGAL's defaults (0.2, 0.1): with those the
  // skeleton cuts the corners of bent, flat limbs (the cactus arms) and leaves the surface.
  mcs.set_medially_centered_speed_tradeoff(kMedialAttraction);
  mcs.set_quality_speed_tradeoff(kQuality);
  // contract_until_convergence, with progress and cancel between iterations.
  const double originalArea = PMP::area(mesh);
  double lastArea = 0.0;
  const int maxIterations = 500;
  for (int iteration = 0; iteration < maxIterations; ++iteration) {
    mcs.contract_geometry();
    mcs.collapse_edges();
    mcs.split_faces();
    mcs.detect_degeneracies();
    const double area = PMP::area(mcs.meso_skeleton());
    const double ratio = std::abs(lastArea - area) / originalArea;
    // Area falls from the original toward 0: report the share of the way done.
    reportProgress(progress, 0.1, 0.85, std::clamp(1.0 - area / originalArea, 0.0, 1.0), "skeleton");
    if (ratio < 1e-4) break;
    lastArea = area;
  }
  Skeletonization::Skeleton skeleton;
  mcs.convert_to_skeleton(skeleton);
  reportProgress(progress, 0.85, 0.9, 0.0, "skeleton");

  CurveSkeleton out;
  const auto n = boost::num_vertices(skeleton);
  if (n < 2) throw Error("the skeleton collapsed to a point: the shape has no elongated part to rig");
  std::vector<int> meshVertexNode(mesh.number_of_vertices(), -1);
  for (std::size_t v = 0; v < n; ++v) {
    out.nodes.push_back(toVec(skeleton[v].point));
    double sum = 0.0;
    for (const auto mv : skeleton[v].vertices) {
      sum += (toVec(mesh.point(mv)) - out.nodes.back()).norm();
      meshVertexNode[static_cast<std::size_t>(mv.idx())] = static_cast<int>(v);
    }
    out.radius.push_back(
        skeleton[v].vertices.empty() ? 0.0 : sum / static_cast<double>(skeleton[v].vertices.size()));
  }
  for (const auto e : CGAL::make_range(boost::edges(skeleton))) {
    out.edges.emplace_back(static_cast<int>(boost::source(e, skeleton)),
                           static_cast<int>(boost::target(e, skeleton)));
  }
  // Nodes without surface: the mean radius of their neighbours (repeated until all are set).
  for (int pass = 0; pass < 8; ++pass) {
    for (const auto& [a, b] : out.edges) {
      auto& ra = out.radius[static_cast<std::size_t>(a)];
      auto& rb = out.radius[static_cast<std::size_t>(b)];
      if (ra == 0.0 && rb > 0.0) ra = rb;
      if (rb == 0.0 && ra > 0.0) rb = ra;
    }
  }
  // Every input vertex gets a node: directly, or through the nearest vertex of the remeshed or
  // simplified copy.
  out.vertexNode.assign(input.vertices.size(), 0);
  if (!onCopy) {
    for (std::size_t v = 0; v < input.vertices.size(); ++v)
      out.vertexNode[v] = std::max(0, meshVertexNode[v]);
  } else {
    using Traits = CGAL::Search_traits_3<Kernel>;
    using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
    std::vector<Point> kept;
    std::map<Point, int> nodeOf;
    for (const auto v : mesh.vertices()) {
      kept.push_back(mesh.point(v));
      nodeOf[mesh.point(v)] = std::max(0, meshVertexNode[static_cast<std::size_t>(v.idx())]);
    }
    Search::Tree tree(kept.begin(), kept.end());
    for (std::size_t v = 0; v < input.vertices.size(); ++v) {
      const Vec3& p = input.vertices[v];
      Search search(tree, Point(p.x(), p.y(), p.z()), 1);
      out.vertexNode[v] = nodeOf[search.begin()->first];
    }
  }
  reportProgress(progress, 0.9, 1.0, 1.0, "skeleton");
  return out;
}
}  // namespace

struct SurfaceQueries::Impl {
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  Mesh mesh;
  Tree tree;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, Kernel>> side;
};

SurfaceQueries::SurfaceQueries(const TriangleMesh& mesh) : d_(new Impl) {
  d_->mesh = toCgal(mesh);
  d_->tree.insert(faces(d_->mesh).first, faces(d_->mesh).second, d_->mesh);
  d_->tree.accelerate_distance_queries();
  d_->side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, Kernel>>(d_->mesh);
}

SurfaceQueries::~SurfaceQueries() {
  delete d_;
}

bool SurfaceQueries::crosses(const Vec3& a, const Vec3& b) const {
  return d_->tree.do_intersect(Kernel::Segment_3(Point(a.x(), a.y(), a.z()), Point(b.x(), b.y(), b.z())));
}

bool SurfaceQueries::inside(const Vec3& p) const {
  return (*d_->side)(Point(p.x(), p.y(), p.z())) == CGAL::ON_BOUNDED_SIDE;
}

}  // namespace polyp::model
