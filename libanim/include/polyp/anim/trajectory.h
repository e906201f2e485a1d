#pragma once
/// Stroke → trajectory (report §3.2.1): smoothing, fixed-step resampling, closed loop or
/// mirrored back-and-forth cycle.

#include <span>
#include <vector>

#include "polyp/anim/stroke.h"

namespace polyp::anim {

/// How a drawn stroke becomes a cycle.
enum class LoopMode {
  Auto,      ///< closed when the stroke ends near its start, otherwise ping-pong
  Closed,    ///< play as drawn, the end blended into the start (closeSeam)
  PingPong,  ///< play forward, then mirrored backward (report §3.2.1)
};

/// Whether several drawn repetitions are turned into one averaged cycle (report §3.2.2).
enum class CycleMode {
  None,     ///< the stroke is one cycle (closed or mirrored)
  Extract,  ///< average its repetitions: back-and-forth curves, or loops for closed strokes
};

/// How a stroke is smoothed before it is resampled.
enum class StrokeFilter {
  Centred,    ///< a centred moving average, the ends kept (smoothing = its half-width)
  Prototype,  ///< the report's prototype's: each sample averaged with the one before, the last
              ///< sample replaced by the one before it (so a stroke ends a sample early), then
              ///< resampled at the multiples of 16 ms of the stroke's clock (its animation clock's)
};

/// The processing choices stored with every motion, so a trajectory can always be re-derived.
struct StrokeProcessing {
  int smoothing = 1;  ///< moving-average half-width, in samples, on positions and times
  StrokeFilter filter = StrokeFilter::Centred;
  LoopMode loop = LoopMode::Auto;  ///< with Extract, chooses back-and-forth or loop averaging
  bool cleanPath = false;          ///< drop the approach before the real motion (cycles.h)
  CycleMode cycles = CycleMode::None;
  double speed = 1.0;  ///< retiming: 2 plays twice as fast as drawn
  /// Auto loop: closed when |end - start| < closeFraction * (largest distance from the start).
  double closeFraction = 0.15;
  bool operator==(const StrokeProcessing&) const = default;
};

/// A fix drawn over an existing motion (issue: "fixing a stroke is a gesture, not a redo").
/// Edits are kept with the motion and applied in order to the drawn sequence before it becomes
/// a cycle, so the trajectory can always be re-derived.
struct StrokeEdit {
  enum class Kind {
    Redraw,    ///< the new samples replace the drawn sequence from `from` on, for their duration
    Continue,  ///< the new samples are appended after the end of the drawn sequence
  };
  Kind kind = Kind::Continue;
  Stroke stroke;      ///< as drawn, part rest frame, on its own clock
  double from = 0.0;  ///< Redraw: time (s) in the drawn sequence where the replacement starts
  bool operator==(const StrokeEdit&) const = default;
};

/// One cycle sampled at a fixed step; the cycle wraps from the last point to the first in one step.
struct Trajectory {
  static constexpr double kStep = 0.016;  ///< seconds (report §3.2.1: 16 ms)

  std::vector<Vec3> points;  ///< part rest frame
  bool closed = false;       ///< true: played as drawn; false: built by mirroring

  double period() const { return static_cast<double>(points.size()) * kStep; }
  /// Position at cycle time tau (any real: wrapped into [0, period)), linear between samples.
  Vec3 sample(double tau) const;
};

/// Centred moving average of positions and times, endpoints kept (report §3.2.1 "filtering").
Stroke smoothStroke(const Stroke& stroke, int halfWidth);

/// The prototype's filter (StrokeFilter::Prototype) on positions and times: s'_0 = s_0,
/// s'_i = (s_{i−1} + s_i) / 2, and s'_{n−1} = s_{n−2}.
Stroke prototypeFilter(const Stroke& stroke);

/// Samples the stroke at t0, t0 + step, … (linear in time), up to its last time.
/// @return #K points, K = floor(duration / step) + 1
std::vector<Vec3> resampleStroke(const Stroke& stroke, double step);

/// Whether an Auto loop would close this resampled stroke (its end returns near its start).
bool isClosedStroke(std::span<const Vec3> points, double closeFraction);

/// The whole pipeline: validate, smooth, resample (every kStep × speed of drawing time, played
/// every kStep), drop the approach, extract a cycle or close/mirror the stroke. Throws Error.
Trajectory makeTrajectory(const Stroke& stroke, const StrokeProcessing& processing,
                          std::span<const StrokeEdit> edits = {});

/// Blends the end of a closed cycle into its start: the wrap from the last sample to the first
/// steps like the samples around it, the excess spread over a few samples on both sides of the
/// seam (at least kEditSeamSamples, more for a wide gap, at most a quarter of the cycle each).
void closeSeam(std::vector<Vec3>& points);

/// The drawn sequence with one edit applied, seams blended over kEditSeamSamples on each side.
/// Throws Error on a degenerate edit stroke or a window outside the sequence.
void applyEdit(std::vector<Vec3>& points, const StrokeEdit& edit, double step);

constexpr int kEditSeamSamples = 3;

}  // namespace polyp::anim
