#include "polyp/model/io/project_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/model/core/atomic_file.h"
#include "polyp/model/scenes/anemone.h"
#include "project_test_helpers.h"

using namespace polyp;
using namespace project_test;

TEST(ProjectFile, RoundTripKeepsEverythingAndBytesAreStable) {
  const anim::Scene scene = animatedScene();
  const std::string first = model::serializeProject(scene);
  const anim::Scene loaded = model::parseProject(first);
  EXPECT_EQ(model::serializeProject(loaded), first);
  const auto& a = scene.creatures[0];
  const auto& b = loaded.creatures[0];
  ASSERT_EQ(b.parts.size(), a.parts.size());
  ASSERT_TRUE((ownMotion(b.parts[2]) != nullptr));
  EXPECT_EQ(ownMotion(b.parts[2])->stroke, ownMotion(a.parts[2])->stroke);  // the raw stroke is kept
  EXPECT_EQ(ownMotion(b.parts[2])->processing, ownMotion(a.parts[2])->processing);
  EXPECT_EQ(ownMotion(b.parts[2])->trajectory.points, ownMotion(a.parts[2])->trajectory.points);
  EXPECT_EQ(ownMotion(b.parts[2])->effector, 14);
  EXPECT_EQ(ownMotion(b.parts[2])->startTime, 0.75);
  EXPECT_EQ(b.skin.restVertices, a.skin.restVertices);
  EXPECT_EQ(b.skin.weights, a.skin.weights);
  EXPECT_EQ(b.parts[3].attachment, a.parts[3].attachment);
}

TEST(ProjectFile, RefusesForeignTruncatedAndCorruptFiles) {
  const std::string good = model::serializeProject(animatedScene());
  EXPECT_EQ(parseError("{\"hello\": 1}"), "not a Polyp project (no \"format\": \"polyp\")");
  EXPECT_NE(parseError(good.substr(0, good.size() / 2)).find("not valid JSON"), std::string::npos);
  EXPECT_NE(parseError("").find("not valid JSON"), std::string::npos);

  std::string newer = good;
  const std::string next = std::to_string(model::kProjectVersion + 1);
  const std::string version = "\"version\": " + std::to_string(model::kProjectVersion);
  newer.replace(newer.find(version), version.size(), "\"version\": " + next);
  EXPECT_EQ(parseError(newer), "version " + next + " was written by a newer Polyp; this one reads up to " +
                                   std::to_string(model::kProjectVersion));

  std::string badEffector = good;
  badEffector.replace(badEffector.find("\"effector\": 14"), 14, "\"effector\": 99");
  EXPECT_NE(
      parseError(badEffector).find("scene.creatures[0].parts[2].layers[0]: effector 99 is out of range"),
      std::string::npos)
      << parseError(badEffector);

  std::string badBlob = good;
  const auto at = badBlob.find("\"weights_f32x4\": \"") + 18;
  badBlob[at] = '!';
  EXPECT_NE(
      parseError(badBlob).find("scene.creatures[0].mesh.weights_f32x4: base64 text has a bad character"),
      std::string::npos);
}

TEST(ProjectFile, FuzzedBytesNeverCrash) {
  const std::string good = model::serializeProject(animatedScene());
  std::uint64_t state = 12345;
  for (int trial = 0; trial < 300; ++trial) {
    std::string bytes = good;
    for (int k = 0; k < 1 + trial % 7; ++k) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      bytes[(state >> 33) % bytes.size()] = static_cast<char>((state >> 20) & 0xff);
    }
    try {
      const anim::Scene s = model::parseProject(bytes);
      EXPECT_EQ(s.creatures.size(), 1u);  // a harmless flip (inside a number, say) may still load
    } catch (const anim::Error&) {
    }
  }
}

