// polyp-cli from outside: the commands a script would run, and the bad inputs it must refuse.

#include "cli_fixture.h"

using namespace polyp_cli_test;

TEST_F(Cli, DemoInfoDescribesTheAnemone) {
  ASSERT_EQ(run("demo anemone --tentacles 8 -o " + path("a.polyp").string()).code, 0);
  const Result r = run("info " + path("a.polyp").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json info = Json::parse(r.out);
  ASSERT_EQ(info["parts"].size(), 9u);
  EXPECT_EQ(info["parts"][0]["name"], "body");
  EXPECT_TRUE(info["parts"][0]["parent"].is_null());
  EXPECT_EQ(info["parts"][5]["parent"], "body");
  EXPECT_EQ(info["parts"][5]["joints"], 21);
  EXPECT_EQ(info["parts"][5]["vertices"], 674);
  EXPECT_EQ(info["parts"][5]["has_motion"], false);
  EXPECT_EQ(run("demo anemone --tentacles 3 --joints 7 --seed 9 -o " + path("b.polyp").string()).code, 0);
  EXPECT_EQ(Json::parse(run("info " + path("b.polyp").string() + " --json").out)["parts"][1]["joints"], 7);
}

// The bending law of report §3.2.3, observed from outside the library.
TEST_F(Cli, StrokeThenPoseReproducesTheBendingLaw) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const Json rest = Json::parse(run("pose " + path("a.polyp").string() + " --time 0 --json").out);
  const Json& restT = part(rest, "tentacle_2");
  // A world-frame stroke: from beside the resting effector, sweeping sideways.
  const Json root = restT["joints"][0];
  const auto axis = sub(restT["joints"][20], root);
  Json samples = Json::array();
  for (int k = 0; k <= 30; ++k) {
    const double s = k / 30.0;
    samples.push_back({k * 20.0, root[0].get<double>() + 0.75 * axis[0] + 12.0 * s,
                       root[1].get<double>() + 0.75 * axis[1],
                       root[2].get<double>() + 0.75 * axis[2] + 6.0 * s});
  }
  write("s.json", Json{{"polyp_stroke", 1}, {"frame", "world"}, {"samples", samples}}.dump());
  const Result applied =
      run("stroke " + path("a.polyp").string() + " --part tentacle_2 --effector 15 --input " +
          path("s.json").string() + " --at 1.5 -o " + path("b.polyp").string());
  ASSERT_EQ(applied.code, 0) << applied.err;
  // The bending law alone: secondary motion off for the scene.
  ASSERT_EQ(
      run("set " + path("b.polyp").string() + " --scene secondary=off -o " + path("b.polyp").string()).code,
      0);

  const Json info = Json::parse(run("info " + path("b.polyp").string() + " --json").out);
  EXPECT_EQ(info["parts"][3]["has_motion"], true);
  const Json pose = Json::parse(run("pose " + path("b.polyp").string() + " --time 1.5 --json").out);
  EXPECT_EQ(pose["time"], 1.5);
  const Json& t = part(pose, "tentacle_2");
  // At the stroke's start time the target is its first sample (after smoothing, which keeps endpoints).
  const Json first = samples[0];
  const std::vector<double> target = sub(Json::array({first[1], first[2], first[3]}), t["joints"][0]);
  EXPECT_LT(angle(sub(t["joints"][15], t["joints"][0]), target), 1e-6);

  // Later, every joint turns by the same angle α = 2θ/(N+1), and bone lengths are unchanged.
  const Json later = Json::parse(run("pose " + path("b.polyp").string() + " --time 1.9 --json").out);
  const Json& b = part(later, "tentacle_2");
  const auto chord = sub(b["joints"][15], b["joints"][0]);
  const double theta = angle(axis, chord);
  EXPECT_GT(theta, 0.2);
  const double alpha = 2.0 * theta / 16.0;
  EXPECT_NEAR(angle(sub(b["joints"][1], b["joints"][0]), axis), alpha, 1e-6);
  for (int j = 2; j <= 20; ++j) {
    EXPECT_NEAR(angle(sub(b["joints"][j], b["joints"][j - 1]), sub(b["joints"][j - 1], b["joints"][j - 2])),
                alpha, 1e-6);
    const auto bone = sub(b["joints"][j], b["joints"][j - 1]);
    EXPECT_NEAR(std::sqrt(bone[0] * bone[0] + bone[1] * bone[1] + bone[2] * bone[2]), 1.5, 1e-6);
  }
  // The body stays put.
  EXPECT_EQ(part(later, "body")["joints"], part(rest, "body")["joints"]);
}

