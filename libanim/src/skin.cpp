#include <cassert>

#include "polyp/anim/evaluate.h"

namespace polyp::anim {

void skinMatrices(const Creature& creature, const CreaturePose& pose, SkinMatrices& out) {
  out.transforms.resize(pose.positions.size());
  std::size_t j = 0;
  for (const Part& part : creature.parts) {
    const Quat restInverse = part.restFrame.rotation.conjugate();
    for (const Vec3& rest : part.restJoints) {
      // x ↦ p_j + W_j R_rest⁻¹ (x − q_j): the joint's motion from its rest frame, creature → world.
      const Eigen::Matrix3d a = (pose.rotations[j] * restInverse).toRotationMatrix();
      const Vec3 b = pose.positions[j] - a * (part.restFrame * rest);
      out.transforms[j].leftCols<3>() = a.cast<float>();
      out.transforms[j].col(3) = b.cast<float>();
      ++j;
    }
  }
}

void skin(const SkinBinding& binding, const SkinMatrices& matrices,
          std::span<Eigen::Vector3f> vertices) {
  assert(vertices.size() == binding.vertexCount());
  const auto n = static_cast<std::ptrdiff_t>(binding.vertexCount());
  const auto* m = matrices.transforms.data();
#pragma omp parallel for schedule(static) if (n > 20000)
  for (std::ptrdiff_t v = 0; v < n; ++v) {
    const Eigen::Vector4f x = binding.restVertices[v].homogeneous();
    const auto& joints = binding.joints[v];
    const auto& weights = binding.weights[v];
    Eigen::Vector3f sum = weights[0] * (m[joints[0]] * x);
    for (int k = 1; k < SkinBinding::kMaxInfluences; ++k) {
      if (weights[k] != 0.0f) sum += weights[k] * (m[joints[k]] * x);
    }
    vertices[v] = sum;
  }
}

void skin(const Creature& creature, const CreaturePose& pose, std::span<Eigen::Vector3f> vertices) {
  SkinMatrices matrices;
  skinMatrices(creature, pose, matrices);
  skin(creature.skin, matrices, vertices);
}

}  // namespace polyp::anim
