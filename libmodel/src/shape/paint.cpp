#include "polyp/model/shape/paint.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "polyp/anim/message.h"

namespace polyp::model {

using anim::Error;
using anim::Vec3;

// CGAL translation unit (outline_skeleton.cpp): the inner straight skeleton of a simple polygon as
// segments (2D points, distances to the outline).
struct OutlineEdge {
  Eigen::Vector2d a, b;
  double ra, rb;
};
std::vector<OutlineEdge> outlineSkeleton(const std::vector<Eigen::Vector2d>& polygon);

namespace {
/// Painted coordinates, widths and view origins beyond this (scene units; a creature is about 100)
/// are a damaged file, not a drawing: at 1e19 a step of the path resampling no longer moves.
constexpr double kMaxCoordinate = 1e6;
/// The most samples the resampled path of one brush stroke may have (a quarter width apart).
constexpr double kMaxPathSamples = 1e5;

/// The brush's smallest diameter along the stroke.
double narrowest(const PaintStroke& s) {
  return s.widths.empty() ? s.width : *std::min_element(s.widths.begin(), s.widths.end());
}

void check(const PaintStroke& s) {
  if (s.points.empty()) throw Error("a painted stroke needs at least one point");
  for (const auto& p : s.points) {
    if (!p.allFinite()) throw Error("a painted stroke has a NaN or infinite coordinate");
    if (p.cwiseAbs().maxCoeff() > kMaxCoordinate)
      throw Error(anim::message("a painted stroke has a point at (", p.x(), ", ", p.y(), "), beyond ±",
                                kMaxCoordinate, " (the file is damaged?)"));
  }
  if (!s.outline && !(s.width > 0.0 && s.width <= kMaxCoordinate))
    throw Error(anim::message("the brush width must be positive and at most ", kMaxCoordinate, " (it is ",
                              s.width, ")"));
  if (!s.widths.empty() && s.widths.size() != s.points.size())
    throw Error(anim::message("a painted stroke has ", s.points.size(), " points and ", s.widths.size(),
                              " widths: one per point"));
  for (const double w : s.widths) {
    if (!(w > 0.0 && w <= kMaxCoordinate))
      throw Error(anim::message("a width along a painted stroke must be positive and at most ",
                                kMaxCoordinate, " (it is ", w, ")"));
  }
  if (!s.origin.allFinite() || !s.right.allFinite() || !s.up.allFinite() || s.right.norm() < 1e-12 ||
      s.up.norm() < 1e-12 || std::abs(s.right.normalized().dot(s.up.normalized())) > 1e-6) {
    throw Error("the view plane of a painted stroke is not valid (right and up must be perpendicular)");
  }
  if (s.origin.cwiseAbs().maxCoeff() > kMaxCoordinate)
    throw Error(
        anim::message("a painted stroke's view plane is beyond ±", kMaxCoordinate, " from the origin"));
  if (!s.outline) {
    double length = 0.0;
    for (std::size_t k = 1; k < s.points.size(); ++k) length += (s.points[k] - s.points[k - 1]).norm();
    if (length / (0.25 * narrowest(s)) > kMaxPathSamples)
      throw Error(anim::message("a painted stroke is ", length / narrowest(s), " brush widths long; at most ",
                                0.25 * kMaxPathSamples));
  }
}

Vec3 lift(const PaintStroke& s, const Eigen::Vector2d& p) {
  return s.origin + p.x() * s.right.normalized() + p.y() * s.up.normalized();
}
}  // namespace

std::vector<SkeletonCurve> strokeSkeleton(const PaintStroke& stroke) {
  check(stroke);
  std::vector<SkeletonCurve> out;
  if (stroke.outline) {
    if (stroke.points.size() < 3) throw Error("an outline needs at least 3 points");
    const auto edges = outlineSkeleton(stroke.points);
    double length = 0.0, deepest = 0.0;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& e : edges) {
      length += (e.b - e.a).norm();
      for (const auto& [p, r] : {std::pair{e.a, e.ra}, std::pair{e.b, e.rb}}) {
        if (r > deepest) std::tie(deepest, centre) = std::pair{r, p};
      }
    }
    // A round blob (a drawn circle: its bisectors meet in a knot of tiny edges) is a ball at its
    // deepest point; a longer region, a tube along its skeleton.
    if (length < deepest) return {{{lift(stroke, centre), deepest}}};
    for (const auto& e : edges) out.push_back({{lift(stroke, e.a), e.ra}, {lift(stroke, e.b), e.rb}});
    return out;
  }
  // The path, resampled every quarter of the narrowest width, lightly smoothed (the hand shakes);
  // the radius half the width there (interpolated between the points' widths).
  const double step = 0.25 * narrowest(stroke);
  const auto widthAt = [&](std::size_t k) { return stroke.widths.empty() ? stroke.width : stroke.widths[k]; };
  std::vector<Eigen::Vector2d> path{stroke.points.front()};
  std::vector<double> radius{0.5 * widthAt(0)};
  for (std::size_t i = 0; i < stroke.points.size(); ++i) {
    // As many steps as fit (counted, so the loop ends whatever the rounding).
    const Eigen::Vector2d from = path.back();
    const double fromRadius = radius.back();
    const Eigen::Vector2d& p = stroke.points[i];
    const double gap = (p - from).norm();
    const auto steps = static_cast<long>(std::floor(gap / step));
    for (long k = 1; k <= steps; ++k) {
      const double f = step * static_cast<double>(k) / gap;
      path.push_back(from + f * (p - from));
      radius.push_back(fromRadius + f * (0.5 * widthAt(i) - fromRadius));
    }
  }
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Eigen::Vector2d> q = path;
    for (std::size_t k = 1; k + 1 < path.size(); ++k)
      q[k] = 0.25 * path[k - 1] + 0.5 * path[k] + 0.25 * path[k + 1];
    path = std::move(q);
  }
  SkeletonCurve curve;
  for (std::size_t k = 0; k < path.size(); ++k) curve.push_back({lift(stroke, path[k]), radius[k]});
  out.push_back(std::move(curve));
  return out;
}

