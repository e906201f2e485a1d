#pragma once
/// Triangle meshes and polygon soups as plain arrays: what the model and rig pipelines pass
/// between their steps (CGAL and OpenMesh stay inside their translation units).

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "polyp/anim/types.h"

namespace polyp::model {

/// Polygons as read from a file: any sizes, indices unchecked.
struct PolygonSoup {
  std::vector<anim::Vec3> points;
  std::vector<std::vector<std::size_t>> polygons;
};

/// An indexed triangle mesh; counter-clockwise triangles seen from outside when closed.
struct TriangleMesh {
  std::vector<anim::Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  bool operator==(const TriangleMesh&) const = default;
};

/// Combinatorial facts about a triangle mesh.
struct MeshTopology {
  int boundaryEdges = 0;     ///< edges with one face
  int nonManifoldEdges = 0;  ///< edges with three or more faces
  int components = 0;        ///< face-connected pieces
  int eulerCharacteristic = 0;
  bool closedManifold() const { return boundaryEdges == 0 && nonManifoldEdges == 0; }
};

MeshTopology topology(const TriangleMesh& mesh);

/// Signed volume (positive when outward oriented and closed).
double signedVolume(const TriangleMesh& mesh);

/// Axis-aligned bounds: {min, max}.
std::array<anim::Vec3, 2> bounds(const std::vector<anim::Vec3>& points);

/// The largest angle (radians) between the normals of two triangles sharing an edge, among
/// edges within `within` of `near` (all edges by default): a crease detector (0 for a plane).
double largestDihedralTurn(const TriangleMesh& mesh, const anim::Vec3& near = anim::Vec3::Zero(),
                           double within = INFINITY);

}  // namespace polyp::model
