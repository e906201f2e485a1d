// Secondary motion (report §3.2.4, §3.3): own velocity skinning, induced motion, blending.

#include "polyp/anim/secondary.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/coral.h"

using namespace polyp::anim;

namespace {

/// A one-way sweep of the target, `seconds` long, then mirrored (ping-pong).
Stroke sweep(const Vec3& from, const Vec3& to, double seconds) {
  Stroke s;
  for (int k = 0; k <= 60; ++k) s.samples.push_back({seconds * k / 60.0, from + (to - from) * (k / 60.0)});
  return s;
}

Creature anemoneWithSwingingBody(double seconds, double gain = 1.0) {
  Creature c = polyp::model::buildAnemone({});
  setOwnMotion(c.parts[0],
               makeMotion(c.parts[0], 15, sweep(Vec3(-25, 52, 0), Vec3(25, 52, 0), seconds), {}, 0.0));
  for (auto& p : c.parts) p.secondary.inducedGain = gain;
  return c;
}

/// How far a part's tip is from where its parent would carry it rigidly (its induced motion).
Vec3 tipOffset(const Creature& c, int part, const CreaturePose& pose) {
  const int tip = c.jointOffsets()[part] + c.parts[part].jointCount() - 1;
  return pose.positions[tip] - pose.partFrames[part] * c.parts[part].restJoints.back();
}

double tipLag(const Creature& c, int part, double t) {
  CreaturePose pose;
  evaluateCreature(c, t, pose);
  return tipOffset(c, part, pose).norm();
}

/// Velocity of the body's top joint (the tentacles' attachment) at t.
Vec3 bodyTopVelocity(const Creature& c, double t) {
  CreaturePose before, after;
  evaluateBending(c, t - 0.01, before);
  evaluateBending(c, t + 0.01, after);
  return (after.positions[20] - before.positions[20]) / 0.02;
}

void expectBoneLengthsKept(const Creature& c, const CreaturePose& pose) {
  const auto offsets = c.jointOffsets();
  for (std::size_t i = 0; i < c.parts.size(); ++i) {
    for (int j = 1; j < c.parts[i].jointCount(); ++j) {
      const double rest = (c.parts[i].restJoints[j] - c.parts[i].restJoints[j - 1]).norm();
      const double posed = (pose.positions[offsets[i] + j] - pose.positions[offsets[i] + j - 1]).norm();
      EXPECT_NEAR(posed / rest, 1.0, 1e-9) << c.parts[i].name << " bone " << j;
    }
  }
}

}  // namespace

TEST(Secondary, StillBodyInducesNothing) {
  Creature c = polyp::model::buildAnemone({});
  setOwnMotion(c.parts[3], makeMotion(c.parts[3], 20, sweep(Vec3(0, 30, 0), Vec3(10, 25, 0), 0.5), {}, 0.0));
  CreaturePose with, without;
  for (double t : {0.1, 0.37, 0.8}) {
    evaluateCreature(c, t, with);
    evaluateBending(c, t, without);
    const auto offsets = c.jointOffsets();
    for (std::size_t j = 0; j < with.positions.size(); ++j) {
      const bool own = static_cast<int>(j) >= offsets[3] && static_cast<int>(j) < offsets[4];
      if (!own) {
        EXPECT_EQ(with.positions[j], without.positions[j]);  // body and other tentacles at rest
      }
    }
  }
}

TEST(Secondary, SwingingBodyMakesTentacleTipsLagBehind) {
  const Creature c = anemoneWithSwingingBody(0.8);
  CreaturePose pose;
  const double t = 0.4;  // mid-sweep, the body's top moving toward +x
  evaluateCreature(c, t, pose);
  const Vec3 velocity = bodyTopVelocity(c, t);
  ASSERT_GT(velocity.x(), 0.0);
  for (int part = 1; part < 9; ++part) {
    const Vec3 lag = tipOffset(c, part, pose);
    EXPECT_GT(lag.norm(), 0.3) << c.parts[part].name;
    EXPECT_LT(lag.dot(velocity), 0.0) << c.parts[part].name << ": the tip moves against the body's motion";
    // The detail's root does not move from its attachment.
    EXPECT_LT((pose.positions[c.jointOffsets()[part]] - pose.partFrames[part].translation).norm(), 1e-12);
  }
  expectBoneLengthsKept(c, pose);
}

