#include "polyp/anim/group.h"

#include <algorithm>
#include <cmath>

#include "polyp/anim/joint_motion.h"
#include "polyp/anim/message.h"

namespace polyp::anim {

int retargetedEffector(const Part& reference, int effector, const Part& target, double scale) {
  const double wanted = scale * (reference.restJoints[effector] - reference.restJoints[0]).norm();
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

Motion pasteMotion(const Part& reference, const Part& target, int effector) {
  if (!reference.motion) throw Error(message("part '", reference.name, "' has no motion to copy"));
  const Motion& m = *reference.motion;
  // report §3.4.1: trajectories are local to their part, so copying is scaling by the size ratio;
  // the effector goes to the same scaled distance, so the stroke drives the same place.
  const double scale = target.chainLength() / reference.chainLength();
  auto scaled = [scale](Stroke s) {
    for (auto& sample : s.samples) sample.p *= scale;
    return s;
  };
  std::vector<StrokeEdit> edits = m.edits;
  for (auto& e : edits) e.stroke = scaled(std::move(e.stroke));
  if (effector < 0) effector = retargetedEffector(reference, m.effector, target, scale);
  Motion pasted = makeMotion(target, effector, scaled(m.stroke), m.processing, m.startTime, std::move(edits));
  pasted.syncToParent = m.syncToParent;
  pasted.orientation = m.orientation;  // local space: the same orientation in the target's frame
  return pasted;
}

std::vector<Motion> pasteJointMotions(const Part& reference, const Part& target) {
  std::vector<Motion> out;
  if (target.rigid) return out;
  const double scale = target.chainLength() / reference.chainLength();
  for (const Motion& m : reference.jointMotions) {
    const int pivot = retargetedEffector(reference, m.from, target, scale);
    const int effector = retargetedEffector(reference, m.effector, target, scale);
    if (!(pivot < effector) || effector >= target.jointCount()) continue;
    Stroke stroke = m.stroke;
    for (auto& sample : stroke.samples) sample.p *= scale;
    Motion pasted = makeJointMotion(target, pivot, effector, std::move(stroke), m.processing, m.startTime);
    pasted.orientation = m.orientation;
    out.push_back(std::move(pasted));
  }
  return out;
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

namespace polyp::anim {

namespace {
/// The turn about +y taking the direction of `from` to that of `to`, on the plane normal to y.
double turnAboutRestAxis(const Vec3& from, const Vec3& to) {
  // About +y, (z, x) turns counter-clockwise: compare the angles of the two (z, x) projections.
  return std::atan2(to.x(), to.z()) - std::atan2(from.x(), from.z());
}

const Motion& motionOf(const Creature& creature, int part) {
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  if (!p.motion) throw Error(message("part '", p.name, "' has no motion to orient"));
  return *p.motion;
}

/// The stroke point as it would play with no orientation (mirror only).
Vec3 unturned(const Motion& m, const Vec3& p) {
  Motion plain = m;
  plain.orientation = 0.0;
  return plain.oriented(p);
}
}  // namespace

double randomOrientation(std::uint64_t seed, int part) {
  // SplitMix64 of (seed, part): reproducible, and different for every part.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(part + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return 2.0 * M_PI * static_cast<double>(z >> 11) / 9007199254740992.0;
}

double orientationToward(const Creature& creature, int part, const Vec3& worldTarget) {
  const Motion& m = motionOf(creature, part);
  const RigidTransform frame = creature.placement * creature.parts[static_cast<std::size_t>(part)].restFrame;
  return turnAboutRestAxis(unturned(m, m.stroke.samples.back().p), frame.inverse() * worldTarget);
}

double globalOrientation(const Creature& creature, int reference, int part) {
  const Motion& r = motionOf(creature, reference);
  const Motion& m = motionOf(creature, part);
  const Quat toWorldR =
      creature.placement.rotation * creature.parts[static_cast<std::size_t>(reference)].restFrame.rotation;
  const Quat toWorldM =
      creature.placement.rotation * creature.parts[static_cast<std::size_t>(part)].restFrame.rotation;
  const Vec3 axisR = r.oriented(r.stroke.samples.back().p) - r.oriented(r.stroke.samples.front().p);
  const Vec3 axisM = unturned(m, m.stroke.samples.back().p) - unturned(m, m.stroke.samples.front().p);
  return turnAboutRestAxis(axisM, toWorldM.conjugate() * (toWorldR * axisR));
}

void mirrorMotion(const Creature& creature, int part, const Vec3& normal, const Vec3& point, Motion& motion) {
  const RigidTransform frame =
      creature.placement * creature.parts.at(static_cast<std::size_t>(part)).restFrame;
  const Vec3 n = normal.normalized();
  // The plane in the part frame, then in the frame before the orientation turn (mirror first).
  const Vec3 inPart = frame.rotation.conjugate() * n;
  const double offset = n.dot(point - frame.translation);
  const Vec3 beforeTurn = Eigen::AngleAxisd(-motion.orientation, Vec3::UnitY()) * inPart;
  const Eigen::Vector4d plane(beforeTurn.x(), beforeTurn.y(), beforeTurn.z(), offset);
  // The played motion is R·M0·p; reflecting it by S gives R·(R⁻¹SR)·M0·p. Two reflections across
  // the same plane cancel.
  if (motion.mirror && (*motion.mirror - plane).norm() < 1e-9) {
    motion.mirror.reset();
  } else if (!motion.mirror) {
    motion.mirror = plane;
  } else {
    throw Error("the motion is already mirrored across another plane: mirror it back first");
  }
}

}  // namespace polyp::anim

namespace polyp::anim {

double randomTimingOffset(std::uint64_t seed, int part, double period) {
  return randomOrientation(seed ^ 0xA5A5A5A5A5A5A5A5ULL, part) / (2.0 * M_PI) * period;
}

double strokeTimingOffset(const Creature& creature, int part, const Stroke& worldStroke) {
  validateStroke(worldStroke);
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  const int effector = p.motion ? p.motion->effector : p.jointCount() - 1;
  const Vec3 at = creature.placement * (p.restFrame * p.restJoints[static_cast<std::size_t>(effector)]);
  double best = INFINITY, time = 0.0;
  for (std::size_t i = 0; i + 1 < worldStroke.samples.size(); ++i) {
    // The nearest point on each segment, its time interpolated.
    const StrokeSample& a = worldStroke.samples[i];
    const StrokeSample& b = worldStroke.samples[i + 1];
    const Vec3 ab = b.p - a.p;
    const double f =
        ab.squaredNorm() > 0.0 ? std::clamp((at - a.p).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const double d = (a.p + f * ab - at).norm();
    if (d < best) {
      best = d;
      time = a.t + f * (b.t - a.t);
    }
  }
  return time - worldStroke.samples.front().t;
}

}  // namespace polyp::anim
