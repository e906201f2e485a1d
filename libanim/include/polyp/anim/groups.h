#pragma once
/// Named groups of parts and groups of groups (issue 5): membership, the units a tool treats
/// alike, and edits that keep every index valid.

#include <vector>

#include "polyp/anim/creature.h"

namespace polyp::anim {

/// Every part in group g and, recursively, in its sub-groups: sorted, each part once.
std::vector<int> groupMembers(const Creature& creature, int g);

/// The units a tool treats alike. A group without sub-groups: one unit per part. A group of groups:
/// one unit per sub-group (all its members), plus one per part listed directly — so the petals
/// of one flower share a random timing offset while the flowers differ.
std::vector<std::vector<int>> groupUnits(const Creature& creature, int g);

/// One unit per part, for a plain selection.
std::vector<std::vector<int>> singleUnits(const std::vector<int>& parts);

/// Throws Error naming the first problem: an empty or repeated name, a bad part or group index,
/// a group containing itself (directly or through its sub-groups).
void validateGroups(const Creature& creature);

/// The creature's groups with `group` added (or replacing the one of the same name); throws
/// Error (nothing changed) when the result would be invalid.
std::vector<Group> withGroup(const Creature& creature, Group group);

/// The creature's groups without group g; groups that contained it lose it, indices renumbered.
std::vector<Group> withoutGroup(const Creature& creature, int g);

}  // namespace polyp::anim
