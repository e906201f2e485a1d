#include "polyp/model/rig/rig_edit.h"

#include <algorithm>

#include "polyp/anim/message.h"
#include "polyp/model/rig/rig.h"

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

/// What moved `from`, on `to`: its joint k is `to`'s joints[k] (-1: gone); what cannot follow is
/// dropped, noted.
anim::MotionStack follow(const anim::Part& from, const anim::Part& to, std::vector<int> joints,
                         std::vector<std::string>* notes) {
  return from.layers.remapped({from, to, std::move(joints)}, notes);
}

/// The first `count` joints of a chain, numbered as they were.
std::vector<int> firstJoints(int jointCount, int count) {
  std::vector<int> j(static_cast<std::size_t>(jointCount), -1);
  for (int k = 0; k < std::min(count, jointCount); ++k) j[static_cast<std::size_t>(k)] = k;
  return j;
}

/// Offset of a detail in the rest frame of its parent's joint.
anim::RigidTransform offsetOf(const anim::Creature& c, int parent, int joint,
                              const anim::RigidTransform& detail) {
  return c.restJointFrame(parent, joint).inverse() * detail;
}

}  // namespace

anim::Creature splitPart(const anim::Creature& creature, int part, int joint,
                         std::vector<std::string>* notes) {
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
  head.layers = follow(p, head, firstJoints(p.jointCount(), joint + 1), notes);
  tip.name = p.name + "_tip";
  tip.parent = part;
  tip.kind = p.kind;
  tip.secondary = p.secondary;
  tip.restFrame = anim::frameAlong(world[static_cast<std::size_t>(joint)], world.back());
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

anim::Creature mergeIntoParent(const anim::Creature& creature, int child, std::vector<std::string>* notes) {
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
  merged.layers = follow(p, merged, firstJoints(p.jointCount(), base), notes);
  for (const anim::MotionLayer& layer : d.layers) {
    if (notes)
      notes->push_back(message(d.name, ": ", anim::layerName(layer), " is gone (", d.name, " is part of ",
                               p.name, " now: draw it again from its joints there)"));
  }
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

namespace {

/// One part of the re-rooted creature: a run of an old part's joints (in either direction).
struct Segment {
  int from = 0;             ///< old part index
  std::vector<int> joints;  ///< old joint numbers, in the new chain's order
  int parent = -1;          ///< segment index, -1 for the root
  int parentJoint = 0;      ///< joint number in the parent segment
  bool whole = false;       ///< the old part unchanged (frame and joints kept)
  std::string name;
};

/// A name not used by any part of `c` nor in `taken`.
std::string freshName(const anim::Creature& c, const std::vector<Segment>& taken, std::string name) {
  const auto used = [&](const std::string& n) {
    return c.findPart(n) >= 0 ||
           std::any_of(taken.begin(), taken.end(), [&](const Segment& s) { return s.name == n; });
  };
  if (!used(name)) return name;
  for (int i = 2;; ++i) {
    std::string candidate = name;
    candidate.append("_").append(std::to_string(i));
    if (!used(candidate)) return candidate;
  }
}

}  // namespace

anim::Creature rerootAt(const anim::Creature& creature, int part, std::vector<std::string>* notes) {
  const int P = static_cast<int>(creature.parts.size());
  if (part < 0 || part >= P) throw Error(message("no part ", part, " to make the root"));
  if (part == 0) throw Error(message(creature.parts[0].name, " is already the root"));
  const auto at = [](auto& v, int i) -> auto& {
    return v[static_cast<std::size_t>(i)];
  };
  // The way up from the new root: enter[i] = the joint of part i where the way comes in, and
  // next[i] = the part it comes from; -1 off the way.
  std::vector<int> enter(static_cast<std::size_t>(P), -1), from(static_cast<std::size_t>(P), -1);
  for (int i = part; at(creature.parts, i).parent >= 0; i = at(creature.parts, i).parent) {
    const anim::Part& p = at(creature.parts, i);
    at(enter, p.parent) = p.attachment.parentJoint;
    at(from, p.parent) = i;
  }
  // Segments: a part off the way (and the new root) stays whole; one on the way entered at joint
  // a becomes a..last (forward, the name kept) and a..0 (backward).
  std::vector<Segment> segments;
  std::vector<int> forward(static_cast<std::size_t>(P), -1), backward(static_cast<std::size_t>(P), -1);
  for (int i = 0; i < P; ++i) {
    const anim::Part& p = at(creature.parts, i);
    const int last = p.jointCount() - 1, a = std::max(at(enter, i), 0);
    if (a < last) {
      at(forward, i) = static_cast<int>(segments.size());
      Segment s{.from = i, .joints = {}, .whole = a == 0, .name = p.name};
      for (int k = a; k <= last; ++k) s.joints.push_back(k);
      segments.push_back(std::move(s));
    }
    if (a > 0) {
      at(backward, i) = static_cast<int>(segments.size());
      Segment s{.from = i, .joints = {}, .name = {}};
      for (int k = a; k >= 0; --k) s.joints.push_back(k);
      s.name = a < last ? freshName(creature, segments, p.name + "_base") : p.name;
      segments.push_back(std::move(s));
    }
  }
  // Where an old joint's position went, and where its bone (k → k+1, or the tip) went: run
  // backward, the bone starts at the joint that was k + 1.
  const auto position = [&](int i, int k) {
    const int a = std::max(at(enter, i), 0);
    if (k >= a && at(forward, i) >= 0) return std::pair{at(forward, i), k - a};
    return std::pair{at(backward, i), a - k};
  };
  const auto bone = [&](int i, int k) {
    const int a = std::max(at(enter, i), 0);
    if (k < a) return std::pair{at(backward, i), a - k - 1};
    return position(i, k);
  };
  for (auto& s : segments) {
    const anim::Part& p = at(creature.parts, s.from);
    if (s.from == part) continue;
    // On the way: hang where the old child's root joint went; off it: stay on the same joint.
    std::tie(s.parent, s.parentJoint) =
        at(enter, s.from) >= 0 ? position(at(from, s.from), 0) : position(p.parent, p.attachment.parentJoint);
  }
  // Parents first: breadth-first from the new root.
  std::vector<int> order{at(forward, part)}, index(segments.size(), -1);
  at(index, order[0]) = 0;
  for (std::size_t head = 0; head < order.size(); ++head) {
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (segments[s].parent == order[head]) {
        index[s] = static_cast<int>(order.size());
        order.push_back(static_cast<int>(s));
      }
    }
  }
  anim::Creature c = creature;
  c.parts.clear();
  // What moves the whole creature (its travel) goes with its root; every other layer follows its
  // own piece.
  anim::Part oldRoot = at(creature.parts, 0), rest = oldRoot;
  oldRoot.layers.clear();
  rest.layers.clear();
  for (const anim::MotionLayer& layer : at(creature.parts, 0).layers)
    (layer.movesCreature() ? oldRoot : rest).layers.set(layer.clone());
  for (const int si : order) {
    const Segment& s = at(segments, si);
    const anim::Part& old = s.from == 0 ? rest : at(creature.parts, s.from);
    anim::Part p = old;
    p.name = s.name;
    p.parent = s.parent < 0 ? -1 : at(index, s.parent);
    std::vector<int> joints(old.restJoints.size(), -1);
    for (std::size_t k = 0; k < s.joints.size(); ++k)
      joints[static_cast<std::size_t>(s.joints[k])] = static_cast<int>(k);
    if (!s.whole) {
      const std::vector<Vec3> world = worldJoints(old);
      p.restFrame = anim::frameAlong(at(world, s.joints.front()), at(world, s.joints.back()));
      p.restJoints.clear();
      for (const int k : s.joints) p.restJoints.push_back(p.restFrame.inverse() * at(world, k));
      p.restJoints.front() = Vec3::Zero();
    }
    p.layers = follow(old, p, std::move(joints), notes);
    if (c.parts.empty()) {  // the new root: the creature's travel
      for (const anim::MotionLayer& travel : follow(oldRoot, p, {}, notes)) p.layers.set(travel.clone());
    }
    c.parts.push_back(std::move(p));
  }
  // Attachments, in the new parents' rest joint frames.
  for (std::size_t n = 1; n < c.parts.size(); ++n) {
    const Segment& s = at(segments, order[n]);
    anim::Part& p = c.parts[n];
    p.attachment.parentJoint = s.parentJoint;
    p.attachment.offset = offsetOf(c, p.parent, s.parentJoint, p.restFrame);
  }
  c.parts[0].attachment = {};
  const std::vector<int> oldOffsets = creature.jointOffsets(), newOffsets = c.jointOffsets();
  std::vector<int> map(static_cast<std::size_t>(creature.jointCount()));
  for (int i = 0; i < P; ++i) {
    for (int k = 0; k < at(creature.parts, i).jointCount(); ++k) {
      const auto [seg, joint] = bone(i, k);
      at(map, at(oldOffsets, i) + k) = at(newOffsets, at(index, seg)) + joint;
    }
  }
  remapSkin(c, map);
  for (auto& g : c.groups) {  // a group holds every piece of its parts
    std::vector<int> members;
    for (const int m : g.parts) {
      for (const int seg : {at(forward, m), at(backward, m)})
        if (seg >= 0) members.push_back(at(index, seg));
    }
    std::sort(members.begin(), members.end());
    g.parts = std::move(members);
  }
  c.validate();
  return c;
}

}  // namespace polyp::model
