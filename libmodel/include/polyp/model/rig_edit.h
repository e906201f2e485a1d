#pragma once
/// Corrections of an automatic rig (issue 6): split a part at a joint, merge a part into the
/// parent it continues. Pure functions: they return the corrected creature (the app keeps the old
/// one for undo). Skin weights, part labels, attachments and groups follow; the motions of the
/// parts involved are cleared (their joints changed).

#include "polyp/anim/creature.h"

namespace polyp::model {

/// Joints `joint`…last of `part` become a new detail ("<name>_tip") attached at that joint;
/// details attached past it move to the new part. Throws Error unless 0 < joint < last.
anim::Creature splitPart(const anim::Creature& creature, int part, int joint);

/// Appends the joints of `child` to its parent's chain and removes it; its details attach to the
/// parent. Throws Error unless `child` attaches at its parent's last joint (it continues it).
anim::Creature mergeIntoParent(const anim::Creature& creature, int child);

/// Makes `part` the root. Each part on the way from it up to the old root is turned around at the
/// joint its child on that way attaches to: the joints past it stay one part (the name kept), the
/// joints back to its old root become a part running the other way ("<name>_base"), both details
/// of the junction. Every bone keeps its vertices; details elsewhere keep their motions. Throws
/// Error when `part` is already the root.
anim::Creature rerootAt(const anim::Creature& creature, int part);

}  // namespace polyp::model
