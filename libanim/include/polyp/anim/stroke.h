#pragma once
/// A stroke as the user drew it: timed points in a part's rest frame. Kept forever; every
/// trajectory is re-derived from it.

#include <vector>

#include "polyp/anim/types.h"

namespace polyp::anim {

struct StrokeSample {
  double t = 0.0;         ///< seconds, on the stroke's own clock (non-decreasing)
  Vec3 p = Vec3::Zero();  ///< target point, part rest frame (origin at the root joint)
};

struct Stroke {
  std::vector<StrokeSample> samples;
  bool operator==(const Stroke& o) const;
};

/// Throws Error when the stroke cannot make a motion: fewer than 2 samples, a NaN or infinite
/// value, times that go backwards, or a duration shorter than one trajectory step.
void validateStroke(const Stroke& stroke);

}  // namespace polyp::anim
