// Rigging a painted shape from its strokes (stroke_rig.h): one part per stroke, the hierarchy as
// painted, weights by bone heat.

#include "polyp/model/rig/stroke_rig.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "polyp/anim/message.h"
#include "rig/rig_graph.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using anim::Vec3;

namespace {

/// A stroke's axis: the polyline its part follows, with the paint's radius at each point.
struct Axis {
  std::vector<Vec3> p;
  std::vector<double> r;

  double meanRadius() const {
    double mean = 0.0;
    for (const double x : r) mean += x / static_cast<double>(r.size());
    return mean;
  }
  double length() const {
    double l = 0.0;
    for (std::size_t k = 1; k < p.size(); ++k) l += (p[k] - p[k - 1]).norm();
    return l;
  }
  /// How deep q lies in the paint: its distance to the axis over the radius there (< 1 inside).
  double depth(const Vec3& q) const {
    if (p.size() == 1) return (q - p[0]).norm() / r[0];
    double best = INFINITY;
    for (std::size_t k = 1; k < p.size(); ++k) {
      const Vec3 d = p[k] - p[k - 1];
      const double f =
          d.squaredNorm() > 0.0 ? std::clamp((q - p[k - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      const double radius = r[k - 1] + f * (r[k] - r[k - 1]);
      best = std::min(best, (q - (p[k - 1] + f * d)).norm() / std::max(radius, 1e-12));
    }
    return best;
  }
  /// The axis from arc length `from` on.
  Axis from(double at) const {
    Axis out;
    double walked = 0.0;
    for (std::size_t k = 1; k < p.size(); ++k) {
      const double l = (p[k] - p[k - 1]).norm();
      if (out.p.empty() && walked + l >= at) {
        const double f = l > 0.0 ? std::clamp((at - walked) / l, 0.0, 1.0) : 0.0;
        out.p.push_back(p[k - 1] + f * (p[k] - p[k - 1]));
        out.r.push_back(r[k - 1] + f * (r[k] - r[k - 1]));
      }
      if (!out.p.empty()) {
        out.p.push_back(p[k]);
        out.r.push_back(r[k]);
      }
      walked += l;
    }
    if (out.p.empty()) return *this;
    return out;
  }
  void reverse() {
    std::reverse(p.begin(), p.end());
    std::reverse(r.begin(), r.end());
  }
};

/// The longest path through an outline's skeleton edges (a tree of segments).
Axis longestPath(const std::vector<SkeletonCurve>& edges) {
  std::vector<SkeletonPoint> nodes;
  std::vector<std::vector<std::pair<int, double>>> next;
  double scale = 0.0;
  for (const auto& e : edges)
    for (const auto& s : e) scale = std::max(scale, s.p.cwiseAbs().maxCoeff());
  const double same = 1e-9 * std::max(scale, 1.0);
  const auto node = [&](const SkeletonPoint& s) {
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if ((nodes[i].p - s.p).norm() <= same) return static_cast<int>(i);
    nodes.push_back(s);
    next.emplace_back();
    return static_cast<int>(nodes.size()) - 1;
  };
  for (const auto& e : edges) {
    if (e.size() < 2) continue;
    const int a = node(e.front()), b = node(e.back());
    if (a == b) continue;
    const double l = (e.front().p - e.back().p).norm();
    next[static_cast<std::size_t>(a)].push_back({b, l});
    next[static_cast<std::size_t>(b)].push_back({a, l});
  }
  // Farthest node from `from` (distances along the tree), and the way back to `from`.
  const auto farthest = [&](int from, std::vector<int>& back) {
    std::vector<double> dist(nodes.size(), -1.0);
    back.assign(nodes.size(), -1);
    std::vector<int> stack{from};
    dist[static_cast<std::size_t>(from)] = 0.0;
    int far = from;
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      if (dist[static_cast<std::size_t>(n)] > dist[static_cast<std::size_t>(far)]) far = n;
      for (const auto& [m, l] : next[static_cast<std::size_t>(n)]) {
        if (dist[static_cast<std::size_t>(m)] >= 0.0) continue;
        dist[static_cast<std::size_t>(m)] = dist[static_cast<std::size_t>(n)] + l;
        back[static_cast<std::size_t>(m)] = n;
        stack.push_back(m);
      }
    }
    return far;
  };
  std::vector<int> back;
  const int a = farthest(0, back);
  const int b = farthest(a, back);
  Axis axis;
  for (int n = b; n >= 0; n = back[static_cast<std::size_t>(n)]) {
    axis.p.push_back(nodes[static_cast<std::size_t>(n)].p);
    axis.r.push_back(nodes[static_cast<std::size_t>(n)].radius);
  }
  return axis;
}

Axis axisOf(const PaintStroke& stroke, const std::vector<SkeletonCurve>& curves) {
  Axis axis;
  if (curves.size() == 1 && curves[0].size() == 1) {  // a round blob: a short part through its centre
    const SkeletonPoint& c = curves[0][0];
    const Vec3 up = stroke.up.normalized();
    axis.p = {c.p - 0.5 * c.radius * up, c.p + 0.5 * c.radius * up};
    axis.r = {c.radius, c.radius};
    return axis;
  }
  if (!stroke.outline) {
    for (const auto& s : curves[0]) {
      axis.p.push_back(s.p);
      axis.r.push_back(s.radius);
    }
    return axis;
  }
  return longestPath(curves);
}

/// Where along the axis (arc length) it leaves the parent's paint: the first point with depth ≥ 1
/// in the parent (sampled every tenth of the radius), at most half its length.
double leavesParentAt(const Axis& axis, const Axis& parent) {
  const double total = axis.length();
  double at = 0.0;
  for (std::size_t k = 1; k < axis.p.size(); ++k) {
    const Vec3 a = axis.p[k - 1], b = axis.p[k];
    const double l = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(l / std::max(0.1 * axis.r[k], 1e-12))));
    for (int i = 0; i < steps; ++i) {
      const double f = static_cast<double>(i) / steps;
      if (parent.depth(a + f * (b - a)) >= 1.0) return std::min(at + f * l, 0.5 * total);
    }
    at += l;
  }
  return 0.5 * total;
}

/// The stroke a stroke hangs on (issue 28), as a person painting reads it: one that starts where
/// an earlier stroke starts is its sibling (its parent's child; the root's child when that stroke
/// is the root), so arms painted from one spot hang on what they start from, not on each other;
/// else it is a child of the earlier stroke its start lies deepest inside (depth relative to that
/// stroke's width, over the part of it that is its own), the coarser (earlier, wider) one when two
/// are nearly as deep. A stroke drawn toward the shape (its end inside, its start outside) is
/// turned round first. `own[j]`, `partOf[j]` and `hangsOn[j]` (the stroke j hangs on, −1 for the
/// root) are those of the strokes before k.
int parentStroke(std::size_t k, Axis& axis, const std::vector<Axis>& axes, const std::vector<Axis>& own,
                 const std::vector<int>& partOf, const std::vector<int>& hangsOn) {
  double atStart = INFINITY, atEnd = INFINITY;
  for (std::size_t j = 0; j < k; ++j) {
    if (partOf[j] < 0) continue;
    atStart = std::min(atStart, own[j].depth(axis.p.front()));
    atEnd = std::min(atEnd, own[j].depth(axis.p.back()));
  }
  if (atEnd < 1.0 && atEnd < 0.5 * atStart) axis.reverse();
  // Siblings: the start within the width of an earlier stroke's start (the wider of the two).
  for (std::size_t j = 0; j < k; ++j) {
    if (partOf[j] < 0) continue;
    const double reach = 1.5 * std::max(axes[j].r.front(), axis.r.front());
    if ((axes[j].p.front() - axis.p.front()).norm() <= reach)
      return hangsOn[j] >= 0 ? hangsOn[j] : static_cast<int>(j);
  }
  // Children: the deepest inside, the coarser on a near tie.
  int best = -1;
  double deepest = INFINITY, width = 0.0;
  for (std::size_t j = 0; j < k; ++j) {
    if (partOf[j] < 0) continue;
    const double d = own[j].depth(axis.p.front()), w = axes[j].meanRadius();
    if (d < 0.85 * deepest || (d < 1.15 * deepest && w > width))
      std::tie(best, deepest, width) = std::tuple{static_cast<int>(j), d, w};
  }
  return best;
}

/// Each vertex's stroke: the one whose paint (its own convolution field) is strongest there.
std::vector<int> vertexStrokes(const std::vector<std::vector<SkeletonCurve>>& curves,
                               const TriangleMesh& mesh, const Progress& progress) {
  std::vector<ConvolutionField> fields;
  for (const auto& c : curves) fields.emplace_back(c);
  std::vector<int> label(mesh.vertices.size(), 0);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (v % 512 == 0)
      reportProgress(progress, 0.0, 0.2, static_cast<double>(v) / mesh.vertices.size(), "parts");
    double strongest = -1.0;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const double f = fields[k](mesh.vertices[v]);
      if (f > strongest) {
        strongest = f;
        label[v] = static_cast<int>(k);
      }
    }
  }
  return label;
}

}  // namespace

