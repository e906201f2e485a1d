#include "polyp/anim/group.h"

#include <cmath>

#include "polyp/anim/message.h"

namespace polyp::anim {

int retargetedEffector(const Part& reference, int effector, const Part& target) {
  const double wanted = (reference.restJoints[effector] - reference.restJoints[0]).norm();
  int best = 1;
  double bestGap = INFINITY;
  for (int j = 1; j < target.jointCount(); ++j) {
    const double gap = std::abs((target.restJoints[j] - target.restJoints[0]).norm() - wanted);
    if (gap < bestGap) {
      bestGap = gap;
      best = j;
    }
  }
  return best;
}

Motion pasteMotion(const Part& reference, const Part& target) {
  if (!reference.motion) throw Error(message("part '", reference.name, "' has no motion to copy"));
  const Motion& m = *reference.motion;
  // report §3.4.1: trajectories are local to their part, so copying is scaling by the size ratio.
  const double scale = target.chainLength() / reference.chainLength();
  auto scaled = [scale](Stroke s) {
    for (auto& sample : s.samples) sample.p *= scale;
    return s;
  };
  std::vector<StrokeEdit> edits = m.edits;
  for (auto& e : edits) e.stroke = scaled(std::move(e.stroke));
  Motion pasted = makeMotion(target, retargetedEffector(reference, m.effector, target), scaled(m.stroke),
                             m.processing, m.startTime, std::move(edits));
  pasted.syncToParent = m.syncToParent;
  return pasted;
}

std::vector<int> siblingsOf(const Creature& creature, int reference) {
  std::vector<int> out;
  const int parent = creature.parts[static_cast<std::size_t>(reference)].parent;
  for (int i = 0; i < static_cast<int>(creature.parts.size()); ++i) {
    if (i != reference && creature.parts[static_cast<std::size_t>(i)].parent == parent) out.push_back(i);
  }
  return out;
}

std::vector<int> similarTo(const Creature& creature, int reference, double tolerance) {
  const Part& r = creature.parts[static_cast<std::size_t>(reference)];
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(creature.parts.size()); ++i) {
    const Part& p = creature.parts[static_cast<std::size_t>(i)];
    const bool length = std::abs(p.chainLength() - r.chainLength()) <= tolerance * r.chainLength();
    const bool joints = std::abs(p.jointCount() - r.jointCount()) <= tolerance * r.jointCount();
    if (i != reference && length && joints) out.push_back(i);
  }
  return out;
}

}  // namespace polyp::anim
