#include "polyp/anim/part.h"

namespace polyp::anim {

double Part::chainLength() const {
  return anim::chainLength(restJoints);
}

RigidTransform frameAlong(const Vec3& root, const Vec3& tip) {
  const Vec3 y = (tip - root).normalized();
  Vec3 helper = std::abs(y.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitZ();
  const Vec3 z = helper.cross(y).normalized();
  const Vec3 x = y.cross(z);
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = z;
  return {Quat(m).normalized(), root};
}

}  // namespace polyp::anim
