#pragma once
// Motions the libmodel tests give parts: a stroke from a function of its progress, a drawn motion
// of a given deformation, and an imported clip that sways the whole chain.

#include <cmath>
#include <functional>
#include <memory>

#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"

namespace polyp_test {

using polyp::anim::Vec3;

/// A stroke of `count` samples over `seconds`, at(f) its point at progress f ∈ [0, 1].
inline polyp::anim::Stroke strokeOf(double seconds, const std::function<Vec3(double)>& at, int count = 41) {
  polyp::anim::Stroke s;
  for (int k = 0; k < count; ++k)
    s.samples.push_back({seconds * k / (count - 1), at(static_cast<double>(k) / (count - 1))});
  return s;
}

/// The part's own motion toward `effector` along the stroke, deforming as said.
inline polyp::anim::Motion drawn(const polyp::anim::Part& p, int effector, polyp::anim::Deform deform,
                                 const polyp::anim::Stroke& s) {
  polyp::anim::Motion m = polyp::anim::makeMotion(p, effector, s, {}, 0.2);
  m.deform = deform;
  return m;
}

/// An imported clip of 1.6 s: joint j turns about (0.3, 0, 1) by amplitude sin(2π t / 1.6) (j + 1) / J.
inline std::shared_ptr<polyp::anim::Keyframes> swayClip(int joints, double amplitude) {
  auto k = std::make_shared<polyp::anim::Keyframes>();
  k->joints = joints;
  for (int i = 0; i <= 16; ++i) {
    const double t = 0.1 * i;
    k->times.push_back(t);
    k->shifts.push_back(Vec3::Zero());
    for (int j = 0; j < joints; ++j)
      k->rotations.emplace_back(Eigen::AngleAxisd(
          amplitude * std::sin(2.0 * M_PI * t / 1.6) * (j + 1) / joints, Vec3(0.3, 0, 1).normalized()));
  }
  return k;
}

}  // namespace polyp_test
