#pragma once
/// Stateful secondary-motion models (report §3.3.1) behind an interface a plugin can implement.
/// A stateful model cannot be evaluated at an arbitrary time, so it simulates the loop once
/// (with warm-up loops until the motion repeats) and bakes joint rotations: playback, scrubbing
/// and export then read the bake, and evaluation stays a pure function of time.

#include <memory>
#include <string>
#include <vector>

#include "polyp/anim/scene.h"

namespace polyp::anim {

/// Joint rotations of one part over one loop, sampled at equal steps; the loop wraps exactly.
struct BakedMotion {
  double loop = 0.0;  ///< seconds
  int joints = 0;
  std::vector<Quat> rotations;  ///< frames × joints, each joint's turn from rest in the part frame
  int warmupLoops = 0;          ///< loops simulated before the recorded one

  int frames() const { return joints > 0 ? static_cast<int>(rotations.size()) / joints : 0; }
  /// Rotations of every joint at time t (wrapped into the loop), slerped between frames.
  void sample(double t, std::span<Quat> out) const;
};

class SecondaryMotionModel {
 public:
  virtual ~SecondaryMotionModel() = default;
  virtual std::string name() const = 0;
  /// Simulates part `part` of `creature` driven by its ancestors' and its own drawn motion over
  /// `loop` seconds and returns the baked loop. Throws Error when the simulation fails.
  virtual BakedMotion bake(const Creature& creature, int part, double loop) const = 0;
};

/// report §3.3.1: particles at the joints, bone-length constraints, angle springs toward the
/// drawn (or rest) shape, drag, a zero-length spring from the effector to its target,
/// semi-implicit integration, then re-bending each bone toward its particle.
class MassSpringModel : public SecondaryMotionModel {
 public:
  struct Parameters {
    double shapeStiffness = 1000.0;   ///< k3, 1/s² per carried particle: pull toward the drawn shape
    double effectorStiffness = 40.0;  ///< zero-length spring effector → target, 1/s²
    double drag = 0.5;                ///< μ, 1/s: the water's drag on each particle
    double springDamping = 20.0;      ///< 1/s per carried particle: damping of neighbours' relative motion
    double substep = 0.002;           ///< s
    int maxWarmupLoops = 30;
    double repeatTolerance = 1e-5;  ///< loop start states closer than this × part length: repeated
  };
  MassSpringModel() = default;
  explicit MassSpringModel(Parameters p) : parameters_(p) {}
  std::string name() const override { return "mass_spring"; }
  BakedMotion bake(const Creature& creature, int part, double loop) const override;

 private:
  Parameters parameters_;
};

/// The loop a part's bake covers: the scene loop when set, else the longest cycle (drawn or an
/// imported clip, as it plays) among the part and its ancestors (0 when none of them moves).
double bakeLoop(const Scene& scene, const Creature& creature, int part);

/// Stateful models from plugins, by name (SecondaryModel::Plugin): registered once at start (a
/// later registration of the same name replaces it). Thread-safe.
void registerSecondaryModel(std::shared_ptr<const SecondaryMotionModel> model);
/// The registered model of that name, or null.
std::shared_ptr<const SecondaryMotionModel> findSecondaryModel(const std::string& name);
/// The names registered, sorted.
std::vector<std::string> secondaryModelNames();

/// Re-bakes every part whose model is stateful (and drops stale bakes). Call after any edit.
void refreshBakes(Scene& scene);

}  // namespace polyp::anim
