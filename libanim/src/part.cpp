#include "polyp/anim/part.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "polyp/anim/message.h"

namespace polyp::anim {

namespace {

/// A motion from its stroke, processing and edits, the trajectory derived.
Motion assembled(int effector, Stroke stroke, StrokeProcessing processing, double startTime,
                 std::vector<StrokeEdit> edits) {
  if (!std::isfinite(startTime)) throw Error("stroke start time is NaN or infinite");
  Motion motion;
  motion.effector = effector;
  motion.trajectory = makeTrajectory(stroke, processing, edits);
  motion.edits = std::move(edits);
  motion.stroke = std::move(stroke);
  motion.processing = processing;
  motion.startTime = startTime;
  return motion;
}

}  // namespace

double Motion::cycleTime(double t) const {
  const double period = played().period();
  if (period <= 0.0) return 0.0;
  double r = std::fmod((t - (synced ? syncedStart : startTime)) * loopRate, period);
  if (r < 0.0) r += period;
  return r >= period ? 0.0 : r;
}

Vec3 Motion::oriented(const Vec3& p) const {
  Vec3 q = p;
  if (mirror) {
    const Vec3 n = mirror->head<3>();
    q -= 2.0 * (n.dot(q) - (*mirror)[3]) * n;
  }
  return orientation == 0.0 ? q : Vec3(Eigen::AngleAxisd(orientation, Vec3::UnitY()) * q);
}

double Part::chainLength() const {
  double length = 0.0;
  for (std::size_t i = 1; i < restJoints.size(); ++i) length += (restJoints[i] - restJoints[i - 1]).norm();
  return length;
}

double Part::longestCycle() const {
  double longest = 0.0;
  if (motion) longest = motion->playedLength();
  if (keyframes && !motion) longest = std::max(longest, keyframes->duration() / clipRate);
  if (wave) longest = std::max(longest, wave->playedPeriod());
  if (travel) longest = std::max(longest, travel->playedLength());
  for (const Motion& m : jointMotions) longest = std::max(longest, m.playedLength());
  return longest;
}

void Part::madePeriods(std::vector<double>& out) const {
  if (motion)
    out.push_back(motion->trajectory.period());
  else if (keyframes)
    out.push_back(keyframes->duration());
  if (wave) out.push_back(wave->period);
  if (travel) out.push_back(travel->trajectory.period());
  for (const Motion& m : jointMotions) out.push_back(m.trajectory.period());
}

Vec3 Part::travelOffset(double t) const {
  if (!travel) return Vec3::Zero();
  return travel->target(t) - travel->oriented(travel->played().sample(0.0));
}

Motion makeMotion(const Part& part, int effector, Stroke stroke, StrokeProcessing processing,
                  double startTime, std::vector<StrokeEdit> edits) {
  if (effector < 1 || effector >= part.jointCount()) {
    throw Error(message("effector ", effector, " is out of range: part '", part.name, "' has joints 1..",
                        part.jointCount() - 1, " (0 is its root)"));
  }
  return assembled(effector, std::move(stroke), processing, startTime, std::move(edits));
}

const char* deformName(Deform deform) {
  return deform == Deform::Stretch ? "stretch" : deform == Deform::Both ? "both" : "bend";
}

std::optional<Deform> deformNamed(std::string_view name) {
  for (const Deform d : {Deform::Bend, Deform::Stretch, Deform::Both})
    if (name == deformName(d)) return d;
  return std::nullopt;
}

Deform chooseDeform(const Part& part, int effector, const Stroke& stroke, const Vec3& view) {
  if (effector < 1 || effector >= part.jointCount() || stroke.samples.size() < 2) return Deform::Bend;
  Vec3 axis = part.restJoints[static_cast<std::size_t>(effector)] - part.restJoints[0];
  if (view.norm() > 0.0) axis -= axis.dot(view.normalized()) * view.normalized();  // as seen
  Vec3 mean = Vec3::Zero();
  for (const auto& s : stroke.samples) mean += s.p;
  mean /= static_cast<double>(stroke.samples.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const auto& s : stroke.samples) spread += (s.p - mean) * (s.p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(spread);
  const Vec3 main = solver.eigenvectors().col(2);  // the largest spread
  if (!(axis.norm() > 0.0) || !main.allFinite()) return Deform::Bend;
  const double c = std::abs(main.dot(axis.normalized()));
  return c > std::cos(M_PI / 6.0) ? Deform::Stretch : c < std::cos(M_PI / 3.0) ? Deform::Bend : Deform::Both;
}

double stretchAt(const Part& part, const Motion& motion, double t, double bentReach) {
  if (motion.deform == Deform::Bend) return 1.0;
  const Vec3 rest = part.restJoints[static_cast<std::size_t>(motion.effector)] - part.restJoints[0];
  const double reach = rest.norm();
  if (!(reach > 0.0)) return 1.0;
  const Vec3 to = motion.target(t) - part.restJoints[0];
  const double s = motion.deform == Deform::Stretch ? to.dot(rest) / (reach * reach)
                                                    : to.norm() / (bentReach > 0.0 ? bentReach : reach);
  return std::isfinite(s) ? std::clamp(s, 0.25, 4.0) : 1.0;
}

Motion makeTravel(const Part& part, Stroke stroke, StrokeProcessing processing, double startTime,
                  std::vector<StrokeEdit> edits) {
  if (part.parent >= 0) {
    throw Error(message("part '", part.name,
                        "' hangs on another part: only a root part travels (its details follow)"));
  }
  return assembled(0, std::move(stroke), processing, startTime, std::move(edits));
}

Motion withEdit(const Part& part, const Motion& motion, StrokeEdit edit) {
  std::vector<StrokeEdit> edits = motion.edits;
  edits.push_back(std::move(edit));
  Motion edited =
      makeMotion(part, motion.effector, motion.stroke, motion.processing, motion.startTime, std::move(edits));
  edited.syncToParent = motion.syncToParent;
  edited.orientation = motion.orientation;
  edited.mirror = motion.mirror;
  edited.deform = motion.deform;
  edited.from = motion.from;
  return edited;
}

}  // namespace polyp::anim
