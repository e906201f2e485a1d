// Model and rig budgets (docs/architecture.md): painting one stroke on a typical creature → new mesh
// under 150 ms; rigging a 20k-face mesh under 3 s. Mesh sizes are reported as counters.

#include <benchmark/benchmark.h>

#include <cmath>

#include "polyp/model/rig/rig.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/shape/level_of_detail.h"
#include "polyp/model/shape/paint.h"

namespace {

using polyp::model::PaintStroke;

PaintStroke brush(std::vector<Eigen::Vector2d> points, double width, double depth = 0.0) {
  PaintStroke s;
  s.points = std::move(points);
  s.width = width;
  s.origin = Eigen::Vector3d(0, 0, depth);
  return s;
}

/// A painted anemone: a body and `tentacles` strokes fanning from its top (as seen from the front).
std::vector<PaintStroke> paintedAnemone(int tentacles) {
  std::vector<PaintStroke> strokes{brush({{0, 0}, {0, 30}, {0, 60}}, 36.0)};
  for (int i = 0; i < tentacles; ++i) {
    const double a = M_PI * (0.15 + 0.7 * i / std::max(1, tentacles - 1));
    const Eigen::Vector2d start(10.0 * std::cos(a), 56.0);
    strokes.push_back(
        brush({start, start + 20.0 * Eigen::Vector2d(std::cos(a), std::sin(a)),
               start + 40.0 * Eigen::Vector2d(std::cos(a), std::sin(a)) + Eigen::Vector2d(0, 8)},
              6.0, (i % 2 ? 6.0 : -6.0)));
  }
  return strokes;
}

void paintOneStroke(benchmark::State& state) {
  std::vector<PaintStroke> strokes = paintedAnemone(8);
  const PaintStroke next = strokes.back();
  strokes.pop_back();
  std::size_t faces = 0;
  for (auto _ : state) {
    auto all = strokes;
    all.push_back(polyp::model::placedOnSurface(strokes, next));
    const auto mesh = polyp::model::paintedShape(all);
    faces = mesh.triangles.size();
    benchmark::DoNotOptimize(mesh.vertices.data());
  }
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(paintOneStroke)->Unit(benchmark::kMillisecond)->UseRealTime();

void rigPaintedAnemone(benchmark::State& state) {
  polyp::model::ImplicitOptions fine;
  fine.voxelsPerRadius = static_cast<double>(state.range(0));
  const auto mesh = polyp::model::paintedShape(paintedAnemone(8), fine);
  std::size_t parts = 0;
  for (auto _ : state) {
    const auto creature = polyp::model::rigMesh(mesh, "anemone");
    parts = creature.parts.size();
  }
  state.counters["faces"] = static_cast<double>(mesh.triangles.size());
  state.counters["parts"] = static_cast<double>(parts);
}
BENCHMARK(rigPaintedAnemone)
    ->ArgName("voxelsPerRadius")
    ->Arg(3)
    ->Arg(5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

// The level of detail a viewer draws in motion, made when a scene is loaded or rebuilt.
void coarserTriangles(benchmark::State& state) {
  const auto creature = polyp::model::buildAnemone({.tentacles = static_cast<int>(state.range(0))});
  std::size_t kept = 0;
  for (auto _ : state) kept = polyp::model::coarserTriangles(creature.skin, 0.25).size();
  state.counters["faces"] = static_cast<double>(creature.skin.triangles.size());
  state.counters["kept"] = static_cast<double>(kept);
}
BENCHMARK(coarserTriangles)->ArgName("tentacles")->Arg(8)->Arg(56)->Arg(1000)->Unit(benchmark::kMillisecond);

/// Both levels a view makes (in motion, and seen small), in one pass.
void coarserLevels(benchmark::State& state) {
  const auto creature = polyp::model::buildAnemone({.tentacles = static_cast<int>(state.range(0))});
  std::vector<std::vector<std::array<std::uint32_t, 3>>> levels;
  for (auto _ : state)
    levels = polyp::model::coarserLevels(creature.skin,
                                         {polyp::model::kMotionDetail, polyp::model::kDistantDetail});
  state.counters["faces"] = static_cast<double>(creature.skin.triangles.size());
  state.counters["motion"] = static_cast<double>(levels[0].size());
  state.counters["distant"] = static_cast<double>(levels[1].size());
}
BENCHMARK(coarserLevels)->ArgName("tentacles")->Arg(56)->Arg(1000)->Unit(benchmark::kMillisecond);
