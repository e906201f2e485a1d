// Copy-paste retargeting (report §3.4.1) and the selections it applies to.

#include "polyp/anim/group.h"

#include <gtest/gtest.h>

#include "polyp/anim/bend.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/coral.h"
#include "polyp/model/shape/tube.h"

using namespace polyp::anim;

namespace {
Part chain(const std::string& name, int joints, double length) {
  Part p;
  p.name = name;
  p.restJoints = polyp::model::straightChain(joints, length);
  return p;
}
Stroke sweep(double radius) {
  Stroke s;
  for (int k = 0; k <= 30; ++k)
    s.samples.push_back({k * 0.02, radius * Vec3(std::sin(0.02 * k), std::cos(0.02 * k), 0.0)});
  return s;
}
}  // namespace

TEST(Paste, TrajectoryScalesByTheLengthRatioAndTheEffectorToTheSameFraction) {
  Part reference = chain("reference", 21, 30.0);
  setOwnMotion(reference, makeMotion(reference, 15, sweep(22.0), {}, 0.4));
  const Part bigger = chain("bigger", 13, 45.0);  // other joint count and size
  const Motion pasted = pasteMotion(reference, bigger);
  ASSERT_EQ(pasted.trajectory.points.size(), ownMotion(reference)->trajectory.points.size());
  for (std::size_t i = 0; i < pasted.trajectory.points.size(); ++i) {
    EXPECT_LT((pasted.trajectory.points[i] - 1.5 * ownMotion(reference)->trajectory.points[i]).norm(), 1e-9);
  }
  // The reference's effector sits 22.5 from its root, 3/4 of its 30; the stroke is scaled 1.5×,
  // so the effector goes to 33.75 of the bigger part's 45: its joint 9 (joints 3.75 apart).
  EXPECT_EQ(pasted.effector, 9);
  EXPECT_EQ(pasted.startTime, 0.4);
  EXPECT_EQ(pasted.processing, ownMotion(reference)->processing);
  // report §3.4.1 at one size: the joint at the same distance; beyond the target's reach, its tip.
  EXPECT_EQ(retargetedEffector(reference, 15, chain("same", 16, 30.0)), 11);  // 22.5 of 30, 2 apart: 22
  EXPECT_EQ(retargetedEffector(reference, 15, chain("small", 6, 10.0)), 5);
  EXPECT_THROW(pasteMotion(bigger, reference), Error);  // nothing to copy
}

// issue 14: a motion pasted onto a part of another size bends it the same way: the tip turns
// from rest by the same angle (it turned 61.1° on a polyp and 46.3° on a 3.8× longer branch).
TEST(Paste, APartOfAnotherSizeBendsTheSameWay) {
  const Creature coral = polyp::model::buildCoral({});
  int polyp = -1, branch = -1;
  for (int i = 0; i < static_cast<int>(coral.parts.size()); ++i) {
    if (polyp < 0 && coral.parts[i].name.rfind("polyp", 0) == 0) polyp = i;
    if (branch < 0 && coral.parts[i].name.rfind("branch", 0) == 0) branch = i;
  }
  ASSERT_GE(polyp, 0);
  ASSERT_GE(branch, 0);
  Part reference = coral.parts[polyp];
  const Part& target = coral.parts[branch];
  const double length = reference.chainLength();
  ASSERT_GT(target.chainLength() / length, 2.0);
  Stroke s;  // a sweep beside the polyp's tip, 40° to one side
  for (int k = 0; k <= 30; ++k) {
    const double a = 0.7 * k / 30.0;
    s.samples.push_back({k * 0.02, length * Vec3(std::sin(a), std::cos(a), 0.0)});
  }
  for (const int effector : {reference.jointCount() - 1, reference.jointCount() - 2}) {
    setOwnMotion(reference, makeMotion(reference, effector, s, {}, 0.0));
    Part pasted = target;
    setOwnMotion(pasted, pasteMotion(reference, target));
    auto tipTurn = [](const Part& p, double t) {
      std::vector<Vec3> joints(p.restJoints.size());
      std::vector<Quat> rotations(p.restJoints.size());
      bendChain(p.restJoints, ownMotion(p)->effector, ownMotion(p)->target(t), joints, rotations);
      const Vec3 rest = p.restJoints.back() - p.restJoints.front(), posed = joints.back() - joints.front();
      return std::atan2(rest.cross(posed).norm(), rest.dot(posed));
    };
    for (const double t : {0.15, 0.3, 0.6}) {
      EXPECT_NEAR(tipTurn(pasted, t), tipTurn(reference, t), M_PI / 180.0)
          << "effector " << effector << ", t = " << t;
    }
  }
}

TEST(Paste, SiblingsAndSimilarParts) {
  const Creature c = polyp::model::buildAnemone({.tentacles = 5});
  EXPECT_EQ(siblingsOf(c, 1), (std::vector<int>{2, 3, 4, 5}));
  EXPECT_EQ(similarTo(c, 1), (std::vector<int>{2, 3, 4, 5}));  // the body is 2.5 times longer
  EXPECT_EQ(similarTo(c, 0), std::vector<int>{});
}

namespace {
Creature animatedAnemone() {
  Creature c = polyp::model::buildAnemone({.tentacles = 6});
  for (int i = 1; i <= 6; ++i) setOwnMotion(c.parts[i], makeMotion(c.parts[i], 15, sweep(22.0), {}, 0.0));
  return c;
}
Vec3 worldEnd(const Creature& c, int part) {
  const Motion& m = *ownMotion(c.parts[part]);
  return c.placement * (c.parts[part].restFrame * m.oriented(m.stroke.samples.back().p));
}
}  // namespace

