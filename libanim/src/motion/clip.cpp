#include "polyp/anim/motion/clip.h"

#include <algorithm>
#include <cmath>

#include "polyp/anim/bend.h"
#include "polyp/anim/message.h"
#include "polyp/anim/part.h"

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
  const double u = wrapInto(t, times.back());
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

namespace {

/// Rest arc length to each joint over the chain's length: where each joint lies along it, 0 → 1.
std::vector<double> fractions(std::span<const Vec3> joints) {
  std::vector<double> f(joints.size(), 0.0);
  for (std::size_t k = 1; k < joints.size(); ++k) f[k] = f[k - 1] + (joints[k] - joints[k - 1]).norm();
  const double length = f.back();
  for (double& x : f) x = length > 0.0 ? x / length : 0.0;
  return f;
}

class ClipLayer final : public MotionLayer {
 public:
  ClipLayer(std::shared_ptr<const Keyframes> clip, double start, Turn turn)
      : clip_(std::move(clip)), start_(start), turn_(std::move(turn)) {}
  std::unique_ptr<MotionLayer> clone() const override { return std::make_unique<ClipLayer>(*this); }
  LayerKind kind() const override { return LayerKind::Clip; }
  Stage stage() const override { return Stage::Base; }
  int slot() const override { return 0; }  // under a drawn motion

  void apply(const Part& part, double t, ChainPose& pose) const override {
    sample(part, t, pose.positions, pose.rotations, true);
    pose.stretch = clip_->stretchAt(clipTime(t));
  }
  bool takesSecondary() const override { return false; }

  double start() const override { return start_; }
  double madePeriod() const override { return clip_->duration(); }
  double playedPeriod() const override { return clip_->duration() / rate_; }
  void setRate(double rate) override { rate_ = rate > 0.0 ? rate : 1.0; }
  std::unique_ptr<MotionLayer> startingAt(double t) const override {
    if (!std::isfinite(t)) throw Error("the start time is not a finite number");
    return std::make_unique<ClipLayer>(clip_, t, turn_);
  }

  Turn turn() const override { return turn_; }
  std::unique_ptr<MotionLayer> turned(const Turn& turn) const override {
    if (!std::isfinite(turn.angle)) throw Error("the turn is not a finite angle");
    return std::make_unique<ClipLayer>(clip_, start_, turn);
  }
  /// The tip where the clip bends it furthest from rest (mirrored, not turned).
  Vec3 reach(const Part& part) const override { return tipAt(part, farthestKey(part, restTip(part))); }
  /// From where the tip is furthest from its reach to its reach.
  Vec3 heading(const Part& part) const override {
    const Vec3 reached = reach(part);
    return reached - tipAt(part, farthestKey(part, reached));
  }

