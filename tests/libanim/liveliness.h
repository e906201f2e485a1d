#pragma once
// Issue 29: how lively secondary motion is — a body swung fast, and what its details do: the
// largest turn between consecutive bones, and the curl (the tip away from the leaning chain).

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"

namespace polyp::test {

/// A straight sweep of the target, `seconds` long (played there and back).
inline anim::Stroke sweep(const anim::Vec3& from, const anim::Vec3& to, double seconds) {
  anim::Stroke s;
  for (int k = 0; k <= 60; ++k) s.samples.push_back({seconds * k / 60.0, from + (to - from) * (k / 60.0)});
  return s;
}

/// The creature with its body's tip swept 0.6 of the body's length across in `seconds`, and back
/// (issue 29's fast swing at 0.4 s).
inline anim::Creature swinging(anim::Creature c, double seconds) {
  const anim::Part& body = c.parts[0];
  const int effector = body.jointCount() - 1;
  const anim::Vec3 tip = body.restJoints[static_cast<std::size_t>(effector)];
  const anim::Vec3 across = 0.3 * body.chainLength() * (tip - body.restJoints[0]).unitOrthogonal();
  anim::setOwnMotion(c.parts[0], anim::makeMotion(c.parts[0], effector,
                                                  sweep(tip - across, tip + across, seconds), {}, 0.0));
  return c;
}

struct Liveliness {
  double bendDeg = 0.0;  ///< the largest turn between two consecutive bones (degrees)
  double curl = 0.0;     ///< the tip's distance from the leaning chain, over the chain's length
};

/// One detail's chain as posed with secondary motion (`joints`) and without it (`plain`): the
/// leaning chain is the plain chain turned rigidly about its root to fit the posed joints best
/// (Kabsch), so a detail that only leans has no curl, and one with a drawn motion of its own is
/// measured by what secondary motion adds to it.
inline Liveliness measure(const anim::Part& part, const anim::Vec3* plain, const anim::Vec3* joints) {
  const std::size_t n = part.restJoints.size();
  Liveliness l;
  for (std::size_t j = 2; j < n; ++j) {
    const anim::Vec3 a = joints[j - 1] - joints[j - 2], b = joints[j] - joints[j - 1];
    l.bendDeg = std::max(l.bendDeg, std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / M_PI);
  }
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t j = 1; j < n; ++j) h += (plain[j] - plain[0]) * (joints[j] - joints[0]).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  const anim::Vec3 leaning = joints[0] + r * (plain[n - 1] - plain[0]);
  l.curl = (joints[n - 1] - leaning).norm() / part.chainLength();
  return l;
}

/// Over the loop of a swing (80 poses): the most lively of the body's details.
inline Liveliness overSwing(const anim::Creature& c, double seconds) {
  Liveliness most;
  const auto offsets = c.jointOffsets();
  anim::CreaturePose pose, plain;
  for (int k = 0; k < 80; ++k) {
    const double t = 2.0 * seconds * k / 80.0;
    anim::evaluateCreature(c, t, pose);
    anim::evaluateBending(c, t, plain);
    for (std::size_t i = 1; i < c.parts.size(); ++i) {
      if (c.parts[i].parent != 0) continue;
      const auto first = static_cast<std::size_t>(offsets[i]);
      const Liveliness l = measure(c.parts[i], &plain.positions[first], &pose.positions[first]);
      most.bendDeg = std::max(most.bendDeg, l.bendDeg);
      most.curl = std::max(most.curl, l.curl);
    }
  }
  return most;
}

}  // namespace polyp::test