TEST(Orientation, RandomOffsetsAreReproducibleAndDiffer) {
  EXPECT_EQ(randomOrientation(7, 3), randomOrientation(7, 3));
  EXPECT_NE(randomOrientation(7, 3), randomOrientation(7, 4));
  EXPECT_NE(randomOrientation(7, 3), randomOrientation(8, 3));
  for (int i = 0; i < 100; ++i) {
    EXPECT_GE(randomOrientation(1, i), 0.0);
    EXPECT_LT(randomOrientation(1, i), 2.0 * M_PI);
  }
}

TEST(Orientation, TargetMatchesABruteForceSearchAndFollowsTheHandle) {
  Creature c = animatedAnemone();
  for (const Vec3& target : {Vec3(40, 90, 10), Vec3(-30, 80, -25), Vec3(0, 120, 0.5)}) {
    for (int part = 1; part <= 6; ++part) {
      Motion& m = *ownMotion(c.parts[part]);
      m.orientation = orientationToward(c, part, target);
      const double chosen = (worldEnd(c, part) - target).norm();
      double best = INFINITY;
      for (int k = 0; k < 3600; ++k) {
        m.orientation = 2.0 * M_PI * k / 3600;
        best = std::min(best, (worldEnd(c, part) - target).norm());
      }
      EXPECT_LE(chosen, 1.01 * best + 1e-9) << "part " << part;
    }
  }
  EXPECT_NE(orientationToward(c, 1, Vec3(40, 90, 10)), orientationToward(c, 1, Vec3(-40, 90, 10)));
}

TEST(Orientation, GlobalAlignsOrientationAxesInWorldSpace) {
  Creature c = animatedAnemone();
  ownMotion(c.parts[1])->orientation = 0.4;
  auto axis = [&](int part) {
    const Motion& m = *ownMotion(c.parts[part]);
    const Quat r = c.placement.rotation * c.parts[part].restFrame.rotation;
    return Vec3(r * (m.oriented(m.stroke.samples.back().p) - m.oriented(m.stroke.samples.front().p)))
        .normalized();
  };
  for (int part = 2; part <= 6; ++part) {
    // As aligned with the reference, in world space, as a turn about the part's rest axis allows.
    Motion& m = *ownMotion(c.parts[part]);
    m.orientation = globalOrientation(c, 1, part);
    const double chosen = axis(part).dot(axis(1));
    double best = -1.0;
    for (int k = 0; k < 3600; ++k) {
      m.orientation = 2.0 * M_PI * k / 3600;
      best = std::max(best, axis(part).dot(axis(1)));
    }
    EXPECT_GE(chosen, best - 1e-5) << part;
    EXPECT_GT(chosen, 0.5) << part;
  }
}

TEST(Orientation, MirroringTwiceIsTheIdentityAndMirrorsTheWorldTrajectory) {
  Creature c = animatedAnemone();
  ownMotion(c.parts[2])->orientation = 0.7;
  const Motion before = *ownMotion(c.parts[2]);
  const Vec3 normal(1, 0, 0), point(0, 0, 0);  // the sagittal plane x = 0
  c.parts[2].layers = mirroredLayers(c, 2, normal, point);
  const Motion& m = *ownMotion(c.parts[2]);
  const RigidTransform frame = c.placement * c.parts[2].restFrame;
  for (double t : {0.0, 0.13, 0.4}) {
    const Vec3 original = frame * before.target(t), mirrored = frame * m.target(t);
    EXPECT_LT((mirrored - Vec3(-original.x(), original.y(), original.z())).norm(), 1e-9);
  }
  c.parts[2].layers = mirroredLayers(c, 2, normal, point);
  EXPECT_FALSE(ownMotion(c.parts[2])->mirror.has_value());
  for (double t : {0.0, 0.13, 0.4})
    EXPECT_LT((ownMotion(c.parts[2])->target(t) - before.target(t)).norm(), 1e-12);
}

TEST(Timing, RandomOffsetsAreReproducibleWithinTheCycle) {
  EXPECT_EQ(randomTimingOffset(3, 2, 1.5), randomTimingOffset(3, 2, 1.5));
  EXPECT_NE(randomTimingOffset(3, 2, 1.5), randomTimingOffset(3, 5, 1.5));
  for (int i = 0; i < 50; ++i) {
    EXPECT_GE(randomTimingOffset(9, i, 1.5), 0.0);
    EXPECT_LT(randomTimingOffset(9, i, 1.5), 1.5);
  }
}

TEST(Timing, StrokeOffsetsIncreaseAlongTheGradient) {
  // Tentacles on one ring; a gradient stroke drawn across the top from -x to +x over 2 s.
  const Creature c = polyp::model::buildAnemone({.tentacles = 8});
  Stroke gradient;
  for (int k = 0; k <= 50; ++k) gradient.samples.push_back({k * 0.04, Vec3(-40.0 + 1.6 * k, 95.0, 0.0)});
  std::vector<std::pair<double, double>> byX;  // (effector x at rest, offset)
  for (int i = 1; i <= 8; ++i) {
    const Vec3 tip = c.placement * (c.parts[i].restFrame * c.parts[i].restJoints.back());
    byX.emplace_back(tip.x(), strokeTimingOffset(c, i, gradient));
  }
  std::sort(byX.begin(), byX.end());
  for (std::size_t k = 1; k < byX.size(); ++k) EXPECT_GE(byX[k].second, byX[k - 1].second);
  EXPECT_GT(byX.back().second - byX.front().second, 1.0);
}
