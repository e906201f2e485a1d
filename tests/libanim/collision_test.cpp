// Issue 30: the collision shape (a capsule per bone, the radius of the rest skin round it) and the
// measure of how deep posed parts pass through each other, against closed forms.

#include "polyp/anim/collision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "polyp/model/scenes/anemone.h"
#include "straight_chain.h"

using namespace polyp::anim;

namespace {

Scene twoChainsApart(double gap) {
  Scene scene;
  scene.creatures = {polyp_anim_test::straightChain("a"), polyp_anim_test::straightChain("b")};
  scene.creatures[1].placement.translation = Vec3(gap, 0, 0);
  return scene;
}

}  // namespace

// Segment distances worked out by hand: crossing at right angles 2 apart, parallel side by side,
// end to end along a line, and the closest points at an end of one segment.
TEST(Collision, SegmentDistancesMatchClosedForms) {
  EXPECT_NEAR(segmentDistanceSquared(Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(0, -1, 2), Vec3(0, 1, 2)), 4.0,
              1e-15);
  EXPECT_NEAR(segmentDistanceSquared(Vec3(0, 0, 0), Vec3(0, 5, 0), Vec3(3, 1, 0), Vec3(3, 2, 0)), 9.0, 1e-15);
  EXPECT_NEAR(segmentDistanceSquared(Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(0, 3, 0), Vec3(0, 7, 0)), 4.0, 1e-15);
  // (2, 0, 0)–(2, 4, 0) against the point-like end (0, 6, 0)…(−1, 9, 0): closest (2, 4) to (0, 6).
  EXPECT_NEAR(segmentDistanceSquared(Vec3(2, 0, 0), Vec3(2, 4, 0), Vec3(0, 6, 0), Vec3(-1, 9, 0)), 8.0,
              1e-15);
  EXPECT_NEAR(segmentDistanceSquared(Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(1, 1, 4), Vec3(1, 1, 4)), 9.0, 1e-15);
}

// The demo anemone's body is a cylinder of radius 20 and its tentacles taper from 3: the capsules
// have those radii; each tentacle's base, sunk in the body's top, touches it at rest and is left
// out, its tip is not.
TEST(Collision, CapsulesTakeTheRadiusOfTheRestSkin) {
  Scene scene;
  scene.creatures = {polyp::model::buildAnemone({})};
  const CollisionShape shape = collisionShape(scene);
  ASSERT_EQ(shape.capsules.size(), 9u * 20u);
  for (int b = 5; b < 15; ++b)
    EXPECT_NEAR(shape.capsules[static_cast<std::size_t>(b)].radius, 20.0, 1.0) << b;
  const auto [first, last] = shape.partCapsules[0][3];
  EXPECT_LT(shape.capsules[static_cast<std::size_t>(first)].radius, 3.3);
  EXPECT_GT(shape.capsules[static_cast<std::size_t>(first)].radius, 1.5);
  EXPECT_LT(shape.capsules[static_cast<std::size_t>(last - 2)].radius,
            0.6 * shape.capsules[static_cast<std::size_t>(first)].radius);
  const auto touches = [&](int a, int b) {
    return std::binary_search(shape.restContacts.begin(), shape.restContacts.end(), std::pair(a, b));
  };
  bool baseTouches = false;
  for (int body = 0; body < 20; ++body) {
    baseTouches = baseTouches || touches(body, first);
    EXPECT_FALSE(touches(body, last - 1)) << body;
  }
  EXPECT_TRUE(baseTouches);
}

// Two chains of unit bones without skin (radius 1/20 of their 20 length: 1), 3 apart at rest: no
// contact. Posed 1.5 apart, every bone meets the three across from it 2 − 1.5 = 0.5 deep (in the
// thinner radius, 1: 0.5), and the two after those, √(1.5² + 1) away, 2 − √3.25 deep; stretched
// ×4, the second's radius is 1/√4 = 0.5 and they just touch.
TEST(Collision, PenetrationDepthIsInThinnerRadii) {
  const Scene scene = twoChainsApart(3.0);
  const CollisionShape shape = collisionShape(scene);
  EXPECT_TRUE(shape.restContacts.empty());
  std::vector<CreaturePose> poses = evaluateRest(scene).creatures;
  std::vector<Penetration> found;
  penetrations(shape, poses, 0.0, found);
  EXPECT_TRUE(found.empty());
  for (Vec3& p : poses[1].positions) p.x() = 1.5;
  penetrations(shape, poses, 0.0, found);
  EXPECT_EQ(found.size(), 20u + 2u * 19u + 2u * 18u);
  int across = 0;
  for (const Penetration& p : found) {
    const int a = shape.capsules[static_cast<std::size_t>(p.a)].joint;
    const int b = shape.capsules[static_cast<std::size_t>(p.b)].joint;
    EXPECT_NEAR(p.depth, std::abs(a - b) <= 1 ? 0.5 : 2.0 - std::sqrt(3.25), 1e-12) << a << " " << b;
    across += std::abs(a - b) <= 1;
    EXPECT_NE(shape.capsules[static_cast<std::size_t>(p.a)].creature,
              shape.capsules[static_cast<std::size_t>(p.b)].creature);
  }
  EXPECT_EQ(across, 58);
  penetrations(shape, poses, 0.6, found);
  EXPECT_TRUE(found.empty());
  std::fill(poses[1].stretches.begin(), poses[1].stretches.end(), 4.0);
  penetrations(shape, poses, 1e-9, found);
  EXPECT_TRUE(found.empty());
}
