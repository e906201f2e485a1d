#include <algorithm>
#include <cassert>
#include <cmath>

#include "polyp/anim/evaluate.h"

namespace polyp::anim {

Eigen::Matrix3d stretchMatrix(const Part& part, int joint, double s) {
  if (s == 1.0 || part.restJoints.size() < 2) return Eigen::Matrix3d::Identity();
  const auto k = static_cast<std::size_t>(std::min(joint, part.jointCount() - 2));
  const Vec3 bone = part.restFrame.rotation * (part.restJoints[k + 1] - part.restJoints[k]);
  if (!(bone.norm() > 0.0)) return Eigen::Matrix3d::Identity();
  const Vec3 d = bone.normalized();
  const double across = 1.0 / std::sqrt(s);
  return across * Eigen::Matrix3d::Identity() + (s - across) * d * d.transpose();
}

void skinMatrices(const Creature& creature, const CreaturePose& pose, SkinMatrices& out) {
  out.transforms.resize(pose.positions.size());
  std::size_t j = 0;
  const bool stretched = pose.stretches.size() == pose.positions.size();
  for (const Part& part : creature.parts) {
    const Quat restInverse = part.restFrame.rotation.conjugate();
    for (std::size_t k = 0; k < part.restJoints.size(); ++k) {
      const Vec3& rest = part.restJoints[k];
      // x ↦ p_j + W_j R_rest⁻¹ S_j (x − q_j): the joint's motion from its rest frame, creature →
      // world, S_j its stretch (identity unless stretched).
      Eigen::Matrix3d a = (pose.rotations[j] * restInverse).toRotationMatrix();
      if (stretched && pose.stretches[j] != 1.0)
        a = a * stretchMatrix(part, static_cast<int>(k), pose.stretches[j]);
      const Vec3 b = pose.positions[j] - a * (part.restFrame * rest);
      out.transforms[j].leftCols<3>() = a.cast<float>();
      out.transforms[j].col(3) = b.cast<float>();
      ++j;
    }
  }
}

namespace {
/// Linear blend skinning of one vertex.
inline Eigen::Vector3f skinned(const SkinBinding& binding, const Eigen::Matrix<float, 3, 4>* m,
                               std::size_t v) {
  const Eigen::Vector4f x = binding.restVertices[v].homogeneous();
  const auto& joints = binding.joints[v];
  const auto& weights = binding.weights[v];
  Eigen::Vector3f sum = weights[0] * (m[joints[0]] * x);
  for (int k = 1; k < SkinBinding::kMaxInfluences; ++k) {
    if (weights[k] != 0.0f) sum += weights[k] * (m[joints[k]] * x);
  }
  return sum;
}
}  // namespace

void skin(const SkinBinding& binding, const SkinMatrices& matrices, std::span<Eigen::Vector3f> vertices) {
  assert(vertices.size() == binding.vertexCount());
  const auto n = static_cast<std::ptrdiff_t>(binding.vertexCount());
  const auto* m = matrices.transforms.data();
  // Parallel only when it is milliseconds of work (see evaluate.cpp: OpenMP's threads spin after).
#pragma omp parallel for schedule(static) if (n > 200000)
  for (std::ptrdiff_t v = 0; v < n; ++v) vertices[v] = skinned(binding, m, static_cast<std::size_t>(v));
}

void skin(const SkinBinding& binding, const SkinMatrices& matrices, std::span<const std::uint32_t> which,
          std::span<Eigen::Vector3f> vertices) {
  assert(vertices.size() == which.size());
  const auto n = static_cast<std::ptrdiff_t>(which.size());
  const auto* m = matrices.transforms.data();
#pragma omp parallel for schedule(static) if (n > 200000)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    assert(which[i] < binding.vertexCount());
    vertices[i] = skinned(binding, m, which[i]);
  }
}

void vertexNormals(std::span<const Eigen::Vector3f> vertices,
                   std::span<const std::array<std::uint32_t, 3>> triangles,
                   std::span<Eigen::Vector3f> normals) {
  assert(normals.size() == vertices.size());
  std::fill(normals.begin(), normals.end(), Eigen::Vector3f::Zero());
  for (const auto& t : triangles) {
    // The cross product's length is twice the area: summing it weights faces by area.
    const Eigen::Vector3f n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    normals[t[0]] += n;
    normals[t[1]] += n;
    normals[t[2]] += n;
  }
  for (auto& n : normals) {
    const float length = n.norm();
    if (length > 0.0f) n /= length;
  }
}

void skin(const Creature& creature, const CreaturePose& pose, std::span<Eigen::Vector3f> vertices) {
  SkinMatrices matrices;
  skinMatrices(creature, pose, matrices);
  skin(creature.skin, matrices, vertices);
}

}  // namespace polyp::anim
