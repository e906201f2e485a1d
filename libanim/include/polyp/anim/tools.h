#pragma once
/// The orientation and timing tools (report §3.4.2–3.4.3) applied to a selection: one function
/// each, shared by polyp-cli and the app, returning the parts' new layers so the caller can make
/// the change one undoable step. Every kind of motion takes them (motion/layer.h): all the layers
/// of a part turn and shift together. Units (groups.h) decide which parts share a random value.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "polyp/anim/creature.h"

namespace polyp::anim {

/// What now moves some parts: (part index, its new layers).
using MotionChanges = std::vector<std::pair<int, MotionStack>>;

enum class OrientationMode { Local, Random, Target, Global, Mirror };

struct OrientationTool {
  OrientationMode mode = OrientationMode::Local;
  std::uint64_t seed = 1;       ///< Random
  Vec3 target = Vec3::Zero();   ///< Target, world
  int reference = -1;           ///< Global (required); Local (copy its orientation; else 0)
  Vec3 normal = Vec3::UnitX();  ///< Mirror plane, world (sagittal: x; front: z)
  Vec3 point = Vec3::Zero();
};

/// Orients every part of every unit, all its layers turned by the same amount about its rest axis.
/// Random draws one angle per unit (from its first part); target, global and mirror are geometric
/// and act on each part. Throws Error (nothing changed) when a part has no motion or the
/// reference is missing.
MotionChanges applyOrientation(const Creature& creature, const std::vector<std::vector<int>>& units,
                               const OrientationTool& tool);

enum class TimingMode { Same, Random, Stroke, Anchor };

struct TimingTool {
  TimingMode mode = TimingMode::Same;
  int reference = -1;            ///< whose start time is the base (default: the first part)
  std::uint64_t seed = 1;        ///< Random
  std::optional<Stroke> stroke;  ///< Stroke: the gradient stroke, world
  double at = 0.0;               ///< Anchor: the reference's current scene time (s)
};

/// Times every part of every unit, all its layers shifted by the same amount: same (the
/// reference's start), random (one offset per unit, within its first part's played cycle), stroke
/// (a unit's offset is the mean of its parts' stroke times), anchor (each cycle starts at `at`).
/// Starts are those of each part's lead layer. Throws Error (nothing changed) as above.
MotionChanges applyTiming(const Creature& creature, const std::vector<std::vector<int>>& units,
                          const TimingTool& tool);

}  // namespace polyp::anim