TriangleMesh paintedShape(const std::vector<PaintStroke>& strokes, const ImplicitOptions& options) {
  if (strokes.empty()) return {};
  std::vector<SkeletonCurve> curves;
  for (const auto& s : strokes) {
    for (auto& c : strokeSkeleton(s)) curves.push_back(std::move(c));
  }
  return convolutionSurface(curves, options);
}

PaintStroke placedOnSurface(const std::vector<PaintStroke>& existing, PaintStroke stroke) {
  check(stroke);
  if (existing.empty()) return stroke;
  std::vector<SkeletonCurve> curves;
  for (const auto& s : existing) {
    for (auto& c : strokeSkeleton(s)) curves.push_back(std::move(c));
  }
  const Vec3 start = lift(stroke, stroke.points.front());
  const Vec3 toward = stroke.right.normalized().cross(stroke.up.normalized());  // toward the viewer
  // Only what the line of sight through the start reaches matters.
  const auto field = ConvolutionField(curves).onLine(start, toward);
  if (!field) return stroke;
  // March from the viewer's side through the shape, in steps of a quarter of the thinnest part
  // there; the first step that lands inside brackets the surface, which bisection then finds.
  const auto [lo, hi] = field->support();
  const double reach = (hi - start).cwiseAbs().cwiseMax((lo - start).cwiseAbs()).norm();
  const double step = 0.25 * field->smallestRadius();
  const auto steps = static_cast<int>(std::min(1e6, std::ceil(2.0 * reach / step)));
  const auto inside = [&](double t) { return (*field)(start + t * toward) >= ConvolutionField::level(); };
  for (int i = 1; i <= steps; ++i) {
    double in = reach - 2.0 * reach * i / steps;
    if (!inside(in)) continue;
    double out = reach - 2.0 * reach * (i - 1) / steps;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (in + out);
      (inside(mid) ? in : out) = mid;
    }
    stroke.origin += in * toward;
    return stroke;
  }
  // The line passes near the shape but not through it (a start at a stroke's rounded tip, just
  // past its surface): the depth of the skeleton the line passes closest to (relative to its
  // radius), so the new stroke joins it instead of floating in front of it.
  double closest = INFINITY, depth = 0.0;
  for (const auto& curve : curves) {
    for (const auto& s : curve) {
      const double along = (s.p - start).dot(toward);
      const double off = (s.p - start - along * toward).norm() / std::max(s.radius, 1e-12);
      if (off < closest) std::tie(closest, depth) = std::pair{off, along};
    }
  }
  stroke.origin += depth * toward;
  return stroke;
}

void numberStrokes(std::vector<PaintStroke>& strokes) {
  int next = 0;
  for (const auto& s : strokes) next = std::max(next, s.id + 1);
  for (auto& s : strokes)
    if (s.id < 0) s.id = next++;
}

PaintStroke mirroredStroke(PaintStroke stroke, const Vec3& normal, const Vec3& point) {
  if (!(normal.norm() > 1e-12) || !normal.allFinite() || !point.allFinite())
    throw Error("a mirror plane needs a finite, non-zero normal");
  const Vec3 n = normal.normalized();
  const auto reflect = [&](const Vec3& v) { return Vec3(v - 2.0 * v.dot(n) * n); };
  stroke.origin = point + reflect(stroke.origin - point);
  stroke.right = reflect(stroke.right);
  stroke.up = reflect(stroke.up);
  stroke.id = -1;
  return stroke;
}

}  // namespace polyp::model