TEST(Secondary, LagGrowsWithSpeedAndGain) {
  const double slow = tipLag(anemoneWithSwingingBody(1.6), 2, 0.8);
  const double fast = tipLag(anemoneWithSwingingBody(0.8), 2, 0.4);
  const double floppy = tipLag(anemoneWithSwingingBody(1.6, 3.0), 2, 0.8);
  EXPECT_GT(fast, 1.3 * slow);
  EXPECT_GT(floppy, 1.3 * slow);
  EXPECT_EQ(tipLag(anemoneWithSwingingBody(0.8, 0.0), 2, 0.4), 0.0);
  Creature off = anemoneWithSwingingBody(0.8);
  CreaturePose with, without;
  evaluateCreature(off, 0.4, with, SceneSecondary{false, 1.0});
  evaluateBending(off, 0.4, without);
  EXPECT_EQ(with.positions, without.positions);
}

// Figure 37's fix: a detail lying along its parent's rotation axis still responds.
TEST(Secondary, DetailAlongTheRotationAxisResponds) {
  Creature c = polyp::model::buildAnemone({.tentacles = 0});
  Part t;
  t.name = "along_axis";
  t.parent = 0;
  t.restFrame.translation = Vec3(0, 75, 0);
  t.restFrame.rotation = Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitZ());  // along z
  for (int k = 0; k < 21; ++k) t.restJoints.push_back(Vec3(0, 1.5 * k, 0));
  t.attachment = {20, c.restJointFrame(0, 20).inverse() * t.restFrame};
  c.parts.push_back(t);
  // The body bends in the x-y plane: its top turns about z, the detail's own axis.
  setOwnMotion(c.parts[0],
               makeMotion(c.parts[0], 15, sweep(Vec3(-25, 52, 0), Vec3(25, 52, 0), 0.8), {}, 0.0));
  EXPECT_GT(tipLag(c, 1, 0.4), 0.3);
}

// Figure 38's fix: with only the root animated, level-2 details move too.
TEST(Secondary, ThreeLevelsRespondToTheRootAlone) {
  Creature c = polyp::model::buildCoral({});
  setOwnMotion(c.parts[0],
               makeMotion(c.parts[0], 15, sweep(Vec3(-20, 42, 0), Vec3(20, 42, 5), 0.7), {}, 0.0));
  CreaturePose with, without;
  evaluateCreature(c, 0.35, with);
  evaluateBending(c, 0.35, without);
  const auto offsets = c.jointOffsets();
  int moving = 0, polyps = 0;
  for (std::size_t i = 0; i < c.parts.size(); ++i) {
    if (c.parts[i].parent <= 0) continue;  // level 2 only
    ++polyps;
    moving += tipOffset(c, static_cast<int>(i), with).norm() > 0.05;
  }
  EXPECT_EQ(polyps, 24);
  EXPECT_EQ(moving, polyps);
  expectBoneLengthsKept(c, with);
}

