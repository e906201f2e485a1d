#include "polyp/anim/evaluate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "polyp/anim/motion/drawn.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp::anim;

namespace {

Stroke swing(const Vec3& from, const Vec3& to, double seconds) {
  Stroke s;
  for (int k = 0; k <= 40; ++k) {
    const double f = k / 40.0;
    s.samples.push_back({f * seconds, (1.0 - f) * from + f * to});
  }
  return s;
}

Creature anemone() {
  polyp::model::AnemoneOptions o;
  o.tentacles = 8;
  return polyp::model::buildAnemone(o);
}

}  // namespace

TEST(Evaluate, RestPoseWithoutMotion) {
  const Creature c = anemone();
  CreaturePose pose;
  evaluateCreature(c, 1.234, pose);
  const auto offsets = c.jointOffsets();
  for (std::size_t i = 0; i < c.parts.size(); ++i) {
    for (int j = 0; j < c.parts[i].jointCount(); ++j) {
      const Vec3 rest = c.restJointFrame(static_cast<int>(i), j).translation;
      EXPECT_LT((pose.positions[offsets[i] + j] - rest).norm(), 1e-9);
    }
  }
}

TEST(Evaluate, BendingTheBodyCarriesTentacleRootsRigidly) {
  Creature c = anemone();
  Part& body = c.parts[0];
  setOwnMotion(body, makeMotion(body, 15, swing(Vec3(0, 56, 0), Vec3(30, 50, 0), 1.0), {}, 0.0));
  CreaturePose pose;
  evaluateBending(c, 0.9, pose);  // without secondary motion, details ride rigidly
  const auto offsets = c.jointOffsets();
  const int top = offsets[0] + body.jointCount() - 1;
  const RigidTransform topFrame{pose.rotations[top], pose.positions[top]};
  EXPECT_GT((pose.positions[top] - c.restJointFrame(0, body.jointCount() - 1).translation).norm(), 5.0);
  for (std::size_t i = 1; i < c.parts.size(); ++i) {
    const Part& t = c.parts[i];
    // The tentacle's root is where its attachment puts it on the deformed top joint …
    const RigidTransform root = topFrame * t.attachment.offset;
    EXPECT_LT((pose.positions[offsets[i]] - root.translation).norm(), 1e-9);
    // … and the (unanimated) tentacle stays straight, its shape carried rigidly.
    for (int j = 1; j < t.jointCount(); ++j) {
      EXPECT_LT((pose.positions[offsets[i] + j] - root * t.restJoints[j]).norm(), 1e-9);
    }
  }
}

TEST(Evaluate, AnimatedTentacleBendsWhileTheBodyStaysPut) {
  Creature c = anemone();
  Part& t = c.parts[3];
  setOwnMotion(t, makeMotion(t, 15, swing(Vec3(0, 22, 0), Vec3(0, 15, 15), 0.6), {}, 0.0));
  CreaturePose rest, pose;
  evaluateCreature(c, 0.0, rest);
  evaluateCreature(c, 0.5, pose);
  const auto offsets = c.jointOffsets();
  for (int j = 0; j < c.parts[0].jointCount(); ++j) EXPECT_EQ(pose.positions[j], rest.positions[j]);
  EXPECT_GT((pose.positions[offsets[3] + 20] - rest.positions[offsets[3] + 20]).norm(), 1.0);
  EXPECT_EQ(pose.positions[offsets[3]], rest.positions[offsets[3]]);  // its root is on the still body
}

TEST(Evaluate, IsAPureFunctionOfTime) {
  Creature c = anemone();
  setOwnMotion(c.parts[0], makeMotion(c.parts[0], 10, swing(Vec3(0, 37, 0), Vec3(20, 30, 5), 1.3), {}, 0.25));
  setOwnMotion(c.parts[2], makeMotion(c.parts[2], 20, swing(Vec3(0, 30, 0), Vec3(10, 20, 0), 0.7), {}, 0.0));
  Scene scene;
  scene.creatures.push_back(c);
  const ScenePose a = evaluate(scene, 0.8123);
  evaluate(scene, 3.0);  // evaluating other times in between changes nothing
  const ScenePose b = evaluate(scene, 0.8123);
  ASSERT_EQ(a.creatures[0].positions.size(), b.creatures[0].positions.size());
  for (std::size_t j = 0; j < a.creatures[0].positions.size(); ++j) {
    EXPECT_EQ(a.creatures[0].positions[j], b.creatures[0].positions[j]);  // bit-identical
    EXPECT_EQ(a.creatures[0].rotations[j].coeffs(), b.creatures[0].rotations[j].coeffs());
  }
}