// A stroke recorded in the original prototype's user study, replayed on the demo body.
TEST_F(Cli, RecordedStrokeBendsTheBodyAndCarriesTheTentacles) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const std::string stroke = std::string(POLYP_TEST_DATA) + "/strokes/bend_body.json";
  const Result applied = run("stroke " + path("a.polyp").string() + " --part body --effector 15 --input " +
                             stroke + " -o " + path("b.polyp").string());
  ASSERT_EQ(applied.code, 0) << applied.err;
  const Json swaying = Json::parse(run("pose " + path("b.polyp").string() + " --time 0.6 --json").out);
  ASSERT_EQ(
      run("set " + path("b.polyp").string() + " --scene secondary=off -o " + path("b.polyp").string()).code,
      0);
  const Json rest = Json::parse(run("pose " + path("a.polyp").string() + " --time 0 --json").out);
  const Json bent = Json::parse(run("pose " + path("b.polyp").string() + " --time 0.6 --json").out);
  const auto moved = [](const Json& a, const Json& b) {
    const auto d = sub(a, b);
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  };
  EXPECT_GT(moved(part(bent, "body")["joints"][20], part(rest, "body")["joints"][20]), 10.0);
  for (int i = 0; i < 8; ++i) {
    const std::string name = "tentacle_" + std::to_string(i);
    EXPECT_GT(moved(part(bent, name)["joints"][0], part(rest, name)["joints"][0]), 5.0) << name;
    // Carried rigidly: the tentacle keeps its shape.
    EXPECT_NEAR(moved(part(bent, name)["joints"][20], part(bent, name)["joints"][0]),
                moved(part(rest, name)["joints"][20], part(rest, name)["joints"][0]), 1e-9);
    // With secondary motion on (the default) the same tentacle sways off its rigid pose.
    EXPECT_GT(moved(part(swaying, name)["joints"][20], part(bent, name)["joints"][20]), 0.5) << name;
  }
}

TEST_F(Cli, StrokeProcessingOptions) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  // Three back-and-forth swings of 0.8 s, drawn in the body's frame.
  Json samples = Json::array();
  for (int k = 0; k <= 150; ++k) {
    const double t = k * 0.016, a = 0.4 * std::sin(2.0 * M_PI * t / 0.8);
    samples.push_back({t * 1000.0, 56.0 * std::sin(a), 56.0 * std::cos(a), 0.0});
  }
  write("swing.json", Json{{"polyp_stroke", 1}, {"frame", "part"}, {"samples", samples}}.dump());
  const std::string base = "stroke " + path("a.polyp").string() + " --part body --effector 15 --input " +
                           path("swing.json").string();
  ASSERT_EQ(run(base + " --cycles extract --clean-path --speed 2 -o " + path("b.polyp").string()).code, 0);
  ASSERT_EQ(run(base + " --loop pingpong -o " + path("c.polyp").string()).code, 0);
  // Extracted and played twice as fast, one cycle lasts 0.4 s: the pose repeats after 0.4 s.
  const auto body = [&](const std::string& file, double t) {
    return part(
        Json::parse(run("pose " + path(file).string() + " --time " + std::to_string(t) + " --json").out),
        "body")["joints"][20];
  };
  EXPECT_LT(std::sqrt(std::pow(sub(body("b.polyp", 0.1), body("b.polyp", 0.5))[0], 2)), 0.5);
  EXPECT_GT(std::sqrt(std::pow(sub(body("b.polyp", 0.1), body("b.polyp", 0.3))[0], 2)), 3.0);
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {" --cycles some", "--cycles expects extract or none"},
           {" --loop spiral", "--loop expects auto, closed or pingpong"},
           {" --speed 0", "speed 0 is out of range (0, 100]"}}) {
    const Result r = run(base + args + " -o " + path("d.polyp").string());
    EXPECT_NE(r.code, 0) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("d.polyp")));
  }
}

