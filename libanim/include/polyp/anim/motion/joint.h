#pragma once
/// Per-joint motions (issue 19; the report's §5: "being able to draw one trajectory per joint
/// instead of one trajectory per object would make it possible to create more complex
/// animations"): a second stroke drawn from a joint further out than the part's effector gives
/// that joint its own trajectory, on top of the part's motion.
///
/// Each is a Motion whose `from` is its pivot — the effector nearer the root (of the part's own
/// motion or of another per-joint one). The pivot's frame, as the motions nearer the root pose
/// it, carries the stroke; the joints past the pivot bend (the report's law, from their posed
/// shape) so that the motion's effector points from the pivot at its target.

#include <memory>
#include <vector>

#include "polyp/anim/motion/layer.h"
#include "polyp/anim/motion/motion.h"

namespace polyp::anim {

/// A per-joint motion from a stroke drawn from `effector`, pivoting on joint `from` (1 ≤ from <
/// effector < #J). The stroke is in the part's rest frame as the pivot carries it: the shape of
/// the chain up to the pivot at rest (pivotStroke turns one drawn on the posed part into that).
/// Throws Error naming what is wrong.
Motion makeJointMotion(const Part& part, int from, int effector, Stroke stroke, StrokeProcessing processing,
                       double startTime, std::vector<StrokeEdit> edits = {});

/// The pivot a stroke drawn from `effector` gets: the furthest effector short of it among the
/// part's motions (its own and per-joint ones); 0 when there is none (the stroke is then the
/// part's own motion).
int pivotFor(const Part& part, int effector);

/// A per-joint motion as a layer.
std::unique_ptr<MotionLayer> jointLayer(Motion motion);

/// Sets `motion` among the part's per-joint motions, replacing one from the same effector, in
/// pivot order (nearest the root first).
void setJointMotion(Part& part, Motion motion);

/// Removes the per-joint motion of that effector; false when there is none.
bool removeJointMotion(Part& part, int effector);

/// The part's per-joint motions, in pivot order.
std::vector<const Motion*> jointMotions(const Part& part);

/// A stroke drawn in the part frame on the part as posed at scene time t, in the terms a
/// per-joint motion pivoting on `from` keeps: each sample p ↦ q_from + R⁻¹ (p − P), (P, R) the
/// pivot's pose at t (the part's own motion and the per-joint ones nearer the root; no wave, no
/// stretch), q_from its rest position. Played back at t, its first sample is where it was drawn.
Stroke pivotStroke(const Part& part, int from, double t, const Stroke& drawn);

}  // namespace polyp::anim
