// polyp-cli group tools from outside: paste, orient, timing, group, loop.

#include "cli_fixture.h"

using namespace polyp_cli_test;

TEST_F(Cli, LoopMakesTheWholeSceneRepeat) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const std::string stroke = std::string(POLYP_TEST_DATA) + "/strokes/bend_body.json";
  ASSERT_EQ(run("stroke " + path("a.polyp").string() + " --part body --effector 15 --input " + stroke +
                " -o " + path("b.polyp").string())
                .code,
            0);
  ASSERT_EQ(run("loop " + path("b.polyp").string() + " --length 3.5 -o " + path("c.polyp").string()).code, 0);
  const auto joints = [&](double t) {
    return Json::parse(
        run("pose " + path("c.polyp").string() + " --time " + std::to_string(t) + " --json").out)["parts"];
  };
  const Json a = joints(0.25), b = joints(3.75);
  for (std::size_t p = 0; p < a.size(); ++p) {
    for (std::size_t j = 0; j < a[p]["joints"].size(); ++j) {
      const auto d = sub(a[p]["joints"][j], b[p]["joints"][j]);
      EXPECT_LT(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1e-6);  // 1e-8 of the creature
    }
  }
  const Result bad = run("loop " + path("b.polyp").string() + " --length -2 -o " + path("d.polyp").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("--length -2 is out of range"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(path("d.polyp")));
}

TEST_F(Cli, PasteCopiesAMotionToSiblings) {
  ASSERT_TRUE(demoWithStroke("b.polyp"));
  const Result r = run("paste " + path("b.polyp").string() + " --from tentacle_0 --to-siblings -o " +
                       path("c.polyp").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const Json info = Json::parse(run("info " + path("c.polyp").string() + " --json").out);
  for (const auto& p : info["parts"]) EXPECT_EQ(p["has_motion"], p["name"] != "body") << p["name"];
  const Result some = run("paste " + path("b.polyp").string() +
                          " --from tentacle_0 --to tentacle_3,tentacle_5 -o " + path("d.polyp").string());
  ASSERT_EQ(some.code, 0) << some.err;
  const Json partial = Json::parse(run("info " + path("d.polyp").string() + " --json").out);
  EXPECT_EQ(partial["parts"][4]["has_motion"], true);
  EXPECT_EQ(partial["parts"][5]["has_motion"], false);
  const Result bad = run("paste " + path("b.polyp").string() + " --from tentacle_1 --to-siblings -o " +
                         path("e.polyp").string());
  EXPECT_NE(bad.err.find("part 'tentacle_1' has no motion to copy"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(path("e.polyp")));
}

TEST_F(Cli, OrientTurnsAndMirrorsMotions) {
  ASSERT_TRUE(demoWithStroke("b.polyp"));
  ASSERT_EQ(
      run("set " + path("b.polyp").string() + " --scene secondary=off -o " + path("b.polyp").string()).code,
      0);
  const auto tip = [&](const std::string& file) {
    return part(Json::parse(run("pose " + path(file).string() + " --time 0.3 --json").out),
                "tentacle_0")["joints"][20];
  };
  ASSERT_EQ(run("orient " + path("b.polyp").string() + " --parts tentacle_0 --mode random --seed 4 -o " +
                path("r.polyp").string())
                .code,
            0);
  EXPECT_NE(tip("r.polyp"), tip("b.polyp"));
  ASSERT_EQ(run("orient " + path("b.polyp").string() + " --parts tentacle_0 --mode mirror -o " +
                path("m.polyp").string())
                .code,
            0);
  ASSERT_EQ(run("orient " + path("m.polyp").string() + " --parts tentacle_0 --mode mirror -o " +
                path("mm.polyp").string())
                .code,
            0);
  const auto d = sub(tip("mm.polyp"), tip("b.polyp"));
  EXPECT_LT(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1e-9);  // mirroring twice: the original
  const Result bad = run("orient " + path("b.polyp").string() + " --parts tentacle_1 --mode random -o " +
                         path("x.polyp").string());
  EXPECT_NE(bad.err.find("part 'tentacle_1' has no motion to orient"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(path("x.polyp")));
}

TEST_F(Cli, TimingPatterns) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  write(
      "s.json",
      R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 22, 0], [300, 6, 21, 0], [600, 12, 19, 2]]})");
  std::string file = path("a.polyp").string();
  for (int i = 0; i < 3; ++i) {
    const std::string next = path("m" + std::to_string(i) + ".polyp").string();
    ASSERT_EQ(run("stroke " + file + " --part tentacle_" + std::to_string(i) + " --effector 15 --input " +
                  path("s.json").string() + " -o " + next)
                  .code,
              0);
    file = next;
  }
  ASSERT_EQ(run("set " + file + " --scene secondary=off -o " + file).code, 0);
  const auto tip = [&](const std::string& f, const std::string& name, double t) {
    return part(Json::parse(run("pose " + f + " --time " + std::to_string(t) + " --json").out),
                name)["joints"][20];
  };
  // Anchor: tentacle_1 starts its cycle at the reference's current time, 1.25 s.
  ASSERT_EQ(run("timing " + file + " --parts tentacle_1 --mode anchor --at 1.25 -o " +
                path("anchor.polyp").string())
                .code,
            0);
  EXPECT_EQ(tip(path("anchor.polyp").string(), "tentacle_1", 1.25), tip(file, "tentacle_1", 0.0));
  // Random: reproducible from the seed, different between parts.
  ASSERT_EQ(run("timing " + file + " --parts tentacle_0,tentacle_1,tentacle_2 --mode random --seed 5 -o " +
                path("r1.polyp").string())
                .code,
            0);
  ASSERT_EQ(run("timing " + file + " --parts tentacle_0,tentacle_1,tentacle_2 --mode random --seed 5 -o " +
                path("r2.polyp").string())
                .code,
            0);
  EXPECT_EQ(tip(path("r1.polyp").string(), "tentacle_2", 0.4),
            tip(path("r2.polyp").string(), "tentacle_2", 0.4));
  int shifted = 0;  // each part gets its own offset: they no longer move in step
  for (const char* name : {"tentacle_0", "tentacle_1", "tentacle_2"}) {
    shifted += tip(path("r1.polyp").string(), name, 0.4) != tip(file, name, 0.4);
  }
  EXPECT_GE(shifted, 2);
  const Result bad =
      run("timing " + file + " --parts tentacle_0 --mode anchor -o " + path("x.polyp").string());
  EXPECT_NE(bad.err.find("--mode anchor needs --at"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(path("x.polyp")));
}