// Report eq. 6: α = 0 below the low speed (own motion exactly), 1 above the high one (induced exactly).
TEST(Secondary, BlendIsOwnBelowLowAndInducedAboveHigh) {
  EXPECT_EQ(inducedBlend(0.1, 0.4, 1.6), 0.0);
  EXPECT_EQ(inducedBlend(2.0, 0.4, 1.6), 1.0);
  EXPECT_DOUBLE_EQ(inducedBlend(1.0, 0.4, 1.6), 0.5);
  double last = 0.0;
  for (double s = 0.4; s <= 1.6; s += 0.01) {
    EXPECT_GE(inducedBlend(s, 0.4, 1.6), last);
    last = inducedBlend(s, 0.4, 1.6);
  }

  const Stroke own = sweep(Vec3(0, 30, 0), Vec3(8, 25, 6), 0.6);
  Creature c = anemoneWithSwingingBody(0.8);
  setOwnMotion(c.parts[2], makeMotion(c.parts[2], 20, own, {}, 0.0));
  Creature ownOnly = c, inducedOnly = c;
  ownOnly.parts[2].secondary.inducedGain = 0.0;
  removeOwnMotion(inducedOnly.parts[2]);
  CreaturePose pose, reference;
  const int first = c.jointOffsets()[2];

  c.parts[2].secondary.blendLow = 1e6;  // never fast enough: own motion
  c.parts[2].secondary.blendHigh = 2e6;
  evaluateCreature(c, 0.4, pose);
  evaluateCreature(ownOnly, 0.4, reference);
  for (int j = 0; j < 21; ++j)
    EXPECT_LT((pose.positions[first + j] - reference.positions[first + j]).norm(), 1e-12);

  c.parts[2].secondary.blendLow = 0.0;  // always fast enough: induced motion replaces the drawn one
  c.parts[2].secondary.blendHigh = 1e-9;
  evaluateCreature(c, 0.4, pose);
  evaluateCreature(inducedOnly, 0.4, reference);
  for (int j = 0; j < 21; ++j)
    EXPECT_LT((pose.positions[first + j] - reference.positions[first + j]).norm(), 1e-9);
}

TEST(Secondary, OwnVelocitySkinningBendsOnlyPastTheEffectorAndIsZeroWhenStill) {
  Creature c = polyp::model::buildAnemone({});
  setOwnMotion(c.parts[5],
               makeMotion(c.parts[5], 10, sweep(Vec3(-10, 15, 0), Vec3(10, 15, 0), 0.5), {}, 0.0));
  CreaturePose with, without;
  evaluateCreature(c, 0.25, with);
  evaluateBending(c, 0.25, without);
  const int first = c.jointOffsets()[5];
  for (int j = 0; j <= 10; ++j)
    EXPECT_LT((with.positions[first + j] - without.positions[first + j]).norm(), 1e-12);
  EXPECT_GT((with.positions[first + 20] - without.positions[first + 20]).norm(), 0.2);
  expectBoneLengthsKept(c, with);

  // The kernel itself: no angular velocity, no change.
  std::vector<Vec3> rest(21), joints(21);
  for (int k = 0; k < 21; ++k) rest[k] = joints[k] = Vec3(0, k, 0);
  std::vector<Quat> rotations(21, Quat::Identity());
  ownVelocitySkinning(rest, 10, Vec3::Zero(), 10.0, rotations, joints);
  EXPECT_EQ(joints, rest);
  // Extreme speed never folds the chain: under 90° at the tip, 35° between consecutive bones.
  ownVelocitySkinning(rest, 10, Vec3(0, 0, 1e6), 10.0, rotations, joints);
  const Vec3 tipBone = joints[20] - joints[19];
  EXPECT_GE(tipBone.y(), -1e-9);
  EXPECT_NEAR(tipBone.norm(), 1.0, 1e-12);
  for (int k = 10; k < 20; ++k) {
    const Vec3 a = joints[k] - joints[k - 1], b = joints[k + 1] - joints[k];
    EXPECT_LT(std::acos(std::clamp(a.dot(b), -1.0, 1.0)), 35.0 * M_PI / 180.0) << k;
  }
}

