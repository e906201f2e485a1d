#include "aids.h"

#include <algorithm>

namespace polyp::app {

void aidGeometry(const anim::Scene& scene, const anim::ScenePose& pose, double t, bool trajectories,
                 bool effectors, AidGeometry& out) {
  std::size_t line = 0, animated = 0;
  for (const anim::Creature& creature : scene.creatures)
    for (const anim::Part& part : creature.parts) animated += part.layers.ownStroke(part) ? 1 : 0;
  // At most kPointBudget points over every trajectory (a thousand animated parts draw 16 each,
  // a few parts their 64): a crowd of loops is read by its shape, not by its samples.
  constexpr std::size_t kPointBudget = 16384;
  const int most =
      static_cast<int>(std::clamp<std::size_t>(kPointBudget / std::max<std::size_t>(animated, 1), 8, 64));
  out.effectors.clear();
  out.targets.clear();
  for (std::size_t c = 0; c < scene.creatures.size() && c < pose.creatures.size(); ++c) {
    const anim::Creature& creature = scene.creatures[c];
    const anim::CreaturePose& posed = pose.creatures[c];
    const auto offsets = creature.jointOffsets();
    for (std::size_t p = 0; p < creature.parts.size(); ++p) {
      // The part's own stroke: its trajectory, its effector and target (report Fig. 25).
      const anim::Part& part = creature.parts[p];
      const anim::MotionLayer* own = part.layers.ownStroke(part);
      const anim::Motion* motion = own ? own->stroke() : nullptr;
      if (!motion) continue;
      const anim::RigidTransform& frame = posed.partFrames[p];
      if (trajectories) {
        const anim::Trajectory& played = motion->played();
        const int samples = std::clamp(static_cast<int>(played.points.size()), 2, most);
        if (out.trajectories.size() <= line) out.trajectories.emplace_back();
        std::vector<anim::Vec3>& points = out.trajectories[line++];
        points.clear();
        for (int k = 0; k <= samples; ++k)
          points.push_back(frame * motion->oriented(played.sample(played.period() * k / samples)));
      }
      if (effectors) {
        out.effectors.push_back(posed.positions[static_cast<std::size_t>(offsets[p] + motion->effector)]);
        out.targets.push_back(frame * motion->target(t));
      }
    }
  }
  out.trajectories.resize(line);
}

}  // namespace polyp::app
