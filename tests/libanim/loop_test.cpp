// A scene-wide loop (report §3.4): every cycle retimed by the least change that repeats it a
// whole number of times, so the whole scene loops without a seam.

#include <gtest/gtest.h>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/sync.h"
#include "polyp/model/anemone.h"

using namespace polyp::anim;

namespace {
/// A closed loop stroke of exactly `period` seconds (its cycle is period long).
Stroke loopOf(double period, double radius) {
  Stroke s;
  const int n = static_cast<int>(std::lround(period / Trajectory::kStep));
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * k / n;
    s.samples.push_back(
        {k * Trajectory::kStep, Vec3(radius * std::sin(a), 20.0, radius * (1.0 - std::cos(a)))});
  }
  return s;
}
}  // namespace

TEST(SceneLoop, EveryCycleFitsAndTheSceneRepeats) {
  Scene scene;
  scene.creatures.push_back(polyp::model::buildAnemone({.tentacles = 3}));
  Creature& c = scene.creatures[0];
  const double periods[] = {1.3, 0.7, 2.1};
  for (int i = 0; i < 3; ++i) {
    StrokeProcessing closed;
    closed.loop = LoopMode::Closed;
    c.parts[i + 1].motion = makeMotion(c.parts[i + 1], 15, loopOf(periods[i], 4.0), closed, 0.1 * i);
    ASSERT_NEAR(c.parts[i + 1].motion->trajectory.period(), periods[i], 0.0161);
  }
  scene.loopLength = 4.0;
  refreshDerived(scene);
  const ScenePose start = evaluate(scene, 0.0), end = evaluate(scene, 4.0), mid = evaluate(scene, 1.7),
                  midNext = evaluate(scene, 5.7);
  for (std::size_t j = 0; j < start.creatures[0].positions.size(); ++j) {
    EXPECT_LT((start.creatures[0].positions[j] - end.creatures[0].positions[j]).norm(), 1e-9) << j;
    EXPECT_LT((mid.creatures[0].positions[j] - midNext.creatures[0].positions[j]).norm(), 1e-9) << j;
  }
  // No cycle changed its duration by more than it had to.
  for (int i = 0; i < 3; ++i) {
    const Motion& m = *c.parts[i + 1].motion;
    const double drawn = m.trajectory.period(), played = drawn / m.loopRate;
    const int n = repetitionsInLoop(drawn, 4.0);
    EXPECT_NEAR(played * n, 4.0, 1e-12);
    for (int other = 1; other <= 12; ++other) {
      EXPECT_LE(std::abs(played - drawn), std::abs(4.0 / other - drawn) + 1e-12) << "period " << drawn;
    }
  }
  EXPECT_EQ(repetitionsInLoop(1.3, 4.0), 3);
  EXPECT_EQ(repetitionsInLoop(0.7, 4.0), 6);
  EXPECT_EQ(repetitionsInLoop(2.1, 4.0), 2);
  EXPECT_EQ(repetitionsInLoop(9.0, 4.0), 1);  // longer than the loop: played faster, once
}
