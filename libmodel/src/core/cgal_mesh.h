#pragma once
// The CGAL surface mesh the repair and skeleton units work on, and its conversions from and to
// TriangleMesh. Include only in CGAL translation units (its headers compile slowly).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <vector>

#include "polyp/model/core/mesh.h"

namespace polyp::model::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

inline Mesh toCgal(const TriangleMesh& mesh) {
  std::vector<Point> points;
  for (const auto& p : mesh.vertices) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : mesh.triangles) {
    polygons.push_back(
        {static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});
  }
  Mesh out;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, out);
  return out;
}

/// A triangle mesh without garbage (collect_garbage first) to a TriangleMesh.
inline TriangleMesh fromCgal(const Mesh& mesh) {
  TriangleMesh out;
  out.vertices.reserve(mesh.number_of_vertices());
  for (const auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (const auto f : mesh.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      t[static_cast<std::size_t>(k++)] = static_cast<int>(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace polyp::model::cgal
