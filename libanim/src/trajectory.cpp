#include "polyp/anim/trajectory.h"

#include <algorithm>
#include <cmath>

#include "polyp/anim/cycles.h"
#include "polyp/anim/message.h"

namespace polyp::anim {

namespace {

/// x wrapped into [0, period).
double wrap(double x, double period) {
  double r = std::fmod(x, period);
  if (r < 0.0) r += period;
  return r >= period ? 0.0 : r;
}

}  // namespace

Vec3 Trajectory::sample(double tau) const {
  if (points.empty()) return Vec3::Zero();
  const std::size_t n = points.size();
  const double u = wrap(tau, period()) / kStep;
  const auto i = std::min(static_cast<std::size_t>(u), n - 1);
  const double f = u - static_cast<double>(i);
  return (1.0 - f) * points[i] + f * points[(i + 1) % n];
}

Stroke smoothStroke(const Stroke& stroke, int halfWidth) {
  const auto& in = stroke.samples;
  const int n = static_cast<int>(in.size());
  Stroke out = stroke;
  for (int i = 1; i + 1 < n; ++i) {
    // A symmetric window keeps the average unbiased near the ends.
    const int h = std::min({halfWidth, i, n - 1 - i});
    StrokeSample sum{0.0, Vec3::Zero()};
    for (int k = i - h; k <= i + h; ++k) {
      sum.t += in[k].t;
      sum.p += in[k].p;
    }
    out.samples[i] = {sum.t / (2 * h + 1), sum.p / (2 * h + 1)};
  }
  // Averaging windows of different widths can reorder times by rounding; keep them monotonic.
  for (int i = 1; i < n; ++i) {
    out.samples[i].t = std::max(out.samples[i].t, out.samples[i - 1].t);
  }
  return out;
}

Stroke prototypeFilter(const Stroke& stroke) {
  const auto& in = stroke.samples;
  Stroke out = stroke;
  const std::size_t n = in.size();
  for (std::size_t i = 1; i + 1 < n; ++i)
    out.samples[i] = {0.5 * (in[i - 1].t + in[i].t), 0.5 * (in[i - 1].p + in[i].p)};
  if (n >= 2) out.samples[n - 1] = in[n - 2];
  return out;
}

namespace {

/// The stroke at t0, t0 + step, … (count times), linear in time between its samples.
std::vector<Vec3> sampleStroke(const Stroke& stroke, double t0, std::size_t count, double step) {
  const auto& s = stroke.samples;
  std::vector<Vec3> points;
  points.reserve(count);
  std::size_t seg = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double t = t0 + static_cast<double>(k) * step;
    while (seg + 2 < s.size() && s[seg + 1].t <= t) ++seg;
    const double dt = s[seg + 1].t - s[seg].t;
    const double f = dt > 0.0 ? std::clamp((t - s[seg].t) / dt, 0.0, 1.0) : 1.0;
    points.push_back((1.0 - f) * s[seg].p + f * s[seg + 1].p);
  }
  return points;
}

/// The prototype's resampling: at the multiples of the step of the stroke's clock from its first
/// time on, up to its last time rounded to the millisecond.
std::vector<Vec3> resampleOnGrid(const Stroke& stroke, double step) {
  const double first = std::ceil(stroke.samples.front().t / step - 1e-9) * step;
  const double last = std::round(stroke.samples.back().t * 1e3) * 1e-3 + 1e-9;
  if (last < first) throw Error("the stroke is too short to make a motion once filtered");
  return sampleStroke(stroke, first, static_cast<std::size_t>(std::floor((last - first) / step)) + 1, step);
}

}  // namespace

std::vector<Vec3> resampleStroke(const Stroke& stroke, double step) {
  const auto& s = stroke.samples;
  const double t0 = s.front().t;
  return sampleStroke(stroke, t0, static_cast<std::size_t>(std::floor((s.back().t - t0) / step)) + 1, step);
}

bool isClosedStroke(std::span<const Vec3> points, double closeFraction) {
  double extent = 0.0;
  for (const auto& p : points) extent = std::max(extent, (p - points.front()).norm());
  return extent > 0.0 && (points.back() - points.front()).norm() < closeFraction * extent;
}

