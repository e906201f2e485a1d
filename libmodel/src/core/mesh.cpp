#include "polyp/model/core/mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace polyp::model {

using anim::Vec3;

namespace {
std::pair<int, int> edgeKey(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}
int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) {
    parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    i = parent[static_cast<std::size_t>(i)];
  }
  return i;
}
}  // namespace

MeshTopology topology(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) edges[edgeKey(t[k], t[(k + 1) % 3])].push_back(static_cast<int>(f));
  }
  MeshTopology out;
  std::vector<int> parent(mesh.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [edge, faces] : edges) {
    if (faces.size() == 1) ++out.boundaryEdges;
    if (faces.size() >= 3) ++out.nonManifoldEdges;
    for (std::size_t k = 1; k < faces.size(); ++k) {
      parent[static_cast<std::size_t>(findRoot(parent, faces[k]))] = findRoot(parent, faces[0]);
    }
  }
  for (std::size_t f = 0; f < parent.size(); ++f)
    out.components += findRoot(parent, static_cast<int>(f)) == static_cast<int>(f);
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles) {
    for (const int v : t) used[static_cast<std::size_t>(v)] = true;
  }
  const int vertices = static_cast<int>(std::count(used.begin(), used.end(), true));
  out.eulerCharacteristic =
      vertices - static_cast<int>(edges.size()) + static_cast<int>(mesh.triangles.size());
  return out;
}

double signedVolume(const TriangleMesh& mesh) {
  double six = 0.0;
  for (const auto& t : mesh.triangles) {
    six += mesh.vertices[static_cast<std::size_t>(t[0])].dot(
        mesh.vertices[static_cast<std::size_t>(t[1])].cross(mesh.vertices[static_cast<std::size_t>(t[2])]));
  }
  return six / 6.0;
}

std::array<Vec3, 2> bounds(const std::vector<Vec3>& points) {
  std::array<Vec3, 2> b{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
  for (const auto& p : points) {
    b[0] = b[0].cwiseMin(p);
    b[1] = b[1].cwiseMax(p);
  }
  return b;
}

double largestDihedralTurn(const TriangleMesh& mesh, const Vec3& near, double within) {
  std::vector<Vec3> normals;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    normals.push_back((mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                          .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a)
                          .normalized());
  }
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) edges[edgeKey(t[k], t[(k + 1) % 3])].push_back(static_cast<int>(f));
  }
  double largest = 0.0;
  for (const auto& [edge, faces] : edges) {
    if (faces.size() != 2) continue;
    const Vec3 middle = 0.5 * (mesh.vertices[static_cast<std::size_t>(edge.first)] +
                               mesh.vertices[static_cast<std::size_t>(edge.second)]);
    if ((middle - near).norm() > within) continue;
    const double c = std::clamp(
        normals[static_cast<std::size_t>(faces[0])].dot(normals[static_cast<std::size_t>(faces[1])]), -1.0,
        1.0);
    largest = std::max(largest, std::acos(c));
  }
  return largest;
}

}  // namespace polyp::model
