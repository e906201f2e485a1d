// Copy-paste retargeting (report §3.4.1) and the selections it applies to.

#include "polyp/anim/group.h"

#include <gtest/gtest.h>

#include "polyp/model/anemone.h"
#include "polyp/model/tube.h"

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

TEST(Paste, TrajectoryScalesByTheLengthRatioAndTheEffectorByDistance) {
  Part reference = chain("reference", 21, 30.0);
  reference.motion = makeMotion(reference, 15, sweep(22.0), {}, 0.4);
  const Part bigger = chain("bigger", 11, 45.0);  // other joint count and size
  const Motion pasted = pasteMotion(reference, bigger);
  ASSERT_EQ(pasted.trajectory.points.size(), reference.motion->trajectory.points.size());
  for (std::size_t i = 0; i < pasted.trajectory.points.size(); ++i) {
    EXPECT_LT((pasted.trajectory.points[i] - 1.5 * reference.motion->trajectory.points[i]).norm(), 1e-9);
  }
  // The reference's effector sits 22.5 from its root; the bigger part's joints are 4.5 apart:
  // joint 5 (22.5) is the closest.
  EXPECT_EQ(pasted.effector, 5);
  EXPECT_EQ(pasted.startTime, 0.4);
  EXPECT_EQ(pasted.processing, reference.motion->processing);
  EXPECT_EQ(retargetedEffector(reference, 15, chain("small", 6, 10.0)), 5);  // beyond its reach: its tip
  EXPECT_THROW(pasteMotion(bigger, reference), Error);                       // nothing to copy
}

TEST(Paste, SiblingsAndSimilarParts) {
  const Creature c = polyp::model::buildAnemone({.tentacles = 5});
  EXPECT_EQ(siblingsOf(c, 1), (std::vector<int>{2, 3, 4, 5}));
  EXPECT_EQ(similarTo(c, 1), (std::vector<int>{2, 3, 4, 5}));  // the body is 2.5 times longer
  EXPECT_EQ(similarTo(c, 0), std::vector<int>{});
}
