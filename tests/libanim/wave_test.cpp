// Travelling waves (issue 19): the bones follow θ(u, t) = A·D^u·sin(2π(u/W − t/T)) exactly, the
// crest runs from the root to the tip at W/T part lengths a second, the wave rides over a bend
// and carries the details, and loops without a seam.

#include "polyp/anim/motion/wave.h"

#include <gtest/gtest.h>

#include <cmath>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/anim/sync.h"
#include "polyp/model/scenes/anemone.h"
#include "straight_chain.h"

using namespace polyp::anim;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// A straight 21-joint chain of unit bones along +y, alone in its creature.
Creature chain() {
  return polyp_anim_test::straightChain("eel");
}

TravellingWave wave(double amplitudeDeg, double wavelength, double period, double decay = 1.0) {
  TravellingWave w;
  w.amplitude = amplitudeDeg * kDeg;
  w.wavelength = wavelength;
  w.period = period;
  w.decay = decay;
  return w;
}

/// The signed turn of bone k (joint k → k+1) from +y about +z, in the posed chain.
double boneAngle(const CreaturePose& pose, int k) {
  const Vec3 d =
      pose.positions[static_cast<std::size_t>(k + 1)] - pose.positions[static_cast<std::size_t>(k)];
  return std::atan2(-d.x(), d.y());
}

}  // namespace

TEST(Wave, EveryBoneFollowsTheClosedForm) {
  Creature c = chain();
  c.parts[0].layers.set(waveLayer(wave(20, 0.5, 1.5, 0.4)));
  CreaturePose pose;
  for (const double t : {0.0, 0.37, 1.1, 2.9}) {
    evaluateCreature(c, t, pose);
    for (int k = 0; k < 20; ++k) {
      const double u = k / 20.0;
      const double closed = 20 * kDeg * std::pow(0.4, u) * std::sin(2 * M_PI * (u / 0.5 - t / 1.5));
      EXPECT_NEAR(boneAngle(pose, k), closed, 1e-12) << "bone " << k << " at t = " << t;
      // Bone lengths never change.
      EXPECT_NEAR((pose.positions[k + 1] - pose.positions[k]).norm(), 1.0, 1e-12);
    }
  }
}

TEST(Wave, TheCrestRunsFromRootToTipAtTheStatedWavelength) {
  Creature c = chain();
  const double W = 0.4, T = 2.0;
  c.parts[0].layers.set(waveLayer(wave(15, W, T)));
  CreaturePose now, later;
  // One bone's fraction (1/20) later along the chain is one bone's travel, T·(1/20)/W seconds on:
  // bone k + 1 then has the angle bone k had.
  const double step = T * (1.0 / 20.0) / W;
  evaluateCreature(c, 0.3, now);
  evaluateCreature(c, 0.3 + step, later);
  for (int k = 0; k + 1 < 20; ++k) EXPECT_NEAR(boneAngle(later, k + 1), boneAngle(now, k), 1e-12) << k;
  // Travelling the other way would not match: the tip-ward bone's old angle differs.
  double backward = 0.0;
  for (int k = 1; k < 20; ++k)
    backward = std::max(backward, std::abs(boneAngle(later, k - 1) - boneAngle(now, k)));
  EXPECT_GT(backward, 5 * kDeg);
  // At a fixed time the phase grows along the chain by 2π per W part lengths: bones 8 apart
  // (W = 0.4 of 20 bones) have the same angle.
  for (int k = 0; k + 8 < 20; ++k) EXPECT_NEAR(boneAngle(now, k + 8), boneAngle(now, k), 1e-12);
}

