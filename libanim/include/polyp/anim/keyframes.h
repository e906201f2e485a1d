#pragma once
/// Keyframed motion (issue 7): an imported clip (glTF), played as it was made. A part with
/// keyframes and no drawn motion takes its joints' turns from them; no secondary motion is added
/// on top (the clip already holds whatever motion its maker gave it). A drawn motion overrides.

#include <span>
#include <vector>

#include "polyp/anim/types.h"

namespace polyp::anim {

struct Keyframes {
  int joints = 0;               ///< joints per sample (the part's)
  std::vector<double> times;    ///< seconds, increasing, times[0] = 0; the clip loops over times.back()
  std::vector<Quat> rotations;  ///< #times × joints: each joint's frame in the part frame (as bending gives)
  std::vector<Vec3> shifts;     ///< #times: the root joint's displacement in the part frame
  /// #times, or empty (none): the chain's length scale s at each key (a stretching clip, issue 19;
  /// the skin scales by s along the bones and 1/√s across, as a stretching motion's), in [0.25, 4].
  std::vector<double> stretches;
  double duration() const { return times.empty() ? 0.0 : times.back(); }
  /// The length scale at time t (wrapped, linear between keys); 1 without stretches.
  double stretchAt(double t) const;
  /// Throws Error unless the sizes agree, the times increase from 0 and every value is finite.
  void validate() const;
  /// The chain at time t (wrapped into the clip; linear between samples, rotations by slerp):
  /// joint frames and positions in the part frame, bones as long as at rest (stretchAt scales them).
  void sample(double t, std::span<const Vec3> restJoints, std::span<Vec3> positions,
              std::span<Quat> rotations) const;
  bool operator==(const Keyframes&) const = default;
};

}  // namespace polyp::anim
