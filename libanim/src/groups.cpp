#include "polyp/anim/groups.h"

#include <algorithm>
#include <set>

#include "polyp/anim/message.h"

namespace polyp::anim {

namespace {
void collect(const Creature& creature, int g, std::set<int>& parts, std::vector<bool>& visiting) {
  const Group& group = creature.groups.at(static_cast<std::size_t>(g));
  if (visiting[static_cast<std::size_t>(g)]) {
    throw Error(message("group '", group.name, "' contains itself through its sub-groups"));
  }
  visiting[static_cast<std::size_t>(g)] = true;
  parts.insert(group.parts.begin(), group.parts.end());
  for (const int sub : group.groups) collect(creature, sub, parts, visiting);
  visiting[static_cast<std::size_t>(g)] = false;
}
}  // namespace

std::vector<int> groupMembers(const Creature& creature, int g) {
  std::set<int> parts;
  std::vector<bool> visiting(creature.groups.size(), false);
  collect(creature, g, parts, visiting);
  return {parts.begin(), parts.end()};
}

std::vector<std::vector<int>> groupUnits(const Creature& creature, int g) {
  const Group& group = creature.groups.at(static_cast<std::size_t>(g));
  if (group.groups.empty()) return singleUnits(groupMembers(creature, g));
  std::vector<std::vector<int>> units;
  for (const int sub : group.groups) units.push_back(groupMembers(creature, sub));
  for (const int part : group.parts) units.push_back({part});
  return units;
}

std::vector<std::vector<int>> singleUnits(const std::vector<int>& parts) {
  std::vector<std::vector<int>> units;
  for (const int part : parts) units.push_back({part});
  return units;
}

void validateGroups(const Creature& creature) {
  const int partCount = static_cast<int>(creature.parts.size());
  const int groupCount = static_cast<int>(creature.groups.size());
  for (int g = 0; g < groupCount; ++g) {
    const Group& group = creature.groups[static_cast<std::size_t>(g)];
    const std::string where = message("creature '", creature.name, "', group ", g);
    if (group.name.empty()) throw Error(where + " has no name");
    if (creature.findGroup(group.name) != g)
      throw Error(message(where, ": the name '", group.name, "' is used twice"));
    for (const int p : group.parts) {
      if (p < 0 || p >= partCount)
        throw Error(message(where, " ('", group.name, "'): part ", p, " does not exist"));
    }
    for (const int sub : group.groups) {
      if (sub < 0 || sub >= groupCount) {
        throw Error(message(where, " ('", group.name, "'): sub-group ", sub, " does not exist"));
      }
    }
  }
  for (int g = 0; g < groupCount; ++g) (void)groupMembers(creature, g);  // throws on a cycle
}

std::vector<Group> withGroup(const Creature& creature, Group group) {
  Creature check;
  check.name = creature.name;
  check.parts = creature.parts;
  check.groups = creature.groups;
  const int existing = creature.findGroup(group.name);
  if (existing >= 0)
    check.groups[static_cast<std::size_t>(existing)] = std::move(group);
  else
    check.groups.push_back(std::move(group));
  validateGroups(check);
  return check.groups;
}

std::vector<Group> withoutGroup(const Creature& creature, int g) {
  std::vector<Group> out;
  for (int i = 0; i < static_cast<int>(creature.groups.size()); ++i) {
    if (i == g) continue;
    Group copy = creature.groups[static_cast<std::size_t>(i)];
    std::erase(copy.groups, g);
    for (int& sub : copy.groups) sub -= sub > g ? 1 : 0;
    out.push_back(std::move(copy));
  }
  return out;
}

}  // namespace polyp::anim
