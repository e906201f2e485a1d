// The mass-spring model (report §3.3.1), baked over the loop so playback stays a function of t.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/secondary_model.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp::anim;

namespace {

/// The demo anemone with its body swinging side to side and tentacles left to the given model.
Scene swingingAnemone(SecondaryModel model) {
  Scene scene;
  Creature c = polyp::model::buildAnemone({});
  Stroke s;
  // A smooth side-to-side swing drawn as one closed loop (springs feel accelerations: a ping-pong
  // sweep at constant speed would crack them like a whip at every turn).
  for (int k = 0; k <= 100; ++k) {
    s.samples.push_back(
        {k * 0.016, Vec3(20.0 * std::sin(2 * M_PI * k / 100), 52.0, 3.0 * std::sin(4 * M_PI * k / 100))});
  }
  setOwnMotion(c.parts[0], makeMotion(c.parts[0], 15, s, {}, 0.0));
  for (std::size_t i = 1; i < c.parts.size(); ++i) c.parts[i].secondary.model = model;
  scene.creatures.push_back(std::move(c));
  refreshBakes(scene);
  return scene;
}

}  // namespace

TEST(MassSpring, BakedLoopIsPeriodicAndKeepsBoneLengths) {
  const Scene scene = swingingAnemone(SecondaryModel::MassSpring);
  const Creature& c = scene.creatures[0];
  ASSERT_TRUE(c.parts[1].baked);
  const double loop = c.parts[1].baked->loop;
  EXPECT_NEAR(loop, ownMotion(c.parts[0])->trajectory.period(), 1e-12);
  EXPECT_LT(c.parts[1].baked->warmupLoops, 30) << "the motion should repeat before the warm-up limit";
  const ScenePose a = evaluate(scene, 0.0), b = evaluate(scene, loop), mid = evaluate(scene, 0.3 * loop);
  for (std::size_t j = 0; j < a.creatures[0].positions.size(); ++j) {
    EXPECT_LT((a.creatures[0].positions[j] - b.creatures[0].positions[j]).norm(), 1e-6);
  }
  const auto offsets = c.jointOffsets();
  for (std::size_t i = 1; i < c.parts.size(); ++i) {
    for (int k = 1; k < c.parts[i].jointCount(); ++k) {
      const double rest = (c.parts[i].restJoints[k] - c.parts[i].restJoints[k - 1]).norm();
      const double posed =
          (mid.creatures[0].positions[offsets[i] + k] - mid.creatures[0].positions[offsets[i] + k - 1])
              .norm();
      EXPECT_NEAR(posed / rest, 1.0, 1e-9);
    }
  }
}

TEST(MassSpring, StaysStableOverAHundredLoops) {
  const Scene scene = swingingAnemone(SecondaryModel::VelocitySkinning);
  const Creature& c = scene.creatures[0];
  const double loop = ownMotion(c.parts[0])->trajectory.period();
  // The largest joint turn in the recorded loop after `loops` forced warm-up loops.
  auto largestTurn = [&](int loops) {
    MassSpringModel::Parameters p;
    p.maxWarmupLoops = loops;
    p.repeatTolerance = -1.0;  // never stop early
    const BakedMotion baked = MassSpringModel(p).bake(c, 3, loop);
    EXPECT_EQ(baked.warmupLoops, loops);
    std::vector<Quat> turns(static_cast<std::size_t>(baked.joints));
    double largest = 0.0;
    for (double t = 0.0; t < baked.loop; t += 0.01) {
      baked.sample(t, turns);
      for (const auto& q : turns) {
        EXPECT_TRUE(q.coeffs().allFinite());
        largest = std::max(largest, Eigen::AngleAxisd(q).angle());
      }
    }
    return largest;
  };
  const double early = largestTurn(10), late = largestTurn(100);
  EXPECT_GT(late, 0.01);                 // it sways
  EXPECT_LT(late, 1.05 * early + 1e-9);  // and a hundred loops later it has not grown
  EXPECT_LT(late, M_PI / 2);
}

