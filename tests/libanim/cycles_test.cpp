// Stroke understanding (report §3.2.2 and §5) against synthetic strokes of known ground truth,
// and the recorded strokes of the original study.

#include "polyp/anim/cycles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "polyp/anim/trajectory.h"

using namespace polyp::anim;

namespace {

constexpr double kRadius = 20.0;  // target distance from the root
constexpr double kSwing = 0.5;    // swing half-angle (rad)
double amplitude() {
  return 2.0 * kRadius * std::sin(kSwing);
}
double phaseAt(double u);

/// Ground truth, by phase φ ∈ [0, 2π): a back-and-forth swing (same path both ways) or a loop.
Vec3 swing(double phi) {
  const double a = kSwing * std::sin(phi);
  return kRadius * Vec3(std::sin(a), std::cos(a), 0.15 * std::sin(a) * std::sin(a));
}
Vec3 circle(double phi) {
  return Vec3(6.0 * std::cos(phi), kRadius, 6.0 * std::sin(phi));
}
Vec3 figureEight(double phi) {
  return Vec3(6.0 * std::sin(phi), kRadius, 4.0 * std::sin(2.0 * phi));
}

/// `k` repetitions of a cycle of period `period`, drawn like a person would: tempo easing ±20%
/// within each repetition, durations ±2%, positional noise (σ = 4% of the amplitude per axis, up to
/// ~10%), 5% outlier samples, pointer events every 16 ± 4 ms.
Stroke drawn(Vec3 (*truth)(double), int k, double period, unsigned seed, double size) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.04 * size);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), chance(0.0, 1.0);
  Stroke s;
  double t = 0.0;
  for (int r = 0; r < k; ++r) {
    const double duration = period * (1.0 + 0.02 * unit(rng));
    for (double local = 0.0; local < duration; local += 0.016 + 0.004 * unit(rng)) {
      const double u = local / duration;
      const double phi = phaseAt(u);  // tempo easing ±20%
      Vec3 p = truth(phi) + Vec3(noise(rng), noise(rng), noise(rng));
      if (chance(rng) < 0.05) p += 0.5 * size * Vec3(unit(rng), unit(rng), unit(rng));
      s.samples.push_back({t + local, p});
    }
    t += duration;
  }
  return s;
}

/// Phase of the known cycle at fraction u of a repetition, tempo easing included (the drawn
/// cycle's own timing, which extraction keeps).
double phaseAt(double u) {
  return 2.0 * M_PI * (u + 0.2 / (2.0 * M_PI) * std::sin(2.0 * M_PI * u));
}

/// Mean distance between a cycle and the known one, at the best time alignment.
double meanError(const std::vector<Vec3>& cycle, Vec3 (*truth)(double)) {
  double best = INFINITY;
  const auto n = static_cast<double>(cycle.size());
  for (int shift = 0; shift < 360; ++shift) {
    double sum = 0.0;
    for (std::size_t i = 0; i < cycle.size(); ++i) {
      sum += (cycle[i] - truth(phaseAt(shift / 360.0 + static_cast<double>(i) / n))).norm();
    }
    best = std::min(best, sum / n);
  }
  return best;
}

Trajectory extract(const Stroke& s, LoopMode loop = LoopMode::Auto) {
  StrokeProcessing p;
  p.cycles = CycleMode::Extract;
  p.loop = loop;
  p.smoothing = 0;
  return makeTrajectory(s, p);
}

}  // namespace

TEST(Cycles, BackAndForthRepetitionsGiveOneCleanCycle) {
  for (int k = 2; k <= 8; ++k) {
    const Stroke s = drawn(swing, k, 1.0, 100 + k, amplitude());
    const Trajectory t = extract(s);
    EXPECT_TRUE(t.closed);
    EXPECT_NEAR(t.period(), 1.0, 0.03) << "k=" << k;
    EXPECT_LT(meanError(t.points, swing), 0.05 * amplitude()) << "k=" << k;
  }
}

TEST(Cycles, LoopRepetitionsGiveOneCleanLoop) {
  for (int k = 2; k <= 8; ++k) {
    for (auto* truth : {circle, figureEight}) {
      const Stroke s = drawn(truth, k, 0.9, 200 + k, 12.0);
      std::vector<Vec3> points = resampleStroke(s, Trajectory::kStep);
      EXPECT_TRUE(isLoopingStroke(points)) << "k=" << k;
      const Trajectory t = extract(s);
      EXPECT_NEAR(t.period(), 0.9, 0.03 * 0.9) << "k=" << k;
      EXPECT_LT(meanError(t.points, truth), 0.05 * 12.0) << "k=" << k;
    }
  }
}

TEST(Cycles, BackAndForthIsNotTakenForALoop) {
  for (int k = 2; k <= 6; ++k) {
    EXPECT_FALSE(
        isLoopingStroke(resampleStroke(drawn(swing, k, 1.0, 300 + k, amplitude()), Trajectory::kStep)));
  }
}