// Own velocity skinning's law (secondary.h) against its closed form: a straight chain of 20 unit
// bones (L = 20) on the y axis, effector 15, turning at ω = 0.5 rad/s about z; k = 2 s.
//   v_e = ω × p_15 = (−7.5, 0, 0): ‖v_e‖/L = 0.375 a second; the bone ending at joint 15 + m,
//   s = m, turns by −k · 0.375 · m / 20 = −0.0375 m rad (the tip's −0.1875 rad, 10.7°, and
//   2.15° a bone: well inside the soft clamp, x/(1 + x⁴)^¼ = 0.99984 of the worst, 0.1194).
//   So joint 15 + m lies at p_15 + Σ_{j≤m} (−sin θ_j, cos θ_j, 0), θ_j = −0.0375 j (times 0.99984).
TEST(Secondary, OwnVelocitySkinningMatchesItsClosedForm) {
  std::vector<Vec3> rest(21), joints(21);
  for (int k = 0; k < 21; ++k) rest[k] = joints[k] = Vec3(0, k, 0);
  std::vector<Quat> rotations(21, Quat::Identity());
  ownVelocitySkinning(rest, 15, Vec3(0, 0, 0.5), 2.0, rotations, joints);
  const double worst = std::max(0.1875 / (0.5 * M_PI), 0.0375 / (35.0 * M_PI / 180.0));
  const double scale = 1.0 / std::pow(1.0 + std::pow(worst, 4.0), 0.25);
  EXPECT_GT(scale, 0.9998);
  Vec3 expected(0, 15, 0);
  for (int m = 1; m <= 5; ++m) {
    const double theta = -scale * 0.0375 * m;  // about +z: a turn by θ < 0 sends +y towards +x
    expected += Vec3(-std::sin(theta), std::cos(theta), 0.0);
    EXPECT_NEAR((joints[15 + m] - expected).norm(), 0.0, 1e-12) << m;
  }
  for (int k = 0; k <= 15; ++k) EXPECT_EQ(joints[k], rest[k]);
  EXPECT_GT(joints[20].x(), 0.4);  // behind a chain turning towards −x: it lags
}

// The running average own velocity skinning feels (kOwnLag), by Gauss–Laguerre quadrature,
// against its closed form: for φ(t) = A sin Ωt the exponential average, time constant τ, of
// dφ/dt is A Ω (cos Ωt + Ωτ sin Ωt) / (1 + (Ωτ)²) — the rate, lagging.
TEST(Secondary, TheLaggedRateMatchesTheExponentialAverageOfASine) {
  const double amplitude = 0.7, frequency = 2.0 * M_PI / 2.6, tau = kOwnLag;
  const auto phi = [&](double t) { return amplitude * std::sin(frequency * t); };
  for (double t = 0.0; t < 2.6; t += 0.13) {
    double lagged = phi(t);
    for (std::size_t q = 0; q < kLaguerreNodes.size(); ++q)
      lagged -= kLaguerreWeights[q] * phi(t - tau * kLaguerreNodes[q]);
    lagged /= tau;
    const double wt = frequency * tau;
    const double exact =
        amplitude * frequency * (std::cos(frequency * t) + wt * std::sin(frequency * t)) / (1.0 + wt * wt);
    EXPECT_NEAR(lagged, exact, 2e-3 * amplitude * frequency) << t;
  }
}