// The report's Figure 54: the two models on the same motion.
TEST(MassSpring, ComparesWithVelocitySkinningOnTheSameMotion) {
  const Scene spring = swingingAnemone(SecondaryModel::MassSpring);
  const Scene skinning = swingingAnemone(SecondaryModel::VelocitySkinning);
  const Creature& c = spring.creatures[0];
  const auto offsets = c.jointOffsets();
  const double loop = c.parts[1].baked->loop;
  double sum = 0.0;
  int samples = 0;
  double largestSway = 0.0;
  for (double t = 0.0; t < loop; t += 0.032) {
    const ScenePose a = evaluate(spring, t), b = evaluate(skinning, t);
    for (int j = offsets[1]; j < static_cast<int>(a.creatures[0].positions.size()); ++j) {
      sum += (a.creatures[0].positions[j] - b.creatures[0].positions[j]).norm();
      ++samples;
    }
    const int tip = offsets[1] + 20;
    largestSway = std::max(
        largestSway,
        (a.creatures[0].positions[tip] - a.creatures[0].partFrames[1] * c.parts[1].restJoints[20]).norm());
  }
  const double mean = sum / samples;
  const double tentacle = c.parts[1].chainLength();
  RecordProperty("mean_joint_difference", std::to_string(mean));
  RecordProperty("mean_joint_difference_per_tentacle_length", std::to_string(mean / tentacle));
  std::printf(
      "mass-spring vs velocity skinning: mean joint distance %.3f (%.1f%% of a tentacle), "
      "largest mass-spring tip sway %.3f\n",
      mean, 100.0 * mean / tentacle, largestSway);
  EXPECT_GT(largestSway, 0.05 * tentacle);  // the springs do swing the tentacles
  EXPECT_LT(mean, 0.5 * tentacle);          // and stay in the same family of motion
}

// issue 14, one pose function: the bake follows its parent as evaluation poses it — here a
// parent that plays an imported clip (the bake's own copy of the root frame once ignored clips
// and saw a still body).
TEST(MassSpring, FollowsAParentPlayingAClip) {
  Scene scene;
  Creature c = polyp::model::buildAnemone({.tentacles = 2});
  auto clip = std::make_shared<Keyframes>();
  clip->joints = c.parts[0].jointCount();
  for (int f = 0; f <= 40; ++f) {  // the body swings ±20° about z once in 1.6 s
    const double t = 1.6 * f / 40.0;
    clip->times.push_back(t);
    clip->shifts.push_back(Vec3::Zero());
    for (int j = 0; j < clip->joints; ++j)
      clip->rotations.emplace_back(
          Eigen::AngleAxisd(0.35 * std::sin(2.0 * M_PI * t / 1.6) * (j + 1) / clip->joints, Vec3::UnitZ()));
  }
  clip->validate();
  c.parts[0].layers.set(clipLayer(clip));
  c.parts[1].secondary.model = SecondaryModel::MassSpring;
  scene.creatures.push_back(std::move(c));
  refreshBakes(scene);
  const Part& tentacle = scene.creatures[0].parts[1];
  ASSERT_TRUE(tentacle.baked) << "a clip parent gives the bake its loop";
  EXPECT_NEAR(tentacle.baked->loop, 1.6, 1e-12);
  // The swing shakes the tentacle: its tip turns in its own root frame during the loop.
  double largest = 0.0;
  std::vector<Quat> turns(static_cast<std::size_t>(tentacle.jointCount()));
  for (double t = 0.0; t < 1.6; t += 0.05) {
    tentacle.baked->sample(t, turns);
    largest = std::max(largest, Eigen::AngleAxisd(turns.back()).angle());
  }
  EXPECT_GT(largest, 2.0 * M_PI / 180.0);
}
