// The report's prototype scenes and logs (issue 18): the scenes as its scene files lay them out,
// and every recorded log replayed in order to the animation its author ended with.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/group.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/core/atomic_file.h"
#include "polyp/model/rig/rig.h"
#include "polyp/model/scenes/prototype_scene.h"
#include "polyp/model/scenes/stroke_log.h"

using namespace polyp;
using anim::Vec3;
using Json = nlohmann::json;

namespace {

const std::string kPrototype = std::string(POLYP_TEST_DATA) + "/prototype";

Json readJson(const std::string& path) {
  return Json::parse(model::readFile(path));
}

Vec3 vec(const Json& a) {
  return Vec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
}

std::vector<std::string> logNames() {
  return {"Bend_Levels",     "Cycle_Pole",      "Default_Levels", "Example2_Flower",    "Example_Flower",
          "ParentVS2_Test2", "ParentVS3_Test2", "ParentVS_Test2", "Performance_Anemone"};
}

std::string refusal(const std::string& text) {
  try {
    model::parseStrokeLog(text);
  } catch (const anim::Error& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

// Part k is the prototype's object k, where its scene file puts it: root, rest direction and tip
// of every object of every scene, in world coordinates, with the parents it names.
TEST(PrototypeScene, EveryObjectWhereThePrototypePutsIt) {
  const Json layout = readJson(kPrototype + "/scenes.json");
  for (const auto& name : model::prototypeSceneNames()) {
    const anim::Scene scene = model::buildPrototypeScene(name);
    const anim::Creature& c = scene.creatures.at(0);
    const Json& objects = layout[name]["objects"];
    ASSERT_EQ(c.parts.size(), objects.size()) << name;
    anim::CreaturePose rest;
    anim::evaluateCreature(c, 0.0, rest);
    const auto offsets = c.jointOffsets();
    for (std::size_t k = 0; k < c.parts.size(); ++k) {
      const Json& o = objects[k];
      const anim::Part& p = c.parts[k];
      EXPECT_EQ(p.parent, o["parent"].is_null() ? -1 : o["parent"].get<int>()) << name << " " << k;
      EXPECT_EQ(p.jointCount(), o["bones"].get<int>() - 1);
      const Vec3 root = rest.positions[offsets[k]], tip = rest.positions[offsets[k] + p.jointCount() - 1];
      EXPECT_LT((root - vec(o["root"])).norm(), 1e-6) << name << " object " << k;
      EXPECT_LT((tip - vec(o["tip"])).norm(), 1e-6) << name << " object " << k;
      EXPECT_LT(((tip - root).normalized() - vec(o["rest_direction"])).norm(), 1e-9) << name << " " << k;
      EXPECT_NEAR((rest.positions[offsets[k] + 1] - root).norm(), o["bone_length"].get<double>(), 1e-9);
    }
  }
}

TEST(PrototypeScene, HierarchiesAndNamesOfTheReportsScenes) {
  const anim::Creature levels = model::buildPrototypeScene("levels").creatures.at(0);
  const auto depths = model::partDepths(levels);
  EXPECT_EQ(*std::max_element(depths.begin(), depths.end()), 2);  // body → branch → leaf: three levels
  EXPECT_EQ(levels.parts[1].name, "branch_1");
  EXPECT_EQ(levels.parts[2].name, "leaf_2");
  EXPECT_EQ(levels.parts[2].parent, 1);
  EXPECT_EQ(levels.parts[2].attachment.parentJoint, 20);  // the leaves sit at their branch's tip
  const anim::Creature flower = model::buildPrototypeScene("Flower").creatures.at(0);
  EXPECT_EQ(flower.parts[0].name, "stem");
  for (std::size_t k = 1; k < flower.parts.size(); ++k) EXPECT_EQ(flower.parts[k].parent, 0);
  EXPECT_EQ(model::buildPrototypeScene("anemone-study").creatures.at(0).parts.size(), 64u);
  EXPECT_EQ(model::prototypeDemoName("Anemone"), "anemone-study");
  try {
    model::buildPrototypeScene("Reef");
    FAIL() << "an unknown scene was built";
  } catch (const anim::Error& e) {
    EXPECT_STREQ(e.what(),
                 "no prototype scene 'Reef' (there are Test1, Test2, Anemone, Flower, Pole, Levels)");
  }
}

// Every child's tube starts inside its parent, so a junction cannot open: the centre of its base
// cap (the first vertex past its rings) is within the parent's radius of the parent's axis.
TEST(PrototypeScene, ChildrenStartInsideTheirParents) {
  for (const auto& name : model::prototypeSceneNames()) {
    const anim::Creature c = model::buildPrototypeScene(name).creatures.at(0);
    const auto& skin = c.skin;
    for (std::size_t k = 1; k < c.parts.size(); ++k) {
      const anim::Part& p = c.parts[k];
      const anim::Part& parent = c.parts[p.parent];
      const Vec3 base = p.restFrame * Vec3(0, -0.5, 0);  // just below the root, along its axis
      const Vec3 local = parent.restFrame.inverse() * base;
      const double fromAxis = std::hypot(local.x(), local.z());
      double radius = 0.0;  // the parent's radius at that height, from its vertices
      for (std::size_t v = 0; v < skin.vertexCount(); ++v) {
        if (skin.vertexPart[v] != p.parent) continue;
        const Vec3 q = parent.restFrame.inverse() * skin.restVertices[v].cast<double>();
        if (std::abs(q.y() - local.y()) < parent.chainLength() / 20.0)
          radius = std::max(radius, std::hypot(q.x(), q.z()));
      }
      EXPECT_LT(fromAxis, radius) << name << " " << p.name;
    }
  }
}

// A stroke recorded in the prototype lands on the same object and bends it as there: the chord
// from the root to the effector points at the stroke's target (the prototype's bend law).
TEST(StrokeLog, ARecordedStrokeBendsItsObjectTowardItsTargets) {
  const model::StrokeLog log = model::loadStrokeLog(kPrototype + "/logs/Bend_Levels.json");
  const anim::Scene scene = model::replayStrokeLog(log);
  const anim::Creature& c = scene.creatures.at(0);
  const anim::Motion& m = *ownMotion(c.parts[0]);
  EXPECT_EQ(m.effector, 15);
  anim::SceneSecondary still;
  still.enabled = false;
  double worst = 0.0;
  for (double s = 0.2; s <= 0.8; s += 0.1) {  // along the drawn cycle, in the part frame at rest
    const double t = m.startTime + s * m.playedLength();
    anim::CreaturePose pose;
    anim::evaluateCreature(c, t, pose, still);
    const Vec3 root = pose.positions[0], effector = pose.positions[15];
    const Vec3 target = c.parts[0].restFrame * m.target(t);
    worst = std::max(
        worst,
        std::acos(std::clamp((effector - root).normalized().dot((target - root).normalized()), -1.0, 1.0)));
  }
  EXPECT_LT(worst * 180.0 / M_PI, 1.0);
}

// The logs' strokes read in each object's frame as the prototype stored them: a stroke starts at
// its effector at rest, and the strokes drawn on a petal and then on the stem, with the camera
// still, lie in one world drawing plane once their objects' frames take them to the world (in raw
// stored coordinates their planes are 45 degrees apart).
TEST(StrokeLog, StrokesReadInTheirObjectsFrames) {
  auto normal = [](const anim::Creature& c, const model::LogStroke& s) {
    Eigen::MatrixXd points(static_cast<Eigen::Index>(s.stroke.samples.size()), 3);
    for (std::size_t i = 0; i < s.stroke.samples.size(); ++i)
      points.row(static_cast<Eigen::Index>(i)) =
          (c.parts[s.on.object].restFrame * s.stroke.samples[i].p).transpose();
    const Eigen::MatrixXd centred = points.rowwise() - points.colwise().mean();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
    return Vec3(svd.matrixV().col(2));
  };
  for (const char* name : {"Example_Flower", "Example2_Flower", "ParentVS_Test2"}) {
    const model::StrokeLog log = model::loadStrokeLog(kPrototype + "/logs/" + name + ".json");
    const anim::Creature c = model::buildPrototypeScene(log.scene).creatures.at(0);
    ASSERT_NE(log.strokes[0].on.object, log.strokes[1].on.object);
    EXPECT_GT(std::abs(normal(c, log.strokes[0]).dot(normal(c, log.strokes[1]))), 0.99) << name;
    for (const auto& s : {log.strokes[0], log.strokes[1]}) {
      const anim::Part& p = c.parts[s.on.object];
      EXPECT_LT((s.stroke.samples.front().p - p.restJoints[s.on.effector]).norm(), 1.5)
          << name << " " << p.name;
    }
  }
}

// Every log replays, its actions in order: the parts left animated are those an independent
// reading of its history gives, nothing is refused; by Polyp's rules the result loops without a
// seam, as the prototype played it each cycle keeps its own timeline, mirrored, with the
// prototype's secondary motion (replay_fidelity_test holds it against the prototype itself).
TEST(StrokeLog, EveryRecordedLogReplaysToItsAuthorsAnimation) {
  for (const auto& name : logNames()) {
    const std::string path = kPrototype + "/logs/" + name + ".json";
    const Json raw = readJson(path);
    std::set<int> expected;
    for (const auto& a : raw["actions"]) {
      if (a.contains("path")) expected.insert(a["path"]["objectIndex"].get<int>());
      if (a.contains("paste")) {
        for (const auto& t : a["paste"]) expected.insert(t["objectIndex"].get<int>());
      }
      if (a.contains("delete")) {
        for (const auto& t : a["delete"]) expected.erase(t["objectIndex"].get<int>());
      }
    }
    model::ReplayReport report;
    const anim::Scene prototype = model::replayStrokeLog(model::loadStrokeLog(path));
    EXPECT_EQ(prototype.loopLength, 0.0) << name;
    for (const auto& p : prototype.creatures.at(0).parts) {
      EXPECT_EQ(p.secondary.model, anim::SecondaryModel::Prototype) << name << " " << p.name;
      if (const anim::Motion* m = ownMotion(p)) {
        EXPECT_FALSE(m->trajectory.closed) << name << " " << p.name << ": the prototype mirrors every stroke";
      }
    }
    const anim::Scene scene =
        model::replayStrokeLog(model::loadStrokeLog(path), &report, model::ReplayRules::Polyp);
    const anim::Creature& c = scene.creatures.at(0);
    std::set<int> animated;
    for (std::size_t k = 0; k < c.parts.size(); ++k) {
      if (ownMotion(c.parts[k])) animated.insert(static_cast<int>(k));
    }
    EXPECT_EQ(animated, expected) << name;
    EXPECT_EQ(report.animated.size(), expected.size()) << name;
    EXPECT_TRUE(report.refused.empty()) << name << ": " << report.refused.front();
    EXPECT_EQ(report.strokes, static_cast<int>(raw["strokes"].size())) << name;
    ASSERT_GT(scene.loopLength, 0.0) << name;
    ASSERT_LT(scene.loopLength, 60.0) << name;
    for (double t : {0.0, 0.37, 1.9}) {
      const anim::ScenePose a = anim::evaluate(scene, t), b = anim::evaluate(scene, t + scene.loopLength);
      double seam = 0.0;
      for (std::size_t j = 0; j < a.creatures[0].positions.size(); ++j) {
        ASSERT_TRUE(a.creatures[0].positions[j].allFinite()) << name;
        seam = std::max(seam, (a.creatures[0].positions[j] - b.creatures[0].positions[j]).norm());
      }
      EXPECT_LT(seam, 1e-6) << name << " at t = " << t;
    }
  }
}

// A paste copies the referent's stroke scaled by the ratio of heights, onto the effector the log
// names for each target (ParentVS: a 37-unit tentacle's motion onto 31- and 34-unit ones).
TEST(StrokeLog, PastesScaleByHeightOntoTheLoggedEffectors) {
  const anim::Scene scene =
      model::replayStrokeLog(model::loadStrokeLog(kPrototype + "/logs/ParentVS_Test2.json"));
  const anim::Creature& c = scene.creatures.at(0);
  const anim::Motion& from = *ownMotion(c.parts[31]);
  for (int k : {1, 19}) {
    const anim::Motion& to = *ownMotion(c.parts[k]);
    const double ratio = c.parts[k].chainLength() / c.parts[31].chainLength();
    EXPECT_NEAR(ratio, k == 1 ? 31.0 / 37.0 : 34.0 / 37.0, 1e-12);
    EXPECT_EQ(to.effector, 15);
    ASSERT_EQ(to.stroke.samples.size(), from.stroke.samples.size());
    for (std::size_t i = 0; i < to.stroke.samples.size(); ++i)
      EXPECT_LT((to.stroke.samples[i].p - ratio * from.stroke.samples[i].p).norm(), 1e-9);
    EXPECT_DOUBLE_EQ(to.startTime, from.startTime);
  }
}

TEST(StrokeLog, RefusesLogsWhoseSceneOrObjectsDoNotExist) {
  const std::string good = model::readFile(kPrototype + "/logs/Bend_Levels.json");
  EXPECT_TRUE(model::looksLikeStrokeLog(good));
  EXPECT_FALSE(model::looksLikeStrokeLog(R"({"polyp_stroke": 1, "frame": "part", "samples": []})"));
  EXPECT_FALSE(model::looksLikeStrokeLog("not json"));
  Json log = Json::parse(good);
  log["scene"] = "Reef";
  EXPECT_EQ(refusal(log.dump()),
            "scene: no prototype scene 'Reef' (Polyp has Test1, Test2, Anemone, Flower, Pole, Levels)");
  log = Json::parse(good);
  log["actions"][0]["path"]["objectIndex"] = 46;
  EXPECT_EQ(refusal(log.dump()), "actions[0].path.objectIndex: no object 46 in scene levels (objects 0..45)");
  log = Json::parse(good);
  log["actions"][0]["path"]["linkIndex"] = 21;
  EXPECT_EQ(refusal(log.dump()), "actions[0].path.linkIndex: value 21 is out of range 0..20");
  log = Json::parse(good);
  log["actions"].push_back({{"path", {{"objectIndex", 1}, {"linkIndex", 15}}}});
  EXPECT_EQ(refusal(log.dump()), "strokes: 1 strokes for 2 path actions (one each)");
  log = Json::parse(good);
  log["actions"].push_back({{"paste", Json::array({{{"objectIndex", 0}, {"linkIndex", 15}}})}});
  EXPECT_EQ(refusal(log.dump()), "actions[1].paste: a paste needs its referent and at least one target");
  log = Json::parse(good);
  log["strokes"][0]["samples"][3][1] = "x";
  EXPECT_EQ(refusal(log.dump()), "strokes[0].samples[3][1]: expected a number");
  EXPECT_NE(refusal(good.substr(0, good.size() / 2)).find("stroke log is not valid JSON"), std::string::npos);
}

// A stroke that cannot make a motion (one sample) is refused with why, the rest of the log still
// replays, and a paste of its object has nothing to copy.
TEST(StrokeLog, AStrokeThatCannotMoveIsRefusedAndTheRestReplays) {
  Json log = readJson(kPrototype + "/logs/Default_Levels.json");
  log["strokes"][0]["samples"] = Json::array({log["strokes"][0]["samples"][0]});
  model::ReplayReport report;
  const anim::Scene scene = model::replayStrokeLog(model::parseStrokeLog(log.dump()), &report);
  ASSERT_EQ(report.refused.size(), 2u);
  EXPECT_EQ(report.refused[0],
            "action 0 (Default_Levels): the stroke on branch_6 was refused: stroke has 1 sample; at least 2 "
            "are needed");
  EXPECT_EQ(report.refused[1], "action 1 (Default_Levels): nothing to paste, branch_6 has no motion");
  EXPECT_EQ(report.strokes, 2);
  EXPECT_TRUE((ownMotion(scene.creatures[0].parts[7]) != nullptr));
}
