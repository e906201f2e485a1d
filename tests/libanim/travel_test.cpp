// Travel (issue 19): a stroke drawn from a root part's root moves the whole creature along it,
// cyclically; velocity skinning extended to translation makes the details trail against the
// velocity; the loop stays seamless.

#include <gtest/gtest.h>

#include <cmath>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/sync.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp::anim;

namespace {

Creature anemone() {
  polyp::model::AnemoneOptions o;
  o.tentacles = 6;
  return polyp::model::buildAnemone(o);
}

/// A circle of radius r in the part's x–z plane, drawn from the root in `seconds`.
Stroke circle(double r, double seconds) {
  Stroke s;
  for (int k = 0; k <= 80; ++k) {
    const double a = 2 * M_PI * k / 80.0;
    s.samples.push_back({seconds * k / 80.0, Vec3(r * std::cos(a) - r, 0, r * std::sin(a))});
  }
  return s;
}

/// Out along +x to x = 60 in `seconds`, then (ping-pong) back.
Stroke line(double seconds) {
  Stroke s;
  for (int k = 0; k <= 40; ++k) s.samples.push_back({seconds * k / 40.0, Vec3(60.0 * k / 40.0, 0, 0)});
  return s;
}

double distanceToPolyline(const Vec3& p, const std::vector<Vec3>& line) {
  double best = INFINITY;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec3 d = line[k + 1] - line[k];
    const double f = std::clamp((p - line[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (line[k] + f * d)).norm());
  }
  return best;
}

}  // namespace

TEST(Travel, TheRootFollowsItsStrokeAndTheCreatureComesAlong) {
  Creature c = anemone();
  CreaturePose still, pose;
  evaluateBending(c, 0.0, still);  // at rest, before it travels
  Part& body = c.parts[0];
  body.layers.set(travelLayer(makeTravel(body, circle(20, 2.0), {}, 0.5)));
  std::vector<Vec3> drawn;
  for (const auto& s : travelOf(body)->stroke.samples) drawn.push_back(c.placement * body.restFrame * s.p);
  const auto offsets = c.jointOffsets();
  double farthest = 0.0;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.5 + 2.0 * k / 20.0;
    evaluateBending(c, t, pose);
    const Vec3 root = pose.positions[0];
    // On the drawn path (the smoothing of every stroke takes a little off the circle).
    EXPECT_LT(distanceToPolyline(root, drawn), 0.04 * 20) << "t = " << t;
    farthest = std::max(farthest, (root - still.positions[0]).norm());
    // Everything moved by the same shift: the creature comes along, unbent.
    for (std::size_t j = 0; j < pose.positions.size(); j += 7)
      EXPECT_LT(((pose.positions[j] - root) - (still.positions[j] - still.positions[0])).norm(), 1e-9);
  }
  EXPECT_GT(farthest, 35.0);      // the circle's diameter is 40
  evaluateBending(c, 0.5, pose);  // where its cycle starts, the creature is where it stood
  EXPECT_LT((pose.positions[offsets[1]] - still.positions[offsets[1]]).norm(), 1e-9);
}

TEST(Travel, TheTentaclesTrailAgainstTheVelocity) {
  Creature c = anemone();
  Part& body = c.parts[0];
  StrokeProcessing pingpong;
  pingpong.loop = LoopMode::PingPong;
  body.layers.set(travelLayer(makeTravel(body, line(1.0), pingpong, 0.0)));
  const auto offsets = c.jointOffsets();
  CreaturePose rigid, trailing, before, after;
  for (const double t : {0.5, 1.5}) {  // out at full speed, then back
    evaluateBending(c, t, rigid);
    evaluateCreature(c, t, trailing);
    evaluateBending(c, t - 0.01, before);
    evaluateBending(c, t + 0.01, after);
    const Vec3 velocity = (after.positions[0] - before.positions[0]) / 0.02;
    ASSERT_GT(velocity.norm(), 30.0);
    for (std::size_t i = 1; i < c.parts.size(); ++i) {
      const std::size_t tip = static_cast<std::size_t>(offsets[i] + c.parts[i].jointCount() - 1);
      const Vec3 lag = trailing.positions[tip] - rigid.positions[tip];
      EXPECT_LT(lag.dot(velocity.normalized()), -1.0) << c.parts[i].name << " at t = " << t;
      // The root of each tentacle rides on the body: only what is past it trails.
      EXPECT_LT((trailing.positions[offsets[i]] - rigid.positions[offsets[i]]).norm(), 1e-9);
    }
  }
}

TEST(Travel, LoopsWithoutASeam) {
  Scene scene;
  scene.creatures.push_back(anemone());
  Part& body = scene.creatures[0].parts[0];
  body.layers.set(travelLayer(makeTravel(body, circle(15, 2.3), {}, 0.2)));
  scene.loopLength = 4.0;
  refreshDerived(scene);
  EXPECT_NEAR(travelOf(scene.creatures[0].parts[0])->playedLength(), 2.0, 1e-9);
  for (const double t : {0.0, 0.77, 3.1}) {
    const ScenePose a = evaluate(scene, t), b = evaluate(scene, t + 4.0);
    for (std::size_t j = 0; j < a.creatures[0].positions.size(); ++j)
      EXPECT_LT((a.creatures[0].positions[j] - b.creatures[0].positions[j]).norm(), 1e-6) << j;
  }
}

TEST(Travel, OnlyARootPartTravels) {
  Creature c = anemone();
  try {
    (void)makeTravel(c.parts[1], circle(5, 1.0), {}, 0.0);
    ADD_FAILURE() << "a tentacle travelled";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("only a root part travels"), std::string::npos) << e.what();
  }
}
