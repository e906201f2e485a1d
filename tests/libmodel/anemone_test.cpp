#include "polyp/model/scenes/anemone.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace polyp;

TEST(Anemone, DefaultsMatchThePrototype) {
  const anim::Creature c = model::buildAnemone({});
  ASSERT_EQ(c.parts.size(), 9u);
  EXPECT_EQ(c.parts[0].name, "body");
  EXPECT_EQ(c.parts[0].parent, -1);
  for (std::size_t i = 1; i < c.parts.size(); ++i) {
    EXPECT_EQ(c.parts[i].name, "tentacle_" + std::to_string(i - 1));
    EXPECT_EQ(c.parts[i].parent, 0);
    EXPECT_EQ(c.parts[i].jointCount(), 21);
    EXPECT_NEAR(c.parts[i].chainLength(), 0.4 * c.parts[0].chainLength(), 1e-9);
    EXPECT_EQ(c.parts[i].attachment.parentJoint, 20);
  }
  // 32 around × 20 along: 21 rings of 32 vertices and two cap centres per tube.
  std::map<int, int> perPart;
  for (auto p : c.skin.vertexPart) ++perPart[p];
  for (const auto& [part, count] : perPart) EXPECT_EQ(count, 21 * 32 + 2) << part;
  EXPECT_EQ(c.skin.triangles.size(), 9u * (20 * 32 * 2 + 2 * 32));
  EXPECT_NO_THROW(c.validate());
}

TEST(Anemone, TentaclesSitOnTheTopAndLeanOutward) {
  const anim::Creature c = model::buildAnemone({.tentacles = 56});
  ASSERT_EQ(c.parts.size(), 57u);
  for (std::size_t i = 1; i < c.parts.size(); ++i) {
    const anim::RigidTransform& f = c.parts[i].restFrame;
    EXPECT_NEAR(f.translation.y(), 75.0, 1e-9);
    EXPECT_LT(std::hypot(f.translation.x(), f.translation.z()), 20.0);
    const anim::Vec3 axis = f.rotation * anim::Vec3::UnitY();
    const anim::Vec3 radial(f.translation.x(), 0.0, f.translation.z());
    EXPECT_GT(axis.y(), 0.3);          // upward
    EXPECT_GT(axis.dot(radial), 0.0);  // outward
  }
}

TEST(Anemone, EveryTubeIsAClosedTwoManifold) {
  const anim::Creature c = model::buildAnemone({.tentacles = 3});
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : c.skin.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "open or inconsistently oriented edge";
  }
}

TEST(Anemone, SeedChangesPlacementReproducibly) {
  const auto a = model::buildAnemone({.tentacles = 8, .seed = 3});
  const auto b = model::buildAnemone({.tentacles = 8, .seed = 3});
  const auto d = model::buildAnemone({.tentacles = 8, .seed = 4});
  EXPECT_EQ(a.parts[2].restFrame, b.parts[2].restFrame);
  EXPECT_FALSE(a.parts[2].restFrame == d.parts[2].restFrame);
}

TEST(Anemone, ManyTentaclesFitAndJointCountIsHonoured) {
  const auto c = model::buildAnemone({.tentacles = 1000, .joints = 9});
  EXPECT_EQ(c.parts.size(), 1001u);
  EXPECT_EQ(c.jointCount(), 1001 * 9);
  std::set<std::pair<long, long>> roots;
  for (std::size_t i = 1; i < c.parts.size(); ++i) {
    const auto& t = c.parts[i].restFrame.translation;
    roots.insert({std::lround(t.x() * 1000), std::lround(t.z() * 1000)});
  }
  EXPECT_EQ(roots.size(), 1000u);  // no two tentacles share a root
  EXPECT_THROW(model::buildAnemone({.tentacles = -1}), anim::Error);
  EXPECT_THROW(model::buildAnemone({.joints = 1}), anim::Error);
}
