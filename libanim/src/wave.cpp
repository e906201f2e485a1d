#include "polyp/anim/wave.h"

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
