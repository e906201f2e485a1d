// Rig corrections (issue 6): split a part at a joint, merge it back; the skeleton and the skin
// stay where they were in the world.

#include "polyp/model/rig/rig_edit.h"

#include <gtest/gtest.h>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp;
using anim::Vec3;

namespace {
std::vector<Vec3> world(const anim::Creature& c) {
  std::vector<Vec3> out;
  for (const auto& p : c.parts) {
    for (const auto& j : p.restJoints) out.push_back(p.restFrame * j);
  }
  return out;
}
/// Each vertex's skinned rest position: Σ w · (joint frame · rest frame⁻¹) · v = v at rest, so
/// compare the weighted joint positions instead (where the vertex's weights pull it).
std::vector<Vec3> pull(const anim::Creature& c) {
  const auto joints = world(c);
  std::vector<Vec3> out;
  for (std::size_t v = 0; v < c.skin.vertexCount(); ++v) {
    Vec3 p = Vec3::Zero();
    for (int k = 0; k < 4; ++k)
      p += c.skin.weights[v][static_cast<std::size_t>(k)] *
           joints[c.skin.joints[v][static_cast<std::size_t>(k)]];
    out.push_back(p);
  }
  return out;
}
}  // namespace

TEST(RigEdit, SplitThenMergeGivesTheChainBack) {
  const anim::Creature original = model::buildAnemone({.tentacles = 3});
  const int t1 = original.findPart("tentacle_1");
  const anim::Creature split = model::splitPart(original, t1, 12);
  ASSERT_EQ(split.parts.size(), original.parts.size() + 1);
  const anim::Part& head = split.parts[static_cast<std::size_t>(t1)];
  const anim::Part& tip = split.parts[static_cast<std::size_t>(t1) + 1];
  EXPECT_EQ(head.jointCount(), 13);
  EXPECT_EQ(tip.jointCount(), 9);
  EXPECT_EQ(tip.parent, t1);
  EXPECT_EQ(tip.attachment.parentJoint, 12);
  EXPECT_EQ(split.parts[static_cast<std::size_t>(t1) + 2].parent, 0);  // tentacle_2 still on the body
  // The tip starts where the joint was; the vertices are pulled to the same places.
  EXPECT_LT(((tip.restFrame * tip.restJoints[0]) - (head.restFrame * head.restJoints[12])).norm(), 1e-9);
  const auto before = pull(original), after = pull(split);
  for (std::size_t v = 0; v < before.size(); ++v) ASSERT_LT((before[v] - after[v]).norm(), 1e-9) << v;
  // At rest the split creature poses exactly as before.
  anim::CreaturePose a, b;
  anim::evaluateCreature(original, 0.0, a);
  anim::evaluateCreature(split, 0.0, b);
  EXPECT_LT((a.positions.back() - b.positions.back()).norm(), 1e-9);

  const anim::Creature merged = model::mergeIntoParent(split, t1 + 1);
  ASSERT_EQ(merged.parts.size(), original.parts.size());
  // Merging duplicates the shared joint: the chain has one more joint, in the same places.
  EXPECT_EQ(merged.parts[static_cast<std::size_t>(t1)].jointCount(), 22);
  const auto back = pull(merged);
  for (std::size_t v = 0; v < before.size(); ++v) ASSERT_LT((before[v] - back[v]).norm(), 1e-9) << v;
  EXPECT_NO_THROW(merged.validate());
}

TEST(RigEdit, RefusesWhatCannotBeDone) {
  const anim::Creature c = model::buildAnemone({.tentacles = 2});
  EXPECT_THROW((void)model::splitPart(c, 1, 0), anim::Error);
  EXPECT_THROW((void)model::splitPart(c, 1, 20), anim::Error);
  EXPECT_THROW((void)model::mergeIntoParent(c, 0), anim::Error);
  try {
    (void)model::mergeIntoParent(c, 1);  // tentacles attach at the body's top joint: allowed
  } catch (const anim::Error& e) {
    FAIL() << e.what();
  }
  anim::Creature mid = c;
  mid.parts[1].attachment.parentJoint = 10;
  try {
    (void)model::mergeIntoParent(mid, 1);
    FAIL();
  } catch (const anim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("attaches in the middle of body"), std::string::npos) << e.what();
  }
}

namespace {
/// Each influence's bone as an unordered pair of rest positions (a chain's tip: the tip twice).
std::vector<std::pair<Vec3, Vec3>> bones(const anim::Creature& c) {
  std::vector<std::pair<Vec3, Vec3>> out;
  for (const auto& p : c.parts) {
    for (int k = 0; k < p.jointCount(); ++k) {
      const Vec3 a = p.restFrame * p.restJoints[static_cast<std::size_t>(k)];
      const Vec3 b =
          p.restFrame * p.restJoints[static_cast<std::size_t>(std::min(k + 1, p.jointCount() - 1))];
      out.emplace_back(a, b);
    }
  }
  return out;
}
bool sameBone(const std::pair<Vec3, Vec3>& x, const std::pair<Vec3, Vec3>& y) {
  const auto near = [](const Vec3& a, const Vec3& b) { return (a - b).norm() < 1e-9; };
  return (near(x.first, y.first) && near(x.second, y.second)) ||
         (near(x.first, y.second) && near(x.second, y.first));
}
/// Every weighted influence of every vertex sits on the same bone before and after.
void expectSameBones(const anim::Creature& before, const anim::Creature& after) {
  const auto a = bones(before), b = bones(after);
  for (std::size_t v = 0; v < before.skin.vertexCount(); ++v) {
    for (std::size_t k = 0; k < 4; ++k) {
      if (before.skin.weights[v][k] == 0.0f) continue;
      const bool tip = a[before.skin.joints[v][k]].first == a[before.skin.joints[v][k]].second;
      if (!tip) {
        ASSERT_TRUE(sameBone(a[before.skin.joints[v][k]], b[after.skin.joints[v][k]])) << v;
      }
    }
  }
}
}  // namespace

