#pragma once
/// Corrections of an automatic rig (issue 6): split a part at a joint, merge a part into the
/// parent it continues. Pure functions: they return the corrected creature (the app keeps the old
/// one for undo). Skin weights, part labels, attachments and groups follow, and so do the motion
/// layers of the parts involved (MotionLayer::remapped: renumbered where their joints are still on
/// the chain, moved to a chain's new tip when it was cut off); each layer that cannot follow is
/// dropped with its reason in `notes`.

#include <string>
#include <vector>

#include "polyp/anim/creature.h"

namespace polyp::model {

/// Joints `joint`…last of `part` become a new detail ("<name>_tip") attached at that joint;
/// details attached past it move to the new part. Throws Error unless 0 < joint < last.
anim::Creature splitPart(const anim::Creature& creature, int part, int joint,
                         std::vector<std::string>* notes = nullptr);

/// Appends the joints of `child` to its parent's chain and removes it; its details attach to the
/// parent. Throws Error unless `child` attaches at its parent's last joint (it continues it). The
/// parent's layers play on the longer chain; the child's own are dropped (noted).
anim::Creature mergeIntoParent(const anim::Creature& creature, int child,
                               std::vector<std::string>* notes = nullptr);

/// Makes `part` the root. Each part on the way from it up to the old root is turned around at the
/// joint its child on that way attaches to: the joints past it stay one part (the name kept), the
/// joints back to its old root become a part running the other way ("<name>_base"), both details
/// of the junction. Every bone keeps its vertices; parts that stay whole keep their motions, the
/// creature's travel goes to its new root. Throws Error when `part` is already the root.
anim::Creature rerootAt(const anim::Creature& creature, int part, std::vector<std::string>* notes = nullptr);

}  // namespace polyp::model
