// Rig corrections (issue 6): split a part at a joint, merge it back; the skeleton and the skin
// stay where they were in the world.

#include "polyp/model/rig_edit.h"

#include <gtest/gtest.h>

#include "polyp/anim/evaluate.h"
#include "polyp/model/anemone.h"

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