anim::Creature rigPainted(const std::vector<PaintStroke>& given, const TriangleMesh& mesh,
                          const std::string& name, const RigOptions& options, RigReport* report,
                          const Progress& progress) {
  if (given.empty()) throw Error("nothing painted: no stroke to rig");
  if (mesh.vertices.empty()) throw Error("the painted shape has no surface");
  std::vector<PaintStroke> strokes = given;
  numberStrokes(strokes);
  const std::size_t n = strokes.size();
  std::vector<std::vector<SkeletonCurve>> curves;
  std::vector<Axis> axes;
  for (const auto& s : strokes) {
    curves.push_back(strokeSkeleton(s));
    axes.push_back(axisOf(s, curves.back()));
  }
  const std::vector<int> label = vertexStrokes(curves, mesh, progress);
  std::vector<int> count(n, 0);
  for (const int k : label) ++count[static_cast<std::size_t>(k)];

  // The parts: every stroke with vertices of its own, parented to the earlier one it starts in.
  anim::Creature creature;
  creature.name = name;
  std::vector<int> partOf(n, -1);
  // The axis a part owns: from where it leaves its parent (what lies inside the parent is the
  // parent's, so a stroke starting where a sibling starts hangs on their parent, not the sibling).
  std::vector<Axis> own(n);
  std::vector<int> hangsOn(n, -1);  // the stroke each hangs on
  for (std::size_t k = 0; k < n; ++k) {
    Axis& axis = axes[k];
    if (count[k] == 0 || axis.length() <= 0.0) {
      // Said, with the stroke it merged into (the one it would hang on): never a silent loss.
      Axis copy = axis;
      const int into = axis.length() > 0.0 && !creature.parts.empty()
                           ? parentStroke(k, copy, axes, own, partOf, hangsOn)
                           : -1;
      rig_graph::note(
          report,
          into < 0
              ? message("stroke ", strokes[k].id, " lies inside the others' paint: no part of its own")
              : message("stroke ", strokes[k].id, " lies inside the paint of stroke ",
                        strokes[static_cast<std::size_t>(into)].id, " (",
                        creature.parts[static_cast<std::size_t>(partOf[static_cast<std::size_t>(into)])].name,
                        "): no part of its own, merged into that part"));
      continue;
    }
    const int parent = creature.parts.empty() ? -1 : parentStroke(k, axis, axes, own, partOf, hangsOn);
    hangsOn[k] = parent;
    const double from = parent < 0 ? 0.0 : leavesParentAt(axis, axes[static_cast<std::size_t>(parent)]);
    own[k] = axis.from(from);
    const double meanRadius = axis.meanRadius();
    const int bones =
        std::clamp(static_cast<int>(std::lround((axis.length() - from) /
                                                std::max(options.jointSpacing * meanRadius, 1e-12))),
                   options.minBones, options.maxBones);
    const std::vector<Vec3> joints = pointsAlong(axis.p, from, bones);
    anim::Part part;
    part.name = parent < 0 ? std::string("body") : message("limb_", strokes[k].id);
    part.paintStroke = strokes[k].id;
    part.restFrame = anim::frameAlong(joints.front(), joints.back());
    for (const auto& j : joints) part.restJoints.push_back(part.restFrame.inverse() * j);
    part.restJoints.front() = Vec3::Zero();
    if (parent >= 0) {
      part.parent = partOf[static_cast<std::size_t>(parent)];
      const int at = nearestJoint(creature.parts[static_cast<std::size_t>(part.parent)], joints.front());
      part.attachment.parentJoint = at;
      part.attachment.offset = creature.restJointFrame(part.parent, at).inverse() * part.restFrame;
    }
    partOf[k] = static_cast<int>(creature.parts.size());
    creature.parts.push_back(std::move(part));
  }
  if (creature.parts.empty()) throw Error("no painted stroke makes a part");
  const auto depths = partDepths(creature);
  rig_graph::note(report, message(creature.parts.size(), " parts from ", n, " strokes, ",
                                  *std::max_element(depths.begin(), depths.end()) + 1, " levels"));
  skinByBoneHeat(mesh, creature,
                 [&](double f, const char* stage) { return !progress || progress(0.2 + 0.8 * f, stage); });
  for (const int k : label) creature.skin.vertexPart.push_back(partOf[static_cast<std::size_t>(k)]);
  creature.validate();
  reportProgress(progress, 0.0, 1.0, 1.0, "done");
  return creature;
}

}  // namespace polyp::model
