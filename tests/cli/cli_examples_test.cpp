// The report's figures as example projects (issue 18): each data/examples/<name>/make.sh is run
// as a user would run it, with this build's polyp-cli, and its result checked against what the
// figure shows.

#include <iostream>
#include <set>

#include "../libanim/liveliness.h"
#include "cli_fixture.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/anim/sync.h"
#include "polyp/model/io/project_file.h"

using namespace polyp_cli_test;
using namespace polyp;

namespace {

const std::string kExamples = std::string(POLYP_TEST_DATA) + "/examples/";

/// Largest distance of any joint between t and t + loop.
double seam(const anim::Scene& scene, double t) {
  const anim::ScenePose a = anim::evaluate(scene, t), b = anim::evaluate(scene, t + scene.loopLength);
  double worst = 0.0;
  for (std::size_t j = 0; j < a.creatures[0].positions.size(); ++j)
    worst = std::max(worst, (a.creatures[0].positions[j] - b.creatures[0].positions[j]).norm());
  return worst;
}

anim::Vec3 tip(const anim::Scene& scene, const std::string& part, double t, bool secondary = true) {
  const anim::Creature& c = scene.creatures[0];
  const int p = c.findPart(part);
  anim::SceneSecondary s = scene.secondary;
  s.enabled = secondary;
  anim::CreaturePose pose;
  anim::evaluateCreature(c, t, pose, s);
  return pose.positions[static_cast<std::size_t>(c.jointOffsets()[p] + c.parts[p].jointCount() - 1)];
}

/// The root part's longest root→tip length over its shortest, at 40 times 0.1 s apart.
double lengthChange(const anim::Scene& scene) {
  double shortest = 1e9, longest = 0.0;
  for (int k = 0; k < 40; ++k) {
    const anim::ScenePose pose = anim::evaluate(scene, 0.1 * k);
    const auto& p = pose.creatures[0].positions;
    const double length = (p[20] - p[0]).norm();
    shortest = std::min(shortest, length), longest = std::max(longest, length);
  }
  return longest / shortest;
}

}  // namespace

class Example : public Cli {
 protected:
  /// Runs the example's script into the test folder and loads what it made.
  anim::Scene make(const std::string& name) {
    const std::string cmd = "POLYP_CLI=" + std::string(POLYP_CLI) + " sh " + kExamples + name + "/make.sh " +
                            path("").string() + " >" + path("out.txt").string() + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(path("out.txt"));
    anim::Scene scene = model::loadProject(path(name + ".polyp"));
    EXPECT_GT(scene.loopLength, 0.0) << name;
    for (double t : {0.1, 0.7}) EXPECT_LT(seam(scene, t), 1e-6) << name << ": a seam at t = " << t;
    return scene;
  }
};

// Figure 46/52: one stroke pasted to every tentacle, started by a current drawn left to right.
TEST_F(Example, ACurrentRunsThroughTheAnemonesTentacles) {
  const anim::Scene scene = make("current");
  const anim::Creature& c = scene.creatures[0];
  int animated = 0, ordered = 0, pairs = 0;
  for (const auto& p : c.parts) animated += ownMotion(p) ? 1 : 0;
  EXPECT_EQ(animated, 63);
  EXPECT_FALSE(ownMotion(c.parts[0]));  // the body stays still
  for (std::size_t a = 1; a < c.parts.size(); ++a) {
    for (std::size_t b = 1; b < c.parts.size(); ++b) {
      const double dx = c.parts[b].restFrame.translation.x() - c.parts[a].restFrame.translation.x();
      if (dx < 10.0) continue;  // b well right of a: the current reaches it later
      ++pairs;
      ordered += ownMotion(c.parts[b])->startTime > ownMotion(c.parts[a])->startTime ? 1 : 0;
    }
  }
  EXPECT_GT(pairs, 500);
  EXPECT_EQ(ordered, pairs);
}

// Issue 29: the current's body swung fast (0.6 of its length in 0.4 s and back) curls its hairs:
// the largest turn between consecutive bones at least 1.2°, the tips at least 5% of a hair's length
// off the leaning hair — by the motion it induces alone (the hairs' sway cleared) and with their
// sway, which the induced motion then takes over; a slower swing curls them less, none folds.
// (The induced motion was 0.4° and a nearly rigid lean.)
TEST_F(Example, AFastSwingOfTheCurrentsBodyCurlsItsHairs) {
  const anim::Scene scene = make("current");
  anim::Creature still = scene.creatures[0];
  for (std::size_t i = 1; i < still.parts.size(); ++i) still.parts[i].layers.clear();
  for (const bool sway : {false, true}) {
    double last = 1e9;
    for (const double seconds : {0.4, 1.0, 3.0}) {
      const anim::Creature c = test::swinging(sway ? scene.creatures[0] : still, seconds);
      const test::Liveliness l = test::overSwing(c, seconds);
      std::cout << (sway ? "swaying" : "still") << " hairs, a " << seconds << " s swing: " << l.bendDeg
                << "° between bones, curl " << l.curl << "\n";
      if (seconds == 0.4) {
        EXPECT_GT(l.bendDeg, 1.2) << sway;
        EXPECT_GT(l.curl, 0.05) << sway;
      }
      EXPECT_LT(l.bendDeg, 40.0);  // never a fold
      if (!sway) {
        EXPECT_LT(l.curl, last) << "a " << seconds << " s swing curls less than a faster one";
      }
      last = l.curl;
    }
  }
}

