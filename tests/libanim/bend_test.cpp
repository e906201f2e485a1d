#include "polyp/anim/bend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

using polyp::anim::bendChain;
using polyp::anim::Quat;
using polyp::anim::Vec3;

namespace {

double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// A straight chain of `bones` equal bones of length `length` from `root` along `direction`.
std::vector<Vec3> straight(int bones, const Vec3& root, const Vec3& direction, double length) {
  std::vector<Vec3> joints;
  for (int i = 0; i <= bones; ++i) joints.push_back(root + i * length * direction.normalized());
  return joints;
}

}  // namespace

// report §3.2.3, eq. 4: with α = 2θ/(N+1) the effector lies on the root→target axis.
TEST(BendChain, EffectorLandsOnRootTargetAxisForEveryChainLength) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 1; n <= 40; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 root(u(rng), u(rng), u(rng));
      const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
      const int extra = trial % 3;  // joints past the effector keep curving
      const auto rest = straight(n + extra, root, dir, 0.5 + u(rng) * 0.25);
      const Vec3 target = root + 3.0 * Vec3(u(rng), u(rng), u(rng));
      std::vector<Vec3> joints(rest.size());
      std::vector<Quat> rotations(rest.size());
      bendChain(rest, n, target, joints, rotations);

      EXPECT_LT(angleBetween(joints[n] - root, target - root), 1e-9) << "N=" << n;
      for (std::size_t i = 1; i < rest.size(); ++i) {
        const double restLength = (rest[i] - rest[i - 1]).norm();
        EXPECT_NEAR((joints[i] - joints[i - 1]).norm(), restLength, 1e-12 * restLength) << "N=" << n;
      }
      EXPECT_EQ(joints[0], root);
    }
  }
}

TEST(BendChain, EveryJointTurnsByTheSameAngle) {
  const auto rest = straight(20, Vec3::Zero(), Vec3::UnitY(), 1.0);
  const int effector = 15;
  const Vec3 target(10.0, 10.0, 0.0);  // θ = 45°
  std::vector<Vec3> joints(rest.size());
  std::vector<Quat> rotations(rest.size());
  bendChain(rest, effector, target, joints, rotations);
  const double alpha = 2.0 * (M_PI / 4.0) / (effector + 1);
  EXPECT_NEAR(angleBetween(joints[1] - joints[0], Vec3::UnitY()), alpha, 1e-12);
  for (std::size_t i = 2; i < joints.size(); ++i) {
    EXPECT_NEAR(angleBetween(joints[i] - joints[i - 1], joints[i - 1] - joints[i - 2]), alpha, 1e-12);
  }
  // The bend is in the plane of the rest axis and the target; it leans toward the target (+x).
  for (const auto& j : joints) EXPECT_NEAR(j.z(), 0.0, 1e-12);
  EXPECT_GT(joints.back().x(), 0.0);
}

TEST(BendChain, TargetOnTheRestAxisKeepsTheRestPose) {
  const auto rest = straight(10, Vec3(1, 2, 3), Vec3::UnitX(), 1.0);
  std::vector<Vec3> joints(rest.size());
  std::vector<Quat> rotations(rest.size());
  bendChain(rest, 10, Vec3(50, 2, 3), joints, rotations);
  for (std::size_t i = 0; i < rest.size(); ++i) EXPECT_LT((joints[i] - rest[i]).norm(), 1e-12);
  bendChain(rest, 10, rest[0], joints, rotations);  // target at the root: direction undefined
  for (std::size_t i = 0; i < rest.size(); ++i) EXPECT_LT((joints[i] - rest[i]).norm(), 1e-12);
}

TEST(BendChain, OppositeTargetFoldsTheEffectorOntoTheAxis) {
  const auto rest = straight(8, Vec3::Zero(), Vec3::UnitY(), 1.0);
  std::vector<Vec3> joints(rest.size());
  std::vector<Quat> rotations(rest.size());
  bendChain(rest, 8, Vec3(0, -5, 0), joints, rotations);
  EXPECT_LT(angleBetween(joints[8], Vec3(0, -1, 0)), 1e-9);
  for (const auto& j : joints) EXPECT_TRUE(j.allFinite());
}

TEST(BendChain, RotationsCarryEachBoneFromRest) {
  const auto rest = straight(12, Vec3::Zero(), Vec3::UnitZ(), 2.0);
  std::vector<Vec3> joints(rest.size());
  std::vector<Quat> rotations(rest.size());
  bendChain(rest, 6, Vec3(3, 1, 4), joints, rotations);
  for (std::size_t i = 0; i + 1 < rest.size(); ++i) {
    EXPECT_LT((rotations[i] * (rest[i + 1] - rest[i]) - (joints[i + 1] - joints[i])).norm(), 1e-12);
  }
}

