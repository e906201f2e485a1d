#pragma once
/// Plain value types shared by all of libanim: vectors, rotations, rigid transforms, errors.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

namespace polyp::anim {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;

/// A rotation followed by a translation: maps a point of a child frame into its parent frame.
struct RigidTransform {
  Quat rotation = Quat::Identity();
  Vec3 translation = Vec3::Zero();

  Vec3 operator*(const Vec3& p) const { return rotation * p + translation; }
  RigidTransform operator*(const RigidTransform& o) const {
    return {rotation * o.rotation, rotation * o.translation + translation};
  }
  RigidTransform inverse() const {
    const Quat inv = rotation.conjugate();
    return {inv, -(inv * translation)};
  }
  bool operator==(const RigidTransform& o) const {
    return rotation.coeffs() == o.rotation.coeffs() && translation == o.translation;
  }
};

/// Normalized lerp from a to b the short way: exact at f = 0 and 1, within 0.5° of the slerp for
/// turns under 60° apart, at a fraction of its cost.
inline Quat nlerp(const Quat& a, const Quat& b, double f) {
  Quat q;
  q.coeffs() = (1.0 - f) * a.coeffs() + (a.coeffs().dot(b.coeffs()) < 0.0 ? -f : f) * b.coeffs();
  return q.normalized();
}

/// x wrapped into [0, period) (0 for a period that is not positive).
inline double wrapInto(double x, double period) {
  if (!(period > 0.0)) return 0.0;
  double r = std::fmod(x, period);
  if (r < 0.0) r += period;
  return r >= period ? 0.0 : r;
}

/// Sum of the bone lengths of a chain of joints.
inline double chainLength(std::span<const Vec3> joints) {
  double length = 0.0;
  for (std::size_t i = 1; i < joints.size(); ++i) length += (joints[i] - joints[i - 1]).norm();
  return length;
}

/// Every library error: a message a user can act on, naming what is wrong and where.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace polyp::anim