  /// The clip resampled on the other chain: each of its joints turns as the joint at the same
  /// fraction of this chain did (slerped between the two around it), the root's shift scaled.
  std::unique_ptr<MotionLayer> carriedTo(const Part& from, const Part& to) const override {
    const std::vector<double> a = fractions(from.restJoints), b = fractions(to.restJoints);
    const double scale = to.chainLength() / from.chainLength();
    auto k = std::make_shared<Keyframes>(*clip_);
    const std::size_t n = from.restJoints.size(), m = to.restJoints.size();
    k->joints = static_cast<int>(m);
    k->rotations.assign(clip_->times.size() * m, Quat::Identity());
    for (std::size_t key = 0; key < clip_->times.size(); ++key) {
      for (std::size_t j = 0; j < m; ++j) {
        const auto above = static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), b[j]) - a.begin());
        const std::size_t hi = std::min(above, n - 1), lo = hi > 0 ? hi - 1 : 0;
        const double w = a[hi] > a[lo] ? std::clamp((b[j] - a[lo]) / (a[hi] - a[lo]), 0.0, 1.0) : 0.0;
        k->rotations[key * m + j] = clip_->rotations[key * n + lo].slerp(w, clip_->rotations[key * n + hi]);
      }
      k->shifts[key] *= scale;
    }
    return std::make_unique<ClipLayer>(std::move(k), start_, turn_);
  }

  /// Each joint still on the chain keeps its turns; joints new to it (a merged detail's) follow
  /// the last of them rigidly.
  std::unique_ptr<MotionLayer> remapped(const ChainMap& map) const override {
    (void)remappedJoint(map, 0);  // the same root, the same frame
    const std::size_t n = map.from.restJoints.size(), m = map.to.restJoints.size();
    std::vector<int> source(m, -1);
    for (std::size_t k = 0; k < n; ++k)
      if (map.joints[k] >= 0 && map.joints[k] < static_cast<int>(m))
        source[map.joints[k]] = static_cast<int>(k);
    for (std::size_t j = 1; j < m; ++j)
      if (source[j] < 0) source[j] = source[j - 1];
    auto k = std::make_shared<Keyframes>(*clip_);
    k->joints = static_cast<int>(m);
    k->rotations.assign(clip_->times.size() * m, Quat::Identity());
    for (std::size_t key = 0; key < clip_->times.size(); ++key)
      for (std::size_t j = 0; j < m; ++j)
        k->rotations[key * m + j] = clip_->rotations[key * n + static_cast<std::size_t>(source[j])];
    return std::make_unique<ClipLayer>(std::move(k), start_, turn_);
  }

  void validate(const Part& part) const override {
    clip_->validate();
    if (clip_->joints != part.jointCount())
      throw Error(message("keyframes for ", clip_->joints, " joints on a chain of ", part.jointCount()));
    if (!std::isfinite(start_)) throw Error("the clip's start time is not finite");
  }

  LayerInfo info() const override {
    LayerInfo info;
    info.kind = "clip";
    info.name = "the imported clip";
    info.start = start_;
    info.cycle = playedPeriod();
    info.made = clip_->duration();
    info.summary = message("Imported clip: ", clip_->times.size(), " keys over ", clip_->duration(), " s");
    info.values = {{"keys", static_cast<double>(clip_->times.size())},
                   {"orientation_deg", turn_.angle * 180.0 / M_PI}};
    return info;
  }

  bool stretches(const Part& part) const override { return !part.rigid && !clip_->stretches.empty(); }

  void keyTimes(double length, std::vector<double>& out) const override {
    constexpr std::size_t kMostSamples = 200000;
    const double span = playedPeriod();
    if (!(span > 0.0)) return;
    for (double cycle = start_ - span * std::ceil(start_ / span); cycle < length - 1e-9; cycle += span) {
      for (const double k : clip_->times) {
        const double at = cycle + k / rate_;
        if (at >= 0.0 && at <= length && out.size() < kMostSamples) out.push_back(at);
      }
      if (out.size() >= kMostSamples) return;
    }
  }

  const std::shared_ptr<const Keyframes>& clip() const { return clip_; }

 private:
  double clipTime(double t) const { return (t - start_) * rate_; }

  /// The chain at scene time t, with the turn (its mirror only when `angle` is false).
  void sample(const Part& part, double t, std::span<Vec3> positions, std::span<Quat> rotations,
              bool angle) const {
    clip_->sample(clipTime(t), part.restJoints, positions, rotations);
    if (!turn_.mirror && (!angle || turn_.angle == 0.0)) return;
    const Vec3 shift = positions[0] - part.restJoints[0];
    const Quat about = angle ? Quat(Eigen::AngleAxisd(turn_.angle, Vec3::UnitY())) : Quat::Identity();
    const Vec3 n = turn_.mirror ? Vec3(turn_.mirror->head<3>()) : Vec3::Zero();
    auto reflect = [&n](const Vec3& v) { return Vec3(v - 2.0 * n.dot(v) * n); };
    for (auto& q : rotations) {
      // A reflected turn: the other way round the reflected axis, (w, v) ↦ (w, −S v).
      if (turn_.mirror) {
        const Vec3 axis = -reflect(q.vec());
        q = Quat(q.w(), axis.x(), axis.y(), axis.z());
      }
      q = about * q * about.conjugate();
    }
    chainFromRotations(part.restJoints, rotations, positions);
    const Vec3 moved = about * (turn_.mirror ? reflect(shift) : shift);
    for (auto& p : positions) p += moved;
  }

  Vec3 restTip(const Part& part) const { return part.restJoints.back(); }
  Vec3 tipAt(const Part& part, double clipTime) const {
    thread_local std::vector<Vec3> positions;
    thread_local std::vector<Quat> rotations;
    positions.resize(part.restJoints.size());
    rotations.resize(part.restJoints.size());
    sample(part, start_ + clipTime / rate_, positions, rotations, false);
    return positions.back();
  }
  /// The clip time of the key whose tip lies furthest from `from`.
  double farthestKey(const Part& part, const Vec3& from) const {
    double best = -1.0, at = 0.0;
    for (const double k : clip_->times) {
      const double d = (tipAt(part, k) - from).squaredNorm();
      if (d > best) best = d, at = k;
    }
    return at;
  }

  std::shared_ptr<const Keyframes> clip_;
  double start_ = 0.0;
  Turn turn_;
  double rate_ = 1.0;  ///< derived: the scene loop's rate
};

}  // namespace

std::unique_ptr<MotionLayer> clipLayer(std::shared_ptr<const Keyframes> clip, double start, Turn turn) {
  return std::make_unique<ClipLayer>(std::move(clip), start, std::move(turn));
}

std::shared_ptr<const Keyframes> clipOf(const MotionLayer& layer) {
  const auto* c = dynamic_cast<const ClipLayer*>(&layer);
  return c ? c->clip() : nullptr;
}

const MotionLayer* clipLayerOf(const Part& part) {
  return part.layers.find(Stage::Base, 0);
}

std::shared_ptr<const Keyframes> clipOf(const Part& part) {
  const MotionLayer* layer = clipLayerOf(part);
  return layer ? clipOf(*layer) : nullptr;
}

}  // namespace polyp::anim
