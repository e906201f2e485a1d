#include "polyp/model/shape/tube.h"

#include <algorithm>
#include <cmath>

namespace polyp::model {

using anim::Vec3;

std::vector<Vec3> straightChain(int count, double length) {
  std::vector<Vec3> joints(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) joints[k] = Vec3(0.0, length * k / (count - 1), 0.0);
  return joints;
}

void appendTube(anim::Creature& creature, int partIndex, const TubeShape& shape) {
  const anim::Part& part = creature.parts[partIndex];
  anim::SkinBinding& skin = creature.skin;
  const int joints = part.jointCount();
  const double length = part.restJoints.back().y();
  const double bone = length / (joints - 1);
  const auto firstJoint = static_cast<std::uint32_t>(creature.jointOffsets()[partIndex]);
  const auto base = static_cast<std::uint32_t>(skin.vertexCount());

  auto addVertex = [&](const Vec3& local) {
    // Hat weights centred on bone midpoints: a vertex mid-bone moves rigidly with that bone.
    const double f = std::clamp(local.y() / bone - 0.5, 0.0, joints - 2.0);
    const auto i0 = std::min(static_cast<int>(f), joints - 2);
    const auto w1 = static_cast<float>(f - i0);
    skin.restVertices.push_back((part.restFrame * local).cast<float>());
    skin.joints.push_back({firstJoint + i0, firstJoint + i0 + 1, firstJoint, firstJoint});
    skin.weights.push_back({1.0f - w1, w1, 0.0f, 0.0f});
    skin.vertexPart.push_back(partIndex);
  };

  const double start = -shape.rootExtension;
  for (int k = 0; k <= shape.along; ++k) {
    const double s = static_cast<double>(k) / shape.along;
    const double h = start + (length - start) * s;
    const double r = shape.radius(std::clamp(h / length, 0.0, 1.0));
    for (int m = 0; m < shape.around; ++m) {
      const double beta = 2.0 * M_PI * m / shape.around;
      addVertex(Vec3(r * std::cos(beta), h, r * std::sin(beta)));
    }
  }
  const auto bottom = static_cast<std::uint32_t>(skin.vertexCount());
  addVertex(Vec3(0.0, start, 0.0));
  const auto top = bottom + 1;
  addVertex(Vec3(0.0, length, 0.0));

  const auto around = static_cast<std::uint32_t>(shape.around);
  auto at = [&](int k, std::uint32_t m) {
    return base + static_cast<std::uint32_t>(k) * around + m % around;
  };
  for (int k = 0; k < shape.along; ++k) {
    for (std::uint32_t m = 0; m < around; ++m) {
      // Counter-clockwise seen from outside: (up × around-tangent) points outward.
      skin.triangles.push_back({at(k, m), at(k + 1, m), at(k, m + 1)});
      skin.triangles.push_back({at(k, m + 1), at(k + 1, m), at(k + 1, m + 1)});
    }
  }
  for (std::uint32_t m = 0; m < around; ++m) {
    skin.triangles.push_back({bottom, at(0, m), at(0, m + 1)});
    skin.triangles.push_back({top, at(shape.along, m + 1), at(shape.along, m)});
  }
}

}  // namespace polyp::model