// Re-root at a tentacle: it becomes the root, the body hangs from its base running the other way
// (its top, where the tentacles were, now its first joint), the other tentacles stay on that top.
TEST(RigEdit, RerootTurnsTheWayAround) {
  const anim::Creature original = model::buildAnemone({.tentacles = 3});
  const int t1 = original.findPart("tentacle_1");
  const anim::Creature r = model::rerootAt(original, t1);
  ASSERT_EQ(r.parts.size(), original.parts.size());
  EXPECT_EQ(r.parts[0].name, "tentacle_1");
  EXPECT_EQ(r.parts[0].parent, -1);
  const int body = r.findPart("body");
  ASSERT_GE(body, 0);
  EXPECT_EQ(r.parts[body].parent, 0);
  EXPECT_EQ(r.parts[body].attachment.parentJoint, 0);
  const auto& ob = original.parts[0];
  const auto& nb = r.parts[body];
  EXPECT_EQ(nb.jointCount(), ob.jointCount());
  EXPECT_LT((nb.restFrame * nb.restJoints.back() - ob.restFrame * ob.restJoints.front()).norm(), 1e-9);
  for (const char* name : {"tentacle_0", "tentacle_2"}) {
    const auto& t = r.parts[r.findPart(name)];
    EXPECT_EQ(t.parent, body) << name;
    EXPECT_EQ(t.attachment.parentJoint, 0) << name;
  }
  expectSameBones(original, r);
  // At rest the creature poses where it was: the same set of joint positions.
  anim::CreaturePose a, b;
  anim::evaluateCreature(original, 0.0, a);
  anim::evaluateCreature(r, 0.0, b);
  for (const Vec3& p : a.positions) {
    double nearest = 1e9;
    for (const Vec3& q : b.positions) nearest = std::min(nearest, (p - q).norm());
    ASSERT_LT(nearest, 1e-6);
  }
  EXPECT_THROW((void)model::rerootAt(r, 0), anim::Error);
}

// A detail attached in the middle of its parent: the parent is cut there into the part that goes
// on (its name and details past the junction) and the part that runs back to its old root.
TEST(RigEdit, RerootAtAMidChainDetailCutsTheParent) {
  anim::Creature c = model::buildAnemone({.tentacles = 2});
  c.groups.push_back({.name = "all", .parts = {0, 1, 2}, .groups = {}});
  anim::Part& t1 = c.parts[1];
  t1.attachment.parentJoint = 10;  // move tentacle_0 to the body's middle
  t1.restFrame = c.restJointFrame(0, 10) * t1.attachment.offset;
  const anim::Creature r = model::rerootAt(c, 1);
  ASSERT_EQ(r.parts.size(), 4u);
  EXPECT_EQ(r.parts[0].name, "tentacle_0");
  const int top = r.findPart("body"), base = r.findPart("body_base");
  ASSERT_GE(top, 0);
  ASSERT_GE(base, 0);
  EXPECT_EQ(r.parts[top].parent, 0);
  EXPECT_EQ(r.parts[base].parent, 0);
  EXPECT_EQ(r.parts[top].jointCount() + r.parts[base].jointCount(), c.parts[0].jointCount() + 1);
  EXPECT_EQ(r.parts[r.findPart("tentacle_1")].parent, top);
  EXPECT_EQ(r.groups[0].parts.size(), 4u);  // the body's pieces both stay in its group
  expectSameBones(c, r);
  // Re-rooting back at the body's top half gives a creature whose root is that half.
  const anim::Creature back = model::rerootAt(r, top);
  EXPECT_EQ(back.parts[0].name, "body");
  EXPECT_NO_THROW(back.validate());
}

// A part split or merged keeps the per-joint motions its chain still has, moved to its new tip when
// it was cut short (issue 27; issue 19 dropped them): the corrected creature validates and poses,
// never reading past a chain's end.
TEST(RigEdit, SplitAndMergeKeepPerJointMotionsOnTheChainTheyHave) {
  anim::Creature c = model::buildAnemone({.tentacles = 3});
  const int t1 = c.findPart("tentacle_1");
  anim::Part& p = c.parts[static_cast<std::size_t>(t1)];
  anim::Stroke s;
  for (int k = 0; k <= 10; ++k) s.samples.push_back({0.05 * k, p.restJoints[18] + Vec3(0.3 * k, 0, 0)});
  anim::setJointMotion(p, anim::makeJointMotion(p, 10, 18, s, {}, 0.0));
  c.validate();
  const anim::Creature split = model::splitPart(c, t1, 12);
  ASSERT_EQ(jointMotions(split.parts[static_cast<std::size_t>(t1)]).size(), 1u);
  EXPECT_EQ(jointMotions(split.parts[static_cast<std::size_t>(t1)])[0]->from, 10);
  EXPECT_EQ(jointMotions(split.parts[static_cast<std::size_t>(t1)])[0]->effector, 12);  // the head's tip
  split.validate();
  anim::CreaturePose pose;
  anim::evaluateCreature(split, 0.3, pose);
  for (const auto& q : pose.positions) ASSERT_TRUE(q.allFinite());
  const anim::Creature merged = model::mergeIntoParent(split, t1 + 1);
  ASSERT_EQ(jointMotions(merged.parts[static_cast<std::size_t>(t1)]).size(), 1u);
  EXPECT_EQ(jointMotions(merged.parts[static_cast<std::size_t>(t1)])[0]->effector, 12);
  merged.validate();
}
