#include "selection.h"

#include <cmath>

namespace polyp::app {

double fractionInside(const std::vector<QPointF>& polyline, const QPolygonF& loop) {
  if (polyline.empty() || loop.size() < 3) return 0.0;
  if (polyline.size() == 1) return loop.containsPoint(polyline[0], Qt::OddEvenFill) ? 1.0 : 0.0;
  constexpr int kSamples = 16;
  double total = 0.0, inside = 0.0;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const QPointF a = polyline[i], b = polyline[i + 1];
    const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
    int in = 0;
    for (int k = 0; k < kSamples; ++k) {
      in += loop.containsPoint(a + (b - a) * ((k + 0.5) / kSamples), Qt::OddEvenFill) ? 1 : 0;
    }
    total += length;
    inside += length * in / kSamples;
  }
  return total > 0.0 ? inside / total : (loop.containsPoint(polyline[0], Qt::OddEvenFill) ? 1.0 : 0.0);
}

}  // namespace polyp::app
