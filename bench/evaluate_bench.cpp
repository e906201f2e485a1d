// Evaluate + skin for demo anemones of 8, 56 and 1,000 tentacles (docs/architecture.md budgets:
// 56 parts under 2 ms on one core, 1,000 parts under 16 ms). Threads: 1 (one core) or all.

#include <benchmark/benchmark.h>
#include <omp.h>

#include <map>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/coral.h"

using namespace polyp;

namespace {

/// The anemone of `tentacles` tentacles with every part animated (a worst case for evaluation).
const anim::Creature& animatedAnemone(int tentacles) {
  static std::map<int, anim::Creature> cache;
  auto it = cache.find(tentacles);
  if (it != cache.end()) return it->second;
  anim::Creature c = model::buildAnemone({.tentacles = tentacles});
  for (auto& part : c.parts) {
    const double length = part.chainLength();
    anim::Stroke s;
    for (int k = 0; k <= 40; ++k) {
      s.samples.push_back(
          {k * 0.025, anim::Vec3(0.4 * length * std::sin(k * 0.08), 0.75 * length, 0.2 * length * k / 40.0)});
    }
    setOwnMotion(part, anim::makeMotion(part, part.jointCount() * 3 / 4, s, {}, 0.0));
  }
  return cache.emplace(tentacles, std::move(c)).first->second;
}

/// The 1,001-part three-level coral (40 branches × 24 polyps), root and branches animated.
const anim::Creature& animatedCoral() {
  static const anim::Creature coral = [] {
    anim::Creature c = model::buildCoral({.branches = 40, .polyps = 24});
    for (auto& part : c.parts) {
      if (part.parent > 0) continue;  // polyps move by induced motion only
      const double length = part.chainLength();
      anim::Stroke s;
      for (int k = 0; k <= 40; ++k) {
        s.samples.push_back(
            {k * 0.025, anim::Vec3(0.4 * length * std::sin(k * 0.08), 0.75 * length, 0.1 * length)});
      }
      setOwnMotion(part, anim::makeMotion(part, part.jointCount() * 3 / 4, s, {}, 0.0));
    }
    return c;
  }();
  return coral;
}

void run(benchmark::State& state, const anim::Creature& c, int threads, bool secondary) {
  omp_set_num_threads(threads == 0 ? omp_get_num_procs() : threads);
  anim::CreaturePose pose;
  anim::SkinMatrices matrices;
  std::vector<Eigen::Vector3f> vertices(c.skin.vertexCount());
  double t = 0.0;
  const anim::SceneSecondary settings{secondary, 1.0};
  for (auto _ : state) {
    anim::evaluateCreature(c, t, pose, settings);
    anim::skinMatrices(c, pose, matrices);
    anim::skin(c.skin, matrices, vertices);
    benchmark::DoNotOptimize(vertices.data());
    t += 1.0 / 60.0;
  }
  state.counters["parts"] = static_cast<double>(c.parts.size());
  state.counters["joints"] = c.jointCount();
  state.counters["vertices"] = static_cast<double>(c.skin.vertexCount());
}

void evaluateAndSkin(benchmark::State& state) {
  run(state, animatedAnemone(static_cast<int>(state.range(0))), static_cast<int>(state.range(1)),
      state.range(2) != 0);
}

void coralEvaluateAndSkin(benchmark::State& state) {
  run(state, animatedCoral(), static_cast<int>(state.range(0)), state.range(1) != 0);
}

void evaluateOnly(benchmark::State& state) {
  const anim::Creature& c = animatedAnemone(static_cast<int>(state.range(0)));
  anim::CreaturePose pose;
  double t = 0.0;
  for (auto _ : state) {
    anim::evaluateBending(c, t, pose);
    benchmark::DoNotOptimize(pose.positions.data());
    t += 1.0 / 60.0;
  }
}

}  // namespace

// Args: tentacles, threads (0 = all cores), secondary motion (0 = bending only, 1 = on).
BENCHMARK(evaluateAndSkin)
    ->ArgNames({"tentacles", "threads", "secondary"})
    ->ArgsProduct({{8, 56, 1000}, {1, 0}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(coralEvaluateAndSkin)
    ->ArgNames({"threads", "secondary"})
    ->ArgsProduct({{1, 0}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(evaluateOnly)->ArgNames({"tentacles"})->Arg(56)->Arg(1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
