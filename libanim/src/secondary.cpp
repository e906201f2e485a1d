#include "polyp/anim/secondary.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "polyp/anim/bend.h"

namespace polyp::anim {

namespace {
/// Linear for small angles, approaching but never reaching ±limit (a rational soft clamp,
/// cheaper than tanh on the hot path).
double softClamp(double angle, double limit) {
  return angle * limit / (limit + std::abs(angle));
}
}  // namespace

std::string secondaryModelName(const SecondarySettings& settings) {
  switch (settings.model) {
    case SecondaryModel::VelocitySkinning:
      return "velocity_skinning";
    case SecondaryModel::MassSpring:
      return "mass_spring";
    case SecondaryModel::Prototype:
      return "prototype";
    case SecondaryModel::Plugin:
      break;
  }
  return settings.pluginModel;
}

bool setBuiltInSecondaryModel(SecondarySettings& settings, std::string_view name) {
  const SecondaryModel model = name == "velocity_skinning" ? SecondaryModel::VelocitySkinning
                               : name == "mass_spring"     ? SecondaryModel::MassSpring
                               : name == "prototype"       ? SecondaryModel::Prototype
                                                           : SecondaryModel::Plugin;
  if (model == SecondaryModel::Plugin) return false;
  settings.model = model;
  settings.pluginModel.clear();
  return true;
}

Vec3 angularVelocity(const Quat& before, const Quat& after, double dt) {
  Quat turn = after * before.conjugate();
  if (turn.w() < 0.0) turn.coeffs() = -turn.coeffs();  // the short way round
  const double s = turn.vec().norm();
  if (s < 1e-15) return Vec3::Zero();
  const double angle = 2.0 * std::atan2(s, turn.w());
  return turn.vec() * (angle / (s * dt));
}

void ownVelocitySkinning(std::span<const Vec3> restJoints, int effector, const Vec3& omega, double stiffness,
                         std::span<Quat> rotations, std::span<Vec3> joints) {
  const int count = static_cast<int>(restJoints.size());
  const double chain = chainLength(restJoints), rate = omega.norm();
  if (effector < 0 || effector + 1 >= count || stiffness <= 0.0 || chain <= 0.0 || rate < 1e-12) return;
  const auto e = static_cast<std::size_t>(effector);
  const double speed = omega.cross(joints[e] - joints[0]).norm() / chain;  // part lengths a second
  // θ_i = k ‖v_e‖/L · s_i/L; the worst of the tip's turn over 90° and one bone's over 35°.
  const double perLength = stiffness * speed / chain;
  double steepest = 0.0;
  for (std::size_t k = e + 1; k < restJoints.size(); ++k)
    steepest = std::max(steepest, perLength * (restJoints[k] - restJoints[k - 1]).norm());
  const double tip = perLength * chainLength(restJoints.subspan(e));
  const double worst = std::max(tip / (0.5 * M_PI), steepest / (35.0 * M_PI / 180.0));
  // Nearly linear up to half the limit, then bending over smoothly (x / (1 + x⁴)^¼).
  const double scale = 1.0 / std::pow(1.0 + worst * worst * worst * worst, 0.25);
  const Vec3 axis = omega / rate;
  double along = 0.0;
  for (std::size_t k = e + 1; k < restJoints.size(); ++k) {
    along += (restJoints[k] - restJoints[k - 1]).norm();
    const Quat turn(Eigen::AngleAxisd(-scale * perLength * along, axis));
    rotations[k - 1] = turn * rotations[k - 1];                          // the bone ending at k
    if (k + 1 == restJoints.size()) rotations[k] = turn * rotations[k];  // the tip follows its bone
  }
  chainFromRotations(restJoints, rotations, joints);
}

Vec3 prototypeEffectorTurn(const std::function<Quat(double, std::span<Vec3>)>& bend, int joints, int effector,
                           double t) {
  if (effector < 1 || effector >= joints) return Vec3::Zero();
  constexpr int kFrames = 150;  // 0.95^150 ≈ 5e-4 of the weight left out
  thread_local std::vector<Vec3> now, before;
  now.resize(static_cast<std::size_t>(joints));
  before.resize(static_cast<std::size_t>(joints));
  const auto e = static_cast<std::size_t>(effector);
  const Quat current = bend(t, now);
  Quat turn = current;  // the root's turn at the frame `now` is at
  Vec3 sum = Vec3::Zero();
  double weight = kPrototypeSmoothing, total = 0.0;
  for (int m = 0; m < kFrames; ++m) {
    const Quat earlier = bend(t - (m + 1) * kPrototypeFrame, before);
    const Vec3 from = before[e] - now[e - 1], to = now[e] - now[e - 1];
    const Vec3 axis = from.cross(to);
    const double s = axis.norm();
    if (s > 1e-15) sum += weight * std::atan2(s, from.dot(to)) * (turn * (axis / s));  // in the world
    total += weight;
    weight *= 1.0 - kPrototypeSmoothing;
    std::swap(now, before);
    turn = earlier;
  }
  return current.conjugate() * (sum / total);
}

void prototypeOwnVelocitySkinning(int effector, const Vec3& omega, double stiffness,
                                  std::span<Quat> rotations, std::span<Vec3> joints) {
  const int count = static_cast<int>(joints.size());
  const int n = count - 1 - effector;  // joints past the effector
  const double rate = omega.norm();
  if (n <= 0 || rate < 1e-15 || stiffness <= 0.0) return;
  const Vec3 axis = omega / rate;
  const Vec3 origin = joints[static_cast<std::size_t>(effector)];
  double turned = 0.0;
  for (int i = effector + 1; i < count; ++i) {
    const double theta = -stiffness * omega.cross(joints[static_cast<std::size_t>(i)] - origin).norm();
    const double alpha = 2.0 * n * theta / (n + 1.0) - turned;
    turned += alpha;
    // The joint before i turns by α: it carries i and every joint after it. The prototype turns
    // that bone about ω's axis as seen in the frame of the bone before it (its local rotation
    // premultiplied), which for a chain bent out of ω's plane is not ω's axis itself.
    const Vec3 about = i >= 2 ? Vec3(rotations[static_cast<std::size_t>(i - 2)] * axis) : axis;
    const Quat q(Eigen::AngleAxisd(alpha, about));
    const Vec3 pivot = joints[static_cast<std::size_t>(i - 1)];
    for (int k = i; k < count; ++k)
      joints[static_cast<std::size_t>(k)] = pivot + q * (joints[static_cast<std::size_t>(k)] - pivot);
    for (int k = i - 1; k < count; ++k)
      rotations[static_cast<std::size_t>(k)] = q * rotations[static_cast<std::size_t>(k)];
  }
}

void inducedDisplacement(std::span<const Vec3> carried, const Vec3& omega, const Vec3& pivot,
                         double closeness, double detail, double ancestorLength, double stiffness,
                         std::span<Vec3> targets) {
  assert(targets.size() == carried.size());
  const double rate = omega.norm();
  std::copy(carried.begin(), carried.end(), targets.begin());
  if (rate < 1e-12 || detail <= 0.0 || ancestorLength <= 0.0 || carried.size() < 2) return;
  // report §3.3.2, eqs. 9–10, with the distance along the detail squared (issue 29): turned
  // about the pivot by θ_i = −k ‖v_i‖, v_i = c (‖p_i − p_0‖ / L)² ω × (p_i − p_pivot), the
  // displacement grows as the square of that distance, so the base keeps its direction and the tip
  // curls behind (with the report's linear factor the whole detail leans like a rigid rod).
  thread_local std::vector<double> theta;
  theta.assign(carried.size(), 0.0);
  double worst = 0.0;  // the largest θ_i over its limit
  for (std::size_t i = 1; i < carried.size(); ++i) {
    const Vec3 arm = carried[i] - pivot;
    const double along = (carried[i] - carried[0]).norm() / detail;
    const Vec3 v = closeness * along * along * omega.cross(arm);
    theta[i] = stiffness * v.norm() / ancestorLength;
    // Large turns are kept where the joint moves at most half the detail's length: the arm to
    // the pivot can be long.
    const double limit = std::min(M_PI / 3.0, 0.5 * detail / std::max(arm.norm(), 1e-12));
    worst = std::max(worst, theta[i] / limit);
  }
  // Softly clamped as a whole (x / (1 + x) on the worst joint), so however fast the parent moves
  // the detail keeps its curl's shape rather than every joint saturating into a rigid lean.
  const double scale = 1.0 / (1.0 + worst);
  for (std::size_t i = 1; i < carried.size(); ++i) {
    if (theta[i] <= 0.0) continue;
    targets[i] = pivot + Eigen::AngleAxisd(-scale * theta[i], omega / rate) * (carried[i] - pivot);
  }
}

void trailingDisplacement(std::span<Vec3> targets, const Vec3& velocity, double detail, double rootLength,
                          double stiffness) {
  const double speed = velocity.norm();
  if (speed < 1e-12 || detail <= 0.0 || rootLength <= 0.0) return;
  for (std::size_t i = 1; i < targets.size(); ++i) {
    const Vec3 arm = targets[i] - targets[0];
    const Vec3 axis = velocity.cross(arm);
    if (axis.norm() < 1e-12 * speed * std::max(arm.norm(), 1e-12)) continue;
    // Turning arm about V × arm by a positive angle moves it against V.
    const double theta = softClamp(stiffness * (arm.norm() / detail) * speed / rootLength, 0.45 * M_PI);
    targets[i] = targets[0] + Eigen::AngleAxisd(theta, axis.normalized()) * arm;
  }
}

double inducedBlend(double speed, double low, double high) {
  if (!(high > low)) return speed >= high ? 1.0 : 0.0;
  const double x = std::clamp((speed - low) / (high - low), 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

}  // namespace polyp::anim