TEST(ProjectFile, SaveIsAtomicAndAFailedSaveLeavesTheOldFile) {
  const auto dir = std::filesystem::temp_directory_path() / "polyp_project_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "scene.polyp";
  model::saveProject(animatedScene(), path);
  const std::string before = model::readFile(path);
  EXPECT_EQ(model::loadProject(path).creatures[0].parts.size(), 5u);
  EXPECT_THROW(model::saveProject(animatedScene(), dir / "missing" / "x.polyp"), anim::Error);
  EXPECT_EQ(model::readFile(path), before);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  try {
    model::loadProject(dir / "nope.polyp");
    FAIL();
  } catch (const anim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(ProjectFile, SecondarySettingsRoundTrip) {
  anim::Scene scene = animatedScene();
  scene.secondary = {false, 0.5};
  scene.creatures[0].parts[1].secondary = {false, anim::SecondaryModel::MassSpring, 0.25, 2.5, 0.1, 0.9, {}};
  const anim::Scene loaded = model::parseProject(model::serializeProject(scene));
  EXPECT_EQ(loaded.secondary, scene.secondary);
  EXPECT_EQ(loaded.creatures[0].parts[1].secondary, scene.creatures[0].parts[1].secondary);
  EXPECT_EQ(loaded.creatures[0].parts[2].secondary, anim::SecondarySettings{});
}

// Every released version stays loadable: the version-1 fixture gives the pose it gave then.
TEST(ProjectFile, Version1FixtureLoadsAndPosesAsItDid) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v1_anemone.polyp");
  ASSERT_EQ(scene.creatures.size(), 1u);
  ASSERT_EQ(scene.creatures[0].parts.size(), 3u);
  EXPECT_TRUE((ownMotion(scene.creatures[0].parts[2]) != nullptr));
  EXPECT_EQ(scene.secondary, anim::SceneSecondary{});  // version 1 predates secondary motion: defaults
  const auto expected = nlohmann::json::parse(
      model::readFile(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v1_anemone.pose_t0.5.json"));
  anim::CreaturePose pose;
  anim::evaluateBending(scene.creatures[0], 0.5, pose);
  std::size_t j = 0;
  for (const auto& part : expected["parts"]) {
    for (const auto& p : part["joints"]) {
      EXPECT_NEAR((pose.positions[j] - anim::Vec3(p[0], p[1], p[2])).norm(), 0.0, 1e-12) << j;
      ++j;
    }
  }
  EXPECT_EQ(j, pose.positions.size());
}

TEST(ProjectFile, Version2FixtureKeepsItsSecondarySettings) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v2_anemone.polyp");
  const auto& parts = scene.creatures.at(0).parts;
  EXPECT_EQ(parts[1].secondary.inducedGain, 2.5);
  EXPECT_EQ(parts[1].secondary.blendLow, 0.2);
  EXPECT_EQ(parts[2].secondary, anim::SecondarySettings{});
  ASSERT_TRUE((ownMotion(parts[2]) != nullptr));
  EXPECT_EQ(ownMotion(parts[2])->processing,
            anim::StrokeProcessing{});  // version 2 predates clean path, cycles, speed
  // The motion it played when it was saved, secondary motion included.
  expectPoseAsSaved(scene, "v2_anemone");
}

// Version 3 (stroke processing, edits, sync, orientation, mirror, scene loop; no groups).
TEST(ProjectFile, Version3FixtureLoadsWithoutGroupsAndPosesAsItDid) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v3_anemone.polyp");
  const auto& c = scene.creatures.at(0);
  EXPECT_TRUE(c.groups.empty());
  EXPECT_EQ(scene.loopLength, 3.0);
  ASSERT_TRUE((ownMotion(c.parts.at(2)) != nullptr));
  EXPECT_TRUE(ownMotion(c.parts[2])->mirror.has_value());
  EXPECT_TRUE(ownMotion(c.parts[0])->processing.cleanPath);
  expectPoseAsSaved(scene, "v3_anemone");
}

TEST(ProjectFile, Version4FixtureKeepsItsGroupsAndPoses) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v4_coral.polyp");
  const auto& c = scene.creatures.at(0);
  ASSERT_EQ(c.groups.size(), 3u);
  EXPECT_EQ(c.groups[2].name, "flowers");
  EXPECT_EQ(c.groups[2].groups, (std::vector<int>{0, 1}));
  EXPECT_TRUE(scene.painting.empty());  // version 4 predates painting
  expectPoseAsSaved(scene, "v4_coral");
}

