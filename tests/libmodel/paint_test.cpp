// Painting (issue 6): a brush stroke becomes a closed round part as wide as the brush; a second
// stroke starting on it blends into one piece; removing the last stroke gives the previous mesh
// back exactly; outlines are inflated around their skeleton; bad strokes are refused.

#include "polyp/model/shape/paint.h"

#include <gtest/gtest.h>

#include "polyp/model/io/regions_file.h"

using namespace polyp;
using anim::Vec3;
using model::PaintStroke;

namespace {
PaintStroke brush(std::vector<Eigen::Vector2d> points, double width) {
  PaintStroke s;
  s.points = std::move(points);
  s.width = width;
  return s;
}
/// Extent of the mesh along `d` among vertices within 1 unit of the plane x = at.
double extentAt(const model::TriangleMesh& mesh, double at, const Vec3& d) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& v : mesh.vertices) {
    if (std::abs(v.x() - at) > 1.0) continue;
    lo = std::min(lo, v.dot(d));
    hi = std::max(hi, v.dot(d));
  }
  return hi - lo;
}
}  // namespace

TEST(Paint, OneStrokeIsAClosedRoundPartAsWideAsTheBrush) {
  const auto mesh = model::paintedShape({brush({{-30, 0}, {-10, 1}, {10, -1}, {30, 0}}, 12.0)});
  const auto t = model::topology(mesh);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.eulerCharacteristic, 2);
  // Mid-stroke: as wide as the brush in the view plane (y) and as deep (z): round, within 10%.
  EXPECT_NEAR(extentAt(mesh, 0.0, Vec3::UnitY()), 12.0, 1.2);
  EXPECT_NEAR(extentAt(mesh, 0.0, Vec3::UnitZ()), 12.0, 1.2);
}

TEST(Paint, ASecondStrokeOnTheFirstBlendsAndUndoGivesTheMeshBack) {
  std::vector<PaintStroke> strokes{brush({{0, -20}, {0, 20}}, 16.0)};
  const auto first = model::paintedShape(strokes);
  PaintStroke tentacle = brush({{0, 15}, {15, 30}, {25, 45}}, 5.0);
  tentacle.origin = Vec3(0, 0, 30);  // drawn in front of the body…
  tentacle = model::placedOnSurface(strokes, tentacle);
  EXPECT_NEAR(tentacle.origin.z(), 8.0, 1.0);  // …placed at the body's surface under its start
  // Over the middle of the body the surface is where a straight line's field puts it: at the
  // brush's radius (the iso-level's definition), found to a hundredth of it.
  PaintStroke middle = brush({{0, 0}, {15, 10}}, 5.0);
  middle.origin = Vec3(0, 0, 30);
  EXPECT_NEAR(model::placedOnSurface(strokes, middle).origin.z(), 8.0, 0.08);
  strokes.push_back(tentacle);
  const auto both = model::paintedShape(strokes);
  const auto t = model::topology(both);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1);
  // No crease where they meet: around the junction (a concave fillet, curved more tightly than
  // the tentacle) neighbouring faces turn at most twice as much as along the tentacle itself
  // (the grid's own facets), where two tubes simply overlapping would meet at an edge of ~90°.
  const double atJunction = model::largestDihedralTurn(both, tentacle.origin + Vec3(0, 15, 0), 8.0);
  const double alongTentacle = model::largestDihedralTurn(both, tentacle.origin + Vec3(15, 30, 0), 6.0);
  EXPECT_LT(atJunction, 2.0 * alongTentacle)
      << atJunction * 180 / M_PI << "° vs " << alongTentacle * 180 / M_PI;
  EXPECT_LT(atJunction * 180.0 / M_PI, 60.0);
  EXPECT_GT(both.vertices.size(), first.vertices.size());
  strokes.pop_back();  // undo
  EXPECT_EQ(model::paintedShape(strokes), first);
}

// A stroke started at another's very tip, where the line of sight just misses the rounded end,
// still joins it (at its depth), where floating in front of it would make a separate piece; one
// started far from everything stays where it was drawn.
TEST(Paint, AStrokeFromAnotherStrokesTipJoinsIt) {
  // data/painted/trunk_to_leaf.json: trunk, branch, twig (width 4), a leaf from the twig's tip.
  std::vector<PaintStroke> strokes =
      model::loadRegionsFile(std::string(POLYP_TEST_DATA) + "/painted/trunk_to_leaf.json");
  ASSERT_EQ(strokes.size(), 4u);
  EXPECT_NEAR(strokes[3].origin.z(), strokes[2].origin.z(), 2.0);  // within the twig's radius
  EXPECT_EQ(model::topology(model::paintedShape(strokes)).components, 1);
  PaintStroke apart = brush({{60, 40}, {65, 50}}, 2.0);
  EXPECT_EQ(model::placedOnSurface(strokes, apart).origin, apart.origin);
}

