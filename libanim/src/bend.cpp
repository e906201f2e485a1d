#include "polyp/anim/bend.h"

#include <cassert>
#include <cmath>

namespace polyp::anim {

BendAngle bendAngle(std::span<const Vec3> restJoints, int effector, const Vec3& target) {
  assert(effector >= 1 && static_cast<std::size_t>(effector) < restJoints.size());
  const Vec3& root = restJoints[0];
  const Vec3 toEffector = restJoints[effector] - root;
  const Vec3 toTarget = target - root;
  Vec3 axis = toEffector.cross(toTarget);
  const double sine = axis.norm();
  const double cosine = toEffector.dot(toTarget);
  double theta = std::atan2(sine, cosine);
  if (sine <= 1e-300 || toTarget.squaredNorm() == 0.0) {
    // Aligned (or undefined) target: rest pose; opposite target: turn half a circle about any normal.
    const bool opposite = cosine < 0.0 && toTarget.squaredNorm() > 0.0;
    axis = opposite ? toEffector.unitOrthogonal() : Vec3::UnitZ();
    theta = opposite ? M_PI : 0.0;
  } else {
    axis /= sine;
  }
  // report §3.2.3, eq. 4: α = 2θ/(N+1), N = bones between the root and the effector.
  return {axis, 2.0 * theta / (effector + 1)};
}

void bendChain(std::span<const Vec3> restJoints, int effector, const Vec3& target, std::span<Vec3> joints,
               std::span<Quat> rotations) {
  const std::size_t count = restJoints.size();
  assert(count >= 2 && joints.size() == count && rotations.size() == count);
  const BendAngle bend = bendAngle(restJoints, effector, target);
  joints[0] = restJoints[0];
  for (std::size_t k = 0; k < count; ++k) {
    rotations[k] = Quat(Eigen::AngleAxisd(static_cast<double>(k + 1) * bend.alpha, bend.axis));
    if (k + 1 < count) joints[k + 1] = joints[k] + rotations[k] * (restJoints[k + 1] - restJoints[k]);
  }
}

}  // namespace polyp::anim

namespace polyp::anim {

void rebendChain(std::span<const Vec3> restJoints, std::span<const Vec3> targets, std::span<Vec3> joints,
                 std::span<Quat> rotations) {
  const std::size_t count = restJoints.size();
  assert(targets.size() == count && joints.size() == count && rotations.size() == count);
  joints[0] = restJoints[0];
  Quat turn = Quat::Identity();
  for (std::size_t k = 0; k + 1 < count; ++k) {
    const Vec3 bone = restJoints[k + 1] - restJoints[k];
    const double length = bone.norm();
    const Vec3 wanted = targets[k + 1] - joints[k];
    const double reach = wanted.norm();
    if (length > 0.0 && reach > 0.0) {
      // The shortest turn from the rest bone to the wanted direction: q ∝ (1 + a·b, a × b).
      const Vec3 a = bone / length, b = wanted / reach;
      const double w = 1.0 + a.dot(b);
      turn = w > 1e-9 ? Quat(w, 0.0, 0.0, 0.0) : Quat::FromTwoVectors(a, b);
      if (w > 1e-9) {
        turn.vec() = a.cross(b);
        turn.normalize();
      }
      joints[k + 1] = joints[k] + b * length;
    } else {
      joints[k + 1] = joints[k] + turn * bone;
    }
    rotations[k] = turn;
  }
  rotations[count - 1] = turn;
}

void chainFromRotations(std::span<const Vec3> restJoints, std::span<const Quat> rotations,
                        std::span<Vec3> joints) {
  joints[0] = restJoints[0];
  for (std::size_t k = 0; k + 1 < restJoints.size(); ++k) {
    joints[k + 1] = joints[k] + rotations[k] * (restJoints[k + 1] - restJoints[k]);
  }
}

}  // namespace polyp::anim
