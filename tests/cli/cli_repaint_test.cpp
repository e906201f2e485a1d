// polyp-cli model to a project and polyp-cli repaint from outside (issue 17): a painted plant is
// rigged one part per stroke; removing a leaf, adding a stroke or repainting one rebuilds the rig
// and keeps the motion of every part whose stroke remains (unchanged: the same bytes in the file).

#include <cmath>

#include "cli_fixture.h"

using namespace polyp_cli_test;

namespace {

const std::string kPlant = std::string(POLYP_TEST_DATA) + "/painted/plant.json";

/// The parts of a saved project by name.
std::map<std::string, Json> parts(const fs::path& file) {
  std::map<std::string, Json> out;
  const Json doc = Json::parse(slurp(file));
  for (const auto& p : doc["scene"]["creatures"][0]["parts"]) out[p["name"]] = p;
  return out;
}

}  // namespace

class Repaint : public Cli {
 protected:
  /// The plant rigged from its strokes, a branch (limb_1) and the leaf on it (limb_3) animated.
  void SetUp() override {
    Cli::SetUp();
    write(
        "sway.json",
        R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 20, 0], [300, 6, 19, 0], [600, 10, 16, 2], [900, 4, 19, 1]]})");
    const Result model = run("model " + kPlant + " -o " + path("plant.polyp").string());
    ASSERT_EQ(model.code, 0) << model.err;
    EXPECT_NE(model.err.find("rig: 5 parts from 5 strokes, 3 levels"), std::string::npos) << model.err;
    for (const char* part : {"limb_1", "limb_3"}) {
      const Result r =
          run("stroke " + path("plant.polyp").string() + " --part " + part + " --effector 6 --input " +
              path("sway.json").string() + " -o " + path("plant.polyp").string());
      ASSERT_EQ(r.code, 0) << r.err;
    }
  }
};

TEST_F(Repaint, RemovingALeafKeepsTheBranchsMotionByteIdentical) {
  const Result r =
      run("repaint " + path("plant.polyp").string() + " --remove 3 -o " + path("out.polyp").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("limb_3's stroke is gone"), std::string::npos) << r.err;
  const auto before = parts(path("plant.polyp")), after = parts(path("out.polyp"));
  EXPECT_EQ(after.size(), 4u);
  EXPECT_FALSE(after.count("limb_3"));
  ASSERT_EQ(after.at("limb_1")["layers"].size(), 1u);
  EXPECT_EQ(after.at("limb_1")["layers"].dump(), before.at("limb_1")["layers"].dump());
  EXPECT_EQ(after.at("limb_1")["joints"], before.at("limb_1")["joints"]);
  // The painting lost the leaf's stroke, and the others keep their ids.
  std::vector<int> ids;
  const Json doc = Json::parse(slurp(path("out.polyp")));
  for (const auto& s : doc["scene"]["painting"]) ids.push_back(s["id"]);
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 2, 4}));
}

TEST_F(Repaint, AddingAStrokeKeepsEveryMotionAndMakesAPart) {
  write("bud.json", R"({"polyp_regions": 1, "strokes": [{"points": [[0, 52], [8, 62], [12, 70]], "width": 3,
    "on_surface": true}]})");
  const Result r = run("repaint " + path("plant.polyp").string() + " --add " + path("bud.json").string() +
                       " -o " + path("out.polyp").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = parts(path("plant.polyp")), after = parts(path("out.polyp"));
  ASSERT_EQ(after.size(), 6u);
  EXPECT_EQ(after.at("limb_5")["parent"], "body");  // the new stroke, id 5, starts on the stem
  for (const char* name : {"limb_1", "limb_3"})
    EXPECT_EQ(after.at(name)["layers"].dump(), before.at(name)["layers"].dump()) << name;
}

TEST_F(Repaint, ARepaintedStrokeKeepsItsPartAndItsMotionOnTheNewChain) {
  // Branch 1 painted again, longer: the same part (name, id), its motion carried onto the new chain
  // as a paste would (its stroke scaled by the ratio of chain lengths).
  write("longer.json",
        R"({"polyp_regions": 1, "strokes": [{"points": [[0, 30], [12, 38], [26, 46]], "width": 5,
    "on_surface": true}]})");
  const Result r = run("repaint " + path("plant.polyp").string() + " --replace 1 --with " +
                       path("longer.json").string() + " -o " + path("out.polyp").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = parts(path("plant.polyp")), after = parts(path("out.polyp"));
  ASSERT_TRUE(after.count("limb_1"));
  EXPECT_NE(after.at("limb_1")["joints"], before.at("limb_1")["joints"]);
  ASSERT_EQ(after.at("limb_1")["layers"].size(), 1u);
  const auto length = [](const Json& part) {
    double sum = 0.0;
    for (std::size_t k = 1; k < part["joints"].size(); ++k) {
      double d = 0.0;
      for (int a = 0; a < 3; ++a)
        d += std::pow(part["joints"][k][a].get<double>() - part["joints"][k - 1][a].get<double>(), 2);
      sum += std::sqrt(d);
    }
    return sum;
  };
  const double scale = length(after.at("limb_1")) / length(before.at("limb_1"));
  EXPECT_GT(scale, 1.05);  // painted longer
  const Json& was = before.at("limb_1")["layers"][0]["stroke"]["samples"];
  const Json& now = after.at("limb_1")["layers"][0]["stroke"]["samples"];
  ASSERT_EQ(now.size(), was.size());
  for (std::size_t k = 0; k < was.size(); ++k) {
    EXPECT_EQ(now[k][0], was[k][0]);  // the same timing
    for (int a = 1; a < 4; ++a) EXPECT_NEAR(now[k][a].get<double>(), scale * was[k][a].get<double>(), 1e-9);
  }
  EXPECT_EQ(after.at("limb_1")["paint_stroke"], 1);
  EXPECT_EQ(after.at("limb_3")["layers"].dump(),
            before.at("limb_3")["layers"].dump());  // the leaf: unchanged
}

TEST_F(Repaint, UnknownStrokesAreRefusedAndNothingIsWritten) {
  const Result r =
      run("repaint " + path("plant.polyp").string() + " --remove 9 -o " + path("out.polyp").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("no painted stroke has id 9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.polyp")));
}
