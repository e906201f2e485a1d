// The project file's motion across versions (issue 19's kinds in versions 8 and 9, issue 27's
// layers in version 10): every kind round-trips and plays the same; a bad one is refused naming
// where; the fixtures of every version 9 kind load into layers and pose as they did.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/wave.h"
#include "project_test_helpers.h"

using namespace polyp;
using namespace project_test;

// Version 8 (issue 19): a part's travelling wave round-trips (same bytes) and plays the same; a
// wave that cannot play is refused naming where.
TEST(ProjectFile, WavesRoundTripAndBadOnesAreRefused) {
  anim::Scene scene = animatedScene();
  anim::TravellingWave w;
  w.amplitude = 0.4;
  w.wavelength = 0.6;
  w.period = 1.25;
  w.decay = 0.5;
  w.startTime = 0.3;
  w.axis = anim::Vec3(1, 0, 0);
  scene.creatures[0].parts[1].layers.set(waveLayer(w));
  const std::string bytes = model::serializeProject(scene);
  const anim::Scene back = model::parseProject(bytes);
  EXPECT_EQ(model::serializeProject(back), bytes);
  ASSERT_TRUE((waveOf(back.creatures[0].parts[1]) != nullptr));
  EXPECT_EQ(*waveOf(back.creatures[0].parts[1]), w);
  EXPECT_FALSE((waveOf(back.creatures[0].parts[0]) != nullptr));
  const anim::ScenePose a = anim::evaluate(scene, 0.7), b = anim::evaluate(back, 0.7);
  EXPECT_EQ(a.creatures[0].positions, b.creatures[0].positions);

  auto doc = nlohmann::json::parse(bytes);
  const std::size_t wave = layerIndex(doc, 1, "wave");
  doc["scene"]["creatures"][0]["parts"][1]["layers"][wave]["period"] = 0.0;
  EXPECT_NE(parseError(doc.dump())
                .find("parts[1].layers[" + std::to_string(wave) + "]: wave period: 0 s must be positive"),
            std::string::npos)
      << parseError(doc.dump());
}

// Version 8: made by `polyp-cli demo anemone --tentacles 4`, then `polyp-cli wave --part tentacle_1
// --amplitude 30 --wavelength 0.6 --period 1.2 --decay 0.5` (tests/fixtures/make_v8.sh).
TEST(ProjectFile, Version8FixtureKeepsItsWave) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v8_wave.polyp");
  const auto& c = scene.creatures.at(0);
  ASSERT_TRUE((waveOf(c.parts.at(2)) != nullptr));
  EXPECT_NEAR(waveOf(c.parts[2])->amplitude, 30 * M_PI / 180, 1e-12);
  EXPECT_EQ(waveOf(c.parts[2])->period, 1.2);
  expectPoseAsSaved(scene, "v8_wave");
}

// Version 9 (issue 19): per-joint motions round-trip (same bytes) and play the same; one that
// cannot be (a pivot past its effector, two on one joint, one that stretches) is refused naming where.
TEST(ProjectFile, JointMotionsRoundTripAndBadOnesAreRefused) {
  anim::Scene scene = animatedScene();
  anim::Part& t = scene.creatures[0].parts[2];
  anim::Stroke s;
  for (int k = 0; k <= 20; ++k)
    s.samples.push_back(
        {k * 0.03, t.restJoints[18] + anim::Vec3(3 * std::sin(k * 0.3), 0, 3 * std::cos(k * 0.3))});
  anim::setJointMotion(t, anim::makeJointMotion(t, 14, 18, s, {}, 0.2));
  const std::string bytes = model::serializeProject(scene);
  const anim::Scene back = model::parseProject(bytes);
  EXPECT_EQ(model::serializeProject(back), bytes);
  ASSERT_EQ(jointMotions(back.creatures[0].parts[2]).size(), 1u);
  EXPECT_EQ(jointMotions(back.creatures[0].parts[2])[0]->from, 14);
  EXPECT_EQ(jointMotions(back.creatures[0].parts[2])[0]->effector, 18);
  const anim::ScenePose a = anim::evaluate(scene, 0.7), b = anim::evaluate(back, 0.7);
  EXPECT_EQ(a.creatures[0].positions, b.creatures[0].positions);

  // Made rigid afterwards (Properties → Rigid), the part keeps them in the file; they do not play.
  anim::Scene rigid = scene;
  rigid.creatures[0].parts[2].rigid = true;
  const anim::Scene rigidBack = model::parseProject(model::serializeProject(rigid));
  EXPECT_EQ(jointMotions(rigidBack.creatures[0].parts[2]).size(), 1u);

  const auto doc = nlohmann::json::parse(bytes);
  const std::size_t k = layerIndex(doc, 2, "per_joint");
  const std::string at = "parts[2].layers[" + std::to_string(k) + "]";
  const auto refusal = [&](const std::string& key, const nlohmann::json& value) {
    auto bad = doc;
    bad["scene"]["creatures"][0]["parts"][2]["layers"][k][key] = value;
    return parseError(bad.dump());
  };
  EXPECT_NE(refusal("pivot", 18).find(at + ": effector 18 does not lie past pivot joint 18"),
            std::string::npos)
      << refusal("pivot", 18);
  EXPECT_NE(refusal("deform", "stretch").find(at + ".deform: a per-joint motion bends"), std::string::npos)
      << refusal("deform", "stretch");
  auto twice = doc;
  auto& list = twice["scene"]["creatures"][0]["parts"][2]["layers"];
  list.push_back(list[k]);
  EXPECT_NE(parseError(twice.dump()).find("the part has the per-joint motion of joint 18 twice"),
            std::string::npos)
      << parseError(twice.dump());
}

