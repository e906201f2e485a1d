#pragma once
/// The curve skeleton of a closed mesh by CGAL's mean curvature flow (on a simplified copy when
/// the mesh is large), with each node's radius and the node of every mesh vertex.

#include <utility>
#include <vector>

#include "polyp/model/core/mesh.h"
#include "polyp/model/core/progress.h"

namespace polyp::model {

struct CurveSkeleton {
  std::vector<anim::Vec3> nodes;
  std::vector<std::pair<int, int>> edges;  ///< a graph: loops where the surface has handles
  std::vector<double> radius;              ///< per node: mean distance to the surface it collapsed from
  std::vector<int> vertexNode;             ///< per mesh vertex: the node it collapsed to
};

/// `mesh` must be closed, manifold and outward oriented (repairMesh); throws Error otherwise —
/// CGAL's skeletonization is never called on an input that breaks its preconditions.
/// Meshes over `maxFaces` faces are skeletonized on a simplified copy (edge collapse).
CurveSkeleton curveSkeleton(const TriangleMesh& mesh, const Progress& progress = {}, int maxFaces = 6000);

/// Segment and inside tests against a closed surface (an AABB tree over its triangles).
class SurfaceQueries {
 public:
  explicit SurfaceQueries(const TriangleMesh& mesh);
  ~SurfaceQueries();
  SurfaceQueries(const SurfaceQueries&) = delete;
  SurfaceQueries& operator=(const SurfaceQueries&) = delete;
  /// Whether the open segment (a, b) crosses the surface.
  bool crosses(const anim::Vec3& a, const anim::Vec3& b) const;
  /// Whether a point lies inside the closed surface.
  bool inside(const anim::Vec3& p) const;

 private:
  struct Impl;
  Impl* d_;
};

}  // namespace polyp::model