TEST(ProjectFile, Version5FixtureLoadsWithoutCameraOrKeyframesAndPoses) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v5_anemone.polyp");
  EXPECT_FALSE(scene.camera.has_value());
  EXPECT_EQ(scene.loopLength, 6.0);
  const auto& c = scene.creatures.at(0);
  EXPECT_FALSE(c.parts.at(3).secondary.enabled);
  for (const auto& p : c.parts) EXPECT_FALSE(clipOf(p)) << p.name;
  expectPoseAsSaved(scene, "v5_anemone");
}

TEST(ProjectFile, Version6FixtureKeepsItsImportedClip) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v6_imported.polyp");
  const auto& c = scene.creatures.at(0);
  ASSERT_EQ(c.parts.size(), 5u);
  for (const auto& p : c.parts) {
    ASSERT_TRUE(clipOf(p)) << p.name;
    EXPECT_EQ(clipOf(p)->times.size(), 61u);  // 6 s at 10 fps, both ends
  }
  EXPECT_EQ(scene.tools, anim::ToolSettings{});
  expectPoseAsSaved(scene, "v6_imported");
}

// Version 10 (tests/fixtures/make_v10.sh, by the last Polyp that wrote it): Blender's textured
// creature imported when textures were dropped, a drawn bend over one clip. It loads in clay
// (no look), poses as it did, and saves as the current version.
TEST(ProjectFile, Version10FixtureLoadsInClayAndPosesAsItDid) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v10_imported.polyp");
  ASSERT_EQ(scene.creatures.size(), 1u);
  EXPECT_TRUE(scene.creatures[0].skin.look.empty());
  EXPECT_EQ(scene.creatures[0].parts.at(2).layers.size(), 2u);  // its clip and the drawn bend
  expectPoseAsSaved(scene, "v10_imported");
  const auto saved = nlohmann::json::parse(model::serializeProject(scene));
  EXPECT_EQ(saved["version"], model::kProjectVersion);
  EXPECT_FALSE(saved["scene"]["creatures"][0]["mesh"].contains("image"));
}

// Version 6: the saved view and imported keyframes come back exactly (same bytes on a second
// save); keyframes that do not fit their chain are refused, naming the part.
TEST(ProjectFile, CameraAndKeyframesRoundTrip) {
  anim::Scene scene = animatedScene();
  scene.camera = anim::ViewCamera{{10, 20, 300}, {0, 30, 0}, {0, 1, 0}, 35.0};
  scene.tools = {.brushWidth = 7.5, .paintOutline = true, .exportFps = 24.0};
  anim::Part& t = scene.creatures[0].parts[1];
  auto k = std::make_shared<anim::Keyframes>();
  k->joints = t.jointCount();
  k->times = {0.0, 0.5, 1.0};
  for (int s = 0; s < 3; ++s) {
    for (int j = 0; j < k->joints; ++j)
      k->rotations.push_back(anim::Quat(Eigen::AngleAxisd(0.1 * s * j / k->joints, anim::Vec3::UnitZ())));
    k->shifts.push_back(anim::Vec3::Zero());
  }
  t.layers.set(clipLayer(k));
  removeOwnMotion(t);
  const std::string bytes = model::serializeProject(scene);
  const anim::Scene back = model::parseProject(bytes);
  EXPECT_EQ(model::serializeProject(back), bytes);
  ASSERT_TRUE(back.camera.has_value());
  EXPECT_EQ(*back.camera, *scene.camera);
  EXPECT_EQ(back.tools, scene.tools);
  ASSERT_TRUE(clipOf(back.creatures[0].parts[1]));
  EXPECT_EQ(*clipOf(back.creatures[0].parts[1]), *k);
  // The keyframes play: the tip is where the last sample puts it.
  anim::CreaturePose a, b;
  anim::evaluateCreature(scene.creatures[0], 0.5, a);
  anim::evaluateCreature(back.creatures[0], 0.5, b);
  EXPECT_EQ(a.positions, b.positions);
  anim::Creature still = scene.creatures[0];
  still.parts[1].layers.clear();
  anim::CreaturePose rest;
  anim::evaluateCreature(still, 0.5, rest);
  const int tip = scene.creatures[0].jointOffsets()[1] + t.jointCount() - 1;
  EXPECT_GT((a.positions[tip] - rest.positions[tip]).norm(), 1.0);  // the clip bends tentacle_0
  auto wrong = std::make_shared<anim::Keyframes>(*k);
  wrong->joints = 3;
  wrong->rotations.resize(9);
  scene.creatures[0].parts[1].layers.set(clipLayer(wrong));
  const std::string bad = model::serializeProject(scene);
  try {
    (void)model::parseProject(bad);
    FAIL();
  } catch (const anim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("keyframes for 3 joints on a chain of"), std::string::npos)
        << e.what();
  }
}

