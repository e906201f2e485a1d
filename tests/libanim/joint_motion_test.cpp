// Per-joint motions (issue 19; the report's §5: "one trajectory per joint"): a stroke drawn from
// a joint further out pivots on the effector nearer the root, as that motion poses it, and bends
// the joints past the pivot so that its own effector points at the carried target — on top of
// the part's motion, which it leaves alone up to the pivot.

#include "polyp/anim/motion/joint.h"

#include <gtest/gtest.h>

#include <cmath>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/group.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/sync.h"
#include "straight_chain.h"

using namespace polyp::anim;

namespace {

/// A straight 21-joint chain of unit bones along +y, alone in its creature.
Creature chain() {
  return polyp_anim_test::straightChain("frond");
}

/// The part's own motion: joint 8 swings side to side in the x–y plane over 1.2 s (ping-pong).
Motion sway(const Part& p) {
  Stroke s;
  for (int k = 0; k <= 30; ++k) s.samples.push_back({1.2 * k / 30.0, Vec3(-4.0 + 8.0 * k / 30.0, 8, 0)});
  return makeMotion(p, 8, s, {}, 0.0);
}

/// A circle of radius r about the rest chain, `ahead` units past `pivot`, in 0.7 s: the joint's
/// own trajectory, as if the chain were at rest up to the pivot.
Stroke circle(int pivot, double ahead, double r) {
  Stroke s;
  for (int k = 0; k <= 40; ++k) {
    const double a = 2 * M_PI * k / 40.0;
    s.samples.push_back({0.7 * k / 40.0, Vec3(r * std::sin(a), pivot + ahead, r * (1.0 - std::cos(a)))});
  }
  return s;
}

Vec3 joint(const CreaturePose& pose, int k) {
  return pose.positions[static_cast<std::size_t>(k)];
}

/// Angle (rad) between the pivot→effector direction and the pivot's frame carrying the target.
double missAngle(const CreaturePose& pose, const CreaturePose& carrier, const Part& part, const Motion& m,
                 double t) {
  const Quat r = carrier.rotations[static_cast<std::size_t>(m.from)];
  const Vec3 wanted = r * (m.target(t) - part.restJoints[static_cast<std::size_t>(m.from)]);
  const Vec3 got = joint(pose, m.effector) - joint(carrier, m.from);
  return std::atan2(wanted.cross(got).norm(), wanted.dot(got));
}

}  // namespace

TEST(JointMotion, TheEffectorPointsFromItsPivotAtTheCarriedTarget) {
  Creature own = chain();
  setOwnMotion(own.parts[0], sway(own.parts[0]));
  Creature both = own;
  Part& p = both.parts[0];
  EXPECT_EQ(pivotFor(p, 20), 8);
  setJointMotion(p, makeJointMotion(p, 8, 20, circle(8, 12, 4), {}, 0.0));
  ASSERT_TRUE(p.animated());
  CreaturePose alone, pose;
  for (const double t : {0.0, 0.21, 0.5, 0.93, 1.7, 2.6}) {
    evaluateBending(own, t, alone);
    evaluateBending(both, t, pose);
    for (int k = 0; k <= 8; ++k)  // up to the pivot, the part's motion alone
      EXPECT_NEAR((joint(pose, k) - joint(alone, k)).norm(), 0.0, 1e-12) << "joint " << k << " at " << t;
    EXPECT_LT(missAngle(pose, alone, p, *jointMotions(p)[0], t), 1e-9) << "t = " << t;
    for (int k = 0; k < 20; ++k)  // bones keep their length
      EXPECT_NEAR((joint(pose, k + 1) - joint(pose, k)).norm(), 1.0, 1e-12);
  }
  // It moves the tip out of the plane the part's own motion keeps it in.
  double outOfPlane = 0.0;
  for (int k = 0; k < 20; ++k) {
    evaluateBending(both, 0.7 * k / 20.0, pose);
    outOfPlane = std::max(outOfPlane, std::abs(joint(pose, 20).z()));
  }
  EXPECT_GT(outOfPlane, 3.0);
}

