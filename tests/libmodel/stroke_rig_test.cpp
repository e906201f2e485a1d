// Rigging painted shapes from their strokes (issue 17): each brush stroke (or outline) is a part,
// its parent the stroke it starts on, so the hierarchy has the depth painted; every part has
// vertices, every joint lies inside the mesh; widths along a stroke taper the shape.

#include "polyp/model/rig/stroke_rig.h"

#include <gtest/gtest.h>

#include <map>

#include "polyp/model/io/regions_file.h"
#include "polyp/model/rig/skeleton.h"

using namespace polyp;

namespace {

struct Painted {
  std::vector<model::PaintStroke> strokes;
  model::TriangleMesh mesh;
  anim::Creature creature;
};

Painted rigged(const std::string& name) {
  Painted p;
  p.strokes = model::loadRegionsFile(std::string(POLYP_TEST_DATA) + "/painted/" + name + ".json");
  model::numberStrokes(p.strokes);
  p.mesh = model::paintedShape(p.strokes);
  p.creature = model::rigPainted(p.strokes, p.mesh, name);
  return p;
}

/// Each part's parent's stroke id (−1 for the root), by its own stroke id.
std::map<int, int> parentStrokes(const anim::Creature& c) {
  std::map<int, int> out;
  for (const auto& part : c.parts)
    out[part.paintStroke] = part.parent < 0 ? -1 : c.parts[static_cast<std::size_t>(part.parent)].paintStroke;
  return out;
}

void expectSoundRig(const Painted& p) {
  const anim::Creature& c = p.creature;
  std::vector<int> vertices(c.parts.size(), 0);
  for (const int part : c.skin.vertexPart) ++vertices[static_cast<std::size_t>(part)];
  const model::SurfaceQueries surface(p.mesh);
  for (std::size_t i = 0; i < c.parts.size(); ++i) {
    EXPECT_GT(vertices[i], 100) << c.parts[i].name << " has (almost) no vertices";
    for (int j = 0; j < c.parts[i].jointCount(); ++j)
      EXPECT_TRUE(surface.inside(c.restJointFrame(static_cast<int>(i), j).translation))
          << c.parts[i].name << " joint " << j << " is outside the mesh";
  }
}

}  // namespace

TEST(StrokeRig, APlantHasItsStemBranchesAndLeavesOnThreeLevels) {
  const Painted p = rigged("plant");
  ASSERT_EQ(p.creature.parts.size(), 5u);
  // Strokes: 0 stem, 1 and 2 branches on the stem, 3 a leaf on branch 1, 4 a leaf on branch 2.
  EXPECT_EQ(parentStrokes(p.creature), (std::map<int, int>{{0, -1}, {1, 0}, {2, 0}, {3, 1}, {4, 2}}));
  EXPECT_EQ(p.creature.parts[0].name, "body");
  expectSoundRig(p);
}

TEST(StrokeRig, AYOfThreeEqualStrokesIsThreeParts) {
  const Painted p = rigged("y");
  EXPECT_EQ(parentStrokes(p.creature), (std::map<int, int>{{0, -1}, {1, 0}, {2, 0}}));
  expectSoundRig(p);
}

TEST(StrokeRig, AStarfishIsItsOutlineAndFiveArms) {
  const Painted p = rigged("starfish");
  EXPECT_EQ(parentStrokes(p.creature), (std::map<int, int>{{0, -1}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}}));
  expectSoundRig(p);
}

TEST(StrokeRig, AnAnemoneIsItsTrunkAndSevenTentacles) {
  const Painted p = rigged("anemone");
  std::map<int, int> expected{{0, -1}};
  for (int k = 1; k <= 7; ++k) expected[k] = 0;
  EXPECT_EQ(parentStrokes(p.creature), expected);
  expectSoundRig(p);
}

TEST(StrokeRig, StrokeOnStrokeOnStrokeIsAsDeepAsPainted) {
  const Painted p = rigged("four_levels");
  EXPECT_EQ(parentStrokes(p.creature), (std::map<int, int>{{0, -1}, {1, 0}, {2, 1}, {3, 2}}));
  EXPECT_EQ(model::partDepths(p.creature).back(), 3);
  expectSoundRig(p);
}

// Strokes painted from one spot (issue 28, data/painted/make_one_spot.py): arms that start where
// each other start are siblings on what they start from, never chained on each other; every
// stroke is a part.
TEST(StrokeRig, ArmsPaintedFromOneSpotAreSiblings) {
  for (const auto& [name, strokes] : std::vector<std::pair<std::string, int>>{
           {"y_from_top", 3}, {"starfish_from_centre", 6}, {"anemone_crown", 8}, {"octopus", 9}}) {
    SCOPED_TRACE(name);
    const Painted p = rigged(name);
    std::map<int, int> expected{{0, -1}};
    for (int k = 1; k < strokes; ++k) expected[k] = 0;
    EXPECT_EQ(parentStrokes(p.creature), expected);
    expectSoundRig(p);
  }
}