TEST(ProjectFile, PaintedStrokesRoundTripAndBadOnesAreRefused) {
  anim::Scene scene = animatedScene();
  anim::PaintStroke body;
  body.points = {{0, 0}, {0, 40}};
  body.width = 20;
  anim::PaintStroke outline;
  outline.outline = true;
  outline.points = {{-5, 0}, {5, 0}, {5, 3}, {-5, 3}};
  outline.origin = anim::Vec3(1, 2, 3);
  outline.right = anim::Vec3(0, 0, 1);
  body.id = 0;
  body.widths = {20, 12};  // tapering (issue 17)
  outline.id = 3;
  scene.painting = {body, outline};
  scene.creatures[0].parts[2].rigid = true;
  scene.creatures[0].parts[1].paintStroke = 3;  // rigged from the outline
  const std::string bytes = model::serializeProject(scene);
  const anim::Scene loaded = model::parseProject(bytes);
  EXPECT_EQ(loaded.painting, scene.painting);
  EXPECT_EQ(loaded.creatures[0].parts[1].paintStroke, 3);
  EXPECT_EQ(loaded.creatures[0].parts[0].paintStroke, -1);
  EXPECT_TRUE(loaded.creatures[0].parts[2].rigid);
  EXPECT_FALSE(loaded.creatures[0].parts[1].rigid);
  EXPECT_EQ(model::serializeProject(loaded), bytes);
  auto doc = nlohmann::json::parse(bytes);
  doc["scene"]["painting"][0]["width"] = -3;
  try {
    (void)model::parseProject(doc.dump());
    FAIL();
  } catch (const anim::Error& e) {
    EXPECT_STREQ(e.what(),
                 "scene.painting[0]: the brush width must be positive and at most 1e+06 (it is -3)");
  }
  doc = nlohmann::json::parse(bytes);
  doc["scene"]["painting"][1]["id"] = 0;
  try {
    (void)model::parseProject(doc.dump());
    FAIL();
  } catch (const anim::Error& e) {
    EXPECT_STREQ(e.what(), "scene.painting[1].id: stroke id 0 is used twice");
  }
}

TEST(ProjectFile, GroupsOfGroupsRoundTrip) {
  anim::Scene scene = animatedScene();
  auto& c = scene.creatures[0];
  c.groups = {{"left", {1}, {}}, {"right", {2}, {}}, {"both", {0}, {0, 1}}};
  const std::string bytes = model::serializeProject(scene);
  const anim::Scene loaded = model::parseProject(bytes);
  EXPECT_EQ(loaded.creatures[0].groups, c.groups);
  EXPECT_EQ(model::serializeProject(loaded), bytes);
}

