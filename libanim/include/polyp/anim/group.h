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

/// report §3.4.1: the reference's motion put in the target's local frame — its raw stroke (and
/// edits) scaled by the ratio of chain lengths, its processing, timing and sync choice kept —
/// with the effector at the same scaled distance along the chain (or `effector`, when one is
/// given). Works across joint counts and sizes. Throws Error when the reference has no motion.
Motion pasteMotion(const Part& reference, const Part& target, int effector = -1);

/// The reference's per-joint motions (joint_motion.h) put on the target as pasteMotion puts its
/// motion: strokes scaled by the ratio of chain lengths, pivot and effector at the same scaled
/// distances along the chain; one whose pivot and effector fall on one joint of the target is
/// left out. Empty when the reference has none.
std::vector<Motion> pasteJointMotions(const Part& reference, const Part& target);

/// Parts sharing the reference's parent (not the reference itself).
std::vector<int> siblingsOf(const Creature& creature, int reference);

/// Parts whose chain length and joint count are both within `tolerance` (relative) of the
/// reference's (not the reference itself).
std::vector<int> similarTo(const Creature& creature, int reference, double tolerance = 0.2);

}  // namespace polyp::anim

namespace polyp::anim {

/// report §3.4.2, random orientation offset: a reproducible angle in [0, 2π) for a part.
double randomOrientation(std::uint64_t seed, int part);

/// report §3.4.2, target: the turn about the part's rest axis that brings the end of its drawn
/// stroke closest to a world point (closed form: the angle between their projections).
double orientationToward(const Creature& creature, int part, const Vec3& worldTarget);

/// Global orientation (the report's unimplemented tool): the turn that aligns the part's
/// orientation axis (its stroke's first → last point) with the reference's, in world space.
double globalOrientation(const Creature& creature, int reference, int part);

/// Mirroring (unimplemented in the report): reflects the part's played trajectory across a world
/// plane; mirroring again across the same plane gives the original back.
void mirrorMotion(const Creature& creature, int part, const Vec3& normal, const Vec3& point, Motion& motion);

}  // namespace polyp::anim

namespace polyp::anim {

/// report §3.4.3, random timing offset: a reproducible offset in [0, period) for a part.
double randomTimingOffset(std::uint64_t seed, int part, double period);

/// report §3.4.3, stroke offset: the time (s) of the gradient stroke's point nearest to the
/// part's effector at rest (world), counted from the stroke's first sample.
double strokeTimingOffset(const Creature& creature, int part, const Stroke& worldStroke);

}  // namespace polyp::anim
