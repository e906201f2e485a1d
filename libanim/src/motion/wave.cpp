#include "polyp/anim/motion/wave.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "polyp/anim/message.h"
#include "polyp/anim/part.h"

namespace polyp::anim {

double waveAngle(const TravellingWave& wave, double u, double t, double rate) {
  const double phase = u / wave.wavelength - (t - wave.startTime) * rate / wave.period;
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
  const double length = chainLength(restJoints);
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
               std::span<Quat> rotations, double rate) {
  const std::size_t n = restJoints.size();
  if (n < 2) return;
  const double length = chainLength(restJoints);
  if (!(length > 0.0)) return;
  const Vec3 axis = wave.axis.normalized();
  double s = 0.0;  // rest arc length to joint k
  for (std::size_t k = 0; k < n; ++k) {
    const double u = k + 1 < n ? s / length : 1.0;
    rotations[k] = rotations[k] * Quat(Eigen::AngleAxisd(waveAngle(wave, u, t, rate), axis));
    if (k + 1 < n) {
      const Vec3 bone = restJoints[k + 1] - restJoints[k];
      joints[k + 1] = joints[k] + rotations[k] * bone;
      s += bone.norm();
    }
  }
}

namespace {

/// The part's rest axis: root → tip.
Vec3 restAxis(const Part& part) {
  const Vec3 along = part.restJoints.back() - part.restJoints.front();
  return along.norm() > 0.0 ? Vec3(along.normalized()) : Vec3::UnitY();
}

class WaveLayer final : public MotionLayer {
 public:
  WaveLayer(TravellingWave wave, Turn turn) : wave_(wave), turn_(std::move(turn)) { played_ = turnedWave(); }
  std::unique_ptr<MotionLayer> clone() const override { return std::make_unique<WaveLayer>(*this); }
  LayerKind kind() const override { return LayerKind::Wave; }
  Stage stage() const override { return Stage::Wave; }
  bool plays(const Part& part) const override { return !part.rigid; }

  void apply(const Part& part, double t, ChainPose& pose) const override {
    applyWave(played_, t, part.restJoints, pose.positions, pose.rotations, rate_);
  }

  double start() const override { return wave_.startTime; }
  double madePeriod() const override { return wave_.period; }
  double playedPeriod() const override { return wave_.period / rate_; }
  void setRate(double rate) override { rate_ = rate > 0.0 ? rate : 1.0; }
  std::unique_ptr<MotionLayer> startingAt(double t) const override {
    if (!std::isfinite(t)) throw Error("the start time is not a finite number");
    TravellingWave w = wave_;
    w.startTime = t;
    return std::make_unique<WaveLayer>(w, turn_);
  }

  Turn turn() const override { return turn_; }
  std::unique_ptr<MotionLayer> turned(const Turn& turn) const override {
    if (!std::isfinite(turn.angle)) throw Error("the turn is not a finite angle");
    return std::make_unique<WaveLayer>(wave_, turn);
  }
  /// The side it waves to, a chain length out: the axis it turns about, across the rest axis.
  Vec3 reach(const Part& part) const override {
    return mirrored(wave_.axis).normalized().cross(restAxis(part)) * part.chainLength();
  }
  Vec3 heading(const Part& part) const override { return reach(part); }

  std::unique_ptr<MotionLayer> carriedTo(const Part&, const Part& to) const override {
    if (to.rigid) throw Error(message(to.name, " is rigid: it cannot wave"));
    return clone();  // in part lengths: it fits any chain as it is
  }

  /// The same wave on the chain it is now part of (measured along it, so a split or merged chain
  /// waves where it waved): wavelength and decay rescaled by the ratio of chain lengths.
  std::unique_ptr<MotionLayer> remapped(const ChainMap& map) const override {
    (void)remappedJoint(map, 0);  // the same root, the same frame
    const double ratio = map.to.chainLength() / map.from.chainLength();
    if (!(ratio > 0.0) || !std::isfinite(ratio)) throw Error(message(map.to.name, " has no length"));
    TravellingWave w = wave_;
    w.wavelength /= ratio;
    w.decay = std::pow(w.decay, ratio);
    return std::make_unique<WaveLayer>(w, turn_);
  }

  void validate(const Part&) const override { checkWave(wave_); }

  LayerInfo info() const override {
    LayerInfo info;
    info.kind = "wave";
    info.name = "the wave";
    info.start = wave_.startTime;
    info.cycle = playedPeriod();
    info.made = wave_.period;
    info.summary = message("Wave: ", std::lround(wave_.amplitude * 180.0 / M_PI), "°, ", wave_.wavelength,
                           " part lengths long");
    info.values = {{"amplitude_deg", wave_.amplitude * 180.0 / M_PI},
                   {"wavelength", wave_.wavelength},
                   {"decay", wave_.decay},
                   {"orientation_deg", turn_.angle * 180.0 / M_PI}};
    return info;
  }

  const TravellingWave& wave() const { return wave_; }

 private:
  /// A turn's axis: mirrored (a reflected turn turns the other way about the reflected axis).
  Vec3 mirrored(const Vec3& axis) const {
    if (!turn_.mirror) return axis;
    const Vec3 n = turn_.mirror->head<3>();
    return -(axis - 2.0 * n.dot(axis) * n);
  }
  TravellingWave turnedWave() const {
    TravellingWave w = wave_;
    w.axis = Eigen::AngleAxisd(turn_.angle, Vec3::UnitY()) * mirrored(wave_.axis);
    return w;
  }

  TravellingWave wave_;
  Turn turn_;
  TravellingWave played_;  ///< derived: the wave with its axis turned
  double rate_ = 1.0;      ///< derived: the scene loop's rate
};

}  // namespace

std::unique_ptr<MotionLayer> waveLayer(TravellingWave wave, Turn turn) {
  return std::make_unique<WaveLayer>(wave, std::move(turn));
}

const TravellingWave* waveOf(const MotionLayer& layer) {
  const auto* w = dynamic_cast<const WaveLayer*>(&layer);
  return w ? &w->wave() : nullptr;
}

const MotionLayer* waveLayerOf(const Part& part) {
  return part.layers.find(Stage::Wave);
}

const TravellingWave* waveOf(const Part& part) {
  const MotionLayer* layer = waveLayerOf(part);
  return layer ? waveOf(*layer) : nullptr;
}

}  // namespace polyp::anim
