// The report's prototype scenes and logs from outside (issue 18): polyp-cli demo builds each
// scene with the prototype's objects in its order; polyp-cli replay plays a recorded log.

#include "cli_fixture.h"

using namespace polyp_cli_test;

namespace {
const std::string kLogs = std::string(POLYP_TEST_DATA) + "/prototype/logs/";
}

TEST_F(Cli, DemoBuildsEachPrototypeSceneInItsObjectOrder) {
  const std::vector<std::pair<std::string, std::size_t>> scenes{
      {"test1", 25}, {"test2", 34}, {"anemone-study", 64}, {"flower", 11}, {"pole", 26}, {"levels", 46}};
  for (const auto& [name, objects] : scenes) {
    const Result made = run("demo " + name + " -o " + path(name + ".polyp").string());
    ASSERT_EQ(made.code, 0) << made.err;
    const Json info = Json::parse(run("info " + path(name + ".polyp").string() + " --json").out);
    ASSERT_EQ(info["parts"].size(), objects) << name;
    EXPECT_EQ(info["parts"][1]["joints"], 21) << name;
    EXPECT_EQ(info["parts"][0]["has_motion"], false) << name;
  }
  const Json levels = Json::parse(run("info " + path("levels.polyp").string() + " --json").out);
  EXPECT_EQ(levels["parts"][7]["name"], "leaf_7");
  EXPECT_EQ(levels["parts"][7]["parent"], "branch_6");
  EXPECT_EQ(levels["parts"][7]["depth"], 2);
  const Result unknown = run("demo reef -o " + path("r.polyp").string());
  EXPECT_EQ(unknown.code, 1);
  EXPECT_NE(unknown.err.find("available: anemone, coral, flowers, euglena, jellyfish, test1, test2, "
                             "anemone-study, flower, pole, "
                             "levels"),
            std::string::npos)
      << unknown.err;
}

TEST_F(Cli, ReplayPlaysALogToTheAnimationItsAuthorEndedWith) {
  const Result r = run("replay " + kLogs + "Default_Levels.json -o " + path("d.polyp").string());
  ASSERT_EQ(r.code, 0) << r.err;
  // Two strokes on a branch, each pasted onto every branch and deleted; a leaf's stroke stays.
  EXPECT_EQ(r.out.substr(0, r.out.find(';')), "Default_Levels on Levels: 3 strokes, 2 pastes, 2 deletes")
      << r.out;
  EXPECT_NE(r.out.find("1 of 46 parts animated"), std::string::npos) << r.out;
  const Json info = Json::parse(run("info " + path("d.polyp").string() + " --json").out);
  for (const auto& p : info["parts"]) EXPECT_EQ(p["has_motion"], p["name"] == "leaf_7") << p["name"];
  EXPECT_EQ(part(info, "leaf_7")["effector"], 20);
  // As the prototype played it (the default): each cycle on its own timeline, no scene loop.
  EXPECT_NE(r.out.find("as the prototype played it"), std::string::npos) << r.out;
  EXPECT_EQ(info["loop_seconds"].get<double>(), 0.0);
  // By Polyp's rules (issue 29: one switch away), the cycles fit one seamless loop.
  const Result polyp = run("replay " + kLogs + "Default_Levels.json --polyp -o " + path("d.polyp").string());
  ASSERT_EQ(polyp.code, 0) << polyp.err;
  EXPECT_NE(polyp.out.find("by Polyp's rules"), std::string::npos) << polyp.out;
  const double loop =
      Json::parse(run("info " + path("d.polyp").string() + " --json").out)["loop_seconds"].get<double>();
  ASSERT_GT(loop, 0.0);
  // The loop is seamless: every joint where it was one loop earlier.
  const Json a = Json::parse(run("pose " + path("d.polyp").string() + " --time 0.3 --json").out);
  const Json b = Json::parse(
      run("pose " + path("d.polyp").string() + " --time " + std::to_string(0.3 + loop) + " --json").out);
  const Json& leafA = part(a, "leaf_7")["joints"];
  const Json& leafB = part(b, "leaf_7")["joints"];
  const Json half = Json::parse(
      run("pose " + path("d.polyp").string() + " --time " + std::to_string(0.3 + loop / 2) + " --json").out);
  auto distance = [](const Json& p, const Json& q) {
    const auto d = sub(p, q);
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  };
  double seam = 0.0;
  for (std::size_t j = 0; j < leafA.size(); ++j) seam = std::max(seam, distance(leafA[j], leafB[j]));
  EXPECT_LT(seam, 1e-4);
  EXPECT_GT(distance(leafA.back(), part(half, "leaf_7")["joints"].back()), 0.5);  // and it moves
  // Without -o it only reports.
  const Result dry = run("replay " + kLogs + "Performance_Anemone.json");
  ASSERT_EQ(dry.code, 0) << dry.err;
  EXPECT_NE(dry.out.find("2 strokes, 0 pastes, 0 deletes; 2 of 64 parts animated"), std::string::npos)
      << dry.out;
}

TEST_F(Cli, ReplayRefusesALogOfAMissingSceneAndWritesNothing) {
  Json log = Json::parse(std::ifstream(kLogs + "Cycle_Pole.json"));
  log["actions"][0]["path"]["objectIndex"] = 30;
  write("bad.json", log.dump());
  const Result r = run("replay " + path("bad.json").string() + " -o " + path("bad.polyp").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("actions[0].path.objectIndex: no object 30 in scene pole (objects 0..25)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("bad.polyp")));
}
