#pragma once
/// A motion drawn as a stroke (report §3.2): the raw stroke, how it was processed, and the cycle
/// derived from both. Three layer kinds are made of one (motion/stroke_layer.h): the part's own
/// motion, a per-joint motion and a travel.

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "polyp/anim/trajectory.h"

namespace polyp::anim {

/// What a drawn motion does to its part (issue 19): bend toward the stroke (the report's law),
/// stretch and shorten along its rest axis (contraction–dilatation: the length scales by s, the
/// section by 1/√s, so the volume is kept), or both (bend toward the target and reach it).
enum class Deform { Bend, Stretch, Both };

/// "bend", "stretch" or "both": a deformation's name in files and on the command line.
const char* deformName(Deform deform);
/// The deformation of that name, or none for another word.
std::optional<Deform> deformNamed(std::string_view name);

/// A drawn motion: the raw stroke, how it was processed, and the trajectory derived from both.
struct Motion {
  int effector = 1;  ///< joint number, root = 0
  /// The joint it pivots on: 0 (the root) for the part's own motion; for a per-joint motion
  /// (motion/joint.h) the effector nearer the root whose frame carries it.
  int from = 0;
  Stroke stroke;  ///< as drawn, part rest frame; never modified
  StrokeProcessing processing;
  std::vector<StrokeEdit> edits;  ///< fixes drawn over it, in order (redraw a window, continue)
  double startTime = 0.0;         ///< scene time (s) at which the trajectory's first point plays
  Trajectory trajectory;          ///< derived from stroke + processing by makeTrajectory
  bool syncToParent = false;      ///< play time-warped onto the parent's turns (sync.h)
  /// report §3.4.2: the trajectory turned by this angle (rad) about the part's rest axis (+y of
  /// its frame, through the root), so the part never stretches.
  double orientation = 0.0;
  /// A mirror plane in the part frame (unit normal, offset: n·p = offset), applied before the
  /// orientation; absent when not mirrored.
  std::optional<Eigen::Vector4d> mirror;
  Deform deform = Deform::Bend;
  /// Derived by refreshDerived when syncToParent: the warped cycle and the scene time it starts.
  std::shared_ptr<const Trajectory> synced;
  double syncedStart = 0.0;
  /// Derived from the scene loop by refreshDerived: the playback rate that makes this cycle repeat
  /// a whole number of times within the loop (1 when there is no loop).
  double loopRate = 1.0;

  /// The cycle that plays: the synchronized one when there is one, else the drawn one.
  const Trajectory& played() const { return synced ? *synced : trajectory; }
  /// Scene time at which a played cycle starts.
  double playedStart() const { return synced ? syncedStart : startTime; }
  /// Scene seconds one played cycle lasts (its period at the loop rate).
  double playedLength() const { return played().period() / (loopRate > 0.0 ? loopRate : 1.0); }
  /// Cycle time at scene time t, in [0, period of the played cycle), at the loop rate.
  double cycleTime(double t) const { return wrapInto((t - playedStart()) * loopRate, played().period()); }
  /// The target at scene time t.
  Vec3 target(double t) const { return oriented(played().sample(cycleTime(t))); }
  /// A trajectory point as it plays: mirrored, then turned about the rest axis.
  Vec3 oriented(const Vec3& p) const;
  /// The same with no orientation turn (the mirror only): where a stroke point lies before the
  /// orientation tools turn it.
  Vec3 unturned(const Vec3& p) const;
};

/// A motion from its stroke, processing and edits, the trajectory derived; throws Error on a
/// degenerate stroke or start time. The effector is not checked (the layer's maker does).
Motion assembleMotion(int effector, Stroke stroke, StrokeProcessing processing, double startTime,
                      std::vector<StrokeEdit> edits = {});

/// The same motion from another stroke (and edits): its processing, timing, sync, turn, mirror
/// and deformation kept, the trajectory derived again. Throws Error (nothing changed) on a bad
/// stroke.
Motion restroked(const Motion& motion, Stroke stroke, std::vector<StrokeEdit> edits);

}  // namespace polyp::anim
