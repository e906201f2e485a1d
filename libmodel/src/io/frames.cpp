#include "polyp/model/io/frames.h"

#include <cstdio>

#include "polyp/anim/evaluate.h"

namespace polyp::model {

TriangleMesh posedMesh(const anim::Scene& scene, double t) {
  TriangleMesh mesh;
  anim::CreaturePose pose;
  for (const auto& c : scene.creatures) {
    anim::evaluateCreature(c, t, pose, scene.secondary);
    std::vector<Eigen::Vector3f> v(c.skin.vertexCount());
    anim::skin(c, pose, v);
    const int base = static_cast<int>(mesh.vertices.size());
    for (const auto& p : v) mesh.vertices.push_back(p.cast<double>());
    for (const auto& f : c.skin.triangles) {
      mesh.triangles.push_back(
          {base + static_cast<int>(f[0]), base + static_cast<int>(f[1]), base + static_cast<int>(f[2])});
    }
  }
  return mesh;
}

std::filesystem::path framePath(const std::filesystem::path& out, int frame) {
  char number[16];
  std::snprintf(number, sizeof number, "_%04d", frame);
  std::filesystem::path p = out;
  p.replace_filename(out.stem().string() + number + out.extension().string());
  return p;
}

}  // namespace polyp::model