TEST(JointMotion, PivotsStackFromTheRootOut) {
  Creature c = chain();
  Part& p = c.parts[0];
  setOwnMotion(p, sway(p));
  setJointMotion(p, makeJointMotion(p, 14, 20, circle(14, 6, 2), {}, 0.0));  // listed first...
  setJointMotion(p, makeJointMotion(p, 8, 14, circle(8, 6, 3), {}, 0.1));
  ASSERT_EQ(jointMotions(p).size(), 2u);
  EXPECT_EQ(jointMotions(p)[0]->from, 8);  // ...played in pivot order
  EXPECT_EQ(pivotFor(p, 20), 14);
  EXPECT_EQ(pivotFor(p, 10), 8);
  EXPECT_EQ(pivotFor(p, 5), 0);
  Creature inner = c;
  removeJointMotion(inner.parts[0],
                    jointMotions(inner.parts[0]).back()->effector);  // the pose the outer pivot is carried by
  CreaturePose carrier, pose;
  for (const double t : {0.05, 0.4, 1.3}) {
    evaluateBending(inner, t, carrier);
    evaluateBending(c, t, pose);
    EXPECT_LT(missAngle(pose, carrier, p, *jointMotions(p)[1], t), 1e-9) << "t = " << t;
  }
  // A second stroke from the same joint replaces the first.
  setJointMotion(p, makeJointMotion(p, 8, 14, circle(8, 6, 1), {}, 0.0));
  EXPECT_EQ(jointMotions(p).size(), 2u);
  EXPECT_TRUE(removeJointMotion(p, 20));
  EXPECT_FALSE(removeJointMotion(p, 20));
}

TEST(JointMotion, AStrokeDrawnOnThePosedPartPlaysWhereItWasDrawn) {
  Creature c = chain();
  Part& p = c.parts[0];
  setOwnMotion(p, sway(p));
  const double drawnAt = 0.45;
  CreaturePose before;
  evaluateBending(c, drawnAt, before);
  // Drawn from the posed tip, out of the plane (the part frame is the world here).
  Stroke drawn;
  for (int k = 0; k <= 20; ++k)
    drawn.samples.push_back(
        {0.5 * k / 20.0, joint(before, 20) + Vec3(0, 0, 5.0 * std::sin(M_PI * k / 20.0))});
  const int pivot = pivotFor(p, 20);
  const Stroke kept = pivotStroke(p, pivot, drawnAt, drawn);
  // Carried by the pivot as posed when drawn, every sample is where it was drawn.
  const Quat r = before.rotations[static_cast<std::size_t>(pivot)];
  for (std::size_t k = 0; k < drawn.samples.size(); ++k) {
    const Vec3 back =
        joint(before, pivot) + r * (kept.samples[k].p - p.restJoints[static_cast<std::size_t>(pivot)]);
    EXPECT_NEAR((back - drawn.samples[k].p).norm(), 0.0, 1e-12) << "sample " << k;
  }
  StrokeProcessing asDrawn;  // played as drawn from its first sample (no loop seam blended)
  asDrawn.loop = LoopMode::PingPong;
  setJointMotion(p, makeJointMotion(p, pivot, 20, kept, asDrawn, drawnAt));
  CreaturePose after;
  evaluateBending(c, drawnAt, after);
  // Its cycle starts where the tip was: nothing jumps.
  for (int k = 0; k <= 20; ++k) EXPECT_NEAR((joint(after, k) - joint(before, k)).norm(), 0.0, 1e-6) << k;
  // Later, the tip points from the posed pivot at the drawn point (carried by the pivot since).
  evaluateBending(c, drawnAt + 0.25, after);
  EXPECT_GT(std::abs(joint(after, 20).z()), 2.0);
}

TEST(JointMotion, LoopsWithTheSceneWithoutASeam) {
  Scene scene;
  scene.creatures.push_back(chain());
  Part& p = scene.creatures[0].parts[0];
  setOwnMotion(p, sway(p));
  setJointMotion(p, makeJointMotion(p, 8, 20, circle(8, 12, 4), {}, 0.3));
  scene.loopLength = fittingLoopLength(scene);
  EXPECT_GT(scene.loopLength, 0.0);
  refreshDerived(scene);
  for (const double t : {0.0, 0.77, 1.9}) {
    const ScenePose a = evaluate(scene, t), b = evaluate(scene, t + scene.loopLength);
    for (std::size_t k = 0; k < a.creatures[0].positions.size(); ++k)
      EXPECT_NEAR((a.creatures[0].positions[k] - b.creatures[0].positions[k]).norm(), 0.0, 1e-9);
  }
}

