#include "polyp/anim/joint_motion.h"

#include <algorithm>

#include "polyp/anim/bend.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/message.h"

namespace polyp::anim {

Motion makeJointMotion(const Part& part, int from, int effector, Stroke stroke, StrokeProcessing processing,
                       double startTime, std::vector<StrokeEdit> edits) {
  if (part.rigid)
    throw Error(message("part '", part.name, "' is rigid: its joints cannot move on their own"));
  if (from < 1 || from >= part.jointCount() - 1) {
    throw Error(message("pivot joint ", from, " is out of range: part '", part.name, "' has joints 1..",
                        part.jointCount() - 2, " to pivot on (0 is its root, where its own motion pivots)"));
  }
  if (effector <= from || effector >= part.jointCount()) {
    throw Error(message("effector ", effector, " does not lie past pivot joint ", from, ": part '", part.name,
                        "' has joints ", from + 1, "..", part.jointCount() - 1, " past it"));
  }
  Motion motion = makeMotion(part, effector, std::move(stroke), processing, startTime, std::move(edits));
  motion.from = from;
  return motion;
}

int pivotFor(const Part& part, int effector) {
  int pivot = 0;
  if (part.motion && part.motion->effector < effector) pivot = part.motion->effector;
  for (const Motion& m : part.jointMotions)
    if (m.effector < effector) pivot = std::max(pivot, m.effector);
  return pivot;
}

void setJointMotion(Part& part, Motion motion) {
  removeJointMotion(part, motion.effector);
  const auto at = std::find_if(part.jointMotions.begin(), part.jointMotions.end(),
                               [&](const Motion& m) { return m.from > motion.from; });
  part.jointMotions.insert(at, std::move(motion));
}

bool removeJointMotion(Part& part, int effector) {
  return std::erase_if(part.jointMotions, [effector](const Motion& m) { return m.effector == effector; }) > 0;
}

Stroke pivotStroke(const Part& part, int from, double t, const Stroke& drawn) {
  if (from < 0 || from >= part.jointCount())
    throw Error(message("no joint ", from, " in part '", part.name, "'"));
  std::vector<Vec3> positions(part.restJoints.size());
  std::vector<Quat> rotations(part.restJoints.size());
  partMotionPose(part, t, positions, rotations, from);
  const auto j = static_cast<std::size_t>(from);
  const Quat back = rotations[j].conjugate();
  Stroke out = drawn;
  for (auto& s : out.samples) s.p = part.restJoints[j] + back * (s.p - positions[j]);
  return out;
}

void applyJointMotions(const Part& part, double t, std::span<Vec3> positions, std::span<Quat> rotations,
                       int beforePivot) {
  if (part.rigid) return;
  thread_local std::vector<Vec3> local, bent;
  thread_local std::vector<Quat> turns;
  for (const Motion& m : part.jointMotions) {
    if (m.from >= beforePivot) break;
    const auto j = static_cast<std::size_t>(m.from);
    const std::size_t n = positions.size() - j;
    const Vec3 pivot = positions[j];
    const Quat r = rotations[j], back = r.conjugate();
    local.resize(n);
    bent.resize(n);
    turns.resize(n);
    for (std::size_t k = 0; k < n; ++k) local[k] = back * (positions[j + k] - pivot);
    // The chain past the pivot, as posed, in the pivot's frame: bend it toward the carried target.
    bendChain(local, m.effector - m.from, m.target(t) - part.restJoints[j], bent, turns);
    for (std::size_t k = 0; k < n; ++k) {
      positions[j + k] = pivot + r * bent[k];
      rotations[j + k] = (r * turns[k] * back * rotations[j + k]).normalized();
    }
  }
}

}  // namespace polyp::anim
