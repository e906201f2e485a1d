// The level of detail drawn in motion (issue 15): fewer triangles over the same vertices, one part
// each, and in a bent pose still on the full mesh's surface.
#include "polyp/model/shape/level_of_detail.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "polyp/anim/evaluate.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/demo_motion.h"

using namespace polyp;

namespace {

using Tri = std::array<std::uint32_t, 3>;

/// Distance from p to the triangle abc (closest point by regions, Ericson §5.1.5).
float pointTriangleDistance(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                            const Eigen::Vector3f& c) {
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const float denominator = 1.0f / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

/// The farthest any vertex of the full mesh, posed, lies from the coarse triangles of its part.
float farthestFromCoarse(const anim::Creature& creature, const std::vector<Eigen::Vector3f>& posed,
                         const std::vector<Tri>& coarse) {
  std::vector<std::vector<Tri>> byPart(creature.parts.size());
  for (const Tri& t : coarse) byPart[static_cast<std::size_t>(creature.skin.vertexPart[t[0]])].push_back(t);
  float worst = 0.0f;
  for (std::size_t v = 0; v < posed.size(); ++v) {
    float nearest = INFINITY;
    for (const Tri& t : byPart[static_cast<std::size_t>(creature.skin.vertexPart[v])])
      nearest = std::min(nearest, pointTriangleDistance(posed[v], posed[t[0]], posed[t[1]], posed[t[2]]));
    worst = std::max(worst, nearest);
  }
  return worst;
}

}  // namespace

TEST(LevelOfDetail, FewerTrianglesOverTheSameVerticesEachInOnePart) {
  const anim::Creature creature = model::buildAnemone({});
  const auto& skin = creature.skin;
  const std::vector<Tri> coarse = model::coarserTriangles(skin, 0.25);
  EXPECT_LT(coarse.size(), skin.triangles.size() / 2);  // what a frame in motion rasterizes
  EXPECT_GT(coarse.size(), skin.triangles.size() / 10);
  std::map<int, int> perPart;
  for (const Tri& t : coarse) {
    for (const auto v : t) ASSERT_LT(v, skin.vertexCount());
    EXPECT_EQ(skin.vertexPart[t[1]], skin.vertexPart[t[0]]);
    EXPECT_EQ(skin.vertexPart[t[2]], skin.vertexPart[t[0]]);
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
    ++perPart[skin.vertexPart[t[0]]];
  }
  EXPECT_EQ(perPart.size(), creature.parts.size());  // every part still drawn
  // Nothing to simplify: the same triangles.
  EXPECT_EQ(model::coarserTriangles(skin, 1.0), skin.triangles);
}

TEST(LevelOfDetail, BentPoseStaysOnTheFullSurface) {
  anim::Scene scene;
  scene.creatures.push_back(model::buildAnemone({}));
  model::addDemoMotions(scene);
  const anim::Creature& creature = scene.creatures[0];
  const std::vector<Tri> coarse = model::coarserTriangles(creature.skin, 0.25);
  const anim::ScenePose pose = anim::evaluate(scene, 0.9);
  std::vector<Eigen::Vector3f> posed(creature.skin.vertexCount());
  anim::skin(creature, pose.creatures[0], posed);
  // Every vertex of the full mesh, bent, lies within 3% of a tentacle's length of the coarse
  // mesh's triangles of its part (a tube kept its rings along the bones, so it bends alike).
  const float worst = farthestFromCoarse(creature, posed, coarse);
  EXPECT_LT(worst, 0.03 * creature.parts[1].chainLength()) << "of " << creature.parts[1].chainLength();
  EXPECT_GT(worst, 0.0f);  // it did simplify
}

// The level for a creature seen smaller than its triangles (a thousand tentacles in one view):
// a fraction of the motion level's triangles, every part still there, and bent it keeps the
// shape within a tenth of a tentacle (a ring kept every few joints, so it bends, not a cone).
TEST(LevelOfDetail, DistantLevelIsCoarserAndStillBends) {
  anim::Scene scene;
  scene.creatures.push_back(model::buildAnemone({}));
  model::addDemoMotions(scene);
  const anim::Creature& creature = scene.creatures[0];
  const auto levels = model::coarserLevels(creature.skin, {model::kMotionDetail, model::kDistantDetail});
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[0], model::coarserTriangles(creature.skin, model::kMotionDetail.keep));
  EXPECT_LT(levels[1].size(), levels[0].size() / 2);
  EXPECT_LT(levels[1].size(), creature.skin.triangles.size() / 6);
  std::set<int> parts;
  for (const Tri& t : levels[1]) parts.insert(creature.skin.vertexPart[t[0]]);
  EXPECT_EQ(parts.size(), creature.parts.size());
  const anim::ScenePose pose = anim::evaluate(scene, 0.9);
  std::vector<Eigen::Vector3f> posed(creature.skin.vertexCount());
  anim::skin(creature, pose.creatures[0], posed);
  const double length = creature.parts[1].chainLength();
  EXPECT_LT(farthestFromCoarse(creature, posed, levels[1]), 0.1 * length) << "of " << length;
  // Without the joint-span and error bounds, tubes collapse toward cones and the body flattens:
  // several times farther off.
  model::DetailLevel loose = model::kDistantDetail;
  loose.maxJointSpan = 1 << 20;
  loose.maxErrorShare = 0.0;
  const auto unbounded = model::coarserLevels(creature.skin, {model::kMotionDetail, loose});
  EXPECT_GT(farthestFromCoarse(creature, posed, unbounded[1]),
            4.0 * farthestFromCoarse(creature, posed, levels[1]));
}

TEST(LevelOfDetail, CancelledOrBrokenInputGivesTheTrianglesBack) {
  anim::Creature creature = model::buildAnemone({});
  const std::atomic<bool> cancelled{true};
  EXPECT_EQ(model::coarserTriangles(creature.skin, 0.25, &cancelled), creature.skin.triangles);
  // Every triangle twice: edges of four faces, which OpenMesh refuses: kept as they are.
  anim::SkinBinding doubled = creature.skin;
  doubled.triangles.insert(doubled.triangles.end(), creature.skin.triangles.begin(),
                           creature.skin.triangles.end());
  const auto kept = model::coarserTriangles(doubled, 0.25);
  EXPECT_GE(kept.size(), creature.skin.triangles.size());
  for (const Tri& t : kept)
    for (const auto v : t) ASSERT_LT(v, doubled.vertexCount());
}
