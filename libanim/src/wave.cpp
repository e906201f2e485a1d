#include "polyp/anim/wave.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "polyp/anim/message.h"

namespace polyp::anim {

double waveAngle(const TravellingWave& wave, double u, double t) {
  const double phase = u / wave.wavelength - (t - wave.startTime) * wave.loopRate / wave.period;
  return wave.amplitude * std::pow(wave.decay, u) * std::sin(2.0 * M_PI * phase);
}

void checkWave(const TravellingWave& wave) {
  const auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(wave.amplitude)) throw Error("wave amplitude: not a finite number");
  if (!finite(wave.wavelength) || !(wave.wavelength > 0.0))
    throw Error(message("wave wavelength: ", wave.wavelength, " (part lengths) must be positive"));
  if (!finite(wave.period) || !(wave.period > 0.0))
    throw Error(message("wave period: ", wave.period, " s must be positive"));
  if (!finite(wave.decay) || !(wave.decay > 0.0))
    throw Error(
        message("wave decay: ", wave.decay, " must be positive (1: the same amplitude along the part)"));
  if (!finite(wave.startTime)) throw Error("wave start time: not a finite number");
  if (!wave.axis.allFinite() || !(wave.axis.norm() > 1e-12))
    throw Error("wave axis: must be a nonzero vector");
}

TravellingWave waveFromStroke(std::span<const Vec3> restJoints, const Stroke& stroke, double startTime) {
  if (restJoints.size() < 2 || stroke.samples.size() < 4)
    throw Error("a wave needs a stroke of several points along the part");
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < restJoints.size(); ++k)
    length += (restJoints[k + 1] - restJoints[k]).norm();
  const Vec3 along = restJoints.back() - restJoints.front();
  if (!(length > 0.0) || !(along.norm() > 0.0)) throw Error("a wave needs a part with length");
  const Vec3 a = along.normalized();
  // Along (part lengths) and across: the side the stroke waves to is the main spread across.
  std::vector<double> x, y;
  std::vector<Vec3> across;
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const auto& s : stroke.samples) {
    const Vec3 d = s.p - restJoints.front();
    if (!d.allFinite()) throw Error("the wave's stroke has a NaN or infinite point");
    x.push_back(d.dot(a) / length);
    across.push_back(d - d.dot(a) * a);
  }
  // Drawn in a plane that need not hold the part, the stroke drifts across it steadily (in depth):
  // that straight-line drift is not the wave, the wiggle about it is.
  const double n = static_cast<double>(across.size());
  double meanX = 0.0, varX = 0.0;
  Vec3 mean = Vec3::Zero(), slope = Vec3::Zero();
  for (std::size_t i = 0; i < across.size(); ++i) meanX += x[i] / n, mean += across[i] / n;
  for (std::size_t i = 0; i < across.size(); ++i) {
    varX += (x[i] - meanX) * (x[i] - meanX);
    slope += (x[i] - meanX) * (across[i] - mean);
  }
  if (varX > 0.0) slope /= varX;
  for (std::size_t i = 0; i < across.size(); ++i) across[i] -= mean + (x[i] - meanX) * slope;
  for (const auto& r : across) spread += r * r.transpose();
  const Vec3 side = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvectors().col(2);
  for (const auto& r : across) y.push_back(r.dot(side) / length);
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  const double height = *hi - *lo;
  // Where it crosses its middle line (half a wavelength apart), along the part.
  std::vector<double> crossings;
  int sign = 0;
  double lastSide = 0.0;  // where it last was clearly on one side
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::abs(y[i]) < 0.1 * height) continue;  // a hand's jitter round the mean line is no crossing
    const int now = y[i] > 0.0 ? 1 : -1;
    if (sign != 0 && now != sign) crossings.push_back(0.5 * (lastSide + x[i]));
    sign = now;
    lastSide = x[i];
  }
  const auto [first, last] = std::minmax_element(x.begin(), x.end());
  const double range = *last - *first, seconds = stroke.samples.back().t - stroke.samples.front().t;
  const double span = crossings.size() >= 2 ? std::abs(crossings.back() - crossings.front()) : 0.0;
  if (crossings.size() < 2 || !(span > 0.02) || !(range > 0.05) || !(seconds > 0.0))
    throw Error(
        message("the stroke does not wave along the part (", crossings.size(),
                " crossing(s) of its middle line): draw it from the root toward the tip, side to side"));
  TravellingWave w;
  w.wavelength = 2.0 * span / static_cast<double>(crossings.size() - 1);
  w.amplitude = std::min(std::atan(2.0 * M_PI * 0.5 * height / w.wavelength), 80.0 * M_PI / 180.0);
  w.period = w.wavelength / (range / seconds);
  w.axis = a.cross(side).normalized();
  w.startTime = startTime;
  checkWave(w);
  return w;
}

void applyWave(const TravellingWave& wave, double t, std::span<const Vec3> restJoints, std::span<Vec3> joints,
               std::span<Quat> rotations) {
  const std::size_t n = restJoints.size();
  if (n < 2) return;
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) length += (restJoints[k + 1] - restJoints[k]).norm();
  if (!(length > 0.0)) return;
  const Vec3 axis = wave.axis.normalized();
  double s = 0.0;  // rest arc length to joint k
  for (std::size_t k = 0; k < n; ++k) {
    const double u = k + 1 < n ? s / length : 1.0;
    rotations[k] = rotations[k] * Quat(Eigen::AngleAxisd(waveAngle(wave, u, t), axis));
    if (k + 1 < n) {
      const Vec3 bone = restJoints[k + 1] - restJoints[k];
      joints[k + 1] = joints[k] + rotations[k] * bone;
      s += bone.norm();
    }
  }
}

}  // namespace polyp::anim
