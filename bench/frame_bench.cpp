// One viewport frame's CPU work for the 56-tentacle demo with every aid on (issue 8: display
// rate with aids on): evaluate with secondary motion, skin into the VTK arrays, and the aids'
// geometry (trajectories, effectors, targets) into theirs; and the render stage offscreen.

#include <benchmark/benchmark.h>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <chrono>
#include <thread>

#include "aids.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/scenes/anemone.h"
#include "scene_actors.h"
#include "scene_style.h"

using namespace polyp;

namespace {

anim::Scene animatedScene(int tentacles) {
  anim::Scene scene;
  anim::Creature c = model::buildAnemone({.tentacles = tentacles});
  for (auto& part : c.parts) {
    const double length = part.chainLength();
    anim::Stroke s;
    for (int k = 0; k <= 40; ++k) {
      s.samples.push_back({k * 0.025, anim::Vec3(0.4 * length * std::sin(k * 0.16), 0.75 * length,
                                                 0.4 * length * std::cos(k * 0.16))});
    }
    setOwnMotion(part, anim::makeMotion(part, part.jointCount() * 3 / 4, s, {}, 0.0));
  }
  scene.creatures.push_back(std::move(c));
  return scene;
}

void frameWithAids(benchmark::State& state) {
  const anim::Scene scene = animatedScene(static_cast<int>(state.range(0)));
  const bool aids = state.range(1) != 0;
  vtkNew<vtkRenderer> renderer;
  app::SceneActors actors(renderer);
  actors.rebuild(scene);
  app::AidGeometry geometry;
  double t = 0.0;
  for (auto _ : state) {
    const anim::ScenePose pose = anim::evaluate(scene, t);
    actors.update(scene, pose);
    if (aids) {
      app::aidGeometry(scene, pose, t, true, true, geometry);
      actors.setTrajectories(geometry.trajectories);
      actors.setEffectors(geometry.effectors, geometry.targets);
    }
    t += 1.0 / 60.0;
  }
  state.counters["parts"] = static_cast<double>(scene.creatures[0].parts.size());
  state.counters["trajectory_points"] = static_cast<double>(actors.trajectoryPoints());
}

/// The render stage alone (issue 15): VTK drawing the skinned scene, the aids on, into an offscreen
/// window of the default viewport's size, the GL finished each frame. Needs an X display (xvfb-run).
void renderFrame(benchmark::State& state) {
  const anim::Scene scene = animatedScene(static_cast<int>(state.range(0)));
  vtkNew<vtkRenderer> renderer;
  app::styleRenderer(renderer);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(738, 555);
  window->SetMultiSamples(static_cast<int>(state.range(1)));
  window->AddRenderer(renderer);
  app::SceneActors actors(renderer);
  actors.setLevelOfDetail(state.range(2) != 0);
  actors.rebuild(scene);
  while (!actors.levelOfDetailReady()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  actors.setMoving(state.range(2) != 0);
  app::AidGeometry geometry;
  actors.update(scene, anim::evaluate(scene, 0.0));
  app::frameCamera(renderer, anim::Vec3(0.0, 0.6, 1.0));
  double t = 0.0;
  for (auto _ : state) {
    const anim::ScenePose pose = anim::evaluate(scene, t);
    actors.update(scene, pose);
    app::aidGeometry(scene, pose, t, true, true, geometry);
    actors.setTrajectories(geometry.trajectories);
    actors.setEffectors(geometry.effectors, geometry.targets);
    window->Render();
    window->WaitForCompletion();
    t += 1.0 / 60.0;
  }
  state.counters["multisamples"] = window->GetMultiSamples();
  double triangles = 0;
  for (vtkActor* actor : actors.meshActors())
    triangles +=
        static_cast<double>(vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())->GetNumberOfPolys());
  state.counters["triangles"] = triangles;
}

}  // namespace

// Args: tentacles, multisamples (0: frames in motion; 8: the still picture, as the GL grants it),
// coarse (1: the level of detail drawn in motion).
BENCHMARK(renderFrame)
    ->ArgNames({"tentacles", "msaa", "coarse"})
    ->Args({8, 8, 0})
    ->Args({8, 0, 0})
    ->Args({8, 0, 1})
    ->Args({56, 8, 0})
    ->Args({56, 0, 0})
    ->Args({56, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Args: tentacles, aids (0 = off, 1 = trajectories + effectors + targets).
BENCHMARK(frameWithAids)
    ->ArgNames({"tentacles", "aids"})
    ->ArgsProduct({{56}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
