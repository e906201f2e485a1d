#include "polyp/anim/keyframes.h"

#include <algorithm>
#include <cmath>

#include "polyp/anim/bend.h"
#include "polyp/anim/message.h"

namespace polyp::anim {

void Keyframes::validate() const {
  if (joints < 2) throw Error("keyframes need at least 2 joints");
  if (times.empty()) throw Error("keyframes need at least one sample");
  if (rotations.size() != times.size() * static_cast<std::size_t>(joints) || shifts.size() != times.size())
    throw Error(message("keyframes hold ", rotations.size(), " rotations and ", shifts.size(), " shifts for ",
                        times.size(), " samples of ", joints, " joints"));
  if (times[0] != 0.0) throw Error("keyframes must start at time 0");
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]) || (i > 0 && !(times[i] > times[i - 1])))
      throw Error(message("keyframe ", i, ": times must increase"));
    if (!shifts[i].allFinite()) throw Error(message("keyframe ", i, ": the shift is not finite"));
  }
  if (!stretches.empty() && stretches.size() != times.size())
    throw Error(message("keyframes hold ", stretches.size(), " stretches for ", times.size(), " samples"));
  for (const double s : stretches) {
    if (!(s >= 0.25 && s <= 4.0)) throw Error(message("a keyframe stretch of ", s, " is outside [0.25, 4]"));
  }
  for (const Quat& q : rotations) {
    if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-3)
      throw Error("a keyframe rotation is not a unit quaternion");
  }
}

namespace {

/// The keys around clip time t and the fraction between them (a = b = 0 for one key).
struct Between {
  std::size_t a = 0, b = 0;
  double f = 0.0;
};
Between between(const std::vector<double>& times, double t) {
  Between x;
  if (times.size() < 2) return x;
  const double T = times.back();
  double u = std::fmod(t, T);
  if (u < 0.0) u += T;
  x.b = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), u) - times.begin());
  x.b = std::min(x.b, times.size() - 1);
  x.a = x.b - 1;
  x.f = std::clamp((u - times[x.a]) / (times[x.b] - times[x.a]), 0.0, 1.0);
  return x;
}

}  // namespace

double Keyframes::stretchAt(double t) const {
  if (stretches.empty()) return 1.0;
  const Between x = between(times, t);
  return (1.0 - x.f) * stretches[x.a] + x.f * stretches[x.b];
}

void Keyframes::sample(double t, std::span<const Vec3> restJoints, std::span<Vec3> positions,
                       std::span<Quat> out) const {
  const std::size_t n = static_cast<std::size_t>(joints);
  const auto [a, b, f] = between(times, t);
  for (std::size_t k = 0; k < n; ++k) out[k] = rotations[a * n + k].slerp(f, rotations[b * n + k]);
  chainFromRotations(restJoints, out, positions);
  const Vec3 shift = (1.0 - f) * shifts[a] + f * shifts[b];
  for (std::size_t k = 0; k < n; ++k) positions[k] += shift;
}

}  // namespace polyp::anim
