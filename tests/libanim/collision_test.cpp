// Issue 30: the collision shape (a capsule per bone, the radius of the rest skin round it) and the
// measure of how deep posed parts pass through each other, against closed forms.

#include "polyp/anim/collision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "liveliness.h"
#include "polyp/anim/motion/drawn.h"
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

namespace {

/// The demo anemone with tentacle 3 bent down and in, across the body's top and into its side, and
/// back, over 1.2 s; its contacts resolved in the pose when `contact`.
Scene tentacleIntoTheBody(bool contact) {
  Scene scene;
  scene.creatures = {polyp::model::buildAnemone({})};
  Creature& c = scene.creatures[0];
  Part& tentacle = c.parts[3];
  const RigidTransform frame = c.restJointFrame(3, 0);
  const Vec3 root = frame.translation;
  const Vec3 inward = Vec3(-root.x(), 0.0, -root.z()).normalized();
  const auto inPart = [&](const Vec3& world) { return Vec3(frame.rotation.conjugate() * (world - root)); };
  const Vec3 from = inPart(root + 12.0 * inward + Vec3(0, 25, 0)),
             to = inPart(root + 25.0 * inward - Vec3(0, 12, 0));
  setOwnMotion(tentacle, makeMotion(tentacle, 20, polyp::test::sweep(from, to, 0.6), {}, 0.0));
  scene.secondary.contact = contact;
  if (contact) c.contact = std::make_shared<const CollisionShape>(collisionShape(c));
  return scene;
}

double deepestAt(const Scene& scene, const CollisionShape& shape, double t) {
  const ScenePose pose = evaluate(scene, t);
  std::vector<Penetration> found;
  penetrations(shape, pose.creatures, 0.0, found);
  double deepest = 0.0;
  for (const Penetration& p : found) deepest = std::max(deepest, p.depth);
  return deepest;
}

}  // namespace

// A tentacle bent into its parent's body bends away from it instead (resolveContacts): through
// the body without contact, within a quarter of its radius with it, its bones' lengths kept, the
// same pose for the same t whatever came before, and the loop still seamless.
TEST(Collision, APartBentIntoItsParentBendsAwayFromIt) {
  const Scene free = tentacleIntoTheBody(false), resolved = tentacleIntoTheBody(true);
  const CollisionShape shape = collisionShape(free);
  double before = 0.0, after = 0.0;
  for (double t = 0.0; t < 1.2; t += 0.05) {
    before = std::max(before, deepestAt(free, shape, t));
    after = std::max(after, deepestAt(resolved, shape, t));
  }
  EXPECT_GT(before, 1.0);
  EXPECT_LT(after, 0.25);
  const ScenePose pose = evaluate(resolved, 0.6);
  const auto& p = pose.creatures[0].positions;
  const int first = resolved.creatures[0].jointOffsets()[3];
  for (int k = first + 1; k < first + 21; ++k) EXPECT_NEAR((p[k] - p[k - 1]).norm(), 1.5, 1e-9) << k;
  evaluate(resolved, 0.2);
  EXPECT_EQ(evaluate(resolved, 0.6).creatures[0].positions, p);
  const double loop = sceneLength(resolved);
  const ScenePose later = evaluate(resolved, 0.6 + loop);
  for (std::size_t j = 0; j < p.size(); ++j) EXPECT_LT((later.creatures[0].positions[j] - p[j]).norm(), 1e-6);
}