// issue 14: what a user sees at the wrap of a cycle — the effector moving on as it moved just
// before — not pose(t) == pose(t + period), which holds by construction.
TEST(Evaluate, TheEffectorDoesNotJumpWhereItsCycleWraps) {
  Creature c = anemone();
  Stroke circle;  // a circle drawn beside tentacle 1's tip in 1 s, 4% of a turn short of closing
  for (int k = 0; k <= 60; ++k) {
    const double a = 2.0 * M_PI * 0.96 * k / 60.0;
    circle.samples.push_back({k / 60.0, Vec3(6.0 * std::sin(a), 28.0, 6.0 * (1.0 - std::cos(a)))});
  }
  StrokeProcessing closed;
  closed.loop = LoopMode::Closed;
  setOwnMotion(c.parts[1], makeMotion(c.parts[1], 20, circle, closed, 0.4));
  setOwnMotion(c.parts[2], makeMotion(c.parts[2], 12, swing(Vec3(0, 18, 0), Vec3(8, 14, 3), 0.9), {}, 0.1));
  for (const bool secondary : {false, true}) {
    for (const int part : {1, 2}) {
      const Motion& m = *ownMotion(c.parts[part]);
      const int effector = c.jointOffsets()[part] + m.effector;
      std::vector<double> steps;
      CreaturePose a, b;
      for (double t = m.startTime; t < m.startTime + 2.0 * m.playedLength(); t += 0.004) {
        evaluateCreature(c, t, a, {.enabled = secondary});
        evaluateCreature(c, t + 0.004, b, {.enabled = secondary});
        steps.push_back((b.positions[effector] - a.positions[effector]).norm());
      }
      const double largest = *std::max_element(steps.begin(), steps.end());
      std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                       steps.end());
      EXPECT_LT(largest / steps[steps.size() / 2], 1.6) << "part " << part << ", secondary " << secondary;
    }
  }
}

TEST(Evaluate, MotionStartsAtItsStartTime) {
  Creature c = anemone();
  const Stroke s = swing(Vec3(0, 22, 0), Vec3(0, 15, 15), 0.6);
  setOwnMotion(c.parts[1], makeMotion(c.parts[1], 15, s, {}, 2.0));
  CreaturePose pose;
  evaluateCreature(c, 2.0, pose);
  const auto offsets = c.jointOffsets();
  const Vec3 effector = pose.positions[offsets[1] + 15] - pose.positions[offsets[1]];
  const RigidTransform frame = c.placement * c.parts[1].restFrame;
  const Vec3 firstTarget = frame.rotation * s.samples.front().p;
  EXPECT_LT(std::atan2(effector.cross(firstTarget).norm(), effector.dot(firstTarget)), 1e-9);
}

TEST(MakeMotion, RefusesAnEffectorOutsideTheChain) {
  const Creature c = anemone();
  const Stroke s = swing(Vec3(0, 22, 0), Vec3(0, 15, 15), 0.6);
  EXPECT_THROW(makeMotion(c.parts[1], 0, s, {}, 0.0), Error);
  try {
    makeMotion(c.parts[1], 21, s, {}, 0.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "effector 21 is out of range: part 'tentacle_0' has joints 1..20 (0 is its root)");
  }
}

// A rigid part (rig corrections, issue 6): the whole chain turns about its root, the effector
// lands on the root→target axis, nothing bends it — not its own lag, nor its parent's motion.
TEST(Evaluate, ARigidPartTurnsAsOnePiece) {
  polyp::anim::Scene scene;
  scene.creatures.push_back(polyp::model::buildAnemone({.tentacles = 2}));
  auto& c = scene.creatures[0];
  polyp::anim::Stroke body;
  for (int k = 0; k <= 30; ++k) body.samples.push_back({k * 0.02, Vec3(-20.0 + 1.3 * k, 52.0, 0.0)});
  setOwnMotion(c.parts[0], polyp::anim::makeMotion(c.parts[0], 15, body, {}, 0.0));
  polyp::anim::Part& t = c.parts[1];
  polyp::anim::Stroke sweep;
  for (int k = 0; k <= 30; ++k) sweep.samples.push_back({k * 0.02, Vec3(0.6 * k, 20.0, 0.2 * k)});
  setOwnMotion(t, polyp::anim::makeMotion(t, 10, sweep, {}, 0.0));
  t.rigid = true;
  const auto offsets = c.jointOffsets();
  for (const double time : {0.1, 0.37, 0.52}) {
    const polyp::anim::ScenePose pose = polyp::anim::evaluate(scene, time);
    const auto& p = pose.creatures[0];
    const Vec3 root = p.positions[static_cast<std::size_t>(offsets[1])];
    const Vec3 axis = (p.positions[static_cast<std::size_t>(offsets[1]) + 20] - root).normalized();
    for (int k = 1; k < t.jointCount(); ++k) {
      const Vec3 j = p.positions[static_cast<std::size_t>(offsets[1] + k)];
      EXPECT_NEAR((j - root).norm(), t.restJoints[static_cast<std::size_t>(k)].norm(),
                  1e-9);  // straight, rigid
      EXPECT_NEAR((j - root).cross(axis).norm(), 0.0, 1e-9);
    }
    // The effector on the root→target axis, in the part's frame.
    const Vec3 target = ownMotion(t)->target(time);
    const Vec3 effector = p.partFrames[1].inverse() * p.positions[static_cast<std::size_t>(offsets[1] + 10)];
    EXPECT_NEAR(effector.normalized().cross(target.normalized()).norm(), 0.0, 1e-9);
  }
}
