#pragma once
/// The demos of the report's §5 (issue 19): creatures its system could not animate.

#include "polyp/anim/scene.h"

namespace polyp::model {

/// A euglena: a spindle body ("body", 21 joints, 60 long) swimming along a closed loop (its
/// travel) while it sways and contracts (bend and stretch), with an inner nucleus and eyespot
/// (PartKind::Inner, carried by the body's skin), and a flagellum from its front beating with a travelling
/// wave that grows toward its tip; a 4 s scene loop. `around`: segments round each tube (0: the skeleton
/// alone).
anim::Scene buildEuglena(int around = 32);

}  // namespace polyp::model
