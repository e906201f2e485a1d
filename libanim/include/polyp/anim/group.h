#pragma once
/// Group tools (report §3.4): copy-paste retargeting of a motion onto similar parts, and the
/// selections they apply to.

#include <cstdint>
#include <vector>

#include "polyp/anim/creature.h"

namespace polyp::anim {

/// The target's joint whose rest distance to its root is closest to that of the reference's
/// effector times `scale` (report §3.4.1 at scale 1, for parts of one size; pasting passes the
/// ratio of chain lengths, so the effector sits at the same fraction of the chain as the
/// stroke it is scaled with), never the root itself.
int retargetedEffector(const Part& reference, int effector, const Part& target, double scale = 1.0);

/// Parts sharing the reference's parent (not the reference itself).
std::vector<int> siblingsOf(const Creature& creature, int reference);

/// Parts whose chain length and joint count are both within `tolerance` (relative) of the
/// reference's (not the reference itself).
std::vector<int> similarTo(const Creature& creature, int reference, double tolerance = 0.2);

}  // namespace polyp::anim

namespace polyp::anim {

/// report §3.4.2, random orientation offset: a reproducible angle in [0, 2π) for a part.
double randomOrientation(std::uint64_t seed, int part);

/// report §3.4.2, target: the turn about the part's rest axis that brings where its motion
/// reaches (its lead layer's reach: a drawn stroke's end) closest to a world point (closed form:
/// the angle between their projections). Throws Error when the part has no motion.
double orientationToward(const Creature& creature, int part, const Vec3& worldTarget);

/// Global orientation (the report's unimplemented tool): the turn that aligns the part's
/// heading (its lead layer's: a stroke's first → last point) with the reference's, in world space.
double globalOrientation(const Creature& creature, int reference, int part);

/// Mirroring (unimplemented in the report): every layer of the part reflected across a world
/// plane; mirroring again across the same plane gives the original back.
MotionStack mirroredLayers(const Creature& creature, int part, const Vec3& normal, const Vec3& point);

}  // namespace polyp::anim

namespace polyp::anim {

/// report §3.4.3, random timing offset: a reproducible offset in [0, period) for a part.
double randomTimingOffset(std::uint64_t seed, int part, double period);

/// report §3.4.3, stroke offset: the time (s) of the gradient stroke's point nearest to the
/// part's effector at rest (world), counted from the stroke's first sample.
double strokeTimingOffset(const Creature& creature, int part, const Stroke& worldStroke);

}  // namespace polyp::anim
