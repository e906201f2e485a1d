// The jellyfish demo (issue 19): its bell contracts and dilates keeping its volume, it swims up
// and sinks round its loop, and its tentacles trail against the swim.

#include <gtest/gtest.h>

#include "polyp/anim/evaluate.h"
#include "polyp/model/scenes/swimmers.h"

using namespace polyp;
using anim::Vec3;

namespace {

/// The volume the skinned triangles of part `part` enclose (the bell is a capped tube).
double partVolume(const anim::Creature& c, const anim::CreaturePose& pose, int part) {
  std::vector<Eigen::Vector3f> v(c.skin.vertexCount());
  anim::skin(c, pose, v);
  double sum = 0.0;
  for (const auto& t : c.skin.triangles) {
    if (c.skin.vertexPart[t[0]] != part || c.skin.vertexPart[t[1]] != part || c.skin.vertexPart[t[2]] != part)
      continue;
    sum += v[t[0]].cast<double>().dot(v[t[1]].cast<double>().cross(v[t[2]].cast<double>())) / 6.0;
  }
  return sum;
}

}  // namespace

TEST(Jellyfish, TheBellContractsAndDilatesKeepingItsVolume) {
  const anim::Scene scene = model::buildJellyfish();
  const anim::Creature& c = scene.creatures.at(0);
  ASSERT_EQ(c.parts.size(), 9u);
  anim::CreaturePose pose;
  anim::evaluateCreature(model::buildJellyfish(32, false).creatures[0], 0.0, pose);
  const double rest = partVolume(c, pose, 0);
  double shortest = 1e9, longest = 0.0, worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    anim::evaluateCreature(c, 0.1 * k, pose, scene.secondary);
    const double height = (pose.positions[20] - pose.positions[0]).norm();
    shortest = std::min(shortest, height), longest = std::max(longest, height);
    worst = std::max(worst, std::abs(partVolume(c, pose, 0) / rest - 1.0));
  }
  EXPECT_GT(longest / shortest, 1.3);  // the length changes by more than 30%
  EXPECT_LT(worst, 0.02);              // the volume by less than 2%
}

TEST(Jellyfish, ItSwimsAndItsTentaclesTrailAgainstTheSwim) {
  const anim::Scene scene = model::buildJellyfish();
  const anim::Creature& c = scene.creatures.at(0);
  const auto offsets = c.jointOffsets();
  anim::SceneSecondary off = scene.secondary;
  off.enabled = false;
  anim::CreaturePose trailing, rigid, before, after;
  int lagging = 0, checked = 0;
  for (const double t : {0.0, 2.0}) {  // drifting right, then left, fastest
    anim::evaluateCreature(c, t, trailing, scene.secondary);
    anim::evaluateCreature(c, t, rigid, off);
    anim::evaluateCreature(c, t - 0.01, before, off);
    anim::evaluateCreature(c, t + 0.01, after, off);
    const Vec3 velocity = (after.positions[0] - before.positions[0]) / 0.02;
    ASSERT_GT(velocity.norm(), 20.0);
    for (std::size_t i = 1; i < c.parts.size(); ++i) {
      const auto tip = static_cast<std::size_t>(offsets[i] + c.parts[i].jointCount() - 1);
      lagging += (trailing.positions[tip] - rigid.positions[tip]).dot(velocity.normalized()) < -1.0 ? 1 : 0;
      ++checked;
    }
  }
  EXPECT_EQ(lagging, checked);
}
