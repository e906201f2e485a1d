// CGAL translation unit: the straight skeleton of a painted outline.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/create_straight_skeleton_2.h>
#include <Eigen/Core>
#include <vector>

#include "polyp/anim/types.h"

namespace polyp::model {

struct OutlineEdge {
  Eigen::Vector2d a, b;
  double ra, rb;
};

std::vector<OutlineEdge> outlineSkeleton(const std::vector<Eigen::Vector2d>& points) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Eigen::Vector2d> distinct;
  for (const auto& p : points) {
    if (distinct.empty() || (p - distinct.back()).norm() > 1e-9) distinct.push_back(p);
  }
  while (distinct.size() > 1 && (distinct.front() - distinct.back()).norm() <= 1e-9) distinct.pop_back();
  if (distinct.size() < 3) throw anim::Error("an outline needs at least 3 distinct points");
  CGAL::Polygon_2<Kernel> polygon;
  for (const auto& p : distinct) polygon.push_back(Kernel::Point_2(p.x(), p.y()));
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 on CGAL's empty traits object
  const bool simple = polygon.is_simple();
#pragma GCC diagnostic pop
  if (!simple) throw anim::Error("the outline crosses itself: draw a loop that does not");
  if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
  const auto skeleton =
      CGAL::create_interior_straight_skeleton_2(polygon.vertices_begin(), polygon.vertices_end());
  if (!skeleton) throw anim::Error("the outline has no skeleton (too thin or degenerate)");
  std::vector<OutlineEdge> out;
  for (auto h = skeleton->halfedges_begin(); h != skeleton->halfedges_end(); ++h) {
    // Inner edges only (both ends inside): the bisectors to the outline's corners are pruned.
    if (!h->is_bisector() || !h->vertex()->is_skeleton() || !h->opposite()->vertex()->is_skeleton()) continue;
    if (&*h > &*h->opposite()) continue;  // each edge once
    const auto& a = h->opposite()->vertex()->point();
    const auto& b = h->vertex()->point();
    out.push_back({{a.x(), a.y()}, {b.x(), b.y()}, h->opposite()->vertex()->time(), h->vertex()->time()});
  }
  if (out.empty()) {
    // A round or convex blob collapses to one point: a sphere at the deepest skeleton node.
    double best = 0.0;
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    for (auto v = skeleton->vertices_begin(); v != skeleton->vertices_end(); ++v) {
      if (v->is_skeleton() && v->time() > best) {
        best = v->time();
        at = {v->point().x(), v->point().y()};
      }
    }
    if (!(best > 0.0)) throw anim::Error("the outline has no skeleton (too thin or degenerate)");
    out.push_back({at, at, best, best});
  }
  return out;
}

}  // namespace polyp::model