// A leaf painted from the very tip of a twig (its start just past the twig's rounded end) joins
// the twig: trunk → branch (from the trunk's side) → twig (from the branch's middle) → leaf.
TEST(StrokeRig, ALeafFromATwigsTipIsTheFourthLevel) {
  const Painted p = rigged("trunk_to_leaf");
  EXPECT_EQ(parentStrokes(p.creature), (std::map<int, int>{{0, -1}, {1, 0}, {2, 1}, {3, 2}}));
  expectSoundRig(p);
}

// A stroke drawn from its tip toward the shape is the same part, its root on the shape.
TEST(StrokeRig, AStrokeDrawnTowardTheShapeStartsOnIt) {
  Painted p = rigged("y");
  std::vector<model::PaintStroke> reversed = p.strokes;
  std::reverse(reversed[2].points.begin(), reversed[2].points.end());
  const anim::Creature c = model::rigPainted(reversed, model::paintedShape(reversed));
  EXPECT_EQ(parentStrokes(c), parentStrokes(p.creature));
  const auto root = [](const anim::Creature& k) { return k.parts[2].restFrame.translation; };
  EXPECT_LT((root(c) - root(p.creature)).norm(), 0.5);
}

// A stroke painted entirely inside another has no surface of its own: no part, never an empty one.
TEST(StrokeRig, AStrokeInsideAnotherMakesNoPart) {
  Painted p = rigged("y");
  model::PaintStroke inside = p.strokes[0];
  inside.id = 7;
  inside.width = 2.0;
  for (auto& q : inside.points) q.y() = 10.0 + 0.3 * q.y();
  p.strokes.push_back(inside);
  model::RigReport report;
  const anim::Creature c = model::rigPainted(p.strokes, model::paintedShape(p.strokes), "y", {}, &report);
  EXPECT_EQ(c.parts.size(), 3u);
  // Said with the stroke it merged into: it starts inside the stem.
  EXPECT_NE(::testing::PrintToString(report.notes).find("stroke 7 lies inside the paint of stroke 0 (body)"),
            std::string::npos)
      << ::testing::PrintToString(report.notes);
}

// Widths along a stroke: a tentacle tapering from 8 to 2 is four times thinner at its tip.
TEST(StrokeRig, AStrokeTapersWithItsWidths) {
  model::PaintStroke s;
  for (int k = 0; k <= 10; ++k) {
    s.points.push_back({0.0, 6.0 * k});
    s.widths.push_back(8.0 - 0.6 * k);
  }
  const model::TriangleMesh mesh = model::paintedShape({s});
  const auto radiusAt = [&](double y) {
    double r = 0.0;
    for (const auto& v : mesh.vertices)
      if (std::abs(v.y() - y) < 1.0) r = std::max(r, std::hypot(v.x(), v.z()));
    return r;
  };
  EXPECT_NEAR(radiusAt(6.0), 0.5 * (8.0 - 0.6), 0.6);
  EXPECT_NEAR(radiusAt(54.0), 0.5 * (8.0 - 5.4), 0.6);
  s.widths.pop_back();
  EXPECT_THROW((void)model::paintedShape({s}), anim::Error);  // one width per point
}

// Mirror painting: one stroke and its twin across x = 0, both parts, the twin's joints the
// mirror images of the stroke's.
TEST(StrokeRig, AMirroredStrokeIsTwoPartsMirrorImagesOfEachOther) {
  std::vector<model::PaintStroke> strokes = model::parseRegionsFile(R"({"polyp_regions": 1, "strokes": [
    {"points": [[0, 0], [0, 40]], "width": 14},
    {"points": [[3, 30], [20, 38], [34, 46]], "width": 5, "on_surface": true, "mirror": true}]})");
  ASSERT_EQ(strokes.size(), 3u);
  EXPECT_EQ(strokes[2].id, 2);
  const model::TriangleMesh mesh = model::paintedShape(strokes);
  const anim::Creature c = model::rigPainted(strokes, mesh);
  ASSERT_EQ(c.parts.size(), 3u);
  EXPECT_EQ(c.parts[1].parent, 0);
  EXPECT_EQ(c.parts[2].parent, 0);
  ASSERT_EQ(c.parts[1].jointCount(), c.parts[2].jointCount());
  for (int j = 0; j < c.parts[1].jointCount(); ++j) {
    const anim::Vec3 a = c.restJointFrame(1, j).translation, b = c.restJointFrame(2, j).translation;
    EXPECT_LT((a - anim::Vec3(-b.x(), b.y(), b.z())).norm(), 1e-6) << j;
  }
  EXPECT_THROW((void)model::parseRegionsFile(R"({"polyp_regions": 1, "strokes": [
    {"points": [[0, 0], [0, 40]], "width": 14, "mirror": {"normal": [0, 0, 0]}}]})"),
               anim::Error);
}
