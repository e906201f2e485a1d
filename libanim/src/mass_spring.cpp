#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "polyp/anim/bend.h"
#include "polyp/anim/message.h"
#include "polyp/anim/secondary_model.h"

namespace polyp::anim {

namespace {

/// Part i's root frame at time t with every ancestor bent toward its own trajectory (report §3.1).
RigidTransform rootAt(const Creature& creature, int i, double t, std::vector<Vec3>& joints,
                      std::vector<Quat>& turns) {
  const Part& part = creature.parts[i];
  if (part.parent < 0) return creature.placement * part.restFrame;
  const RigidTransform parentRoot = rootAt(creature, part.parent, t, joints, turns);
  const Part& parent = creature.parts[part.parent];
  const auto j = static_cast<std::size_t>(part.attachment.parentJoint);
  if (!parent.motion) {
    return parentRoot * RigidTransform{Quat::Identity(), parent.restJoints[j]} * part.attachment.offset;
  }
  joints.resize(parent.restJoints.size());
  turns.resize(parent.restJoints.size());
  const Motion& m = *parent.motion;
  bendChain(parent.restJoints, m.effector, m.target(t), joints, turns);
  return parentRoot * RigidTransform{turns[j], joints[j]} * part.attachment.offset;
}

/// The part's drawn shape at t in its own frame (its bend, or its rest chain).
void shapeAt(const Part& part, double t, std::vector<Vec3>& joints, std::vector<Quat>& turns) {
  joints.resize(part.restJoints.size());
  turns.resize(part.restJoints.size());
  if (!part.motion) {
    joints = part.restJoints;
    return;
  }
  const Motion& m = *part.motion;
  bendChain(part.restJoints, m.effector, m.target(t), joints, turns);
}

}  // namespace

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
    const Quat& a = rotations[static_cast<std::size_t>(i0 * joints + k)];
    const Quat& b = rotations[static_cast<std::size_t>(i1 * joints + k)];
    Quat q;
    q.coeffs() = (1.0 - f) * a.coeffs() + (a.coeffs().dot(b.coeffs()) < 0.0 ? -f : f) * b.coeffs();
    out[static_cast<std::size_t>(k)] = q.normalized();
  }
}

BakedMotion MassSpringModel::bake(const Creature& creature, int index, double loop) const {
  const Part& part = creature.parts.at(static_cast<std::size_t>(index));
  if (!(loop > 0.0) || !std::isfinite(loop)) {
    throw Error(message("part '", part.name, "': a mass-spring bake needs a positive loop length"));
  }
  const Parameters& p = parameters_;
  const auto count = part.restJoints.size();
  const double length = part.chainLength();
  const double floppiness = std::max(0.05, part.secondary.inducedGain);
  const double shapeStiffness = p.shapeStiffness / floppiness;
  const int frames = std::max(1, static_cast<int>(std::lround(loop / Trajectory::kStep)));
  const double frameStep = loop / frames;
  // Explicit springs stay stable while ω·dt is small: ω² ≈ 4 k (J−1) for the stiffest link.
  const double links = static_cast<double>(count);
  const double stable =
      std::min(0.25 / std::sqrt(4.0 * shapeStiffness * links), 0.25 / (p.springDamping * links + 1e-12));
  const int substeps = std::max(1, static_cast<int>(std::ceil(frameStep / std::min(p.substep, stable))));
  const double dt = frameStep / substeps;

  std::vector<Vec3> bones(count), scratch, shape;
  std::vector<Quat> turns, shapeTurns;
  for (std::size_t k = 1; k < count; ++k) bones[k] = part.restJoints[k] - part.restJoints[k - 1];

  // Particles at the joints (world), initialised on the drawn shape at t = 0.
  RigidTransform root = rootAt(creature, index, 0.0, scratch, turns);
  shapeAt(part, 0.0, shape, shapeTurns);
  std::vector<Vec3> x(count), v(count, Vec3::Zero()), next(count), force(count);
  for (std::size_t k = 0; k < count; ++k) x[k] = root * shape[k];

  auto step = [&](double t) {
    root = rootAt(creature, index, t + dt, scratch, turns);
    shapeAt(part, t + dt, shape, shapeTurns);
    next[0] = root.translation;  // the root rides its parent: kinematic
    std::fill(force.begin(), force.end(), Vec3::Zero());
    for (std::size_t k = 1; k < count; ++k) {
      // Angle spring between neighbours toward the drawn shape; equal and opposite, so it adds no
      // energy (a one-sided pull would make the chain flutter like a loose hose).
      // Each link carries every particle beyond it: scale its spring by their number, so the
      // chain bends as a whole instead of sagging at the root.
      const double carried = static_cast<double>(count - k);
      const Vec3 f =
          carried * (shapeStiffness * (x[k - 1] + root.rotation * (shape[k] - shape[k - 1]) - x[k]) +
                     p.springDamping * (v[k - 1] - v[k]));
      force[k] += f - p.drag * v[k];
      force[k - 1] -= f;
      if (part.motion && static_cast<int>(k) == part.motion->effector) {
        force[k] += p.effectorStiffness * (root * shape[k] - x[k]);  // zero-length spring to the target
      }
    }
    for (std::size_t k = 1; k < count; ++k) {
      v[k] += dt * force[k];  // semi-implicit Euler: velocity first, then position
      next[k] = x[k] + dt * v[k];
    }
    for (std::size_t k = 1; k < count; ++k) {
      // Length constraint, root outward; velocities follow the corrected positions.
      const Vec3 d = next[k] - next[k - 1];
      const double n = d.norm();
      if (n > 0.0) next[k] = next[k - 1] + d * (bones[k].norm() / n);
      v[k] = (next[k] - x[k]) / dt;
    }
    std::swap(x, next);
  };
  auto local = [&](std::vector<Vec3>& out) {
    const RigidTransform toPart = root.inverse();
    out.resize(count);
    for (std::size_t k = 0; k < count; ++k) out[k] = toPart * x[k];
  };

  std::vector<std::vector<Vec3>> recorded(static_cast<std::size_t>(frames));
  std::vector<Vec3> start, end;
  local(start);
  BakedMotion baked;
  baked.loop = loop;
  baked.joints = static_cast<int>(count);
  for (int pass = 0;; ++pass) {
    for (int f = 0; f < frames; ++f) {
      local(recorded[static_cast<std::size_t>(f)]);
      for (int s = 0; s < substeps; ++s) step(f * frameStep + s * dt);
    }
    local(end);
    double change = 0.0;
    for (std::size_t k = 0; k < count; ++k) {
      if (!end[k].allFinite())
        throw Error(message("part '", part.name, "': the mass-spring simulation diverged"));
      change = std::max(change, (end[k] - start[k]).norm());
    }
    baked.warmupLoops = pass;
    if (change <= p.repeatTolerance * length || pass >= p.maxWarmupLoops) break;
    start = end;
  }
  // Spread what is left of the seam over the loop, so the last frame leads into the first.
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
  return baked;
}

double bakeLoop(const Scene& scene, const Creature& creature, int part) {
  if (scene.loopLength > 0.0) return scene.loopLength;
  double loop = 0.0;
  for (int i = part; i >= 0; i = creature.parts[static_cast<std::size_t>(i)].parent) {
    const auto& m = creature.parts[static_cast<std::size_t>(i)].motion;
    if (m) loop = std::max(loop, m->played().period());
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