TEST(Secondary, ScrubbingForwardBackwardOrRandomGivesTheSamePoses) {
  Creature c = anemoneWithSwingingBody(0.9);
  setOwnMotion(c.parts[4], makeMotion(c.parts[4], 12, sweep(Vec3(0, 30, 0), Vec3(8, 25, 6), 0.6), {}, 0.2));
  std::vector<double> times;
  for (int k = 0; k < 40; ++k) times.push_back(k * 0.037);
  std::vector<std::vector<Vec3>> forward;
  CreaturePose pose;
  for (double t : times) {
    evaluateCreature(c, t, pose);
    forward.push_back(pose.positions);
  }
  std::vector<std::size_t> order(times.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = order.size() - 1 - i;
  for (std::size_t i : order) {
    evaluateCreature(c, times[i], pose);
    EXPECT_EQ(pose.positions, forward[i]);
  }
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  for (std::size_t i : order) {
    evaluateCreature(c, times[i], pose);
    EXPECT_EQ(pose.positions, forward[i]);
  }
}

// report eqs. 9 and 10 (the distance along the detail squared, issue 29), against values worked
// out by hand. A detail rises from (0,1,0) to (0,3,0) (L = 2) on an ancestor of length L_a = 4
// pivoting at the origin, turning at ω = 2 rad/s about z; c = 0.5, k = 0.03 s.
//   joint 1 at (0,2,0): (‖p−p0‖/L)² = 0.25, ω × p = (−4,0,0), v = 0.5·0.25·(−4,0,0), ‖v‖ = 0.5;
//     θ = k‖v‖/L_a = 0.00375, its limit min(π/3, 0.5·L/‖p‖) = 0.5: 0.0075 of it.
//   joint 2 at (0,3,0): (‖p−p0‖/L)² = 1, ‖v‖ = 0.5·1·6 = 3, θ = 0.0225, limit 1/3: 0.0675 of it,
//     the worst; every θ is scaled by 1/(1 + 0.0675) = 0.9367681.
//   joint 1 turned by −0.0035129 about z: (2 sin θ, 2 cos θ, 0) = (0.0070257, 1.9999877, 0);
//   joint 2 by −0.0210773: (3 sin θ, 3 cos θ, 0) = (0.0632272, 2.9993336, 0).
TEST(Secondary, InducedDisplacementMatchesEquations9And10ByHand) {
  const std::vector<Vec3> carried = {Vec3(0, 1, 0), Vec3(0, 2, 0), Vec3(0, 3, 0)};
  std::vector<Vec3> targets(3);
  inducedDisplacement(carried, Vec3(0, 0, 2), Vec3::Zero(), 0.5, 2.0, 4.0, 0.03, targets);
  EXPECT_EQ(targets[0], carried[0]);  // the detail's root does not move
  EXPECT_NEAR(targets[1].x(), 0.0070257, 1e-7);
  EXPECT_NEAR(targets[1].y(), 1.9999877, 1e-7);
  EXPECT_NEAR(targets[2].x(), 0.0632272, 1e-7);
  EXPECT_NEAR(targets[2].y(), 2.9993336, 1e-7);
  EXPECT_NEAR(targets[1].z(), 0.0, 1e-15);
  // Turning the other way displaces the other way (the lag is against the motion).
  inducedDisplacement(carried, Vec3(0, 0, -2), Vec3::Zero(), 0.5, 2.0, 4.0, 0.03, targets);
  EXPECT_NEAR(targets[2].x(), -0.0632272, 1e-7);
}

// report eq. 6 strictly between its ends: q = q_own (q_own⁻¹ q_induced)^α.
TEST(Secondary, BlendOfOwnAndInducedFollowsEquation6BetweenItsEnds) {
  const Quat own(Eigen::AngleAxisd(0.4, Vec3(0, 0, 1)));
  const Quat induced(Eigen::AngleAxisd(0.9, Vec3(1, 0, 1).normalized()));
  for (const double alpha : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    const Quat slerp = own * Quat::Identity().slerp(alpha, own.conjugate() * induced);
    const Quat blended = blendOwnInduced(own, induced, alpha);
    EXPECT_LT(blended.angularDistance(slerp), 0.5 * M_PI / 180.0) << "alpha " << alpha;
    // Strictly between: nearer the induced turn as α grows.
    EXPECT_NEAR(blended.angularDistance(own) / own.angularDistance(induced), alpha, 0.02) << alpha;
  }
  EXPECT_EQ(blendOwnInduced(own, induced, 0.0).coeffs(), own.coeffs());
  EXPECT_EQ(blendOwnInduced(own, induced, 1.0).coeffs(), induced.coeffs());

  // In evaluation: a blend window around the attachment's speed gives a tentacle between its
  // own and its induced pose, joint by joint as eq. 6 says.
  Creature c = anemoneWithSwingingBody(0.8);
  setOwnMotion(c.parts[2], makeMotion(c.parts[2], 20, sweep(Vec3(0, 30, 0), Vec3(8, 25, 6), 0.6), {}, 0.0));
  Creature ownOnly = c, inducedOnly = c;
  ownOnly.parts[2].secondary.inducedGain = 0.0;
  ownOnly.parts[2].secondary.ownGain = 0.0;
  removeOwnMotion(inducedOnly.parts[2]);
  c.parts[2].secondary.ownGain = 0.0;
  const double t = 0.4;
  CreaturePose before, after;
  evaluateBending(c, t - kVelocityStep, before);
  evaluateBending(c, t + kVelocityStep, after);
  const double speed = (after.partFrames[2].translation - before.partFrames[2].translation).norm() /
                       (2.0 * kVelocityStep) / c.parts[2].chainLength();
  ASSERT_GT(speed, 0.1);
  c.parts[2].secondary.blendLow = 0.0;  // speed sits at the middle of the window: α = 0.5
  c.parts[2].secondary.blendHigh = 2.0 * speed;
  CreaturePose pose, own2, induced2;
  evaluateCreature(c, t, pose);
  evaluateCreature(ownOnly, t, own2);
  evaluateCreature(inducedOnly, t, induced2);
  const int first = c.jointOffsets()[2];
  double moved = 0.0;
  for (int j = 0; j < c.parts[2].jointCount(); ++j) {
    const Quat& q = pose.rotations[first + j];
    const Quat expected = blendOwnInduced(own2.rotations[first + j], induced2.rotations[first + j], 0.5);
    EXPECT_LT(q.angularDistance(expected), 1e-9) << "joint " << j;
    moved = std::max(moved, own2.rotations[first + j].angularDistance(induced2.rotations[first + j]));
  }
  EXPECT_GT(moved, 0.05);  // own and induced differ, so the blend is seen
}

namespace {
/// The largest turn between two consecutive bones of any part but the root.
double largestBoneTurn(const Creature& c, const CreaturePose& pose) {
  const auto offsets = c.jointOffsets();
  double largest = 0.0;
  for (std::size_t i = 1; i < c.parts.size(); ++i) {
    for (int j = 2; j < c.parts[i].jointCount(); ++j) {
      const Vec3 a = pose.positions[offsets[i] + j - 1] - pose.positions[offsets[i] + j - 2];
      const Vec3 b = pose.positions[offsets[i] + j] - pose.positions[offsets[i] + j - 1];
      largest = std::max(largest, std::atan2(a.cross(b).norm(), a.dot(b)));
    }
  }
  return largest;
}
}  // namespace

// issue 14: however fast the parent swings, the induced motion saturates smoothly and no detail
// folds back on itself (it did: 180° at one bone with the demo body swept 0.6 of its length in 0.4 s).
TEST(Secondary, FastSwingsNeverFoldADetail) {
  const std::vector<std::pair<std::string, Creature>> demos = {{"anemone", polyp::model::buildAnemone({})},
                                                               {"coral", polyp::model::buildCoral({})}};
  for (const auto& [name, rest] : demos) {
    const Part& body = rest.parts[0];
    const int effector = body.jointCount() - 1;
    const Vec3 tip = body.restJoints[static_cast<std::size_t>(effector)];
    const Vec3 across = 0.3 * body.chainLength() * tip.unitOrthogonal();
    for (const double seconds : {4.0, 1.0, 0.4, 0.1, 0.03}) {  // 0.15 to 20 body lengths a second
      Creature c = rest;
      setOwnMotion(c.parts[0],
                   makeMotion(c.parts[0], effector, sweep(tip - across, tip + across, seconds), {}, 0.0));
      for (const double gain : {1.0, 3.0}) {
        for (auto& p : c.parts) p.secondary.inducedGain = gain;
        CreaturePose pose;
        double largest = 0.0;
        for (double t = 0.0; t < 2.0 * seconds; t += seconds / 40.0) {
          evaluateCreature(c, t, pose);
          largest = std::max(largest, largestBoneTurn(c, pose));
          expectBoneLengthsKept(c, pose);
        }
        EXPECT_LT(largest, 40.0 * M_PI / 180.0)
            << largest * 180.0 / M_PI << "° at " << name << ", a swing of " << seconds << " s, gain " << gain;
      }
    }
  }
}