TEST(JointMotion, RefusesAPivotOrEffectorOutOfPlaceAndARigidPart) {
  Creature c = chain();
  Part& p = c.parts[0];
  const Stroke s = circle(8, 12, 4);
  EXPECT_THROW(makeJointMotion(p, 0, 20, s, {}, 0.0), Error);   // the root is the part's own motion
  EXPECT_THROW(makeJointMotion(p, 8, 8, s, {}, 0.0), Error);    // the effector past the pivot
  EXPECT_THROW(makeJointMotion(p, 8, 21, s, {}, 0.0), Error);   // no joint 21
  EXPECT_THROW(makeJointMotion(p, 20, 20, s, {}, 0.0), Error);  // nothing past the tip
  p.rigid = true;
  try {
    makeJointMotion(p, 8, 20, s, {}, 0.0);
    ADD_FAILURE() << "a rigid part took a per-joint motion";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rigid"), std::string::npos) << e.what();
  }
}

// report §3.4.1 for per-joint motions: pasted onto a chain of half the length and half the joints,
// the pivot and effector land at the same fraction of the chain, the stroke scaled by 1/2.
TEST(JointMotion, PastesOntoASmallerChainAtTheSameFractions) {
  Creature c = chain();
  Part& p = c.parts[0];
  setOwnMotion(p, sway(p));
  setJointMotion(p, makeJointMotion(p, 8, 20, circle(8, 12, 4), {}, 0.3));
  Part small = polyp_anim_test::straightChain("small", 10).parts[0];  // 10 unit bones: half the length
  Part onto = small;
  onto.layers = p.layers.carriedTo(p, small);
  const std::vector<const Motion*> pasted = jointMotions(onto);
  ASSERT_EQ(pasted.size(), 1u);
  EXPECT_EQ(pasted[0]->from, 4);
  EXPECT_EQ(pasted[0]->effector, 10);
  EXPECT_DOUBLE_EQ(pasted[0]->startTime, 0.3);
  for (std::size_t k = 0; k < pasted[0]->stroke.samples.size(); ++k)
    EXPECT_NEAR((pasted[0]->stroke.samples[k].p - 0.5 * jointMotions(p)[0]->stroke.samples[k].p).norm(), 0.0,
                1e-12);
  // A chain too short for the pivot and effector to differ takes none (the part's own motion goes,
  // and the reason it stays behind is told); a rigid one none.
  std::vector<std::string> refused;
  const Part stub = polyp_anim_test::straightChain("stub", 1).parts[0];
  EXPECT_EQ(p.layers.carriedTo(p, stub, &refused).size(), 1u);
  ASSERT_EQ(refused.size(), 1u);
  EXPECT_NE(refused[0].find("the per-joint motion of joint 20"), std::string::npos) << refused[0];
  small.rigid = true;
  refused.clear();
  EXPECT_EQ(p.layers.carriedTo(p, small, &refused).size(), 1u);
  EXPECT_NE(refused[0].find("rigid"), std::string::npos) << refused[0];
}

// A fix drawn over a joint's own trajectory (Ctrl-drag: continue, redraw) keeps it a per-joint
// motion on the same pivot, its cycle longer by what was added.
TEST(JointMotion, AFixKeepsItsPivot) {
  Creature c = chain();
  Part& p = c.parts[0];
  setOwnMotion(p, sway(p));
  StrokeProcessing once;
  once.loop = LoopMode::PingPong;
  Stroke out;
  for (int k = 0; k <= 10; ++k) out.samples.push_back({0.03 * k, Vec3(0.4 * k, 20, 0)});
  setJointMotion(p, makeJointMotion(p, 8, 20, out, once, 0.0));
  Stroke more;
  for (int k = 0; k <= 10; ++k) more.samples.push_back({0.03 * k, Vec3(4, 20, 0.4 * k)});
  const Motion fixed = withEdit(*jointMotions(p)[0], {StrokeEdit::Kind::Continue, more, 0.0});
  EXPECT_EQ(fixed.from, 8);
  EXPECT_EQ(fixed.effector, 20);
  EXPECT_EQ(fixed.edits.size(), 1u);
  EXPECT_GT(fixed.trajectory.period(), jointMotions(p)[0]->trajectory.period() * 1.5);
}