// Figure 47/53: the tentacles move with no stroke of their own, by the body's velocity skinning.
TEST_F(Example, TheTentaclesFollowTheBodyByVelocitySkinningAlone) {
  const anim::Scene scene = make("parent_skinning");
  const anim::Creature& c = scene.creatures[0];
  for (std::size_t k = 0; k < c.parts.size(); ++k) EXPECT_EQ((ownMotion(c.parts[k]) != nullptr), k == 0) << k;
  double trail = 0.0;
  for (double t = 0.0; t < scene.loopLength; t += scene.loopLength / 16)
    trail = std::max(trail, (tip(scene, "tentacle_1", t) - tip(scene, "tentacle_1", t, false)).norm());
  EXPECT_GT(trail, 2.0);  // units: the 31-unit tentacle trails behind the bending body
}

// Figures 50/51: each flower's petals share their timing, the flowers differ.
TEST_F(Example, FlowersCloseAtDifferentTimesTheirPetalsTogether) {
  const anim::Scene scene = make("flowers");
  const anim::Creature& c = scene.creatures[0];
  std::set<double> starts;
  for (int f = 0; f < 3; ++f) {
    const double first = ownMotion(c.parts[c.findPart("petal_" + std::to_string(f) + "_1")])->startTime;
    for (int k = 1; k <= 10; ++k) {
      const auto& m = ownMotion(c.parts[c.findPart("petal_" + std::to_string(f) + "_" + std::to_string(k))]);
      ASSERT_TRUE((m != nullptr)) << f << " " << k;
      EXPECT_DOUBLE_EQ(m->startTime, first) << "flower " << f << " petal " << k;
    }
    starts.insert(first);
  }
  EXPECT_EQ(starts.size(), 3u);
  EXPECT_FALSE(ownMotion(c.parts[c.findPart("stem_0")]));
  EXPECT_EQ(c.groups.size(), 4u);
}

// Figure 54: the same drive, mass-spring chains beside velocity-skinned ones.
TEST_F(Example, MassSpringBesideVelocitySkinning) {
  anim::Scene scene = make("mass_spring");
  const anim::Creature& c = scene.creatures[0];
  EXPECT_EQ(c.parts[c.findPart("tentacle_28")].secondary.model, anim::SecondaryModel::MassSpring);
  EXPECT_EQ(c.parts[c.findPart("tentacle_27")].secondary.model, anim::SecondaryModel::VelocitySkinning);
  anim::Scene skinned = scene;
  for (auto& p : skinned.creatures[0].parts) p.secondary.model = anim::SecondaryModel::VelocitySkinning;
  anim::refreshDerived(skinned);
  double apart = 0.0, same = 0.0;
  for (double t = 0.0; t < scene.loopLength; t += scene.loopLength / 12) {
    apart = std::max(apart, (tip(scene, "tentacle_28", t) - tip(skinned, "tentacle_28", t)).norm());
    same = std::max(same, (tip(scene, "tentacle_27", t) - tip(skinned, "tentacle_27", t)).norm());
  }
  EXPECT_GT(apart, 1.0);
  EXPECT_LT(same, 1e-9);
}

// Figure 55: five quick jiggles drawn, one even cycle extracted from them.
TEST_F(Example, AJiggleDrawnSeveralTimesIsOneExtractedCycle) {
  const anim::Scene scene = make("jiggle");
  const anim::Motion& m = *ownMotion(scene.creatures[0].parts[3]);
  const double drawn = m.stroke.samples.back().t;
  EXPECT_NEAR(drawn, 2.35, 1e-9);
  EXPECT_LT(m.trajectory.period(), drawn / 3.0);
  EXPECT_GT(m.trajectory.period(), drawn / 8.0);
}

// Issue 19: the euglena swims round its loop, its body sways and contracts, its flagellum waves,
// and its nucleus and eyespot are inner parts; the loop is seamless.
TEST_F(Example, TheEuglenaSwimsContractsAndBeats) {
  const anim::Scene scene = make("euglena");
  const anim::Creature& c = scene.creatures[0];
  ASSERT_TRUE(travelOf(c.parts[0]) && ownMotion(c.parts[0]) && waveOf(c.parts[1]));
  EXPECT_EQ(ownMotion(c.parts[0])->deform, anim::Deform::Both);
  EXPECT_EQ(c.parts[2].kind, anim::PartKind::Inner);
  EXPECT_EQ(c.parts[3].kind, anim::PartKind::Inner);
  EXPECT_EQ(scene.loopLength, 4.0);
  EXPECT_LT(1.0 / lengthChange(scene), 0.92);  // it contracts
  EXPECT_LT(seam(scene, 0.37), 1e-6);
}

