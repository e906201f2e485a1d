#include "polyp/anim/group.h"

#include <algorithm>
#include <cmath>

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

/// The layer that speaks for a part (its lead), or an Error naming the part.
const MotionLayer& leadOf(const Creature& creature, int part) {
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  if (!p.layers.lead()) throw Error(message("part '", p.name, "' has no motion to orient"));
  return *p.layers.lead();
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
  const Part& p = creature.parts[static_cast<std::size_t>(part)];
  const RigidTransform frame = creature.placement * p.restFrame;
  return turnAboutRestAxis(leadOf(creature, part).reach(p), frame.inverse() * worldTarget);
}

double globalOrientation(const Creature& creature, int reference, int part) {
  const Part& r = creature.parts.at(static_cast<std::size_t>(reference));
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  const MotionLayer& lr = leadOf(creature, reference);
  const Quat toWorldR = creature.placement.rotation * r.restFrame.rotation;
  const Quat toWorldM = creature.placement.rotation * p.restFrame.rotation;
  const Vec3 axisR = Eigen::AngleAxisd(lr.turn().angle, Vec3::UnitY()) * lr.heading(r);
  return turnAboutRestAxis(leadOf(creature, part).heading(p), toWorldM.conjugate() * (toWorldR * axisR));
}

MotionStack mirroredLayers(const Creature& creature, int part, const Vec3& normal, const Vec3& point) {
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  (void)leadOf(creature, part);
  const RigidTransform frame = creature.placement * p.restFrame;
  const Vec3 n = normal.normalized();
  // The plane in the part frame.
  return p.layers.mirroredAcross(frame.rotation.conjugate() * n, n.dot(point - frame.translation));
}

}  // namespace polyp::anim

namespace polyp::anim {

double randomTimingOffset(std::uint64_t seed, int part, double period) {
  return randomOrientation(seed ^ 0xA5A5A5A5A5A5A5A5ULL, part) / (2.0 * M_PI) * period;
}

double strokeTimingOffset(const Creature& creature, int part, const Stroke& worldStroke) {
  validateStroke(worldStroke);
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  const int led = p.layers.lead() ? p.layers.lead()->info().effector : -1;
  const int effector = led >= 1 ? led : p.jointCount() - 1;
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
