#include "polyp/anim/bend.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <complex>

namespace polyp::anim {

namespace {

using Complex = std::complex<double>;

/// x wrapped into (−π, π].
double wrapAngle(double x) {
  x = std::remainder(x, 2.0 * M_PI);
  return x <= -M_PI ? x + 2.0 * M_PI : x;
}

/// Every rotation of a bend is about one axis, and the rest root→effector direction is normal to
/// it, so the effector never leaves the bend plane: there the chain's bones up to the effector are
/// complex numbers z_i (u = rest effector direction, v = axis × u), and turning joint i by (i+1)α
/// puts the effector at e(α) = Σ z_i ω^(i+1), ω = e^(iα). Its angle from u is what must equal θ.
struct PlaneChain {
  std::vector<Complex> bones;

  /// The angle of e(α) from u and its derivative in α.
  std::pair<double, double> angle(double alpha) const {
    Complex e(0.0, 0.0), de(0.0, 0.0);
    const Complex omega = std::polar(1.0, alpha);
    Complex turn = omega;
    for (std::size_t i = 0; i < bones.size(); ++i) {
      const Complex z = bones[i] * turn;
      e += z;
      de += Complex(0.0, static_cast<double>(i + 1)) * z;
      turn *= omega;
    }
    const double n = std::norm(e);
    return {std::arg(e), n > 0.0 ? (std::conj(e) * de).imag() / n : 0.0};
  }
};

/// x itself up to half the limit, then saturating smoothly (C¹) toward the limit.
double softLimit(double x, double limit) {
  const double knee = 0.5 * limit;
  if (x <= knee) return x;
  return knee + (limit - knee) * std::tanh((x - knee) / (limit - knee));
}

}  // namespace

BendAngle bendAngle(std::span<const Vec3> restJoints, int effector, const Vec3& target) {
  assert(effector >= 1 && static_cast<std::size_t>(effector) < restJoints.size());
  const Vec3& root = restJoints[0];
  const Vec3 toEffector = restJoints[effector] - root;
  const Vec3 toTarget = target - root;
  Vec3 axis = toEffector.cross(toTarget);
  const double sine = axis.norm();
  const double cosine = toEffector.dot(toTarget);
  double theta = std::atan2(sine, cosine);
  if (sine <= 1e-300 || toTarget.squaredNorm() == 0.0) {
    // Aligned (or undefined) target: rest pose; opposite target: turn half a circle about any normal.
    const bool opposite = cosine < 0.0 && toTarget.squaredNorm() > 0.0;
    axis = opposite ? toEffector.unitOrthogonal() : Vec3::UnitZ();
    theta = opposite ? M_PI : 0.0;
  } else {
    axis /= sine;
  }
  // report §3.2.3, eq. 4: α = 2θ/(N+1), N = bones between the root and the effector.
  BendAngle bend{axis, 2.0 * theta / (effector + 1), 0.0};
  if (theta == 0.0 || toEffector.squaredNorm() == 0.0) return bend;
  // Eq. 4 holds for a straight chain of equal bones; for any other rest chain the same law (one
  // turn α at every joint) is solved by Newton's method so the effector still lands on the ray.
  thread_local PlaneChain plane;
  const Vec3 u = toEffector.normalized(), v = axis.cross(u);
  plane.bones.resize(static_cast<std::size_t>(effector));
  for (int i = 0; i < effector; ++i) {
    const Vec3 b = restJoints[i + 1] - restJoints[i];
    plane.bones[static_cast<std::size_t>(i)] = Complex(b.dot(u), b.dot(v));
  }
  // Far from a straight chain the angle can stop growing with α (an L bent into its corner): the
  // step fades out smoothly as the slope falls toward a quarter of its value at rest, so α stays on the
  // branch that starts at rest and varies continuously with the target; the root's own turn closes whatever
  // miss is left.
  const double floor = 0.25 * std::max(plane.angle(0.0).second, 1e-3 * (effector + 1));
  for (int iteration = 0; iteration < 8; ++iteration) {
    const auto [phi, slope] = plane.angle(bend.alpha);
    const double miss = wrapAngle(theta - phi);
    if (std::abs(miss) < 1e-13) break;
    const double x = std::clamp((slope - floor) / floor, 0.0, 1.0);
    const double trust = x * x * (3.0 - 2.0 * x);
    if (trust == 0.0) break;
    bend.alpha += trust * miss / slope;
  }
  const double left = wrapAngle(theta - plane.angle(bend.alpha).first);
  bend.base = std::abs(left) < 1e-13 ? 0.0 : left;
  return bend;
}

void bendChain(std::span<const Vec3> restJoints, int effector, const Vec3& target, std::span<Vec3> joints,
               std::span<Quat> rotations) {
  const std::size_t count = restJoints.size();
  assert(count >= 2 && joints.size() == count && rotations.size() == count);
  const BendAngle bend = bendAngle(restJoints, effector, target);
  joints[0] = restJoints[0];
  for (std::size_t k = 0; k < count; ++k) {
    rotations[k] = Quat(Eigen::AngleAxisd(bend.turn(static_cast<int>(k)), bend.axis));
    if (k + 1 < count) joints[k + 1] = joints[k] + rotations[k] * (restJoints[k + 1] - restJoints[k]);
  }
}

void rebendChain(std::span<const Vec3> restJoints, std::span<const Vec3> targets, std::span<Vec3> joints,
                 std::span<Quat> rotations, double maxBend) {
  const std::size_t count = restJoints.size();
  assert(targets.size() == count && joints.size() == count && rotations.size() == count);
  joints[0] = restJoints[0];
  Quat turn = Quat::Identity();
  for (std::size_t k = 0; k + 1 < count; ++k) {
    const Vec3 bone = restJoints[k + 1] - restJoints[k];
    const double length = bone.norm();
    const Vec3 wanted = targets[k + 1] - joints[k];
    const double reach = wanted.norm();
    if (length > 0.0 && reach > 0.0) {
      // The bone as the previous joint carries it, and the shortest turn from there to the wanted
      // direction, its angle softly saturated at maxBend, so a joint pushed
      // behind its bone's start bends the chain hard but never folds it back on itself.
      const Vec3 a = (turn * bone) / length, b = wanted / reach;
      const Vec3 normal = a.cross(b);
      const double angle = std::atan2(normal.norm(), a.dot(b));
      const double kept = maxBend > 0.0 ? softLimit(angle, maxBend) : angle;
      Quat step = Quat::Identity();
      if (normal.norm() > 1e-300) {
        step = Quat(Eigen::AngleAxisd(kept, normal.normalized()));
      } else if (a.dot(b) < 0.0) {
        step = Quat(Eigen::AngleAxisd(kept, a.unitOrthogonal()));
      }
      turn = (step * turn).normalized();
    }
    joints[k + 1] = joints[k] + turn * bone;
    rotations[k] = turn;
  }
  rotations[count - 1] = turn;
}

void rescaleChain(std::span<const Vec3> restJoints, std::span<Vec3> targets) {
  const std::size_t count = restJoints.size();
  assert(targets.size() == count);
  if (count < 2) return;
  thread_local std::vector<double> along;  // arc length of the displaced chain at each target
  along.assign(count, 0.0);
  for (std::size_t k = 1; k < count; ++k) along[k] = along[k - 1] + (targets[k] - targets[k - 1]).norm();
  double rest = 0.0;
  for (std::size_t k = 1; k < count; ++k) rest += (restJoints[k] - restJoints[k - 1]).norm();
  const double displaced = along.back();
  if (!(displaced > 0.0) || !(rest > 0.0)) return;
  const double scale = rest / displaced;
  const Vec3 root = targets[0];
  thread_local std::vector<Vec3> placed;
  placed.assign(targets.begin(), targets.end());
  double s = 0.0;
  std::size_t segment = 0;
  for (std::size_t k = 1; k < count; ++k) {
    // Joint k goes where its share of the rest length falls on the displaced chain.
    s += (restJoints[k] - restJoints[k - 1]).norm();
    const double at = s / scale;
    while (segment + 2 < count && along[segment + 1] < at) ++segment;
    const double span = along[segment + 1] - along[segment];
    const double f = span > 0.0 ? std::clamp((at - along[segment]) / span, 0.0, 1.0) : 1.0;
    const Vec3 p = (1.0 - f) * placed[segment] + f * placed[segment + 1];
    targets[k] = root + scale * (p - root);
  }
}

void chainFromRotations(std::span<const Vec3> restJoints, std::span<const Quat> rotations,
                        std::span<Vec3> joints) {
  joints[0] = restJoints[0];
  for (std::size_t k = 0; k + 1 < restJoints.size(); ++k) {
    joints[k + 1] = joints[k] + rotations[k] * (restJoints[k + 1] - restJoints[k]);
  }
}

}  // namespace polyp::anim