TEST(ProjectFile, BadGroupsAreRefusedWithWhere) {
  anim::Scene scene = animatedScene();
  scene.creatures[0].groups = {{"a", {1}, {}}, {"b", {2}, {0}}};
  auto doc = nlohmann::json::parse(model::serializeProject(scene));
  auto refused = [&](const nlohmann::json& bad, const std::string& why) {
    try {
      (void)model::parseProject(bad.dump());
      ADD_FAILURE() << "accepted: " << why;
    } catch (const anim::Error& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  auto cycle = doc;
  cycle["scene"]["creatures"][0]["groups"][0]["groups"] = {"b"};  // a ⊃ b ⊃ a
  refused(cycle, "contains itself");
  auto unknownPart = doc;
  unknownPart["scene"]["creatures"][0]["groups"][0]["parts"] = {"no_such_part"};
  refused(unknownPart, "scene.creatures[0].groups[0].parts[0]: no part named 'no_such_part'");
  auto unknownGroup = doc;
  unknownGroup["scene"]["creatures"][0]["groups"][1]["groups"] = {"zzz"};
  refused(unknownGroup, "no group named 'zzz'");
}

TEST(ProjectFile, StrokeProcessingRoundTrips) {
  anim::Scene scene = animatedScene();
  anim::Part& t = scene.creatures[0].parts[2];
  anim::StrokeProcessing p = ownMotion(t)->processing;
  p.cleanPath = true;
  p.speed = 1.5;
  setOwnMotion(t, anim::makeMotion(t, 14, ownMotion(t)->stroke, p, 0.75));
  const anim::Scene loaded = model::parseProject(model::serializeProject(scene));
  EXPECT_EQ(ownMotion(loaded.creatures[0].parts[2])->processing, p);
  EXPECT_EQ(ownMotion(loaded.creatures[0].parts[2])->trajectory.points, ownMotion(t)->trajectory.points);
}

TEST(ProjectFile, EditsRoundTrip) {
  anim::Scene scene = animatedScene();
  anim::Part& t = scene.creatures[0].parts[2];
  anim::Stroke more;
  for (int k = 0; k <= 10; ++k) more.samples.push_back({k * 0.02, anim::Vec3(10.0 + k * 0.3, 18.0, 6.0)});
  setOwnMotion(t, anim::withEdit(*ownMotion(t), {anim::StrokeEdit::Kind::Continue, more, 0.0}));
  const anim::Scene loaded = model::parseProject(model::serializeProject(scene));
  const auto& m = *ownMotion(loaded.creatures[0].parts[2]);
  ASSERT_EQ(m.edits.size(), 1u);
  EXPECT_EQ(m.edits[0], ownMotion(t)->edits[0]);
  EXPECT_EQ(m.trajectory.points, ownMotion(t)->trajectory.points);
}

TEST(ProjectFile, OrientationAndMirrorRoundTrip) {
  anim::Scene scene = animatedScene();
  anim::Motion& m = *ownMotion(scene.creatures[0].parts[2]);
  m.orientation = 1.25;
  m.mirror = Eigen::Vector4d(1.0, 0.0, 0.0, 2.5);
  const anim::Scene loaded = model::parseProject(model::serializeProject(scene));
  const anim::Motion& l = *ownMotion(loaded.creatures[0].parts[2]);
  EXPECT_EQ(l.orientation, 1.25);
  ASSERT_TRUE(l.mirror.has_value());
  EXPECT_EQ(*l.mirror, *m.mirror);
  EXPECT_FALSE((ownMotion(loaded.creatures[0].parts[1]) != nullptr));
}

// Version 7 (issue 17): a painted shape rigged from its strokes keeps the strokes' ids and each
// part's stroke. Made by `polyp-cli model data/painted/y.json -o v7_painted.polyp`, then a stroke
// on limb_1 (effector 6).
TEST(ProjectFile, Version7FixtureKeepsItsStrokesAndTheirParts) {
  const anim::Scene scene =
      model::loadProject(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/v7_painted.polyp");
  ASSERT_EQ(scene.painting.size(), 3u);
  const auto& c = scene.creatures.at(0);
  ASSERT_EQ(c.parts.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(scene.painting[static_cast<std::size_t>(k)].id, k);
    EXPECT_EQ(c.parts[static_cast<std::size_t>(k)].paintStroke, k);
  }
  EXPECT_TRUE((ownMotion(c.parts[1]) != nullptr));
  expectPoseAsSaved(scene, "v7_painted");
}