TEST_F(Cli, GroupsOfGroupsShareTimingPerSubGroup) {
  const std::string coral = path("c.polyp").string();
  ASSERT_EQ(run("demo coral --branches 3 --polyps 3 -o " + coral).code, 0);
  write(
      "p.json",
      R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 6, 0], [300, 3, 5.5, 0], [600, 5, 4, 1]]})");
  std::string file = path("s.polyp").string();
  ASSERT_EQ(run("stroke " + coral + " --part polyp_0_0 --effector 5 --input " + path("p.json").string() +
                " -o " + file)
                .code,
            0);
  ASSERT_EQ(run("paste " + file + " --from polyp_0_0 --to-similar -o " + file).code, 0);
  for (int b = 0; b < 3; ++b) {
    const std::string names = "polyp_" + std::to_string(b) + "_0,polyp_" + std::to_string(b) + "_1,polyp_" +
                              std::to_string(b) + "_2";
    ASSERT_EQ(
        run("group " + file + " --name flower_" + std::to_string(b) + " --parts " + names + " -o " + file)
            .code,
        0);
  }
  ASSERT_EQ(run("group " + file + " --name flowers --groups flower_0,flower_1,flower_2 -o " + file).code, 0);
  const Result list = run("group " + file);
  EXPECT_EQ(list.out.find("flowers: [flower_0] [flower_1] [flower_2]"), list.out.rfind("flowers:"))
      << list.out;
  EXPECT_NE(list.out.find("flower_1: polyp_1_0 polyp_1_1 polyp_1_2"), std::string::npos) << list.out;
  const Json info = Json::parse(run("info " + file + " --json").out);
  EXPECT_EQ(info["groups"].size(), 4u);

  ASSERT_EQ(
      run("timing " + file + " --group flowers --mode random --seed 9 -o " + path("t.polyp").string()).code,
      0);
  // Read the start times back from the saved project: petals share, flowers differ.
  const Json doc = Json::parse(slurp(path("t.polyp")));
  std::map<std::string, double> start;
  for (const auto& p : doc["scene"]["creatures"][0]["parts"]) {
    if (!p["layers"].empty()) start[p["name"]] = p["layers"][0]["start_time"].get<double>();
  }
  for (int b = 0; b < 3; ++b) {
    const std::string f = "polyp_" + std::to_string(b) + "_";
    EXPECT_EQ(start[f + "0"], start[f + "1"]);
    EXPECT_EQ(start[f + "0"], start[f + "2"]);
  }
  EXPECT_NE(start["polyp_0_0"], start["polyp_1_0"]);
  EXPECT_NE(start["polyp_1_0"], start["polyp_2_0"]);

  // Removing a sub-group drops it from the group of groups; a cycle is refused, nothing written.
  ASSERT_EQ(run("group " + file + " --remove flower_1 -o " + path("r.polyp").string()).code, 0);
  EXPECT_NE(run("group " + path("r.polyp").string()).out.find("flowers: [flower_0] [flower_2]"),
            std::string::npos);
  const Result cycle =
      run("group " + file + " --name flower_0 --groups flowers -o " + path("x.polyp").string());
  EXPECT_EQ(cycle.code, 1);
  EXPECT_NE(cycle.err.find("contains itself"), std::string::npos) << cycle.err;
  const Result unknown = run("timing " + file + " --group nope --mode same -o " + path("x.polyp").string());
  EXPECT_NE(unknown.err.find("unknown group 'nope'"), std::string::npos) << unknown.err;
  EXPECT_FALSE(fs::exists(path("x.polyp")));
}