TEST(Paint, AClosedOutlineIsInflatedAroundItsSkeleton) {
  PaintStroke outline;
  outline.outline = true;
  outline.points = {{-40, -8}, {40, -8}, {40, 8}, {-40, 8}};  // a 80 × 16 rectangle
  const auto curves = model::strokeSkeleton(outline);
  ASSERT_FALSE(curves.empty());
  double deepest = 0.0;
  for (const auto& c : curves) {
    for (const auto& p : c) deepest = std::max(deepest, p.radius);
  }
  EXPECT_NEAR(deepest, 8.0, 1e-9);  // the distance from the axis to the outline
  const auto mesh = model::paintedShape({outline});
  EXPECT_TRUE(model::topology(mesh).closedManifold());
  EXPECT_NEAR(extentAt(mesh, 0.0, Vec3::UnitY()), 16.0, 1.6);
}

// A drawn circle: its corner bisectors meet in a knot of tiny edges near the centre, which alone
// would make almost no field; it becomes a ball as wide as the circle.
TEST(Paint, ARoundOutlineIsABall) {
  PaintStroke circle;
  circle.outline = true;
  for (int k = 0; k < 36; ++k)
    circle.points.emplace_back(30.0 * std::cos(k * M_PI / 18), 30.0 * std::sin(k * M_PI / 18));
  const auto mesh = model::paintedShape({circle});
  EXPECT_TRUE(model::topology(mesh).closedManifold());
  EXPECT_NEAR(extentAt(mesh, 0.0, Vec3::UnitY()), 60.0, 6.0);
  EXPECT_NEAR(extentAt(mesh, 0.0, Vec3::UnitZ()), 60.0, 6.0);  // round in depth too
}

TEST(Paint, BadStrokesAreRefused) {
  EXPECT_THROW((void)model::strokeSkeleton(brush({}, 5.0)), anim::Error);
  EXPECT_THROW((void)model::strokeSkeleton(brush({{0, 0}}, 0.0)), anim::Error);
  EXPECT_THROW((void)model::strokeSkeleton(brush({{0, std::nan("")}}, 3.0)), anim::Error);
  PaintStroke bow;
  bow.outline = true;
  bow.points = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};  // crosses itself
  try {
    (void)model::strokeSkeleton(bow);
    FAIL();
  } catch (const anim::Error& e) {
    EXPECT_STREQ(e.what(), "the outline crosses itself: draw a loop that does not");
  }
  // A one-point stroke is a ball.
  const auto ball = model::paintedShape({brush({{0, 0}}, 10.0)});
  EXPECT_TRUE(model::topology(ball).closedManifold());
}

TEST(RegionsFile, ParsesPlacesAndNamesErrors) {
  const auto strokes = model::parseRegionsFile(R"({"polyp_regions": 1, "strokes": [
    {"points": [[0, -20], [0, 20]], "width": 16},
    {"points": [[0, 15], [20, 40]], "width": 5, "on_surface": true,
     "view": {"origin": [0, 0, 30], "right": [1, 0, 0], "up": [0, 1, 0]}}]})");
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_NEAR(strokes[1].origin.z(), 8.0, 1.0);
  try {
    (void)model::parseRegionsFile(R"({"polyp_regions": 1, "strokes": [{"points": [[0, 0]], "width": -2}]})");
    FAIL();
  } catch (const anim::Error& e) {
    EXPECT_STREQ(e.what(), "strokes[0]: the brush width must be positive and at most 1e+06 (it is -2)");
  }
  EXPECT_THROW((void)model::parseRegionsFile(R"({"strokes": []})"), anim::Error);
  EXPECT_THROW((void)model::parseRegionsFile(R"({"polyp_regions": 1, "strokes": []})"), anim::Error);
}

// issue 17: inputs the fuzzer found that made `polyp-cli model` run forever (a point at 1.1e19,
// which a quarter-width step no longer moves) are refused at once, with what is wrong and where.
TEST(RegionsFile, AbsurdCoordinatesAndFramesAreRefusedNotWalked) {
  const std::vector<std::pair<const char*, const char*>> cases = {
      {R"({"polyp_regions": 1, "strokes": [{"points": [[11111111111111111115, 0], [0, 30]], "width": 16}]})",
       "beyond"},
      {R"({"polyp_regions": 1, "strokes": [{"points": [[0, 0], [0, 30]], "width": 1e-9}]})",
       "brush widths long"},
      {R"({"polyp_regions": 1, "strokes": [{"points": [[0, 0], [0, 30]], "width": 1e300}]})", "at most"},
      {R"({"polyp_regions": 1, "strokes": [{"points": [[0, 0], [0, 30]], "width": 8,
          "view": {"origin": [0, 0, 0], "right": [0, 0, 0], "up": [0, 1, 0]}}]})",
       "view plane"},
      {R"({"polyp_regions": 1, "strokes": [{"points": [[0, 0], [0, 30]], "width": 8,
          "view": {"origin": [1e12, 0, 0], "right": [1, 0, 0], "up": [0, 1, 0]}}]})",
       "view plane"}};
  for (const auto& [text, what] : cases) {
    try {
      (void)model::parseRegionsFile(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const anim::Error& e) {
      EXPECT_NE(std::string(e.what()).find("strokes[0]"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
}
