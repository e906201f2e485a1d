#pragma once
/// Understanding drawn strokes (report §3.2.2, with the improvements its §5 asks for): the
/// extremes of a back-and-forth motion, one clean cycle from several messy ones, the approach
/// before the real motion, and closed loops (circles, figure-eights).

#include <span>
#include <vector>

#include "polyp/anim/types.h"

namespace polyp::anim {

/// Swing angle of each point around the part's root (the origin of the part frame): the signed
/// angle from the mean direction, in the plane of the largest swing (radians).
std::vector<double> swingAngles(std::span<const Vec3> points);

/// Indices where the swing turns (alternating maxima and minima), ignoring wiggles smaller than
/// `hysteresis` × the whole angle range. The first and last samples are not included.
std::vector<int> turningPoints(std::span<const double> angles, double hysteresis = 0.2);

/// The turning points to a fraction of a sample: a running median ignores stray samples, then
/// the vertex of a parabola through the smoothed swing around each turn.
std::vector<double> refinedTurns(std::span<const Vec3> points);

/// One cycle from a stroke of several back-and-forth repetitions, sampled every `step`:
/// the stroke is split at its turning points into forward and backward curves, each curve is
/// matched point by point at equal fractions of its duration, and positions and durations are
/// averaged with the median (robust to outliers; no cluster is ever a singleton). The result
/// goes forward then back and closes on itself. Throws Error with fewer than two turns.
std::vector<Vec3> extractPingPongCycle(std::span<const Vec3> points, double step);

/// The period, in samples, of a closed repeated motion (circles, figure-eights): the first
/// deep minimum of the stroke's self-difference over lags. 0 when it does not repeat.
int repetitionPeriod(std::span<const Vec3> points);

/// One cycle from several repetitions of a closed loop: cut at the period, median of the
/// periods phase by phase. A stroke that does not repeat is one loop, kept as drawn.
std::vector<Vec3> extractClosedCycle(std::span<const Vec3> points);

/// Whether a repeated stroke goes round a loop (true) rather than back and forth on one path:
/// its forward and backward halves differ by more than 15% of the stroke's size.
bool isLoopingStroke(std::span<const Vec3> points);

/// How the approach before the real motion is found (report §3.2.2, "clean path"): the pointer
/// is still — moving under kPauseSpeedFraction of the stroke's median speed — for at least
/// kPauseSeconds, or, without such a pause, the first turning point.
constexpr double kPauseSeconds = 0.12;
constexpr double kPauseSpeedFraction = 0.1;

/// Index of the first sample of the real motion in a resampled stroke (step seconds apart).
int approachEnd(std::span<const Vec3> points, double step);

}  // namespace polyp::anim
