#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "polyp/anim/bend.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/message.h"
#include "polyp/anim/secondary_model.h"

namespace polyp::anim {

void BakedMotion::sample(double t, std::span<Quat> out) const {
  const int n = frames();
  if (n == 0) return;
  double u = std::fmod(t, loop);
  if (u < 0.0) u += loop;
  u = u / loop * n;
  const int i0 = std::min(static_cast<int>(u), n - 1);
  const int i1 = (i0 + 1) % n;
  const double f = u - i0;
  for (int k = 0; k < joints; ++k) {
    out[static_cast<std::size_t>(k)] = nlerp(rotations[static_cast<std::size_t>(i0 * joints + k)],
                                             rotations[static_cast<std::size_t>(i1 * joints + k)], f);
  }
}

namespace {

/// The particles of one part's chain (report §3.3.1), driven by its ancestors' and its own drawn
/// motion as evaluation poses them.
class ChainSimulation {
 public:
  ChainSimulation(const Creature& creature, int index, const MassSpringModel::Parameters& p, double dt)
      : creature_(creature),
        index_(index),
        part_(creature.parts.at(static_cast<std::size_t>(index))),
        p_(p),
        dt_(dt),
        count_(part_.restJoints.size()),
        effector_(part_.layers.effector()),
        shapeStiffness_(p.shapeStiffness / floppiness(part_)),
        bones_(count_),
        shape_(count_),
        shapeTurns_(count_),
        x_(count_),
        v_(count_, Vec3::Zero()),
        next_(count_),
        force_(count_) {
    for (std::size_t k = 1; k < count_; ++k) bones_[k] = part_.restJoints[k] - part_.restJoints[k - 1];
    follow(0.0);  // particles at the joints (world), on the drawn shape at t = 0
    for (std::size_t k = 0; k < count_; ++k) x_[k] = root_ * shape_[k];
  }

  static double floppiness(const Part& part) { return std::max(0.05, part.secondary.inducedGain); }

  /// One semi-implicit step from t to t + dt.
  void step(double t) {
    follow(t + dt_);
    next_[0] = root_.translation;  // the root rides its parent: kinematic
    springForces();
    for (std::size_t k = 1; k < count_; ++k) {
      v_[k] += dt_ * force_[k];  // semi-implicit Euler: velocity first, then position
      next_[k] = x_[k] + dt_ * v_[k];
    }
    for (std::size_t k = 1; k < count_; ++k) {
      // Length constraint, root outward; velocities follow the corrected positions.
      const Vec3 d = next_[k] - next_[k - 1];
      const double n = d.norm();
      if (n > 0.0) next_[k] = next_[k - 1] + d * (bones_[k].norm() / n);
      v_[k] = (next_[k] - x_[k]) / dt_;
    }
    std::swap(x_, next_);
  }

  /// The particles in the part's current root frame.
  void local(std::vector<Vec3>& out) const {
    const RigidTransform toPart = root_.inverse();
    out.resize(count_);
    for (std::size_t k = 0; k < count_; ++k) out[k] = toPart * x_[k];
  }

 private:
  /// The root frame and the drawn shape at t, from the one pose function.
  void follow(double t) { bendingPoseOfPart(creature_, index_, t, root_, shape_, shapeTurns_); }

  void springForces() {
    std::fill(force_.begin(), force_.end(), Vec3::Zero());
    for (std::size_t k = 1; k < count_; ++k) {
      // Angle spring between neighbours toward the drawn shape; equal and opposite, so it adds no
      // energy (a one-sided pull would make the chain flutter like a loose hose).
      // Each link carries every particle beyond it: scale its spring by their number, so the
      // chain bends as a whole instead of sagging at the root.
      const double carried = static_cast<double>(count_ - k);
      const Vec3 f =
          carried * (shapeStiffness_ * (x_[k - 1] + root_.rotation * (shape_[k] - shape_[k - 1]) - x_[k]) +
                     p_.springDamping * (v_[k - 1] - v_[k]));
      force_[k] += f - p_.drag * v_[k];
      force_[k - 1] -= f;
      if (static_cast<int>(k) == effector_) {
        force_[k] += p_.effectorStiffness * (root_ * shape_[k] - x_[k]);  // zero-length spring to the target
      }
    }
  }

