#include "polyp/model/scenes/swimmers.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/anim/sync.h"
#include "polyp/model/shape/tube.h"

namespace polyp::model {

using anim::Vec3;

namespace {

constexpr double kBody = 60.0;

/// A part hung on `parent`'s joint `joint`, its frame at `root` (creature frame) turned from
/// the parent's rest frame by `turn`.
anim::Part detail(const anim::Creature& c, const char* name, int parent, int joint, const Vec3& root,
                  const anim::Quat& turn, int joints, double length, anim::PartKind kind) {
  anim::Part p;
  p.name = name;
  p.parent = parent;
  p.kind = kind;
  p.restFrame.rotation = c.parts[static_cast<std::size_t>(parent)].restFrame.rotation * turn;
  p.restFrame.translation = root;
  p.restJoints = straightChain(joints, length);
  p.attachment.parentJoint = joint;
  p.attachment.offset = c.restJointFrame(parent, joint).inverse() * p.restFrame;
  return p;
}

/// A stroke of n + 1 samples over `seconds`, sample k at f(k / n).
template <class F>
anim::Stroke drawn(int n, double seconds, F f) {
  anim::Stroke s;
  for (int k = 0; k <= n; ++k) s.samples.push_back({seconds * k / n, f(static_cast<double>(k) / n)});
  return s;
}

/// The scene of one creature seen from `eye` toward `focus`; animated, with its 4 s loop and what
/// derives from its motions.
anim::Scene sceneOf(anim::Creature c, const Vec3& eye, const Vec3& focus, bool animated) {
  anim::Scene scene;
  anim::ViewCamera camera;
  camera.position = eye;
  camera.focalPoint = focus;
  scene.camera = camera;
  scene.creatures.push_back(std::move(c));
  if (animated) {
    scene.loopLength = 4.0;
    anim::refreshDerived(scene);
  }
  return scene;
}

}  // namespace

anim::Scene buildEuglena(int around, bool animated) {
  anim::Creature c;
  c.name = "euglena";
  anim::Part body;
  body.name = "body";
  body.restJoints = straightChain(21, kBody);
  c.parts.push_back(body);
  // The flagellum leaves the front (the top joint) and runs on ahead; the nucleus sits in the
  // middle, the eyespot near the front, off the axis.
  c.parts.push_back(detail(c, "flagellum", 0, 20, Vec3(0, kBody - 2.0, 0), anim::Quat::Identity(), 21, 50.0,
                           anim::PartKind::Outer));
  c.parts.push_back(
      detail(c, "nucleus", 0, 8, Vec3(0, 22.0, 0), anim::Quat::Identity(), 3, 12.0, anim::PartKind::Inner));
  c.parts.push_back(detail(c, "eyespot", 0, 17, Vec3(2.5, 49.0, 1.0), anim::Quat::Identity(), 2, 3.0,
                           anim::PartKind::Inner));
  if (around > 0) {
    // A spindle, blunt at the front, pointed behind.
    appendTube(c, 0, {around, 24, [](double s) {
                        return 0.6 + 8.4 * std::pow(std::sin(M_PI * (0.06 + 0.9 * s)), 0.7);
                      }});
    appendTube(c, 1, {std::max(8, around / 3), 20, [](double s) { return 0.9 - 0.6 * s; }, 2.5});
    appendTube(c, 2, {std::max(8, around / 2), 8, [](double s) {
                        return 0.8 + 4.0 * std::sqrt(std::sin(M_PI * s));
                      }});
    appendTube(c, 3, {std::max(8, around / 3), 4, [](double s) {
                        return 0.4 + 1.3 * std::sqrt(std::sin(M_PI * s));
                      }});
  }
  c.validate();
  const Vec3 eye(0.0, 55.0, 340.0), focus(0.0, 55.0, 0.0);
  if (!animated) return sceneOf(std::move(c), eye, focus, false);

  anim::Part& b = c.parts[0];
  // Swimming round a loop, 4 s: a closed stroke drawn from the body's root.
  b.layers.set(anim::travelLayer(anim::makeTravel(
      b,
      drawn(80, 4.0,
            [](double f) {
              const double a = 2.0 * M_PI * f;
              return Vec3(40.0 * std::sin(a), 15.0 * (1.0 - std::cos(a)), 10.0 * std::sin(2.0 * a));
            }),
      {}, 0.0)));
  // The body sways as it goes and contracts and dilates twice a sway (a loop drawn round its front,
  // nearer and farther: bend and stretch both), 2 s a cycle.
  anim::StrokeProcessing closed;
  closed.loop = anim::LoopMode::Closed;
  anim::Motion sway = anim::makeMotion(b, 20,
                                       drawn(80, 2.0,
                                             [](double f) {
                                               const double squeeze = std::sin(2.0 * M_PI * f);
                                               return Vec3(8.0 * std::sin(2.0 * M_PI * f),
                                                           kBody * (1.0 - 0.12 * squeeze * squeeze), 0.0);
                                             }),
                                       closed, 0.0);
  sway.deform = anim::Deform::Both;
  anim::setOwnMotion(b, std::move(sway));
  // The flagellum beats: a wave running to its tip, growing as it goes.
  anim::TravellingWave wave;
  wave.amplitude = 30.0 * M_PI / 180.0;
  wave.wavelength = 0.6;
  wave.period = 0.5;
  wave.decay = 1.6;
  c.parts[1].layers.set(anim::waveLayer(wave));

  return sceneOf(std::move(c), eye, focus, true);
}

anim::Scene buildJellyfish(int around, bool animated) {
  constexpr double kBell = 20.0, kRim = 15.0;
  anim::Creature c;
  c.name = "jellyfish";
  anim::Part bell;
  bell.name = "bell";
  bell.restJoints = straightChain(21, kBell);
  c.parts.push_back(bell);
  constexpr int kTentacles = 8;
  const anim::Quat down(Eigen::AngleAxisd(M_PI, Vec3::UnitZ()));
  for (int k = 0; k < kTentacles; ++k) {
    const double a = 2.0 * M_PI * (k + 0.5) / kTentacles;
    const std::string name = "tentacle_" + std::to_string(k);
    c.parts.push_back(detail(c, name.c_str(), 0, 1, Vec3(kRim * std::cos(a), 1.5, kRim * std::sin(a)), down,
                             21, 45.0 + 5.0 * std::sin(3.0 * a), anim::PartKind::Outer));
  }
  if (around > 0) {
    // A dome: full width at the rim, closing over the top.
    appendTube(c, 0,
               {around, 24, [](double s) { return 1.0 + 18.0 * std::sqrt(std::max(0.0, 1.0 - s * s)); }});
    for (int k = 1; k <= kTentacles; ++k)
      appendTube(c, k, {std::max(8, around / 3), 20, [](double s) { return 1.1 - 0.8 * s; }, 2.0});
  }
  c.validate();
  const Vec3 eye(0.0, 10.0, 300.0), focus(0.0, 10.0, 0.0);
  if (!animated) return sceneOf(std::move(c), eye, focus, false);
  anim::Part& b = c.parts[0];
  // The bell contracts (taller, narrower: the push) and dilates, twice a swim: a stroke drawn up
  // and down its axis from the top, 2 s a cycle.
  anim::StrokeProcessing pingpong;
  pingpong.loop = anim::LoopMode::PingPong;
  anim::Motion pulse = anim::makeMotion(
      b, 20, drawn(20, 1.0, [&](double f) { return Vec3(0.0, kBell * (0.85 + 0.4 * f), 0.0); }), pingpong,
      0.0);
  pulse.deform = anim::Deform::Stretch;
  anim::setOwnMotion(b, std::move(pulse));
  // Up quickly while drifting, then sinking back: a closed loop drawn from the bell's root, 4 s.
  b.layers.set(anim::travelLayer(anim::makeTravel(
      b,
      drawn(80, 4.0,
            [](double f) {
              const double a = 2.0 * M_PI * f;
              return Vec3(20.0 * std::sin(a), 18.0 * (1.0 - std::cos(a)), 6.0 * std::sin(2.0 * a));
            }),
      {}, 0.0)));
  // The tentacles undulate, slowly, each a little later than the one before.
  for (int k = 1; k <= kTentacles; ++k) {
    anim::TravellingWave wave;
    wave.amplitude = 10.0 * M_PI / 180.0;
    wave.wavelength = 0.8;
    wave.period = 2.0;
    wave.startTime = 0.25 * k;
    wave.axis = Vec3(std::sin(2.0 * M_PI * k / kTentacles), 0.0, std::cos(2.0 * M_PI * k / kTentacles));
    c.parts[static_cast<std::size_t>(k)].layers.set(anim::waveLayer(wave));
  }
  return sceneOf(std::move(c), eye, focus, true);
}

}  // namespace polyp::model
