// A scene-wide loop (report §3.4): every cycle retimed by the least change that repeats it a
// whole number of times, so the whole scene loops without a seam.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/sync.h"
#include "polyp/model/scenes/anemone.h"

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
    setOwnMotion(c.parts[i + 1], makeMotion(c.parts[i + 1], 15, loopOf(periods[i], 4.0), closed, 0.1 * i));
    ASSERT_NEAR(ownMotion(c.parts[i + 1])->trajectory.period(), periods[i], 0.0161);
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
    const Motion& m = *ownMotion(c.parts[i + 1]);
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

namespace {

/// `seconds` of a one-way sweep (a ping-pong cycle twice as long).
Stroke sweepOf(const Vec3& from, const Vec3& to, double seconds) {
  Stroke s;
  for (int k = 0; k <= 60; ++k) s.samples.push_back({seconds * k / 60.0, from + (to - from) * (k / 60.0)});
  return s;
}

/// `count` back-and-forths beside a tentacle's tip, `seconds` in all (it comes home: closed).
Stroke backAndForths(int count, double seconds) {
  Stroke s;
  for (int k = 0; k <= 240; ++k) {
    const double t = seconds * k / 240.0;
    s.samples.push_back({t, Vec3(8.0 * std::sin(2.0 * M_PI * count * t / seconds), 28.0, 2.0)});
  }
  return s;
}

/// An imported clip of `seconds` (its last key repeats its first, as exporters write them).
std::shared_ptr<const Keyframes> clipOf(int joints, double seconds) {
  auto k = std::make_shared<Keyframes>();
  k->joints = joints;
  for (int f = 0; f <= 60; ++f) {
    const double t = seconds * f / 60.0;
    k->times.push_back(t);
    k->shifts.push_back(Vec3::Zero());
    for (int j = 0; j < joints; ++j)
      k->rotations.emplace_back(
          Eigen::AngleAxisd(0.05 * (j + 1) * std::sin(2.0 * M_PI * t / seconds), Vec3::UnitZ()));
  }
  k->validate();
  return k;
}

double largestGap(const ScenePose& a, const ScenePose& b) {
  double gap = 0.0;
  for (std::size_t c = 0; c < a.creatures.size(); ++c)
    for (std::size_t j = 0; j < a.creatures[c].positions.size(); ++j)
      gap = std::max(gap, (a.creatures[c].positions[j] - b.creatures[c].positions[j]).norm());
  return gap;
}

}  // namespace

// issue 14: one loop for everything — a synced detail (whose cycle spans several of its parent's),
// an imported clip and a mass-spring bake, alone and together, all repeat with the scene loop.
TEST(SceneLoop, SyncedDetailsClipsAndBakesRepeatInEveryCombination) {
  for (int combination = 1; combination < 8; ++combination) {
    for (const double loop : {4.0, 7.0}) {
      Scene scene;
      scene.creatures.push_back(polyp::model::buildAnemone({.tentacles = 4}));
      Creature& c = scene.creatures[0];
      // The body swings once every 2 s (1 s each way).
      setOwnMotion(c.parts[0],
                   makeMotion(c.parts[0], 15, sweepOf(Vec3(-20, 56, 0), Vec3(20, 56, 0), 1.0), {}, 0.0));
      const bool synced = combination & 1, clip = combination & 2, baked = combination & 4;
      if (synced) {  // three back-and-forths against the body's one: the synced cycle spans 3 swings
        setOwnMotion(c.parts[1], makeMotion(c.parts[1], 20, backAndForths(3, 1.7), {}, 0.3));
        ownMotion(c.parts[1])->syncToParent = true;
      }
      if (clip) c.parts[2].layers.set(clipLayer(clipOf(c.parts[2].jointCount(), 6.0)));
      if (baked) c.parts[3].secondary.model = SecondaryModel::MassSpring;
      scene.loopLength = loop;
      refreshDerived(scene);
      const std::string what =
          "combination " + std::to_string(combination) + ", loop " + std::to_string(loop);
      if (synced) {
        ASSERT_TRUE(ownMotion(c.parts[1])->synced) << what;
      }
      if (baked) {
        ASSERT_TRUE(c.parts[3].baked) << what;
      }
      for (const double t : {0.0, 0.37, 1.91, 3.3}) {
        // The creature is about 105 units tall: 1e-6 of its size.
        EXPECT_LT(largestGap(evaluate(scene, t), evaluate(scene, t + loop)), 1e-4) << what << " t=" << t;
      }
    }
  }
}
