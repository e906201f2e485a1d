#pragma once
/// A part (the report's *object*, §3.1): a linear skeleton with its own cyclic motion, attached
/// to its parent so that it follows the parent's deformed shape rigidly.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "polyp/anim/keyframes.h"
#include "polyp/anim/secondary.h"
#include "polyp/anim/trajectory.h"
#include "polyp/anim/wave.h"

namespace polyp::anim {

enum class PartKind { Outer, Inner };

/// The report's *correspondence* (§3.1): where a detail's root sits on its parent.
struct Attachment {
  int parentJoint = 0;    ///< joint of the parent chain whose deformed frame carries the detail
  RigidTransform offset;  ///< detail's rest frame expressed in that joint's rest frame
  bool operator==(const Attachment&) const = default;
};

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
  /// (joint_motion.h) the effector nearer the root whose frame carries it.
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
  /// Scene seconds one played cycle lasts (its period at the loop rate).
  double playedLength() const { return played().period() / (loopRate > 0.0 ? loopRate : 1.0); }
  /// Cycle time at scene time t, in [0, period of the played cycle), at the loop rate.
  double cycleTime(double t) const;
  /// The target at scene time t.
  Vec3 target(double t) const { return oriented(played().sample(cycleTime(t))); }
  /// A trajectory point as it plays: mirrored, then turned about the rest axis.
  Vec3 oriented(const Vec3& p) const;
};

struct BakedMotion;

struct Part {
  std::string name;
  int parent = -1;               ///< index in Creature::parts, -1 for the root; parents come first
  RigidTransform restFrame;      ///< part frame in creature coordinates at rest (origin: root joint)
  std::vector<Vec3> restJoints;  ///< part frame, root first, restJoints[0] = 0
  Attachment attachment;         ///< ignored for the root
  PartKind kind = PartKind::Outer;
  /// A rigid part (a shell, a horn) never bends: its motion turns the whole chain about its root,
  /// and no secondary motion deforms it (issue 6, rig corrections).
  bool rigid = false;
  /// The painted stroke this part was rigged from (PaintStroke::id), −1 for a part of a mesh's
  /// skeleton: a repainted shape is rigged again with each part's motion kept through its stroke.
  int paintStroke = -1;
  std::optional<Motion> motion;
  /// An imported clip (keyframes.h): plays, as made, when there is no drawn motion.
  std::shared_ptr<const Keyframes> keyframes;
  /// A wave running along the chain (wave.h), laid over the drawn motion or the clip; a rigid
  /// part does not wave.
  std::optional<TravellingWave> wave;
  /// A cyclic journey of the whole creature (issue 19; the report's §5: "the objects can't be
  /// translated"), on a root part only: the path its root joint follows, drawn from it (a motion
  /// with effector 0, never bending). Velocity skinning feels it: the details trail.
  std::optional<Motion> travel;
  /// Per-joint motions (joint_motion.h): strokes drawn from joints further out, each bending the
  /// joints past its pivot on top of the motion nearer the root; in pivot order. Never on a rigid part.
  std::vector<Motion> jointMotions;
  SecondarySettings secondary;
  /// Derived: the loop a stateful model baked (refreshBakes); never saved, rebuilt on load.
  std::shared_ptr<const BakedMotion> baked;
  /// Derived from the scene loop by refreshDerived: the rate the clip plays at, so it repeats a
  /// whole number of times within the loop (1 when there is no loop).
  double clipRate = 1.0;

  int jointCount() const { return static_cast<int>(restJoints.size()); }
  /// Whether anything moves the part itself: a drawn motion, a clip, a wave, a travel.
  bool animated() const {
    return motion.has_value() || keyframes != nullptr || (wave && !rigid) || travel.has_value() ||
           !jointMotions.empty();
  }
  /// Scene seconds the longest of its cycles lasts as it plays (motions, clip, wave, travel); 0
  /// with none.
  double longestCycle() const;
  /// The periods of its cycles as made, before a scene loop retimes them.
  void madePeriods(std::vector<double>& out) const;
  /// Where the travel has taken the root at scene time t, in the part frame (zero without one, and
  /// where its cycle starts).
  Vec3 travelOffset(double t) const;
  /// Sum of rest bone lengths.
  double chainLength() const;
};

/// Builds a motion from a stroke drawn on `part`, or throws Error naming what is wrong
/// (bad effector, degenerate stroke). Nothing is modified.
Motion makeMotion(const Part& part, int effector, Stroke stroke, StrokeProcessing processing,
                  double startTime, std::vector<StrokeEdit> edits = {});

/// The deformation a stroke asks for when the user leaves it to the stroke (`--deform auto`):
/// the stroke's main direction (of its samples' spread) against the part's root→effector axis —
/// within 30° of it: Stretch; beyond 60°: Bend; between: Both. Given the direction the stroke was
/// drawn along (the view's, in the part frame), both are compared as seen, in the drawing plane.
Deform chooseDeform(const Part& part, int effector, const Stroke& stroke, const Vec3& view = Vec3::Zero());

/// The length scale s of a stretching motion at scene time t, within [0.25, 4]: the target's
/// reach along the rest axis over the effector's rest distance (Stretch), or the target's
/// distance over the effector's distance in the bent chain, `bentReach` (Both: the effector lands
/// on the target); 1 for a bending motion.
double stretchAt(const Part& part, const Motion& motion, double t, double bentReach = 0.0);

/// A travel (Part::travel) from a stroke drawn from the part's root; throws Error when the part
/// is not a root or the stroke is degenerate.
Motion makeTravel(const Part& part, Stroke stroke, StrokeProcessing processing, double startTime,
                  std::vector<StrokeEdit> edits = {});

/// The motion with one more edit, re-derived; throws Error (leaving `motion` as it was) when
/// the edit cannot apply.
Motion withEdit(const Part& part, const Motion& motion, StrokeEdit edit);

}  // namespace polyp::anim