// Version 9: a stretching clip (imported from a stretching export) keeps its stretches, which
// scale the chain as they play; one outside [0.25, 4] is refused naming where.
TEST(ProjectFile, ClipStretchesRoundTripAndPlay) {
  anim::Scene scene = animatedScene();
  anim::Part& t = scene.creatures[0].parts[1];
  auto k = std::make_shared<anim::Keyframes>();
  k->joints = t.jointCount();
  k->times = {0.0, 1.0};
  k->rotations.assign(2 * static_cast<std::size_t>(k->joints), anim::Quat::Identity());
  k->shifts.assign(2, anim::Vec3::Zero());
  k->stretches = {1.0, 1.5};
  t.layers.set(clipLayer(k));
  const std::string bytes = model::serializeProject(scene);
  const anim::Scene back = model::parseProject(bytes);
  EXPECT_EQ(model::serializeProject(back), bytes);
  ASSERT_TRUE(clipOf(back.creatures[0].parts[1]));
  EXPECT_EQ(clipOf(back.creatures[0].parts[1])->stretches, k->stretches);
  anim::CreaturePose pose;
  anim::evaluateBending(back.creatures[0], 0.5, pose);  // halfway: s = 1.25
  const int first = back.creatures[0].jointOffsets()[1];
  const double reach = (pose.positions[first + t.jointCount() - 1] - pose.positions[first]).norm();
  EXPECT_NEAR(reach, 1.25 * (t.restJoints.back() - t.restJoints.front()).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(pose.stretches[static_cast<std::size_t>(first)], 1.25);

  k->stretches = {1.0, 5.0};
  const std::string bad = model::serializeProject(scene);
  EXPECT_NE(parseError(bad).find("parts[1].layers[0]: a keyframe stretch of 5 is outside [0.25, 4]"),
            std::string::npos)
      << parseError(bad);
}

// Version 9: made by tests/fixtures/make_v9.sh (`polyp-cli stroke --pivot`).
TEST(ProjectFile, Version9FixtureKeepsItsJointMotion) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v9_joint_motion.polyp");
  const auto& c = scene.creatures.at(0);
  ASSERT_EQ(jointMotions(c.parts.at(2)).size(), 1u);
  EXPECT_EQ(jointMotions(c.parts[2])[0]->from, 10);
  EXPECT_EQ(jointMotions(c.parts[2])[0]->effector, 20);
  expectPoseAsSaved(scene, "v9_joint_motion");
}

// Version 9 of every motion kind (tests/fixtures/make_v9_kinds.sh, written by the last Polyp that
// wrote version 9): the slots load into motion layers, one a kind, and play the poses they played
// then within 1e-12; saved again (version 10, `layers`), the same bytes come back and the same
// poses.
TEST(ProjectFile, Version9KindsLoadIntoLayersAndPlayAsThen) {
  for (const std::string name : {"v9_kinds", "v9_clip"}) {
    const anim::Scene scene =
        model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/" + name + ".polyp");
    for (const std::string t : {"0.5", "1.3"}) expectPoseAsSaved(scene, name, t);
    const std::string bytes = model::serializeProject(scene);
    EXPECT_EQ(nlohmann::json::parse(bytes)["version"], model::kProjectVersion);
    const anim::Scene back = model::parseProject(bytes);
    EXPECT_EQ(model::serializeProject(back), bytes) << name;
    for (const std::string t : {"0.5", "1.3"}) expectPoseAsSaved(back, name, t);
  }
  const anim::Scene kinds =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v9_kinds.polyp");
  const auto& c = kinds.creatures.at(0);
  auto kindsOf = [&](const std::string& part) {
    std::vector<std::string> out;
    for (const anim::MotionLayer& layer : c.parts.at(static_cast<std::size_t>(c.findPart(part))).layers)
      out.push_back(layer.info().kind);
    return out;
  };
  using Kinds = std::vector<std::string>;
  EXPECT_EQ(kindsOf("body"), (Kinds{"bend", "travel"}));
  EXPECT_EQ(kindsOf("tentacle_0"), Kinds{"bend"});
  EXPECT_TRUE(c.parts[1].layers.lead()->isSynced());
  EXPECT_EQ(kindsOf("tentacle_1"), Kinds{"stretch"});
  EXPECT_EQ(kindsOf("tentacle_2"), Kinds{"both"});
  EXPECT_EQ(kindsOf("tentacle_3"), (Kinds{"bend", "per-joint"}));
  EXPECT_EQ(kindsOf("tentacle_4"), Kinds{"wave"});
  EXPECT_EQ(kindsOf("tentacle_5"), Kinds{"bend"});
  const anim::Scene clip =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v9_clip.polyp");
  for (const anim::Part& p : clip.creatures.at(0).parts) {
    ASSERT_EQ(p.layers.size(), 1u) << p.name;
    EXPECT_EQ(p.layers[0].info().kind, "clip") << p.name;
  }
  EXPECT_TRUE(
      clip.creatures[0].parts[1].layers.stretches(clip.creatures[0].parts[1]));  // tentacle_0 stretched
}

// Version 9's slots are checked as they were: a second per-joint motion on one joint is refused
// naming its place.
TEST(ProjectFile, Version9SlotsAreCheckedWhereTheyAre) {
  auto doc = nlohmann::json::parse(
      model::readFile(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v9_kinds.polyp"));
  ASSERT_EQ(doc["version"], 9);
  auto& list = doc["scene"]["creatures"][0]["parts"][4]["joint_motions"];
  ASSERT_EQ(list.size(), 1u);
  list.push_back(list[0]);
  EXPECT_NE(parseError(doc.dump())
                .find("parts[4].joint_motions[1].effector: another per-joint motion moves this joint"),
            std::string::npos)
      << parseError(doc.dump());
}
