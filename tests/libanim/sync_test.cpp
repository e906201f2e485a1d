// Synchronizing a detail to its parent (report §3.3.3, chunk-wise as §5 describes).

#include "polyp/anim/sync.h"

#include <gtest/gtest.h>

#include "polyp/anim/motion/drawn.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp::anim;

namespace {

/// A stroke of `turns` back-and-forth turns over `seconds`, swinging a point `radius` from the
/// root by up to `swing` radians (unequal half-swings, as people draw).
Stroke backAndForth(int turns, double seconds, double radius) {
  Stroke s;
  const int samples = static_cast<int>(seconds / 0.016);
  for (int k = 0; k <= samples; ++k) {
    const double u = static_cast<double>(k) / samples;
    const double a = 0.4 * std::sin(M_PI * turns * u + 0.3) * (1.0 + 0.2 * std::sin(7.0 * u));
    s.samples.push_back({u * seconds, radius * Vec3(std::sin(a), std::cos(a), 0.1 * std::sin(a))});
  }
  return s;
}

/// Scene times of a motion's turns over [from, to).
std::vector<double> turnTimes(const Motion& m, double from, double to) {
  const std::vector<double> cycle = cycleTurnTimes(m.played());
  const double period = m.played().period(), start = m.synced ? m.syncedStart : m.startTime;
  std::vector<double> times;
  for (double lap = std::floor((from - start) / period) - 1; start + lap * period < to; ++lap) {
    for (double c : cycle) {
      const double t = start + lap * period + c;
      if (t >= from && t < to) times.push_back(t);
    }
  }
  return times;
}

}  // namespace

class Sync : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(Sync, EveryChildTurnLandsOnAParentTurn) {
  const auto [childTurns, parentTurns] = GetParam();
  Scene scene;
  scene.creatures.push_back(polyp::model::buildAnemone({.tentacles = 1}));
  Creature& c = scene.creatures[0];
  setOwnMotion(c.parts[0], makeMotion(c.parts[0], 15,
                                      backAndForth(parentTurns, 0.35 * parentTurns + 0.2, 56.0), {}, 0.1));
  setOwnMotion(c.parts[1],
               makeMotion(c.parts[1], 20, backAndForth(childTurns, 0.27 * childTurns + 0.1, 30.0), {}, 0.37));
  const Motion drawn = *ownMotion(c.parts[1]);
  ownMotion(c.parts[1])->syncToParent = true;
  refreshDerived(scene);
  const Motion& child = *ownMotion(c.parts[1]);
  const Motion& parent = *ownMotion(c.parts[0]);
  ASSERT_TRUE(child.synced);

  // Over two whole synchronized cycles, every child turn is within one 16 ms step of a parent turn.
  const double from = child.syncedStart, to = from + 2.0 * child.played().period();
  const std::vector<double> own = turnTimes(child, from, to),
                            theirs = turnTimes(parent, from - 1.0, to + 1.0);
  ASSERT_GE(own.size(), 2u);
  for (double t : own) {
    double nearest = INFINITY;
    for (double p : theirs) nearest = std::min(nearest, std::abs(p - t));
    // One step, plus the turn detector's own sub-sample error (about a millisecond where the
    // warp changes speed at a turn).
    EXPECT_LE(nearest, Trajectory::kStep + 1e-3) << "child turn at " << t;
  }

  // The path is unchanged (each point is the drawn cycle's at the warped time) and the warp only
  // goes forward.
  const SyncedCycle synced = syncToParent(drawn, parent);
  ASSERT_EQ(synced.warp.size(), child.played().points.size());
  for (std::size_t i = 0; i < synced.warp.size(); ++i) {
    EXPECT_EQ(child.played().points[i], drawn.trajectory.sample(synced.warp[i]));
    if (i > 0) {
      EXPECT_GE(synced.warp[i], synced.warp[i - 1]) << "the warp went backwards at sample " << i;
    }
  }
  EXPECT_EQ(child.syncedStart, synced.startTime);
}

INSTANTIATE_TEST_SUITE_P(CurveCounts, Sync,
                         ::testing::Values(std::pair{1, 1}, std::pair{2, 2}, std::pair{4, 5},
                                           std::pair{5, 4}));

TEST(SyncErrors, MotionsWithoutTurnsCannotSync) {
  Creature c = polyp::model::buildAnemone({.tentacles = 1});
  Stroke circle;
  for (int k = 0; k <= 60; ++k) {
    circle.samples.push_back({k * 0.016, Vec3(0.0, 30.0, 0.0)});  // a still target: no turns
  }
  circle.samples.back().p.x() = 1e-9;
  setOwnMotion(c.parts[0], makeMotion(c.parts[0], 15, backAndForth(2, 0.9, 56.0), {}, 0.0));
  setOwnMotion(c.parts[1], makeMotion(c.parts[1], 20, circle, {}, 0.0));
  EXPECT_THROW(syncToParent(*ownMotion(c.parts[1]), *ownMotion(c.parts[0])), Error);
}