TEST_F(Cli, SyncWarpsAPartOntoItsParent) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  auto swing = [&](const std::string& name, int turns, double seconds, double radius) {
    Json samples = Json::array();
    for (int k = 0; k * 0.016 <= seconds; ++k) {
      const double a = 0.4 * std::sin(M_PI * turns * k * 0.016 / seconds + 0.3);
      samples.push_back({k * 16.0, radius * std::sin(a), radius * std::cos(a), 0.0});
    }
    write(name, Json{{"polyp_stroke", 1}, {"frame", "part"}, {"samples", samples}}.dump());
  };
  swing("body.json", 4, 1.5, 56.0);
  swing("tentacle.json", 3, 0.8, 22.0);
  ASSERT_EQ(run("stroke " + path("a.polyp").string() + " --part body --effector 15 --input " +
                path("body.json").string() + " -o " + path("b.polyp").string())
                .code,
            0);
  ASSERT_EQ(run("stroke " + path("b.polyp").string() + " --part tentacle_0 --effector 15 --input " +
                path("tentacle.json").string() + " --at 0.3 -o " + path("c.polyp").string())
                .code,
            0);
  // Own motion only: with secondary motion the body's fast swing would hand the tentacle over to
  // its induced sway, whatever its timing.
  ASSERT_EQ(
      run("set " + path("c.polyp").string() + " --scene secondary=off -o " + path("c.polyp").string()).code,
      0);
  const Result synced =
      run("sync " + path("c.polyp").string() + " --part tentacle_0 -o " + path("d.polyp").string());
  ASSERT_EQ(synced.code, 0) << synced.err;
  const auto tip = [&](const std::string& file, double t) {
    return part(
        Json::parse(run("pose " + path(file).string() + " --time " + std::to_string(t) + " --json").out),
        "tentacle_0")["joints"][20];
  };
  EXPECT_NE(tip("c.polyp", 1.0), tip("d.polyp", 1.0));  // the timing changed
  const Result back =
      run("sync " + path("d.polyp").string() + " --part tentacle_0 --off -o " + path("e.polyp").string());
  ASSERT_EQ(back.code, 0) << back.err;
  EXPECT_EQ(tip("c.polyp", 1.0), tip("e.polyp", 1.0));  // and back as drawn
  const Result orphan =
      run("sync " + path("c.polyp").string() + " --part body -o " + path("f.polyp").string());
  EXPECT_NE(orphan.code, 0);
  EXPECT_NE(orphan.err.find("part 'body' has no parent with a drawn motion to synchronize with"),
            std::string::npos)
      << orphan.err;
  const Result still =
      run("sync " + path("c.polyp").string() + " --part tentacle_1 -o " + path("f.polyp").string());
  EXPECT_NE(still.err.find("part 'tentacle_1' has no motion to synchronize"), std::string::npos) << still.err;
  EXPECT_FALSE(fs::exists(path("f.polyp")));
}

TEST_F(Cli, DemoCoralHasThreeLevels) {
  ASSERT_EQ(run("demo coral --branches 3 --polyps 2 -o " + path("c.polyp").string()).code, 0);
  const Json info = Json::parse(run("info " + path("c.polyp").string() + " --json").out);
  ASSERT_EQ(info["parts"].size(), 10u);
  EXPECT_EQ(info["parts"][1]["name"], "branch_0");
  EXPECT_EQ(info["parts"][1]["parent"], "body");
  EXPECT_EQ(info["parts"][2]["name"], "polyp_0_0");
  EXPECT_EQ(info["parts"][2]["parent"], "branch_0");
}

// polyp-cli set: the secondary-motion settings, reflected by pose.
TEST_F(Cli, SetChangesWhatPoseReports) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const std::string stroke = std::string(POLYP_TEST_DATA) + "/strokes/bend_body.json";
  ASSERT_EQ(run("stroke " + path("a.polyp").string() + " --part body --effector 15 --input " + stroke +
                " -o " + path("b.polyp").string())
                .code,
            0);
  auto tip = [&](const std::string& file) {
    const Json pose = Json::parse(run("pose " + path(file).string() + " --time 0.6 --json").out);
    return part(pose, "tentacle_3")["joints"][20];
  };
  ASSERT_EQ(
      run("set " + path("b.polyp").string() + " --scene secondary=off -o " + path("rigid.polyp").string())
          .code,
      0);
  ASSERT_EQ(run("set " + path("b.polyp").string() + " --all induced_gain=0 own_gain=0 -o " +
                path("stiff.polyp").string())
                .code,
            0);
  ASSERT_EQ(run("set " + path("b.polyp").string() + " --part tentacle_3 induced_gain=3 -o " +
                path("floppy.polyp").string())
                .code,
            0);
  ASSERT_EQ(run("set " + path("b.polyp").string() + " --part tentacle_3 induced_gain=0 -o " +
                path("unswayed.polyp").string())
                .code,
            0);
  EXPECT_EQ(tip("stiff.polyp"), tip("rigid.polyp"));  // no gain, no sway
  EXPECT_NE(tip("b.polyp"), tip("rigid.polyp"));
  const auto d = [](const Json& a, const Json& b) {
    const auto v = sub(a, b);
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  };
  // The tentacle's own sway, from where the body's lag carries it: three times the gain, further.
  EXPECT_GT(d(tip("floppy.polyp"), tip("unswayed.polyp")), d(tip("b.polyp"), tip("unswayed.polyp")));

  write("out.polyp", "precious");
  const std::string out = " -o " + path("out.polyp").string();
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--part tentacle_3 wobble=2", "unknown part setting 'wobble'"},
           {"--part nobody induced_gain=2", "unknown part 'nobody'"},
           {"--all induced_gain=-1", "induced_gain expects a finite number >= 0"},
           {"--all model=jelly",
            "model expects one of velocity_skinning, mass_spring, prototype; got \"jelly\""},
           {"--scene magnitude=x", "magnitude expects a finite number"},
           {"induced_gain=1", "say exactly one of --part NAME, --all or --scene"}}) {
    const Result r = run("set " + path("b.polyp").string() + " " + args + out);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(slurp(path("out.polyp")), "precious");
  }
}

