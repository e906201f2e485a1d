#include "polyp/model/rig_edit.h"

#include <algorithm>

#include "polyp/anim/message.h"
#include "polyp/model/rig.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using anim::Vec3;

namespace {

std::vector<Vec3> worldJoints(const anim::Part& p) {
  std::vector<Vec3> out;
  for (const auto& j : p.restJoints) out.push_back(p.restFrame * j);
  return out;
}

/// Rebuilds the skin's joint indices through `jointMap` (old creature-wide index → new) and the
/// part labels from each vertex's heaviest joint's part.
void remapSkin(anim::Creature& c, const std::vector<int>& jointMap) {
  std::vector<int> jointPart;
  for (std::size_t p = 0; p < c.parts.size(); ++p)
    jointPart.insert(jointPart.end(), c.parts[p].jointCount(), static_cast<int>(p));
  for (std::size_t v = 0; v < c.skin.vertexCount(); ++v) {
    int heaviest = 0;
    for (int k = 0; k < anim::SkinBinding::kMaxInfluences; ++k) {
      auto& j = c.skin.joints[v][static_cast<std::size_t>(k)];
      j = static_cast<std::uint32_t>(jointMap[j]);
      if (c.skin.weights[v][static_cast<std::size_t>(k)] >
          c.skin.weights[v][static_cast<std::size_t>(heaviest)])
        heaviest = k;
    }
    c.skin.vertexPart[v] = jointPart[c.skin.joints[v][static_cast<std::size_t>(heaviest)]];
  }
}

/// Offset of a detail in the rest frame of its parent's joint.
anim::RigidTransform offsetOf(const anim::Creature& c, int parent, int joint,
                              const anim::RigidTransform& detail) {
  return c.restJointFrame(parent, joint).inverse() * detail;
}

}  // namespace

anim::Creature splitPart(const anim::Creature& creature, int part, int joint) {
  const anim::Part& p = creature.parts.at(static_cast<std::size_t>(part));
  if (joint <= 0 || joint >= p.jointCount() - 1) {
    throw Error(
        message("split ", p.name, " at a joint between its first and last (1 to ", p.jointCount() - 2, ")"));
  }
  const std::vector<int> oldOffsets = creature.jointOffsets();
  const std::vector<Vec3> world = worldJoints(p);
  anim::Creature c = creature;
  anim::Part head = p, tip;
  head.restJoints.resize(static_cast<std::size_t>(joint) + 1);
  head.motion.reset();
  tip.name = p.name + "_tip";
  tip.parent = part;
  tip.kind = p.kind;
  tip.secondary = p.secondary;
  tip.restFrame = frameAlong(world[static_cast<std::size_t>(joint)], world.back());
  for (std::size_t k = static_cast<std::size_t>(joint); k < world.size(); ++k)
    tip.restJoints.push_back(tip.restFrame.inverse() * world[k]);
  tip.restJoints.front() = Vec3::Zero();
  c.parts[static_cast<std::size_t>(part)] = head;
  c.parts.insert(c.parts.begin() + part + 1, tip);
  const int q = part + 1;
  c.parts[static_cast<std::size_t>(q)].attachment = {joint, offsetOf(c, part, joint, tip.restFrame)};
  // Indices after the split part move up by one; details past the joint move to the tip.
  for (std::size_t i = static_cast<std::size_t>(q) + 1; i < c.parts.size(); ++i) {
    anim::Part& d = c.parts[i];
    if (d.parent > part) ++d.parent;
    if (d.parent == part && d.attachment.parentJoint > joint) {
      d.parent = q;
      d.attachment.parentJoint -= joint;
      d.attachment.offset = offsetOf(c, q, d.attachment.parentJoint, d.restFrame);
    }
  }
  // Joints: the split part's joint k ≥ joint (and the bone it starts) now belong to the tip.
  const std::vector<int> newOffsets = c.jointOffsets();
  std::vector<int> map(static_cast<std::size_t>(creature.jointCount()));
  for (std::size_t i = 0; i < creature.parts.size(); ++i) {
    const int newIndex = static_cast<int>(i) + (static_cast<int>(i) > part ? 1 : 0);
    for (int k = 0; k < creature.parts[i].jointCount(); ++k) {
      int target = newOffsets[static_cast<std::size_t>(newIndex)] + k;
      if (static_cast<int>(i) == part && k >= joint)
        target = newOffsets[static_cast<std::size_t>(q)] + (k - joint);
      map[static_cast<std::size_t>(oldOffsets[i] + k)] = target;
    }
  }
  remapSkin(c, map);
  for (auto& g : c.groups) {
    for (int& m : g.parts) m += m > part ? 1 : 0;
  }
  c.validate();
  return c;
}

anim::Creature mergeIntoParent(const anim::Creature& creature, int child) {
  const anim::Part& d = creature.parts.at(static_cast<std::size_t>(child));
  if (d.parent < 0) throw Error("the root has no parent to merge into");
  const int part = d.parent;
  const anim::Part& p = creature.parts[static_cast<std::size_t>(part)];
  if (d.attachment.parentJoint != p.jointCount() - 1) {
    throw Error(message(d.name, " attaches in the middle of ", p.name,
                        ": only a part that continues its parent's ", "end can merge into it"));
  }
  const std::vector<int> oldOffsets = creature.jointOffsets();
  anim::Creature c = creature;
  anim::Part& merged = c.parts[static_cast<std::size_t>(part)];
  const int base = merged.jointCount();
  for (const auto& w : worldJoints(d)) merged.restJoints.push_back(merged.restFrame.inverse() * w);
  merged.motion.reset();
  c.parts.erase(c.parts.begin() + child);
  for (std::size_t i = static_cast<std::size_t>(child); i < c.parts.size(); ++i) {
    anim::Part& g = c.parts[i];
    if (g.parent == child) {
      g.parent = part;
      g.attachment.parentJoint += base;
      g.attachment.offset = offsetOf(c, part, g.attachment.parentJoint, g.restFrame);
    } else if (g.parent > child) {
      --g.parent;
    }
  }
  const std::vector<int> newOffsets = c.jointOffsets();
  std::vector<int> map(static_cast<std::size_t>(creature.jointCount()));
  for (std::size_t i = 0; i < creature.parts.size(); ++i) {
    for (int k = 0; k < creature.parts[i].jointCount(); ++k) {
      int target;
      if (static_cast<int>(i) == child) {
        target = newOffsets[static_cast<std::size_t>(part)] + base + k;
      } else {
        target = newOffsets[i - (static_cast<int>(i) > child ? 1 : 0)] + k;
      }
      map[static_cast<std::size_t>(oldOffsets[i] + k)] = target;
    }
  }
  remapSkin(c, map);
  for (std::size_t gi = 0; gi < c.groups.size(); ++gi) {
    auto& members = c.groups[gi].parts;
    const bool hadChild = std::find(members.begin(), members.end(), child) != members.end();
    std::erase(members, child);
    for (int& m : members) m -= m > child ? 1 : 0;
    if (hadChild && std::find(members.begin(), members.end(), part) == members.end()) {
      members.push_back(part);  // the merged part stays in the child's groups
      std::sort(members.begin(), members.end());
    }
  }
  c.validate();
  return c;
}

}  // namespace polyp::model