TEST(Wave, RidesOverTheBendAndCarriesTheDetails) {
  polyp::model::AnemoneOptions o;
  o.tentacles = 4;
  Creature c = polyp::model::buildAnemone(o);
  Part& body = c.parts[0];
  Stroke s;
  for (int k = 0; k <= 40; ++k) s.samples.push_back({k / 40.0, Vec3(30.0 * k / 40.0, 50, 0)});
  setOwnMotion(body, makeMotion(body, 15, s, {}, 0.0));
  CreaturePose bent, waved;
  evaluateBending(c, 0.6, bent);
  body.layers.set(waveLayer(wave(10, 2.0, 1.0)));  // half a wavelength along the body: its top swings
  evaluateBending(c, 0.6, waved);
  const auto offsets = c.jointOffsets();
  // Each body joint's frame is its bent frame turned by θ(u) about the wave's axis.
  double length = body.chainLength(), along = 0.0;
  for (int k = 0; k + 1 < body.jointCount(); ++k) {
    const Quat rel = bent.rotations[k].conjugate() * waved.rotations[k];
    const double closed = waveAngle(*waveOf(body), along / length, 0.6);
    EXPECT_NEAR(2 * std::atan2(rel.vec().dot(Vec3::UnitZ()), rel.w()), closed, 1e-9) << k;
    along += (body.restJoints[k + 1] - body.restJoints[k]).norm();
  }
  // A tentacle rides on the waving body: its root is on the body's posed top joint.
  const int top = offsets[0] + body.jointCount() - 1;
  const RigidTransform topFrame{waved.rotations[top], waved.positions[top]};
  EXPECT_GT((waved.positions[top] - bent.positions[top]).norm(), 1.0);
  for (std::size_t i = 1; i < c.parts.size(); ++i)
    EXPECT_LT((waved.positions[offsets[i]] - (topFrame * c.parts[i].attachment.offset).translation).norm(),
              1e-9);
}

TEST(Wave, LoopsWithoutASeam) {
  Scene scene;
  scene.creatures.push_back(chain());
  scene.creatures[0].parts[0].layers.set(waveLayer(wave(25, 0.7, 1.3)));
  scene.loopLength = 4.0;  // 3 periods of 1.333 s
  refreshDerived(scene);
  EXPECT_NEAR(waveLayerOf(scene.creatures[0].parts[0])->playedPeriod(), 4.0 / 3.0, 1e-12);
  for (const double t : {0.0, 0.41, 2.7}) {
    const ScenePose a = evaluate(scene, t), b = evaluate(scene, t + 4.0);
    for (std::size_t j = 0; j < a.creatures[0].positions.size(); ++j)
      EXPECT_LT((a.creatures[0].positions[j] - b.creatures[0].positions[j]).norm(), 1e-9);
  }
  EXPECT_NEAR(fittingLoopLength(scene), 1.3, 1e-12);
}

TEST(Wave, ARigidPartDoesNotWave) {
  Creature c = chain();
  c.parts[0].rigid = true;
  c.parts[0].layers.set(waveLayer(wave(25, 0.7, 1.3)));
  CreaturePose pose;
  evaluateCreature(c, 0.5, pose);
  for (int k = 0; k <= 20; ++k) EXPECT_LT((pose.positions[k] - Vec3(0, k, 0)).norm(), 1e-12);
}

TEST(Wave, RefusesWhatCannotPlay) {
  const auto refused = [](TravellingWave w, const char* what) {
    try {
      checkWave(w);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused(wave(10, 0.0, 1.0), "wavelength");
  refused(wave(10, 1.0, -1.0), "period");
  refused(wave(10, 1.0, 1.0, 0.0), "decay");
  refused(wave(NAN, 1.0, 1.0), "amplitude");
  TravellingWave w = wave(10, 1.0, 1.0);
  w.axis = Vec3::Zero();
  refused(w, "axis");
  EXPECT_NO_THROW(checkWave(wave(10, 1.0, 1.0)));
}

// The Wave tool: a wavy stroke drawn along a part gives its amplitude, wavelength and speed.
TEST(Wave, AWavyStrokeAlongThePartGivesItsWave) {
  const Creature c = chain();  // 20 units along +y
  Stroke s;
  const double W = 0.4, Y = 0.05;  // in part lengths
  for (int k = 0; k <= 200; ++k) {
    const double x = k / 200.0;
    s.samples.push_back({2.0 * x, Vec3(20.0 * Y * std::sin(2 * M_PI * x / W), 20.0 * x, 0.0)});
  }
  const TravellingWave w = waveFromStroke(c.parts[0].restJoints, s, 0.5);
  EXPECT_NEAR(w.wavelength, W, 0.1 * W);
  EXPECT_NEAR(w.amplitude, std::atan(2 * M_PI * Y / W), 0.1 * std::atan(2 * M_PI * Y / W));
  EXPECT_NEAR(w.period, W / 0.5, 0.1 * W / 0.5);  // drawn at half a part length a second
  EXPECT_NEAR(std::abs(w.axis.z()), 1.0, 1e-9);   // it waves in the x–y plane
  EXPECT_EQ(w.startTime, 0.5);
  // A straight stroke does not wave.
  Stroke straight;
  for (int k = 0; k <= 20; ++k) straight.samples.push_back({k * 0.05, Vec3(0.01 * k, k, 0)});
  EXPECT_THROW((void)waveFromStroke(c.parts[0].restJoints, straight), Error);
}
