#pragma once
/// The demos of the report's §5 (issue 19): creatures its system could not animate.

#include "polyp/anim/scene.h"

namespace polyp::model {

/// A euglena: a spindle body ("body", 21 joints, 60 long) swimming along a closed loop (its
/// travel) while it sways and contracts (bend and stretch), with an inner nucleus and eyespot
/// (PartKind::Inner, carried by the body's skin), and a flagellum from its front beating with a travelling
/// wave that grows toward its tip; a 4 s scene loop. `around`: segments round each tube (0: the skeleton
/// alone).
/// With `animated` false, the same euglena at rest (its inner parts marked, no motion): what the
/// example's strokes animate.
anim::Scene buildEuglena(int around = 32, bool animated = true);

/// A jellyfish: a bell ("bell", a dome 20 tall on a 21-joint axis) that contracts and dilates
/// (a stretch along its axis: narrower when taller, the volume kept) as it swims up and sinks,
/// drifting side to side (its travel), and eight tentacles from its rim, undulating with a slow
/// wave and trailing behind the swim; a 4 s loop. With `animated` false, the same at rest.
anim::Scene buildJellyfish(int around = 32, bool animated = true);

}  // namespace polyp::model
