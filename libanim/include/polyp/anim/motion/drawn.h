#pragma once
/// The part's own drawn motion (report §3.2): its base layer, a stroke drawn from one of its joints
/// (the effector) that bends the chain toward it (§3.2.3), stretches it along its rest axis, or
/// both (issue 19); on a rigid part it turns the whole chain about its root.

#include <memory>
#include <vector>

#include "polyp/anim/motion/layer.h"
#include "polyp/anim/motion/motion.h"

namespace polyp::anim {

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

/// The motion with one more edit, re-derived; throws Error (leaving `motion` as it was) when
/// the edit cannot apply.
Motion withEdit(const Motion& motion, StrokeEdit edit);

/// report §3.4.1: a part's own motion put on another part — its stroke (and edits) scaled by the
/// ratio of chain lengths about the root, everything else kept — with its effector at the same
/// scaled distance along the chain, or `effector` when one is given. Throws Error when that
/// effector is not on the target.
Motion pastedMotion(const Motion& motion, const Part& from, const Part& to, int effector = -1);

/// report §3.4.1: the reference's own drawn motion put in the target's local frame (pastedMotion),
/// its effector retargeted or `effector` when one is given (a log's paste names it). Throws Error
/// when the reference has no drawn motion. (Pasting every layer of a part: MotionStack::carriedTo.)
Motion pasteMotion(const Part& reference, const Part& target, int effector = -1);

/// The part's own motion as a layer (the base; over an imported clip, it plays instead).
std::unique_ptr<MotionLayer> drawnLayer(Motion motion);

/// The part's own drawn motion, or null.
const Motion* ownMotion(const Part& part);
/// The same, to change in place when building a scene in code (a demo, a test); what is derived
/// from it needs refreshDerived after.
Motion* ownMotion(Part& part);
/// Gives the part its own drawn motion (its base layer).
void setOwnMotion(Part& part, Motion motion);
/// Takes the part's own drawn motion away (an imported clip under it plays again); false when it
/// had none.
bool removeOwnMotion(Part& part);

}  // namespace polyp::anim