  const Creature& creature_;
  const int index_;
  const Part& part_;
  const MassSpringModel::Parameters& p_;
  const double dt_;
  const std::size_t count_;
  const int effector_;  ///< the joint its own drawn motion drives (-1: none)
  const double shapeStiffness_;
  std::vector<Vec3> bones_, shape_;
  std::vector<Quat> shapeTurns_;
  RigidTransform root_;
  std::vector<Vec3> x_, v_, next_, force_;
};

/// Substeps per frame that keep explicit springs stable: ω·dt small, ω² ≈ 4 k (J−1) for the
/// stiffest link.
int stableSubsteps(const Part& part, const MassSpringModel::Parameters& p, double frameStep) {
  const double links = static_cast<double>(part.restJoints.size());
  const double k = p.shapeStiffness / ChainSimulation::floppiness(part);
  const double stable = std::min(0.25 / std::sqrt(4.0 * k * links), 0.25 / (p.springDamping * links + 1e-12));
  return std::max(1, static_cast<int>(std::ceil(frameStep / std::min(p.substep, stable))));
}

/// Turns the recorded particles into joint rotations, the seam left between the loop's end and
/// its start spread over the loop so the last frame leads into the first.
void bakeFrames(const Part& part, const std::vector<std::vector<Vec3>>& recorded,
                const std::vector<Vec3>& end, BakedMotion& baked) {
  const auto count = part.restJoints.size();
  const auto frames = static_cast<int>(recorded.size());
  baked.rotations.resize(static_cast<std::size_t>(frames) * count);
  std::vector<Vec3> targets(count), joints(count);
  for (int f = 0; f < frames; ++f) {
    const double share = static_cast<double>(f) / frames;
    for (std::size_t k = 0; k < count; ++k) {
      targets[k] = recorded[static_cast<std::size_t>(f)][k] - share * (end[k] - recorded[0][k]);
    }
    // report §3.3.1 step 4: bend each bone toward its particle, so lengths stay exact.
    rebendChain(part.restJoints, targets, joints,
                std::span<Quat>(baked.rotations.data() + static_cast<std::size_t>(f) * count, count));
  }
}

}  // namespace

BakedMotion MassSpringModel::bake(const Creature& creature, int index, double loop) const {
  const Part& part = creature.parts.at(static_cast<std::size_t>(index));
  if (!(loop > 0.0) || !std::isfinite(loop)) {
    throw Error(message("part '", part.name, "': a mass-spring bake needs a positive loop length"));
  }
  const int frames = std::max(1, static_cast<int>(std::lround(loop / Trajectory::kStep)));
  const double frameStep = loop / frames;
  const int substeps = stableSubsteps(part, parameters_, frameStep);
  const double dt = frameStep / substeps;
  ChainSimulation simulation(creature, index, parameters_, dt);

  // Loops are simulated until one starts where the one before started (the motion repeats).
  std::vector<std::vector<Vec3>> recorded(static_cast<std::size_t>(frames));
  std::vector<Vec3> start, end;
  simulation.local(start);
  BakedMotion baked;
  baked.loop = loop;
  baked.joints = part.jointCount();
  for (int pass = 0;; ++pass) {
    for (int f = 0; f < frames; ++f) {
      simulation.local(recorded[static_cast<std::size_t>(f)]);
      for (int s = 0; s < substeps; ++s) simulation.step(f * frameStep + s * dt);
    }
    simulation.local(end);
    double change = 0.0;
    for (std::size_t k = 0; k < end.size(); ++k) {
      if (!end[k].allFinite())
        throw Error(message("part '", part.name, "': the mass-spring simulation diverged"));
      change = std::max(change, (end[k] - start[k]).norm());
    }
    baked.warmupLoops = pass;
    if (change <= parameters_.repeatTolerance * part.chainLength() || pass >= parameters_.maxWarmupLoops)
      break;
    start = end;
  }
  bakeFrames(part, recorded, end, baked);
  return baked;
}

double bakeLoop(const Scene& scene, const Creature& creature, int part) {
  if (scene.loopLength > 0.0) return scene.loopLength;
  double loop = 0.0;
  for (int i = part; i >= 0; i = creature.parts[static_cast<std::size_t>(i)].parent) {
    loop = std::max(loop, creature.parts[static_cast<std::size_t>(i)].layers.longestCycle());
  }
  return loop;
}

namespace {
std::mutex registryMutex;
std::map<std::string, std::shared_ptr<const SecondaryMotionModel>>& registry() {
  static std::map<std::string, std::shared_ptr<const SecondaryMotionModel>> models;
  return models;
}
}  // namespace

void registerSecondaryModel(std::shared_ptr<const SecondaryMotionModel> model) {
  if (!model) return;
  const std::lock_guard lock(registryMutex);
  registry()[model->name()] = std::move(model);
}

std::shared_ptr<const SecondaryMotionModel> findSecondaryModel(const std::string& name) {
  const std::lock_guard lock(registryMutex);
  const auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second;
}

std::vector<std::string> secondaryModelNames() {
  const std::lock_guard lock(registryMutex);
  std::vector<std::string> names;
  for (const auto& [name, model] : registry()) names.push_back(name);
  return names;
}

void refreshBakes(Scene& scene) {
  const MassSpringModel massSpring;
  for (auto& creature : scene.creatures) {
    for (std::size_t i = 0; i < creature.parts.size(); ++i) {
      Part& part = creature.parts[i];
      std::shared_ptr<const SecondaryMotionModel> plugin;
      const SecondaryMotionModel* model = nullptr;
      if (part.secondary.model == SecondaryModel::MassSpring) model = &massSpring;
      if (part.secondary.model == SecondaryModel::Plugin &&
          (plugin = findSecondaryModel(part.secondary.pluginModel)))
        model = plugin.get();
      const bool stateful = scene.secondary.enabled && part.secondary.enabled && !part.rigid && model;
      const double loop = stateful ? bakeLoop(scene, creature, static_cast<int>(i)) : 0.0;
      part.baked = loop > 0.0
                       ? std::make_shared<const BakedMotion>(model->bake(creature, static_cast<int>(i), loop))
                       : nullptr;
    }
  }
}

}  // namespace polyp::anim
