#pragma once
// Lasso selection (issue 5): a part is selected when most of its projected skeleton lies inside
// the drawn loop.

#include <QPointF>
#include <QPolygonF>
#include <vector>

namespace polyp::app {

/// A part is lassoed when at least this fraction of its projected skeleton's length (its bones,
/// root to tip, as seen on screen) lies inside the loop.
constexpr double kLassoFraction = 0.5;

/// Fraction of a screen polyline's length inside a closed loop (odd-even rule), each segment
/// sampled at 16 points. A single point counts as inside or not; an empty polyline gives 0.
double fractionInside(const std::vector<QPointF>& polyline, const QPolygonF& loop);

}  // namespace polyp::app