TEST(Cycles, StrokeWithoutAReversalCannotBeExtracted) {
  Stroke oneWay;
  for (int i = 0; i <= 50; ++i) oneWay.samples.push_back({i * 0.016, swing(0.5 * M_PI * i / 50.0)});
  try {
    extract(oneWay);
    FAIL() << "extracted a cycle from a stroke that never turns";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cannot extract a cycle: the stroke never turns back; draw it back and forth");
  }
}

// Clean path: the approach before the real motion is dropped, by its reversal or by a pause.
TEST(CleanPath, ApproachIsDroppedWithinTwoSamples) {
  struct Case {
    bool sameDirection, pause;
  };
  for (const Case c : {Case{false, false}, Case{false, true}, Case{true, true}}) {
    std::vector<Vec3> points;
    // Approach: from off to the side toward where the motion starts (the rest pose, φ = 0) …
    const double from = c.sameDirection ? -0.7 : 0.7;
    for (int i = 0; i < 25; ++i)
      points.push_back(kRadius * Vec3(std::sin(from * (1.0 - i / 25.0)), 1.0, 0.0));
    const int pauseSamples = c.pause ? 15 : 0;  // 240 ms still
    for (int i = 0; i < pauseSamples; ++i) points.push_back(points.back());
    const int start = static_cast<int>(points.size());
    // … then two back-and-forth swings that start going +x.
    for (int i = 0; i <= 120; ++i) points.push_back(swing(2.0 * M_PI * 2.0 * i / 120.0));
    const int found = approachEnd(points, Trajectory::kStep);
    EXPECT_LE(std::abs(found - start), 2) << "same direction " << c.sameDirection << ", pause " << c.pause
                                          << ": found " << found << ", start " << start;
  }
}

// Every recorded stroke of the study, through every option, gives a finite periodic trajectory.
TEST(RecordedStrokes, EveryOptionGivesAFinitePeriodicTrajectory) {
  const std::filesystem::path folder = std::filesystem::path(POLYP_TEST_DATA) / "prototype" / "logs";
  ASSERT_TRUE(std::filesystem::exists(folder)) << folder;
  int strokes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "scenes.json") continue;
    const auto log = nlohmann::json::parse(std::ifstream(entry.path()));
    for (const auto& recorded : log["strokes"]) {
      Stroke s;
      const double t0 = recorded["samples"][0][0];
      for (const auto& x : recorded["samples"])
        s.samples.push_back({(x[0].get<double>() - t0) * 1e-3, Vec3(x[1], x[2], x[3])});
      ++strokes;
      for (bool clean : {false, true}) {
        for (CycleMode cycles : {CycleMode::None, CycleMode::Extract}) {
          for (LoopMode loop : {LoopMode::Auto, LoopMode::Closed, LoopMode::PingPong}) {
            for (double speed : {0.5, 1.0, 2.0}) {
              const StrokeProcessing p{.loop = loop, .cleanPath = clean, .cycles = cycles, .speed = speed};
              const std::string what = entry.path().filename().string() + " clean=" + std::to_string(clean) +
                                       " extract=" + std::to_string(cycles == CycleMode::Extract);
              Trajectory t;
              try {
                t = makeTrajectory(s, p);
              } catch (const Error& e) {
                // Only a stroke that never turns back may refuse extraction, with its message.
                EXPECT_EQ(cycles, CycleMode::Extract) << what << ": " << e.what();
                EXPECT_NE(std::string(e.what()).find("never turns back"), std::string::npos)
                    << what << ": " << e.what();
                continue;
              }
              ASSERT_GE(t.points.size(), 2u) << what;
              for (const auto& q : t.points) ASSERT_TRUE(q.allFinite()) << what;
              // The wrap steps no further than the cycle's own steps do (no jump where it repeats).
              double largest = 0.0;
              for (std::size_t k = 0; k + 1 < t.points.size(); ++k)
                largest = std::max(largest, (t.points[k + 1] - t.points[k]).norm());
              EXPECT_LE((t.points.front() - t.points.back()).norm(), 1.6 * largest + 1e-9) << what;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(strokes, 22);
}

TEST(Speed, RetimingScalesThePeriodAndKeepsThePath) {
  Stroke s;
  for (int i = 0; i <= 60; ++i) s.samples.push_back({i * 0.016, swing(0.5 * M_PI * i / 60.0)});
  StrokeProcessing normal, fast;
  fast.speed = 2.0;
  const Trajectory a = makeTrajectory(s, normal), b = makeTrajectory(s, fast);
  EXPECT_NEAR(b.period(), a.period() / 2.0, 2 * Trajectory::kStep);
  EXPECT_LT((a.sample(0.3 * a.period()) - b.sample(0.3 * b.period())).norm(), 0.05 * amplitude());
  StrokeProcessing bad;
  bad.speed = 0.0;
  EXPECT_THROW(makeTrajectory(s, bad), Error);
}