// Issue 19: the jellyfish's bell stretches (read from its stroke along the axis) as it swims.
TEST_F(Example, TheJellyfishPulsesAsItSwims) {
  const anim::Scene scene = make("jellyfish");
  const anim::Creature& c = scene.creatures[0];
  ASSERT_TRUE(travelOf(c.parts[0]) && ownMotion(c.parts[0]));
  EXPECT_EQ(ownMotion(c.parts[0])->deform, anim::Deform::Stretch);
  for (std::size_t i = 1; i < c.parts.size(); ++i)
    EXPECT_TRUE((waveOf(c.parts[i]) != nullptr)) << c.parts[i].name;
  EXPECT_GT(lengthChange(scene), 1.3);
}

// Issue 19: one trajectory per joint — each tentacle sways from joint 10 and its tip curls on its
// own, pivoting on joint 10: up to the pivot it moves as the sway alone, past it the tip leaves
// the plane the sway keeps it in; the loop is seamless.
TEST_F(Example, TheTipsCurlAsTheTentaclesSway) {
  const anim::Scene scene = make("curl");
  anim::Creature swayOnly = scene.creatures[0];
  for (std::size_t i = 1; i < swayOnly.parts.size(); ++i) {
    const anim::Part& p = scene.creatures[0].parts[i];
    ASSERT_TRUE((ownMotion(p) != nullptr)) << p.name;
    ASSERT_EQ(jointMotions(p).size(), 1u) << p.name;
    EXPECT_EQ(jointMotions(p)[0]->from, ownMotion(p)->effector) << p.name;
    removeJointMotion(swayOnly.parts[i], jointMotions(p)[0]->effector);
  }
  double inner = 0.0, tip = 0.0;
  for (int k = 0; k < 12; ++k) {
    const double t = 0.25 * k;
    anim::CreaturePose a, b;
    anim::evaluateBending(scene.creatures[0], t, a);
    anim::evaluateBending(swayOnly, t, b);
    const auto offsets = swayOnly.jointOffsets();
    for (std::size_t i = 1; i < swayOnly.parts.size(); ++i) {
      const auto first = static_cast<std::size_t>(offsets[i]);
      for (int j = 0; j <= ownMotion(swayOnly.parts[i])->effector; ++j)
        inner = std::max(inner, (a.positions[first + j] - b.positions[first + j]).norm());
      // The sway bends the tentacle in its plane through the rest axis: the tip's distance from it.
      const anim::Vec3 normal =
          (b.positions[first + 20] - b.positions[first]).cross(b.positions[first + 10] - b.positions[first]);
      if (normal.norm() > 1e-6)
        tip =
            std::max(tip, std::abs((a.positions[first + 20] - b.positions[first]).dot(normal.normalized())));
    }
  }
  std::cout << "curl: up to the pivot within " << inner << " of the sway alone; the tip " << tip
            << " out of the sway's plane\n";
  EXPECT_LT(inner, 1e-9);
  EXPECT_GT(tip, 3.0);  // of a 30-unit tentacle, the curl 10 units wide
  EXPECT_LT(seam(scene, 0.41), 1e-6);
}

// Issue 30's measure, as a user runs it: polyp-cli collisions samples the loop and says where
// parts pass through each other. The jellyfish's tentacles undulate through its contracting bell
// (the issue measured 11 of 12 samples, 3.5 thinner radii deep); the flowers' petals never meet.
TEST_F(Example, TheCollisionSurveySaysWhichPartsPassThroughWhich) {
  make("jellyfish");
  const Result jelly = run("collisions " + path("jellyfish.polyp").string() + " --json");
  ASSERT_EQ(jelly.code, 0) << jelly.err;
  const Json survey = Json::parse(jelly.out);
  EXPECT_EQ(survey["samples"], 12);
  EXPECT_GE(survey["frames_through"].get<int>(), 8);
  EXPECT_GT(survey["deepest"].get<double>(), 1.0);
  ASSERT_FALSE(survey["pairs"].empty());
  for (const Json& pair : survey["pairs"]) {
    EXPECT_EQ(pair[0], "bell");
    EXPECT_EQ(pair[1].get<std::string>().rfind("tentacle_", 0), 0u) << pair;
  }
  make("flowers");
  const Json flowers = Json::parse(run("collisions " + path("flowers.polyp").string() + " --json").out);
  EXPECT_EQ(flowers["frames_through"], 0);
  EXPECT_TRUE(flowers["pairs"].empty());
  const Result text = run("collisions " + path("jellyfish.polyp").string() + " --samples 4");
  EXPECT_NE(text.out.find("bell through tentacle_"), std::string::npos) << text.out;
  EXPECT_NE(run("collisions " + path("jellyfish.polyp").string() + " --samples 0").code, 0);
}
