#include "polyp/anim/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace polyp::anim;

namespace {

/// A one-way sweep along x over `seconds`, sampled every `dt` with a little jitter in time.
Stroke sweep(double seconds, double dt) {
  Stroke s;
  for (double t = 0.0; t <= seconds + 1e-12; t += dt) {
    const double jitter = 0.003 * std::sin(37.0 * t);
    s.samples.push_back({t + jitter, Vec3(10.0 * t / seconds, 20.0, 0.0)});
  }
  return s;
}

Stroke circle(double seconds, double dt, double radius) {
  Stroke s;
  for (double t = 0.0; t <= seconds + 1e-12; t += dt) {
    const double a = 2.0 * M_PI * t / seconds;
    s.samples.push_back({t, Vec3(radius * std::sin(a), 20.0, radius * (1.0 - std::cos(a)))});
  }
  return s;
}

}  // namespace

TEST(Resample, OutputStepIsExactly16ms) {
  Stroke s = sweep(1.0, 0.023);
  s.samples.back().t = 1.0;
  const auto points = resampleStroke(s, Trajectory::kStep);
  EXPECT_EQ(points.size(), static_cast<std::size_t>(std::floor(1.0 / 0.016)) + 1);
  // Linear stroke sampled linearly in time: point k sits where the stroke was at k × 16 ms.
  Stroke clean;
  for (int k = 0; k <= 50; ++k) clean.samples.push_back({k * 0.02, Vec3(k * 0.02, 0, 0)});
  const auto p = resampleStroke(clean, Trajectory::kStep);
  ASSERT_EQ(p.size(), 63u);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(p[k].x(), k * 0.016, 1e-12);
}

TEST(Trajectory, OneWayStrokeIsMirroredIntoAContinuousCycle) {
  const Stroke s = sweep(0.8, 0.02);
  const Trajectory traj = makeTrajectory(s, {});
  EXPECT_FALSE(traj.closed);
  const auto forward = resampleStroke(smoothStroke(s, 1), Trajectory::kStep);
  ASSERT_EQ(traj.points.size(), 2 * forward.size() - 2);
  EXPECT_NEAR(traj.period(), (2.0 * forward.size() - 2.0) * 0.016, 1e-12);
  // The largest jump anywhere, the seam included, is no larger than the largest forward step.
  double maxStep = 0.0;
  for (std::size_t k = 1; k < forward.size(); ++k)
    maxStep = std::max(maxStep, (forward[k] - forward[k - 1]).norm());
  for (std::size_t k = 0; k < traj.points.size(); ++k) {
    const auto& next = traj.points[(k + 1) % traj.points.size()];
    EXPECT_LE((next - traj.points[k]).norm(), maxStep + 1e-12) << "k=" << k;
  }
  // The mirrored half retraces the forward half.
  for (std::size_t k = 1; k + 1 < forward.size(); ++k) {
    EXPECT_EQ(traj.points[traj.points.size() - k], forward[k]);
  }
}

/// The largest step of a trajectory sampled every 4 ms over two whole cycles (both wraps
/// included), over the median step: 1 for an even pace, large for a jump.
double jumpRatio(const Trajectory& traj) {
  std::vector<double> steps;
  for (double t = 0.0; t < 2.0 * traj.period(); t += 0.004)
    steps.push_back((traj.sample(t + 0.004) - traj.sample(t)).norm());
  const double largest = *std::max_element(steps.begin(), steps.end());
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return largest / steps[steps.size() / 2];
}

/// A circle drawn at an even pace that stops `short` of a whole turn (a fraction of it).
Stroke almostCircle(double seconds, double shortOf, double radius) {
  Stroke s;
  const int n = 90;
  for (int k = 0; k <= n; ++k) {
    const double a = 2.0 * M_PI * (1.0 - shortOf) * k / n;
    s.samples.push_back({seconds * k / n, Vec3(radius * std::sin(a), 20.0, radius * (1.0 - std::cos(a)))});
  }
  return s;
}

