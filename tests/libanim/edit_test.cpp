// Fixing a stroke is a gesture (issue 4): redraw a window of it or continue it, kept and re-derived.

#include <gtest/gtest.h>

#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/part.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp::anim;

namespace {
Stroke line(const Vec3& from, const Vec3& to, double seconds) {
  Stroke s;
  const int n = static_cast<int>(seconds / 0.016);
  for (int k = 0; k <= n; ++k)
    s.samples.push_back({k * 0.016, from + (to - from) * (static_cast<double>(k) / n)});
  return s;
}

/// Drawn one-way strokes play forward then mirrored: the first (size + 2) / 2 points are the
/// drawn sequence, which is what the edits change.
std::size_t forwardCount(const Trajectory& t) {
  return (t.points.size() + 2) / 2;
}
}  // namespace

TEST(Edit, ContinueAppendsFromWhereTheMotionEnded) {
  const Part part = polyp::model::buildAnemone({.tentacles = 1}).parts[1];
  const Motion drawn = makeMotion(part, 15, line(Vec3(0, 20, 0), Vec3(8, 19, 0), 0.48), {}, 0.0);
  const Motion continued =
      withEdit(drawn, {StrokeEdit::Kind::Continue, line(Vec3(9, 19, 0), Vec3(9, 19, 8), 0.32), 0.0});
  ASSERT_EQ(continued.edits.size(), 1u);
  EXPECT_EQ(continued.stroke, drawn.stroke);  // the raw stroke is kept as drawn
  const auto& a = drawn.trajectory.points;
  const auto& b = continued.trajectory.points;
  const std::size_t na = forwardCount(drawn.trajectory), nb = forwardCount(continued.trajectory);
  EXPECT_EQ(nb, na + 20);
  for (std::size_t i = 0; i < na; ++i) EXPECT_EQ(b[i], a[i]);
  EXPECT_LT((b[na] - a[na - 1]).norm(), 1.0);  // no jump at the seam
  EXPECT_LT((b[nb - 1] - Vec3(9, 19, 8)).norm(), 1e-9);
}

TEST(Edit, RedrawReplacesAWindowAndBlendsItsSeams) {
  const Part part = polyp::model::buildAnemone({.tentacles = 1}).parts[1];
  const Motion drawn = makeMotion(part, 15, line(Vec3(-8, 19, 0), Vec3(8, 19, 0), 0.96), {}, 0.0);
  const Motion fixed =
      withEdit(drawn, {StrokeEdit::Kind::Redraw, line(Vec3(-2, 19, 6), Vec3(2, 19, 6), 0.32), 0.32});
  const auto& a = drawn.trajectory.points;
  const auto& b = fixed.trajectory.points;
  ASSERT_EQ(b.size(), a.size());
  const std::size_t n = forwardCount(drawn.trajectory);
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(b[i], a[i]);  // before the window: as drawn
  for (std::size_t i = 41; i < n; ++i) EXPECT_EQ(b[i], a[i]);  // after it: as drawn
  EXPECT_GT(b[30].z(), 5.0);                                   // inside: the new stroke
  for (std::size_t i = 1; i < b.size(); ++i) EXPECT_LT((b[i] - b[i - 1]).norm(), 2.5) << i;  // seams blended
  // A window outside the motion is refused, and the motion is untouched.
  EXPECT_THROW(withEdit(drawn, {StrokeEdit::Kind::Redraw, line(Vec3(0, 19, 0), Vec3(1, 19, 0), 0.2), 5.0}),
               Error);
  EXPECT_EQ(drawn.trajectory.points, a);
}