namespace {

using polyp::anim::bendAngle;
using polyp::anim::rebendChain;

/// Rest chains that are not straight lines of equal bones, as riggers and painters make them.
std::vector<std::pair<std::string, std::vector<Vec3>>> curvedChains() {
  std::vector<std::pair<std::string, std::vector<Vec3>>> chains;
  std::vector<Vec3> arc, s, l, helix, unequal, wobbly;
  for (int i = 0; i <= 14; ++i) {
    const double a = 0.9 * i / 14.0;  // a quarter-circle-ish arc of radius 20
    arc.emplace_back(20.0 * (1.0 - std::cos(a)), 20.0 * std::sin(a), 0.0);
    s.emplace_back(4.0 * std::sin(2.0 * M_PI * i / 14.0), 2.0 * i, 0.0);             // one whole S
    l.push_back(i <= 7 ? Vec3(0.0, 2.0 * i, 0.0) : Vec3(2.0 * (i - 7), 14.0, 0.0));  // a right angle
    helix.emplace_back(3.0 * std::cos(0.6 * i) - 3.0, 1.5 * i, 3.0 * std::sin(0.6 * i));
    unequal.emplace_back(0.0, 0.15 * i * i + 0.5 * i, 0.0);  // straight, bones growing 5×
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  wobbly.push_back(Vec3::Zero());
  for (int i = 1; i <= 14; ++i)
    wobbly.push_back(wobbly.back() + Vec3(0.4 * u(rng), 1.0 + 0.5 * u(rng), 0.4 * u(rng)));
  chains = {{"arc", arc}, {"S", s}, {"L", l}, {"helix", helix}, {"unequal", unequal}, {"wobbly", wobbly}};
  return chains;
}

}  // namespace

// issue 14: the effector lands on the root→target ray for any rest chain, by the report's law
// (one turn α at every joint), solved where eq. 4 alone would miss.
TEST(BendChain, CurvedAndUnequalChainsLandOnTheRayWithOneTurnPerJoint) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& [name, rest] : curvedChains()) {
    for (int effector : {3, 7, 10, 14}) {
      for (int trial = 0; trial < 40; ++trial) {
        // Targets within 120° of the rest effector direction, as strokes drawn beside a part are.
        const Vec3 d = (rest[effector] - rest[0]).normalized();
        Vec3 target = rest[0] + 10.0 * (d + 0.9 * Vec3(u(rng), u(rng), u(rng)));
        std::vector<Vec3> joints(rest.size());
        std::vector<Quat> rotations(rest.size());
        bendChain(rest, effector, target, joints, rotations);
        const std::string what = name + " effector " + std::to_string(effector);
        EXPECT_LT(angleBetween(joints[effector] - rest[0], target - rest[0]), 1e-9) << what;
        const auto bend = bendAngle(rest, effector, target);
        // Up to 45° the law alone lands; further, a chain curled about the bend axis (a helix, an
        // L bent into its corner) may not reach, and a turn of its root makes up a small rest.
        const double theta = angleBetween(rest[effector] - rest[0], target - rest[0]);
        EXPECT_LT(std::abs(bend.base), theta < M_PI / 4.0 ? 1e-9 : 0.25 * theta) << what << ", θ = " << theta;
        for (std::size_t k = 1; k < rest.size(); ++k) {
          // Joint k's frame turns α further than joint k−1's, about the one bend axis.
          const Quat step = rotations[k] * rotations[k - 1].conjugate();
          EXPECT_NEAR(Eigen::AngleAxisd(step).angle(), std::abs(bend.alpha), 1e-9) << what;
          EXPECT_NEAR((joints[k] - joints[k - 1]).norm(), (rest[k] - rest[k - 1]).norm(), 1e-9) << what;
        }
      }
    }
  }
}

TEST(BendChain, StraightEqualBonesKeepEquation4Exactly) {
  const auto rest = straight(12, Vec3(1, 2, 3), Vec3(1, 1, 0), 1.5);
  for (const Vec3& target : {Vec3(10, 3, 3), Vec3(-4, 9, 1), Vec3(1, -5, 3), Vec3(2, 3, 20)}) {
    for (int effector : {1, 5, 12}) {
      const auto bend = bendAngle(rest, effector, target);
      const double theta = angleBetween(rest[effector] - rest[0], target - rest[0]);
      EXPECT_NEAR(bend.alpha, 2.0 * theta / (effector + 1), 1e-15);
      EXPECT_EQ(bend.base, 0.0);
    }
  }
}