void closeSeam(std::vector<Vec3>& points) {
  const std::size_t n = points.size();
  if (n < 4) return;
  std::vector<double> steps(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) steps[k] = (points[k + 1] - points[k]).norm();
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const double median = steps[steps.size() / 2];
  // The wrap should step like its neighbours do; what it steps beyond that is spread over both
  // sides of the seam, over enough samples that each step grows by at most 0.2 of the median.
  const Vec3 wrap = points.front() - points.back();
  const Vec3 expected = 0.5 * ((points[1] - points[0]) + (points[n - 1] - points[n - 2]));
  const Vec3 excess = wrap - expected;
  if (excess.norm() == 0.0) return;
  const double needed = median > 0.0 ? std::ceil(excess.norm() / (0.4 * median)) : 1.0;
  const auto width = static_cast<std::size_t>(
      std::clamp(needed, static_cast<double>(std::min<std::size_t>(kEditSeamSamples, n / 4)),
                 std::max(1.0, std::floor(static_cast<double>(n) / 4.0))));
  for (std::size_t j = 0; j < width; ++j) {
    const double weight = 1.0 - static_cast<double>(j) / static_cast<double>(width);
    points[j] -= 0.5 * weight * excess;
    points[n - 1 - j] += 0.5 * weight * excess;
  }
}

void applyEdit(std::vector<Vec3>& points, const StrokeEdit& edit, double step) {
  validateStroke(edit.stroke);
  std::vector<Vec3> added = resampleStroke(smoothStroke(edit.stroke, 1), step);
  const int seam = kEditSeamSamples;
  if (edit.kind == StrokeEdit::Kind::Continue) {
    // Start where the motion ended: the offset fades out over the first samples of the addition.
    const Vec3 offset = points.back() - added.front();
    for (int k = 0; k < static_cast<int>(added.size()); ++k) {
      added[k] += offset * std::max(0.0, 1.0 - static_cast<double>(k) / seam);
    }
    points.insert(points.end(), added.begin() + 1, added.end());
    return;
  }
  const double length = static_cast<double>(points.size() - 1) * step;
  if (!(edit.from >= 0.0 && edit.from < length)) {
    throw Error(message("redraw starts at ", edit.from, " s, outside the motion (0 to ", length, " s)"));
  }
  const auto first = static_cast<std::size_t>(std::lround(edit.from / step));
  const std::size_t count = added.size(), resume = first + count;  // old samples come back at resume
  // Blend into the old samples at both seams so the replacement joins without a jump.
  const Vec3 startOffset = points[first] - added.front();
  const Vec3 endOffset = resume < points.size() ? Vec3(points[resume] - added.back()) : Vec3::Zero();
  for (std::size_t k = 0; k < count; ++k) {
    const double in = std::max(0.0, 1.0 - static_cast<double>(k) / seam);
    const double out = std::max(0.0, 1.0 - static_cast<double>(count - 1 - k) / seam);
    added[k] += in * startOffset + out * endOffset;
  }
  std::vector<Vec3> edited(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(first));
  edited.insert(edited.end(), added.begin(), added.end());
  if (resume < points.size())
    edited.insert(edited.end(), points.begin() + static_cast<std::ptrdiff_t>(resume), points.end());
  points = std::move(edited);
}

Trajectory makeTrajectory(const Stroke& stroke, const StrokeProcessing& processing,
                          std::span<const StrokeEdit> edits) {
  validateStroke(stroke);
  if (!(processing.speed > 0.0 && processing.speed <= 100.0)) {
    throw Error(message("speed ", processing.speed, " is out of range (0, 100]"));
  }
  const double step = Trajectory::kStep * processing.speed;
  std::vector<Vec3> points =
      processing.filter == StrokeFilter::Prototype
          ? resampleOnGrid(prototypeFilter(stroke), step)
          : resampleStroke(smoothStroke(stroke, std::max(0, processing.smoothing)), step);
  if (points.size() < 2) throw Error("the stroke is too short to make a motion once filtered");
  if (processing.cleanPath) {
    points.erase(points.begin(), points.begin() + approachEnd(points, step));
    if (points.size() < 2) throw Error("nothing is left of the stroke once its approach is removed");
  }
  for (const StrokeEdit& edit : edits) applyEdit(points, edit, step);
  Trajectory trajectory;
  if (processing.cycles == CycleMode::Extract) {
    const bool loops =
        processing.loop == LoopMode::Closed || (processing.loop == LoopMode::Auto && isLoopingStroke(points));
    trajectory.points = loops ? extractClosedCycle(points) : extractPingPongCycle(points, step);
    trajectory.closed = true;  // an extracted cycle comes back to its start by itself
    return trajectory;
  }
  trajectory.closed = processing.loop == LoopMode::Closed ||
                      (processing.loop == LoopMode::Auto && isClosedStroke(points, processing.closeFraction));
  if (trajectory.closed) {
    closeSeam(points);  // a loop drawn by hand never ends exactly where it began
  } else {
    // report §3.2.1: duplicate and mirror, so the cycle has no jump when it starts again.
    for (std::size_t i = points.size() - 1; i-- > 1;) points.push_back(points[i]);
  }
  trajectory.points = std::move(points);
  return trajectory;
}

}  // namespace polyp::anim