TEST_F(Cli, BenchPrintsTheMedianFrameTime) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const Result r = run("bench " + path("a.polyp").string() + " --frames 20");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("parts=9 joints=189 vertices=6066"), std::string::npos) << r.out;
  const auto at = r.out.rfind("ms_per_frame=");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GT(std::stod(r.out.substr(at + 13)), 0.0);
}

// Bad input: non-zero exit, one line on stderr naming the problem, the output file untouched.
TEST_F(Cli, BadInputsAreRefusedAndNeverTouchTheOutput) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const std::string a = path("a.polyp").string();
  write("out.polyp", "precious");
  write("one.json", R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 20, 0]]})");
  write("nan.json", R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 20, 0], [20, 1e999, 0, 0]]})");
  write(
      "back.json",
      R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 20, 0], [40, 1, 20, 0], [20, 2, 20, 0]]})");
  write(
      "good.json",
      R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 20, 0], [40, 1, 20, 0], [80, 2, 20, 0]]})");
  write("truncated.polyp", slurp(path("a.polyp")).substr(0, 5000));
  write("foreign.polyp", R"({"something": "else"})");

  struct Case {
    std::string args, message;
  };
  const std::string out = " -o " + path("out.polyp").string();
  const std::string stroke = "stroke " + a + " --part tentacle_1 --effector 10 --input ";
  const std::vector<Case> cases = {
      {stroke + path("one.json").string() + out, "stroke has 1 sample; at least 2 are needed"},
      {stroke + path("nan.json").string() + out, "NaN or infinite values are not allowed"},
      {stroke + path("back.json").string() + out, "stroke time goes backwards at sample 2"},
      {"stroke " + a + " --part tentacle_99 --effector 10 --input " + path("good.json").string() + out,
       "unknown part 'tentacle_99'"},
      {"stroke " + a + " --part tentacle_1 --effector 21 --input " + path("good.json").string() + out,
       "effector 21 is out of range: part 'tentacle_1' has joints 1..20"},
      {"stroke " + path("truncated.polyp").string() + " --part tentacle_1 --effector 5 --input " +
           path("good.json").string() + out,
       "not valid JSON"},
      {"stroke " + path("foreign.polyp").string() + " --part tentacle_1 --effector 5 --input " +
           path("good.json").string() + out,
       "not a Polyp project"},
      {"stroke " + a + " --part tentacle_1 --effector 5 --input " + path("missing.json").string() + out,
       "cannot open"},
      {"stroke " + a + " --part tentacle_1 --effector 5 --input " + path("good.json").string() + " --at nan" +
           out,
       "--at expects a finite number"},
      {"pose " + path("truncated.polyp").string() + " --time 0", "not valid JSON"},
      {"info " + path("foreign.polyp").string(), "not a Polyp project"},
      {"demo anemone --tentacles -4" + out, "--tentacles expects an integer"},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    EXPECT_NE(r.code, 0) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(slurp(path("out.polyp")), "precious") << c.args;
  }
  // And the good stroke does write.
  EXPECT_EQ(run(stroke + path("good.json").string() + out).code, 0);
  EXPECT_NE(slurp(path("out.polyp")), "precious");
}