// issue 14: the cycle has no jump where it wraps (not sample(t) == sample(t + period), which
// holds by construction), between samples it is the linear interpolation.
TEST(Trajectory, NoJumpAtTheWrap) {
  const Trajectory mirrored = makeTrajectory(sweep(0.7, 0.017), {});
  EXPECT_LT(jumpRatio(mirrored), 1.6);
  EXPECT_LT((mirrored.sample(0.008) - 0.5 * (mirrored.points[0] + mirrored.points[1])).norm(), 1e-12);
  StrokeProcessing closed;
  closed.loop = LoopMode::Closed;
  for (const double shortOf : {0.0, 0.01, 0.04, 0.08, 0.15}) {
    const Trajectory loop = makeTrajectory(almostCircle(1.0, shortOf, 5.0), closed);
    EXPECT_TRUE(loop.closed);
    EXPECT_LT(jumpRatio(loop), 1.6) << "a circle " << shortOf << " of a turn short";
    // Away from the seam the path is the one drawn.
    const auto drawn = resampleStroke(smoothStroke(almostCircle(1.0, shortOf, 5.0), 1), Trajectory::kStep);
    ASSERT_EQ(loop.points.size(), drawn.size());
    const std::size_t mid = drawn.size() / 2;
    EXPECT_LT((loop.points[mid] - drawn[mid]).norm(), 1e-12);
  }
  // Auto detects the 4%-short circle as closed and blends it the same way.
  const Trajectory automatic = makeTrajectory(almostCircle(1.0, 0.04, 5.0), {});
  EXPECT_TRUE(automatic.closed);
  EXPECT_LT(jumpRatio(automatic), 1.6);
}

TEST(Trajectory, StrokeReturningToItsStartIsAClosedLoop) {
  const Stroke loop = circle(1.2, 0.016, 5.0);
  const Trajectory traj = makeTrajectory(loop, {});
  EXPECT_TRUE(traj.closed);
  EXPECT_EQ(traj.points.size(), resampleStroke(smoothStroke(loop, 1), Trajectory::kStep).size());
  // Forced ping-pong mirrors it anyway; forced closed keeps a one-way sweep as drawn.
  StrokeProcessing pingpong;
  pingpong.loop = LoopMode::PingPong;
  EXPECT_FALSE(makeTrajectory(circle(1.2, 0.016, 5.0), pingpong).closed);
  StrokeProcessing closed;
  closed.loop = LoopMode::Closed;
  EXPECT_TRUE(makeTrajectory(sweep(0.8, 0.02), closed).closed);
}

TEST(Trajectory, SmoothingAveragesNeighboursAndKeepsEndpoints) {
  Stroke s;
  for (int k = 0; k < 9; ++k) s.samples.push_back({k * 0.02, Vec3(k % 2 == 0 ? 0.0 : 1.0, 0, 0)});
  const Stroke smooth = smoothStroke(s, 1);
  EXPECT_EQ(smooth.samples.front().p, s.samples.front().p);
  EXPECT_EQ(smooth.samples.back().p, s.samples.back().p);
  EXPECT_NEAR(smooth.samples[4].p.x(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(smooth.samples[4].t, s.samples[4].t, 1e-12);
  // The raw stroke is untouched.
  EXPECT_EQ(s.samples[4].p.x(), 0.0);
}

TEST(Trajectory, DegenerateStrokesAreRefusedWithAMessage) {
  auto message = [](const Stroke& s) {
    try {
      makeTrajectory(s, {});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Stroke one;
  one.samples.push_back({0.0, Vec3(1, 2, 3)});
  EXPECT_EQ(message(one), "stroke has 1 sample; at least 2 are needed");
  Stroke nan = sweep(0.5, 0.02);
  nan.samples[3].p.y() = std::nan("");
  EXPECT_EQ(message(nan), "stroke sample 3 has a NaN or infinite value");
  Stroke back = sweep(0.5, 0.02);
  back.samples[5].t = back.samples[4].t - 0.01;
  EXPECT_NE(message(back).find("stroke time goes backwards at sample 5"), std::string::npos);
  Stroke instant = sweep(0.5, 0.02);
  for (auto& sample : instant.samples) sample.t = 1.0;
  EXPECT_NE(message(instant).find("stroke lasts 0 ms"), std::string::npos);
  Stroke still = sweep(0.5, 0.02);
  for (auto& sample : still.samples) sample.p = Vec3(1, 1, 1);
  EXPECT_EQ(message(still), "stroke does not move: all its points are equal");
}
