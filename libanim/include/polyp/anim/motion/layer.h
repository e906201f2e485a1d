#pragma once
/// Motion layers (issue 27): everything that moves a part is a layer of its stack
/// (motion/stack.h), behind this one interface — a drawn bend, stretch or both, an imported clip,
/// a per-joint stroke, a travelling wave, a travel. Each kind answers every question a tool asks
/// in one place (its file in src/motion/): its pose at t, its cycle and how the loop retimes it,
/// how it goes onto another part, turns, shifts in time, follows a rig edit, checks itself,
/// describes itself. A kind that cannot do something throws an Error that names it and says why.
/// Learned from ozz-animation (a base pose, then additive layers) and Blender's NLA strips (each
/// with its own start and rate).

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "polyp/anim/types.h"

namespace polyp::anim {

struct Part;
struct Motion;
struct Trajectory;

/// The kinds, for the places that must tell them apart: the project file and the glTF exporter.
enum class LayerKind { Drawn, Joint, Wave, Travel, Clip };

/// The order a stack poses its layers in: the base sets the chain (of two base layers, a drawn
/// motion over an imported clip, the drawn one plays), per-joint motions bend it further out from
/// their pivots (nearest the root first), a wave runs over it, the travel moves the root.
enum class Stage { Base = 0, Joint = 1, Wave = 2, Travel = 3 };

/// A part's chain as its layers pose it, in the part frame.
struct ChainPose {
  std::span<Vec3> positions;  ///< #J joint positions
  std::span<Quat> rotations;  ///< #J joint frames from rest
  double stretch = 1.0;       ///< the chain's length scale s, applied after every stage
};

/// What a layer says of itself (info --json, the Properties panel, the timeline).
struct LayerInfo {
  std::string kind;     ///< "bend", "stretch", "both", "per-joint", "wave", "travel" or "clip"
  std::string name;     ///< for a person: "the wave", "the per-joint motion of joint 12"
  double start = 0.0;   ///< scene time at which a played cycle starts
  double cycle = 0.0;   ///< scene seconds a played cycle lasts
  double made = 0.0;    ///< seconds a cycle lasts as made (drawn, imported), before any retiming
  int effector = -1;    ///< the joint it drives, -1 for none
  int pivot = -1;       ///< the joint it pivots on, -1 for none
  std::string summary;  ///< one line for a person: "wave: 25°, 0.70 part lengths long"
  /// What else a person may want to read of it, by name (a wave's amplitude_deg, wavelength, decay).
  std::vector<std::pair<std::string, double>> values;
};

/// A layer's turn (report §3.4.2): mirrored across a plane of the part frame (unit normal n,
/// offset d: n·p = d; none: not mirrored), then turned by `angle` (rad) about the part's rest axis
/// (+y through its root). A drawn target is mirrored across the plane itself; a chain's own
/// motion (a wave, a clip) across the parallel plane through the root.
struct Turn {
  double angle = 0.0;
  std::optional<Eigen::Vector4d> mirror;
  bool operator==(const Turn&) const = default;
};

/// Where the joints of a part went in a rig edit (split, merge, re-root): the old part, the new
/// one, and per old joint its number in the new chain (-1: not in it). A layer follows when the
/// new chain keeps its root and frame and the joints it drives (renumbered, or moved to the new
/// tip when they were cut off).
struct ChainMap {
  const Part& from;
  const Part& to;
  std::vector<int> joints;
};

/// The joint of `map.to` that takes old joint `joint`: its own place when it is still in the new
/// chain, else the new chain's last joint that came from the old one's joints before it (a chain
/// cut short: the effector moves to its new tip); -1 when none did. Throws Error when the new
/// chain does not start at the old root in the same frame (re-rooted pieces).
int remappedJoint(const ChainMap& map, int joint);

class MotionLayer {
 public:
  virtual ~MotionLayer() = default;
  virtual std::unique_ptr<MotionLayer> clone() const = 0;
  virtual LayerKind kind() const = 0;
  virtual Stage stage() const = 0;
  /// Which layer of its stage it is, one a slot: a per-joint motion's effector; in the base, 0 for
  /// an imported clip and 1 for a drawn motion (which plays over it); 0 for the other kinds.
  virtual int slot() const { return 0; }
  /// Its order within the stage: a per-joint motion's pivot (nearest the root first), else 0.
  virtual int order() const { return slot(); }

  // ---- The pose --------------------------------------------------------------------------------
  /// Whether it moves this part (a wave or a per-joint motion on a rigid part does not).
  virtual bool plays(const Part& part) const;
  /// Its contribution at scene time t: a base layer sets the chain and its stretch, the others
  /// move it on. Only called when it plays.
  virtual void apply(const Part& part, double t, ChainPose& pose) const = 0;
  /// Where it has moved the part's root at t (part frame): a travel; zero for the others.
  virtual Vec3 rootShift(double t) const;
  /// Whether it moves the whole creature (a travel): it belongs to the creature's root, wherever a
  /// rig edit puts the root.
  virtual bool movesCreature() const { return false; }

