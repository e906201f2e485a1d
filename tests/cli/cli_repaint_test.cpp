// polyp-cli model to a project and polyp-cli repaint from outside (issue 17): a painted plant is
// rigged one part per stroke; removing a leaf, adding a stroke or repainting one rebuilds the rig
// and keeps the motion of every part whose stroke remains (unchanged: the same bytes in the file).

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
  ASSERT_TRUE(after.at("limb_1").contains("motion"));
  EXPECT_EQ(after.at("limb_1")["motion"].dump(), before.at("limb_1")["motion"].dump());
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
    EXPECT_EQ(after.at(name)["motion"].dump(), before.at(name)["motion"].dump()) << name;
}

TEST_F(Repaint, ARepaintedStrokeKeepsItsPartAndItsMotionOnTheNewChain) {
  // Branch 1 painted again, longer: the same part (name, id), its motion re-derived on the new chain.
  write("longer.json",
        R"({"polyp_regions": 1, "strokes": [{"points": [[0, 30], [12, 38], [26, 46]], "width": 5,
    "on_surface": true}]})");
  const Result r = run("repaint " + path("plant.polyp").string() + " --replace 1 --with " +
                       path("longer.json").string() + " -o " + path("out.polyp").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = parts(path("plant.polyp")), after = parts(path("out.polyp"));
  ASSERT_TRUE(after.count("limb_1"));
  EXPECT_NE(after.at("limb_1")["joints"], before.at("limb_1")["joints"]);
  ASSERT_TRUE(after.at("limb_1").contains("motion"));
  EXPECT_EQ(after.at("limb_1")["motion"]["stroke"], before.at("limb_1")["motion"]["stroke"]);
  EXPECT_EQ(after.at("limb_1")["paint_stroke"], 1);
  EXPECT_EQ(after.at("limb_3")["motion"].dump(),
            before.at("limb_3")["motion"].dump());  // the leaf: unchanged
}

TEST_F(Repaint, UnknownStrokesAreRefusedAndNothingIsWritten) {
  const Result r =
      run("repaint " + path("plant.polyp").string() + " --remove 9 -o " + path("out.polyp").string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("no painted stroke has id 9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.polyp")));
}
