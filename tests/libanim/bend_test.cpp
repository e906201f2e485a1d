#include "polyp/anim/bend.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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
