#pragma once
/// Keyframed motion (issue 7): an imported clip (glTF), played as it was made — a base layer
/// that takes its joints' turns from the keys; no secondary motion is added on top (the clip
/// already holds whatever motion its maker gave it). A drawn motion on the part plays over it.

#include <memory>
#include <span>
#include <vector>

#include "polyp/anim/motion/layer.h"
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

/// A clip as a layer: it starts at scene time `start` and plays with a turn (its joint frames
/// mirrored, then turned about the rest axis).
std::unique_ptr<MotionLayer> clipLayer(std::shared_ptr<const Keyframes> clip, double start = 0.0,
                                       Turn turn = {});
/// The keys of a clip layer as made (before its turn), or null for another kind.
std::shared_ptr<const Keyframes> clipOf(const MotionLayer& layer);
/// The part's imported clip layer, or null.
const MotionLayer* clipLayerOf(const Part& part);
/// The keys of the part's imported clip, or null.
std::shared_ptr<const Keyframes> clipOf(const Part& part);

}  // namespace polyp::anim
