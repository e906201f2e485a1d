#include "polyp/anim/cycles.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "polyp/anim/message.h"

namespace polyp::anim {

namespace {

double median(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  if (values.size() % 2 == 1) return *middle;
  return 0.5 * (*middle + *std::max_element(values.begin(), middle));
}

/// Point at fractional index f of a polyline (linear between samples).
Vec3 at(std::span<const Vec3> points, double f) {
  const double clamped = std::clamp(f, 0.0, static_cast<double>(points.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(clamped), points.size() - 2);
  const double u = clamped - static_cast<double>(i);
  return (1.0 - u) * points[i] + u * points[i + 1];
}

constexpr int kMatchSamples = 48;  // points per curve when curves are matched

/// The median curve (coordinate-wise, at equal fractions of each curve's duration) and the
/// median duration, in samples, of the curves [from, to] of a stroke.
struct MedianCurve {
  std::vector<Vec3> shape;  ///< kMatchSamples + 1 points, start to end
  double samples = 0.0;
};

MedianCurve medianCurve(std::span<const Vec3> points, const std::vector<std::pair<double, double>>& curves) {
  MedianCurve m;
  m.shape.resize(kMatchSamples + 1);
  std::vector<double> xs(curves.size()), ys(curves.size()), zs(curves.size()), lengths;
  for (const auto& [from, to] : curves) lengths.push_back(to - from);
  for (int s = 0; s <= kMatchSamples; ++s) {
    const double u = static_cast<double>(s) / kMatchSamples;
    for (std::size_t c = 0; c < curves.size(); ++c) {
      const Vec3 p = at(points, curves[c].first + u * (curves[c].second - curves[c].first));
      xs[c] = p.x();
      ys[c] = p.y();
      zs[c] = p.z();
    }
    m.shape[s] = Vec3(median(xs), median(ys), median(zs));
  }
  m.samples = median(lengths);
  return m;
}

Vec3 shapeAt(const std::vector<Vec3>& shape, double u) {
  return at(shape, u * (shape.size() - 1));
}

/// A cycle smoothed by a centred moving average that wraps around (drawn cycles are smooth;
/// what is left of the pointer noise after the median is not).
std::vector<Vec3> smoothCycle(const std::vector<Vec3>& cycle, int halfWidth) {
  const int n = static_cast<int>(cycle.size());
  if (n < 2 * halfWidth + 1) return cycle;
  std::vector<Vec3> out(cycle.size(), Vec3::Zero());
  for (int i = 0; i < n; ++i) {
    for (int k = -halfWidth; k <= halfWidth; ++k) out[i] += cycle[static_cast<std::size_t>((i + k + n) % n)];
    out[i] /= 2 * halfWidth + 1;
  }
  return out;
}

constexpr int kCycleSmoothing = 3;  // ± samples (± 48 ms)

/// Swing angles with a running median over 7 samples: a stray pointer sample is no turn.
std::vector<double> robustSwing(std::span<const Vec3> points) {
  const std::vector<double> raw = swingAngles(points);
  std::vector<double> out(raw.size());
  const int n = static_cast<int>(raw.size());
  for (int i = 0; i < n; ++i) {
    const int h = std::min({3, i, n - 1 - i});
    out[i] = median(std::vector<double>(raw.begin() + (i - h), raw.begin() + (i + h + 1)));
  }
  return out;
}

}  // namespace

std::vector<double> refinedTurns(std::span<const Vec3> points) {
  const std::vector<double> robust = robustSwing(points);
  const std::vector<int> turns = turningPoints(robust);
  // Each turn to a fraction of a sample: the vertex of the parabola through the swing angles
  // around it (so curves of few samples still match point for point).
  std::vector<double> raw(robust.size());  // the robust angles, smoothed again so peaks are round
  for (int i = 0, n = static_cast<int>(robust.size()); i < n; ++i) {
    const int h = std::min({2, i, n - 1 - i});
    for (int k = i - h; k <= i + h; ++k) raw[i] += robust[k];
    raw[i] /= 2 * h + 1;
  }
  std::vector<double> at;
  for (std::size_t j = 0; j < turns.size(); ++j) {
    // The running median flattens peaks: find the raw extreme near the turn first.
    int i = turns[j];
    const double neighbour =
        j + 1 < turns.size() ? raw[turns[j + 1]] : (j > 0 ? raw[turns[j - 1]] : raw.front());
    const bool maximum = neighbour < raw[i];
    for (int k = std::max(1, turns[j] - 3); k <= std::min(static_cast<int>(raw.size()) - 2, turns[j] + 3);
         ++k) {
      if (maximum ? raw[k] > raw[i] : raw[k] < raw[i]) i = k;
    }
    double shift = 0.0;
    if (i > 0 && i + 1 < static_cast<int>(raw.size())) {
      const double curvature = raw[i - 1] - 2.0 * raw[i] + raw[i + 1];
      if (std::abs(curvature) > 1e-12)
        shift = std::clamp(0.5 * (raw[i - 1] - raw[i + 1]) / curvature, -0.5, 0.5);
    }
    at.push_back(i + shift);
  }
  return at;
}

namespace {

/// Forward and backward median curves of a back-and-forth stroke, the first being the direction
/// of its first whole curve. Throws Error when it does not turn often enough.
std::pair<MedianCurve, MedianCurve> forwardAndBack(std::span<const Vec3> points) {
  const std::vector<double> at = refinedTurns(points);
  if (at.empty()) {
    throw Error("cannot extract a cycle: the stroke never turns back; draw it back and forth");
  }
  std::vector<std::pair<double, double>> first, second;
  if (at.size() == 1) {
    // One turn: the way there and the way back, as drawn.
    first.emplace_back(0.0, at[0]);
    second.emplace_back(at[0], static_cast<double>(points.size() - 1));
  }
  for (std::size_t j = 0; j + 1 < at.size(); ++j) {
    (j % 2 == 0 ? first : second).emplace_back(at[j], at[j + 1]);
  }
  MedianCurve a = medianCurve(points, first);
  // A single whole curve: its way back is the same path reversed (report §3.2.1's mirror).
  MedianCurve b = second.empty() ? MedianCurve{{a.shape.rbegin(), a.shape.rend()}, a.samples}
                                 : medianCurve(points, second);
  return {std::move(a), std::move(b)};
}

double extent(std::span<const Vec3> points) {
  Vec3 lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

}  // namespace

std::vector<double> swingAngles(std::span<const Vec3> points) {
  std::vector<Vec3> directions;
  Vec3 mean = Vec3::Zero();
  for (const auto& p : points) {
    const double n = p.norm();
    directions.push_back(n > 0.0 ? Vec3(p / n) : (directions.empty() ? Vec3::UnitY() : directions.back()));
    mean += directions.back();
  }
  mean = mean.norm() > 0.0 ? Vec3(mean.normalized()) : Vec3::UnitY();
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const auto& d : directions) {
    const Vec3 e = d - d.dot(mean) * mean;
    spread += e * e.transpose();
  }
  Vec3 side = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvectors().col(2);
  side = (side - side.dot(mean) * mean);
  side = side.norm() > 1e-12 ? Vec3(side.normalized()) : mean.unitOrthogonal();
  std::vector<double> angles;
  angles.reserve(directions.size());
  for (const auto& d : directions) angles.push_back(std::atan2(d.dot(side), d.dot(mean)));
  return angles;
}

std::vector<int> turningPoints(std::span<const double> angles, double hysteresis) {
  std::vector<int> turns;
  if (angles.size() < 3) return turns;
  const auto [lo, hi] = std::minmax_element(angles.begin(), angles.end());
  const double threshold = hysteresis * (*hi - *lo);
  if (threshold <= 0.0) return turns;
  int direction = 0, candidate = 0;
  for (int i = 1; i < static_cast<int>(angles.size()); ++i) {
    const double a = angles[i];
    if (direction == 0) {
      if (std::abs(a - angles[0]) > threshold) {
        direction = a > angles[0] ? 1 : -1;
        candidate = i;
      }
    } else if ((a - angles[candidate]) * direction > 0.0) {
      candidate = i;  // still going the same way: a new extreme
    } else if ((angles[candidate] - a) * direction > threshold) {
      turns.push_back(candidate);  // came back far enough: that extreme was a turn
      direction = -direction;
      candidate = i;
    }
  }
  return turns;
}

std::vector<Vec3> extractPingPongCycle(std::span<const Vec3> points, double) {
  auto [there, back] = forwardAndBack(points);
  // Close the seams: both curves meet at the mean of their ends, the offset fading along each.
  const Vec3 far = 0.5 * (there.shape.back() + back.shape.front());
  const Vec3 near = 0.5 * (back.shape.back() + there.shape.front());
  std::vector<Vec3> cycle;
  auto append = [&](const MedianCurve& c, const Vec3& start, const Vec3& end) {
    const int n = std::max(1, static_cast<int>(std::lround(c.samples)));
    const Vec3 startShift = start - c.shape.front(), endShift = end - c.shape.back();
    for (int k = 0; k < n; ++k) {
      const double u = static_cast<double>(k) / n;
      cycle.push_back(shapeAt(c.shape, u) + (1.0 - u) * startShift + u * endShift);
    }
  };
  append(there, near, far);
  append(back, far, near);
  return smoothCycle(cycle, kCycleSmoothing);
}

int repetitionPeriod(std::span<const Vec3> points) {
  const int n = static_cast<int>(points.size());
  if (n < 8) return 0;
  std::vector<double> difference(static_cast<std::size_t>(n / 2 + 1), 0.0);
  for (int lag = 1; lag <= n / 2; ++lag) {
    double sum = 0.0;
    for (int i = 0; i + lag < n; ++i) sum += (points[i + lag] - points[i]).squaredNorm();
    difference[lag] = sum / (n - lag);
  }
  const double peak = *std::max_element(difference.begin(), difference.end());
  if (peak <= 0.0) return 0;
  // First rise above half the peak, then the bottom of the first dip below a quarter of it.
  int lag = 1;
  while (lag <= n / 2 && difference[lag] < 0.5 * peak) ++lag;
  while (lag <= n / 2 && difference[lag] >= 0.25 * peak) ++lag;
  if (lag > n / 2) return 0;
  while (lag < n / 2 && difference[lag + 1] < difference[lag]) ++lag;
  return lag;
}

std::vector<Vec3> extractClosedCycle(std::span<const Vec3> points) {
  const int period = repetitionPeriod(points);
  if (period == 0) return smoothCycle({points.begin(), points.end()}, kCycleSmoothing);  // one loop: as drawn
  const int n = static_cast<int>(points.size());
  // Repetitions drift (tempo changes): find each one's start where it best matches the first.
  auto mismatch = [&](int start) {
    double sum = 0.0;
    for (int j = 0; j < period; ++j) sum += (points[start + j] - points[j]).squaredNorm();
    return sum;
  };
  std::vector<int> starts{0};
  const int slack = std::max(1, period / 5);
  while (true) {
    const int guess = starts.back() + period;
    int best = -1;
    double bestMismatch = INFINITY;
    for (int s = std::max(starts.back() + 1, guess - slack); s <= guess + slack && s + period <= n; ++s) {
      const double m = mismatch(s);
      if (m < bestMismatch) {
        bestMismatch = m;
        best = s;
      }
    }
    if (best < 0) break;
    starts.push_back(best);
  }
  // Each repetition, start to next start (the last one a period long), at equal fractions.
  std::vector<double> lengths;
  for (std::size_t r = 0; r + 1 < starts.size(); ++r) lengths.push_back(starts[r + 1] - starts[r]);
  if (lengths.empty()) lengths.push_back(period);
  const int samples = std::max(2, static_cast<int>(std::lround(median(lengths))));
  std::vector<Vec3> cycle(static_cast<std::size_t>(samples));
  std::vector<double> xs(starts.size()), ys(starts.size()), zs(starts.size());
  for (int phase = 0; phase < samples; ++phase) {
    const double u = static_cast<double>(phase) / samples;
    for (std::size_t r = 0; r < starts.size(); ++r) {
      const double length = r + 1 < starts.size() ? starts[r + 1] - starts[r] : samples;
      const Vec3 p = at(points, starts[r] + u * length);
      xs[r] = p.x();
      ys[r] = p.y();
      zs[r] = p.z();
    }
    cycle[phase] = Vec3(median(xs), median(ys), median(zs));
  }
  return smoothCycle(cycle, kCycleSmoothing);
}

bool isLoopingStroke(std::span<const Vec3> points) {
  if (turningPoints(robustSwing(points)).size() < 3) return false;
  const auto [there, back] = forwardAndBack(points);
  double apart = 0.0;
  for (int s = 0; s <= kMatchSamples; ++s) {
    apart += (there.shape[s] - back.shape[kMatchSamples - s]).norm();
  }
  return apart / (kMatchSamples + 1) > 0.15 * extent(points);
}

int approachEnd(std::span<const Vec3> points, double step) {
  const int n = static_cast<int>(points.size());
  if (n < 3) return 0;
  std::vector<double> speeds;
  for (int i = 0; i + 1 < n; ++i) speeds.push_back((points[i + 1] - points[i]).norm() / step);
  const double typical = median(speeds);
  const int still = std::max(2, static_cast<int>(std::lround(kPauseSeconds / step)));
  const std::vector<int> turns = turningPoints(robustSwing(points));
  const int reversal = turns.empty() ? -1 : turns.front();
  // A pause after some motion, before the last 40% of the stroke.
  bool moved = false;
  for (int i = 0, run = 0; i + 1 < n && i < 0.6 * n; ++i) {
    const bool slow = speeds[static_cast<std::size_t>(i)] < kPauseSpeedFraction * typical;
    moved = moved || !slow;
    run = slow && moved ? run + 1 : 0;
    if (run >= still) {
      const int pauseStart = i - run + 1;
      int end = i;
      while (end + 1 < n - 1 && speeds[static_cast<std::size_t>(end + 1)] < kPauseSpeedFraction * typical)
        ++end;
      // A pause that begins before (or right at) the first turn marks the start: the motion
      // starts from its last still sample.
      if (reversal < 0 || pauseStart <= reversal + still) return end + 1;
      break;
    }
  }
  return std::max(reversal, 0);
}

}  // namespace polyp::anim