  // ---- Secondary motion ------------------------------------------------------------------------
  /// Whether secondary motion is laid over it (an imported clip plays as made: its maker's own
  /// secondary motion is in it).
  virtual bool takesSecondary() const { return true; }
  /// Whether it is the part's own stroke: the part follows it while its attachment moves slowly
  /// and hands over to the sway its ancestors induce when fast (report eq. 6).
  virtual bool ownStroke() const { return false; }
  /// The joint it drives toward its target (a mass-spring's effector spring), -1 for none.
  virtual int effector() const { return -1; }
  /// Own velocity skinning (report §3.2.4): each joint frame's angular velocity at t (part frame,
  /// rad/s) as felt with a lag — its exponential average over the past with time constant `lag`
  /// (s), a pure function of t; lag 0: the velocity at t. False when it lends none.
  virtual bool angularVelocity(const Part& part, double t, double lag, std::span<Vec3> omega) const;

  // ---- Time: a strip with its own start and rate -----------------------------------------------
  /// Scene time at which its cycle starts, as the user set it.
  virtual double start() const = 0;
  /// Scene time at which a played cycle starts (a synchronized one starts on a parent's turn).
  virtual double playedStart() const { return start(); }
  /// Seconds a cycle lasts as made, before a scene loop retimes it.
  virtual double madePeriod() const = 0;
  /// Scene seconds a cycle lasts as it plays.
  virtual double playedPeriod() const = 0;
  /// Derived, by refreshDerived: the rate (> 0) at which the cycle plays, so it repeats a whole
  /// number of times within the scene loop.
  virtual void setRate(double rate) = 0;
  /// The same layer with its cycle starting at scene time t (the timing tools).
  virtual std::unique_ptr<MotionLayer> startingAt(double t) const = 0;
  /// The same layer synchronized to its parent's turns, or not (report §3.3.3); throws Error for a
  /// kind without turns of its own.
  virtual std::unique_ptr<MotionLayer> synced(bool on) const;
  /// Whether it is synchronized to its parent.
  virtual bool isSynced() const { return false; }
  /// Derived, by refreshDerived: its cycle warped onto the parent's turns and the scene time that
  /// starts (null: it plays as drawn). Only a synchronized layer keeps it.
  virtual void setSyncedCycle(std::shared_ptr<const Trajectory> /*cycle*/, double /*start*/) {}

  // ---- Orientation -----------------------------------------------------------------------------
  virtual Turn turn() const = 0;
  /// The same layer playing with another turn.
  virtual std::unique_ptr<MotionLayer> turned(const Turn& turn) const = 0;
  /// Where it reaches (part frame; mirrored, not turned): what a target orientation aims.
  virtual Vec3 reach(const Part& part) const = 0;
  /// Which way it goes (part frame; mirrored, not turned): what global orientation aligns.
  virtual Vec3 heading(const Part& part) const = 0;

  // ---- Other parts, other rigs -----------------------------------------------------------------
  /// The layer put on another part (paste, report §3.4.1): scaled by the ratio of chain lengths,
  /// its joints at the same fractions of the chain. Throws Error naming the kind when it cannot go
  /// there (a travel onto a detail, a wave onto a rigid part).
  virtual std::unique_ptr<MotionLayer> carriedTo(const Part& from, const Part& to) const = 0;
  /// The layer on the part a rig edit made of its own (see ChainMap); throws Error with the reason
  /// it cannot follow.
  virtual std::unique_ptr<MotionLayer> remapped(const ChainMap& map) const = 0;

  // ---- Check, describe, export -----------------------------------------------------------------
  /// Throws Error (naming the kind, not the part) when it cannot play on this part.
  virtual void validate(const Part& part) const = 0;
  virtual LayerInfo info() const = 0;
  /// The drawn motion behind it (the part's own, a per-joint one, a travel), or null: what stroke
  /// fixes and the Motion panel's processing change, and what the aids draw.
  virtual const Motion* stroke() const { return nullptr; }
  /// The same layer made from another drawn motion (a fix, new processing); throws Error for a
  /// kind with no stroke.
  virtual std::unique_ptr<MotionLayer> withStroke(const Part& part, Motion motion) const;
  /// Whether it may scale the chain (the skin then scales along its bones: glTF section nodes).
  virtual bool stretches(const Part&) const { return false; }
  /// The scene times in [0, length] at which it has keys of its own (an imported clip's), for an
  /// export to keep.
  virtual void keyTimes(double /*length*/, std::vector<double>& /*out*/) const {}
};

/// Its name for a person (LayerInfo::name).
inline std::string layerName(const MotionLayer& layer) {
  return layer.info().name;
}

}  // namespace polyp::anim
