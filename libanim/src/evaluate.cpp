#include "polyp/anim/evaluate.h"

#include <span>

#include "polyp/anim/bend.h"

namespace polyp::anim {

namespace {

/// Scratch arrays of one evaluation; thread-local so evaluation allocates once per thread.
struct Workspace {
  CreaturePose before, after;
  std::vector<Vec3> positions, targets, omega;
  std::vector<Quat> rotations, induced;
};

/// The frame of part i's root at this pose: its rest frame for the root, else carried by the
/// already posed attachment joint of its parent (report §3.1).
RigidTransform rootFrame(const Creature& creature, std::size_t i, const std::vector<int>& offsets,
                         const CreaturePose& pose) {
  const Part& part = creature.parts[i];
  if (part.parent < 0) return creature.placement * part.restFrame;
  const auto j = static_cast<std::size_t>(offsets[part.parent] + part.attachment.parentJoint);
  return RigidTransform{pose.rotations[j], pose.positions[j]} * part.attachment.offset;
}

/// Part-frame bending toward the motion's target at t, or the rest pose.
void bendPart(const Part& part, double t, std::span<Vec3> positions, std::span<Quat> rotations) {
  if (part.motion) {
    const Motion& m = *part.motion;
    bendChain(part.restJoints, m.effector, m.trajectory.sample(m.cycleTime(t)), positions, rotations);
  } else {
    std::copy(part.restJoints.begin(), part.restJoints.end(), positions.begin());
    std::fill(rotations.begin(), rotations.end(), Quat::Identity());
  }
}

void toWorld(const RigidTransform& root, std::span<const Vec3> positions, std::span<const Quat> rotations,
             Vec3* worldPositions, Quat* worldRotations) {
  for (std::size_t k = 0; k < positions.size(); ++k) {
    worldPositions[k] = root * positions[k];
    worldRotations[k] = root.rotation * rotations[k];
  }
}

void resize(CreaturePose& pose, std::size_t joints, std::size_t parts) {
  pose.positions.resize(joints);
  pose.rotations.resize(joints);
  pose.partFrames.resize(parts);
}

/// Index of the first ancestor of part i with a drawn motion (report Figure 38's fix), or -1.
int firstAnimatedAncestor(const Creature& creature, int i) {
  for (int a = creature.parts[i].parent; a >= 0; a = creature.parts[a].parent) {
    if (creature.parts[a].motion) return a;
  }
  return -1;
}

}  // namespace

void evaluateBending(const Creature& creature, double t, CreaturePose& out) {
  resize(out, static_cast<std::size_t>(creature.jointCount()), creature.parts.size());
  const std::vector<int> offsets = creature.jointOffsets();
  thread_local std::vector<Vec3> positions;
  thread_local std::vector<Quat> rotations;
  for (std::size_t i = 0; i < creature.parts.size(); ++i) {
    const Part& part = creature.parts[i];
    const auto count = static_cast<std::size_t>(part.jointCount());
    positions.resize(count);
    rotations.resize(count);
    const RigidTransform root = rootFrame(creature, i, offsets, out);
    out.partFrames[i] = root;
    bendPart(part, t, positions, rotations);
    toWorld(root, positions, rotations, &out.positions[offsets[i]], &out.rotations[offsets[i]]);
  }
}

void evaluateCreature(const Creature& creature, double t, CreaturePose& out,
                      const SceneSecondary& secondary) {
  bool anyMotion = false;
  for (const auto& p : creature.parts) anyMotion = anyMotion || p.motion.has_value();
  if (!secondary.enabled || secondary.magnitude <= 0.0 || !anyMotion) {
    evaluateBending(creature, t, out);
    return;
  }
  thread_local Workspace w;
  const double h = kVelocityStep;
  evaluateBending(creature, t - h, w.before);
  evaluateBending(creature, t + h, w.after);

  resize(out, static_cast<std::size_t>(creature.jointCount()), creature.parts.size());
  const std::vector<int> offsets = creature.jointOffsets();
  for (std::size_t i = 0; i < creature.parts.size(); ++i) {
    const Part& part = creature.parts[i];
    const SecondarySettings& s = part.secondary;
    const auto count = static_cast<std::size_t>(part.jointCount());
    const auto first = static_cast<std::size_t>(offsets[i]);
    w.positions.resize(count);
    w.rotations.resize(count);
    const RigidTransform root = rootFrame(creature, i, offsets, out);
    out.partFrames[i] = root;
    bendPart(part, t, w.positions, w.rotations);

    if (s.enabled && part.motion && s.ownGain > 0.0) {
      // Own angular velocities, in the part frame, from the bending at t ± h.
      w.omega.resize(count);
      const Quat toPartBefore = w.before.partFrames[i].rotation.conjugate();
      const Quat toPartAfter = w.after.partFrames[i].rotation.conjugate();
      for (std::size_t k = 0; k < count; ++k) {
        w.omega[k] = angularVelocity(toPartBefore * w.before.rotations[first + k],
                                     toPartAfter * w.after.rotations[first + k], 2.0 * h);
      }
      ownVelocitySkinning(part.restJoints, part.motion->effector, w.omega,
                          kOwnStiffness * secondary.magnitude * s.ownGain, w.rotations, w.positions);
    }

    const int ancestor =
        s.enabled && s.inducedGain > 0.0 ? firstAnimatedAncestor(creature, static_cast<int>(i)) : -1;
    if (ancestor >= 0) {
      // The ancestors' motion, felt through this part's root frame (report §3.3.2).
      const RigidTransform& a = w.before.partFrames[i];
      const RigidTransform& b = w.after.partFrames[i];
      const Vec3 omega = angularVelocity(a.rotation, b.rotation, 2.0 * h);
      const double length = part.chainLength();
      const double speed = (b.translation - a.translation).norm() / (2.0 * h) / length;
      const double alpha = part.motion ? inducedBlend(speed, s.blendLow, s.blendHigh) : 1.0;
      if (alpha > 0.0) {
        w.targets.resize(count);
        w.induced.resize(count);
        for (std::size_t k = 0; k < count; ++k) w.targets[k] = root * part.restJoints[k];
        const Part& parent = creature.parts[part.parent];
        const double closeness = (part.attachment.parentJoint + 1.0) / parent.jointCount();
        std::vector<Vec3>& displaced = w.omega;  // reused as scratch
        displaced.resize(count);
        inducedDisplacement(w.targets, omega, out.partFrames[ancestor].translation, closeness,
                            creature.parts[ancestor].chainLength(),
                            kInducedStiffness * secondary.magnitude * s.inducedGain, displaced);
        const RigidTransform toPart = root.inverse();
        for (std::size_t k = 0; k < count; ++k) w.targets[k] = toPart * displaced[k];
        rebendChain(part.restJoints, w.targets, displaced, w.induced);
        // report eq. 6: q = q_own (q_own⁻¹ q_induced)^α, joint by joint.
        // (Eigen lerps nearly equal quaternions without renormalizing: keep them unit, lengths exact.)
        for (std::size_t k = 0; k < count; ++k)
          w.rotations[k] = w.rotations[k].slerp(alpha, w.induced[k]).normalized();
        chainFromRotations(part.restJoints, w.rotations, w.positions);
      }
    }
    toWorld(root, w.positions, w.rotations, &out.positions[first], &out.rotations[first]);
  }
}

ScenePose evaluate(const Scene& scene, double t) {
  ScenePose pose;
  pose.time = t;
  pose.creatures.resize(scene.creatures.size());
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    evaluateCreature(scene.creatures[c], t, pose.creatures[c], scene.secondary);
  }
  return pose;
}

}  // namespace polyp::anim