TEST(BendChain, ATargetMovingSmoothlyMovesTheCurvedChainSmoothly) {
  for (const auto& [name, rest] : curvedChains()) {
    std::vector<Vec3> joints(rest.size()), last(rest.size());
    std::vector<Quat> rotations(rest.size());
    const Vec3 d = rest[10] - rest[0];
    const Vec3 side = d.unitOrthogonal() * d.norm();
    double largest = 0.0;
    for (int k = 0; k <= 400; ++k) {  // the target sweeps 150° past the rest direction and back
      const double a = 1.3 * std::sin(2.0 * M_PI * k / 400.0);
      bendChain(rest, 10, rest[0] + std::cos(a) * d + std::sin(a) * side, joints, rotations);
      if (k > 0) {
        for (std::size_t j = 0; j < rest.size(); ++j)
          largest = std::max(largest, (joints[j] - last[j]).norm());
      }
      last = joints;
    }
    // 1.3 rad × 4 / 400 steps of a 1.3-rad swing: about 0.02 rad per step, a small move anywhere.
    EXPECT_LT(largest, 0.1 * d.norm()) << name;
  }
}

// issue 14: a re-bend never folds a bone back onto the one before it.
TEST(RebendChain, ATargetBehindTheBoneSaturatesInsteadOfFolding) {
  const auto rest = straight(10, Vec3::Zero(), Vec3::UnitY(), 1.0);
  std::vector<Vec3> targets = rest, joints(rest.size());
  std::vector<Quat> rotations(rest.size());
  targets[6] = Vec3(0.3, 2.0, 0.0);  // far behind joint 5: the shortest turn would be ~180°
  rebendChain(rest, targets, joints, rotations);
  for (std::size_t k = 2; k < rest.size(); ++k) {
    EXPECT_LT(angleBetween(joints[k] - joints[k - 1], joints[k - 1] - joints[k - 2]),
              polyp::anim::kMaxRebend + 1e-12)
        << k;
  }
  // Turns under half the limit are kept as asked.
  targets = rest;
  for (std::size_t k = 1; k < rest.size(); ++k) {
    const double a = 10.0 * M_PI / 180.0 * (static_cast<double>(k) - 1.0);
    targets[k] = k == 1 ? rest[1] : targets[k - 1] + Vec3(std::sin(a), std::cos(a), 0.0);
  }
  rebendChain(rest, targets, joints, rotations);
  for (std::size_t k = 2; k < rest.size(); ++k) {
    EXPECT_NEAR(angleBetween(joints[k] - joints[k - 1], joints[k - 1] - joints[k - 2]), 10.0 * M_PI / 180.0,
                1e-9);
  }
  // Unclamped (maxBend 0), every bone points exactly at its target.
  rebendChain(rest, targets, joints, rotations, 0.0);
  for (std::size_t k = 1; k < rest.size(); ++k)
    EXPECT_LT(angleBetween(joints[k] - joints[k - 1], targets[k] - joints[k - 1]), 1e-9);
}

// report §3.3.2: a displacement that shortens the chain (here to 60%) is rescaled to the rest
// length before the bend, so no joint is left behind the one before it.
TEST(RescaleChain, AShortenedDisplacementGetsItsLengthBackAlongItsOwnPath) {
  const auto rest = straight(10, Vec3::Zero(), Vec3::UnitY(), 1.0);
  std::vector<Vec3> targets(rest.size());
  for (std::size_t k = 0; k < rest.size(); ++k) {
    const double a = 0.015 * static_cast<double>(k * k);  // curling more toward the tip
    targets[k] = 0.6 * static_cast<double>(k) * Vec3(std::sin(a), std::cos(a), 0.0);
  }
  targets[0] = Vec3::Zero();
  std::vector<Vec3> scaled = targets;
  polyp::anim::rescaleChain(rest, scaled);
  double length = 0.0;
  for (std::size_t k = 1; k < rest.size(); ++k) length += (scaled[k] - scaled[k - 1]).norm();
  EXPECT_NEAR(length, 10.0, 0.1);  // chords of the rescaled path: the rest length, nearly (it was 6)
  for (std::size_t k = 1; k < rest.size(); ++k) {
    EXPECT_NEAR((scaled[k] - scaled[k - 1]).norm(), 1.0, 0.05) << k;
  }
  EXPECT_LT(angleBetween(scaled.back(), targets.back()), 1e-9);
  EXPECT_EQ(scaled[0], targets[0]);
  std::vector<Vec3> joints(rest.size());
  std::vector<Quat> rotations(rest.size());
  rebendChain(rest, scaled, joints, rotations);
  for (std::size_t k = 1; k < rest.size(); ++k) EXPECT_LT((joints[k] - scaled[k]).norm(), 0.1) << k;
}
