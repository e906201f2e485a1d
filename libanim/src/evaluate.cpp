#include "polyp/anim/evaluate.h"

#include <span>

#include "polyp/anim/bend.h"

namespace polyp::anim {

void evaluateCreature(const Creature& creature, double t, CreaturePose& out) {
  const auto total = static_cast<std::size_t>(creature.jointCount());
  out.positions.resize(total);
  out.rotations.resize(total);
  out.partFrames.resize(creature.parts.size());
  std::vector<int> offsets = creature.jointOffsets();

  for (std::size_t i = 0; i < creature.parts.size(); ++i) {
    const Part& part = creature.parts[i];
    const auto count = static_cast<std::size_t>(part.jointCount());
    std::span<Vec3> positions(out.positions.data() + offsets[i], count);
    std::span<Quat> rotations(out.rotations.data() + offsets[i], count);

    // report §3.1: a detail's root follows its parent's deformed joint frame rigidly.
    RigidTransform root;
    if (part.parent < 0) {
      root = creature.placement * part.restFrame;
    } else {
      const auto j = static_cast<std::size_t>(offsets[part.parent] + part.attachment.parentJoint);
      root = RigidTransform{out.rotations[j], out.positions[j]} * part.attachment.offset;
    }

    out.partFrames[i] = root;
    if (part.motion) {
      const Motion& m = *part.motion;
      bendChain(part.restJoints, m.effector, m.trajectory.sample(m.cycleTime(t)), positions, rotations);
    } else {
      std::copy(part.restJoints.begin(), part.restJoints.end(), positions.begin());
      std::fill(rotations.begin(), rotations.end(), Quat::Identity());
    }
    for (std::size_t k = 0; k < count; ++k) {
      positions[k] = root * positions[k];
      rotations[k] = root.rotation * rotations[k];
    }
  }
}

ScenePose evaluate(const Scene& scene, double t) {
  ScenePose pose;
  pose.time = t;
  pose.creatures.resize(scene.creatures.size());
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    evaluateCreature(scene.creatures[c], t, pose.creatures[c]);
  }
  return pose;
}

}  // namespace polyp::anim
