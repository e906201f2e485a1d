// Motions beyond bending from outside (issue 19): polyp-cli wave lays a travelling wave over a
// part; info shows it; the glTF export passes the Khronos validator and three.js plays it as
// polyp-cli poses it.

#include "../tools/node_tools.h"
#include "cli_fixture.h"

using namespace polyp_cli_test;

namespace {

double distance(const Json& p, const Json& q) {
  const auto d = sub(p, q);
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

}  // namespace

class MotionKinds : public Cli {
 protected:
  Json poseAt(const std::string& file, double t) {
    return Json::parse(run("pose " + path(file).string() + " --time " + std::to_string(t) + " --json").out);
  }
  /// Exports `file` to a .glb that the Khronos validator must pass with no error, plays it in
  /// three.js at `times`, and checks every bone whose name starts with `prefix` against polyp-cli's
  /// pose (within 1e-3 of the model's size); returns how many were checked.
  int playsAsPosed(const std::string& file, const std::vector<double>& times,
                   const std::string& prefix = "") {
    const fs::path glb = path(file + ".glb");
    EXPECT_EQ(run("export " + path(file).string() + " -o " + glb.string()).code, 0);
    const Json report = polyp_test::validateGltf(glb);
    EXPECT_FALSE(report.contains("failed")) << report.dump();
    if (report.contains("failed")) return 0;
    EXPECT_EQ(report["numErrors"], 0) << report.dump();
    const Json three = polyp_test::threePose(glb, times);
    EXPECT_FALSE(three.contains("failed")) << three.dump();
    if (three.contains("failed")) return 0;
    const double size = three["size"].get<double>();
    int checked = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const Json pose = poseAt(file, times[k]);
      for (const auto& bone : three["bones"]) {
        const std::string name = bone["name"];
        if (name.rfind(prefix, 0) != 0 || name.ends_with("_section")) continue;  // a joint's, not a joint
        const auto cut = name.rfind("_j");
        const Json& joint = part(pose, name.substr(0, cut))["joints"][std::stoi(name.substr(cut + 2))];
        EXPECT_LT(distance(bone["at"][k], joint), 1e-3 * size) << name << " at " << times[k];
        ++checked;
      }
    }
    return checked;
  }
};

TEST_F(MotionKinds, WaveRunsAlongAPartAndExportsAsItPlays) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const Result made = run("wave " + path("a.polyp").string() +
                          " --part tentacle_0 --amplitude 20 --wavelength 0.5 --period 1.5 --decay 0.8 -o " +
                          path("w.polyp").string());
  ASSERT_EQ(made.code, 0) << made.err;
  const Json info = Json::parse(run("info " + path("w.polyp").string() + " --json").out);
  ASSERT_EQ(layers(part(info, "tentacle_0"), "wave").size(), 1u);
  const Json wave = layers(part(info, "tentacle_0"), "wave")[0];
  EXPECT_DOUBLE_EQ(wave["amplitude_deg"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(wave["wavelength"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(wave["cycle_seconds"].get<double>(), 1.5);
  EXPECT_EQ(part(info, "tentacle_0")["has_motion"], true);
  EXPECT_TRUE(layers(part(info, "tentacle_1"), "wave").empty());
  EXPECT_EQ(part(info, "tentacle_0")["inner"], false);

  // The tentacle moves, the others stay, and the wave repeats after its period.
  const Json rest = poseAt("a.polyp", 0.2), a = poseAt("w.polyp", 0.2), b = poseAt("w.polyp", 1.7);
  double moved = 0.0, seam = 0.0;
  for (std::size_t j = 0; j < part(a, "tentacle_0")["joints"].size(); ++j) {
    const Json& joint = part(a, "tentacle_0")["joints"][j];
    moved = std::max(moved, distance(joint, part(rest, "tentacle_0")["joints"][j]));
    seam = std::max(seam, distance(joint, part(b, "tentacle_0")["joints"][j]));
  }
  EXPECT_GT(moved, 1.0);  // a tentacle of 22 units, two waves along it at 20°
  EXPECT_LT(seam, 1e-6);
  EXPECT_LT(distance(part(a, "tentacle_3")["joints"].back(), part(rest, "tentacle_3")["joints"].back()),
            1e-9);

  // Exported, validated and played by three.js: every joint where polyp-cli poses it.
  EXPECT_EQ(playsAsPosed("w.polyp", {0.0, 0.5, 1.0}, "tentacle_0_j"), 3 * 21);
}

TEST_F(MotionKinds, WaveRefusesWhatCannotPlayAndWritesNothing) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const std::string base = "wave " + path("a.polyp").string() + " -o " + path("w.polyp").string();
  const Result unknown = run(base + " --part nope --amplitude 10 --period 1");
  EXPECT_EQ(unknown.code, 1);
  EXPECT_NE(unknown.err.find("unknown part 'nope'"), std::string::npos) << unknown.err;
  const Result period = run(base + " --part tentacle_0 --amplitude 10 --period 0");
  EXPECT_EQ(period.code, 1);
  EXPECT_NE(period.err.find("wave period: 0 s must be positive"), std::string::npos) << period.err;
  const Result amplitude = run(base + " --part tentacle_0 --period 1");
  EXPECT_NE(amplitude.err.find("missing option --amplitude"), std::string::npos) << amplitude.err;
  EXPECT_FALSE(fs::exists(path("w.polyp")));
  // --off takes a wave away again.
  ASSERT_EQ(run(base + " --part tentacle_0,tentacle_1 --amplitude 10 --period 1").code, 0);
  ASSERT_EQ(
      run("wave " + path("w.polyp").string() + " --part tentacle_0 --off -o " + path("x.polyp").string())
          .code,
      0);
  const Json info = Json::parse(run("info " + path("x.polyp").string() + " --json").out);
  EXPECT_TRUE(layers(part(info, "tentacle_0"), "wave").empty());
  EXPECT_EQ(layers(part(info, "tentacle_1"), "wave").size(), 1u);
}

TEST_F(MotionKinds, TranslateMovesTheCreatureAlongItsStrokeAndExportsAsItPlays) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  // Out 40 units along the body's x and back, drawn from its root in 1.2 s.
  std::string samples;
  for (int k = 0; k <= 24; ++k)
    samples += (k ? ", [" : "[") + std::to_string(50 * k) + ", " + std::to_string(40.0 * k / 24) + ", 0, 0]";
  write("swim.json", R"({"polyp_stroke": 1, "frame": "part", "samples": [)" + samples + "]}");
  const std::string base = "stroke " + path("a.polyp").string() + " --input " + path("swim.json").string();
  const Result made = run(base + " --part body --translate --loop pingpong -o " + path("s.polyp").string());
  ASSERT_EQ(made.code, 0) << made.err;
  const Json info = Json::parse(run("info " + path("s.polyp").string() + " --json").out);
  ASSERT_EQ(layers(part(info, "body"), "travel").size(), 1u);
  EXPECT_NEAR(layers(part(info, "body"), "travel")[0]["cycle_seconds"].get<double>(), 2.4,
              0.05);                                  // out, back
  EXPECT_EQ(part(info, "body")["has_motion"], true);  // it moves: it travels

  const auto poseAt = [&](double t) {
    return Json::parse(
        run("pose " + path("s.polyp").string() + " --time " + std::to_string(t) + " --json").out);
  };
  const Json start = poseAt(0.0), far = poseAt(1.2);
  EXPECT_NEAR(distance(part(far, "body")["joints"][0], part(start, "body")["joints"][0]), 40.0, 1.0);

  const Result tentacle = run(base + " --part tentacle_0 --translate -o " + path("t.polyp").string());
  EXPECT_EQ(tentacle.code, 1);
  EXPECT_NE(tentacle.err.find("only a root part travels"), std::string::npos) << tentacle.err;
  const Result both = run(base + " --part body --translate --effector 3 -o " + path("t.polyp").string());
  EXPECT_EQ(both.code, 1);
  EXPECT_FALSE(fs::exists(path("t.polyp")));

  EXPECT_GT(playsAsPosed("s.polyp", {0.0, 0.6, 1.5}), 3 * 100);
}

TEST_F(MotionKinds, SetInnerMarksAPartCarriedByItsParentsSkin) {
  ASSERT_EQ(run("demo coral -o " + path("c.polyp").string()).code, 0);
  const Result made =
      run("set " + path("c.polyp").string() + " --part branch_0 inner=on -o " + path("i.polyp").string());
  ASSERT_EQ(made.code, 0) << made.err;
  const Json info = Json::parse(run("info " + path("i.polyp").string() + " --json").out);
  EXPECT_EQ(part(info, "branch_0")["inner"], true);
  EXPECT_EQ(part(info, "branch_1")["inner"], false);
  EXPECT_NE(run("info " + path("i.polyp").string()).out.find("inner"), std::string::npos);
  const Result root =
      run("set " + path("c.polyp").string() + " --part body inner=on -o " + path("r.polyp").string());
  EXPECT_EQ(root.code, 1);
  EXPECT_NE(root.err.find("'body' is the root"), std::string::npos) << root.err;
  EXPECT_FALSE(fs::exists(path("r.polyp")));
  // Back to outer, it is carried by its attachment joint again: the file says so.
  ASSERT_EQ(
      run("set " + path("i.polyp").string() + " --part branch_0 inner=off -o " + path("o.polyp").string())
          .code,
      0);
  EXPECT_EQ(part(Json::parse(run("info " + path("o.polyp").string() + " --json").out), "branch_0")["inner"],
            false);
}

TEST_F(MotionKinds, TheEuglenaDemoSwimsBeatsAndExportsAsItPlays) {
  const Result made = run("demo euglena --animated -o " + path("e.polyp").string());
  ASSERT_EQ(made.code, 0) << made.err;
  const Json info = Json::parse(run("info " + path("e.polyp").string() + " --json").out);
  EXPECT_EQ(part(info, "nucleus")["inner"], true);
  EXPECT_EQ(part(info, "eyespot")["inner"], true);
  EXPECT_EQ(part(info, "flagellum")["inner"], false);
  EXPECT_EQ(layers(part(info, "flagellum"), "wave").size(), 1u);
  EXPECT_EQ(layers(part(info, "body"), "travel").size(), 1u);
  EXPECT_EQ(info["loop_seconds"], 4.0);
  EXPECT_EQ(playsAsPosed("e.polyp", {0.0, 1.0, 2.5}), 3 * 47);
}

TEST_F(MotionKinds, APerJointStrokeMovesTheJointsPastItsPivotAndExportsAsItPlays) {
  ASSERT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
  const Json rest = poseAt("a.polyp", 0.0);
  const Json& tentacle = part(rest, "tentacle_0")["joints"];
  // World strokes round the rest chain: joint 10 sways along x in 1 s; the tip circles in 0.8 s.
  const auto strokeAround = [&](const std::string& file, const Json& at, double seconds, bool circle) {
    std::string samples;
    for (int k = 0; k <= 24; ++k) {
      const double a = 2 * M_PI * k / 24.0;
      const double x = circle ? 3 * std::sin(a) : 4.0 * k / 24.0, z = circle ? 3 * (1 - std::cos(a)) : 0.0;
      samples += std::string(k ? ", [" : "[") + std::to_string(1000 * seconds * k / 24) + ", " +
                 std::to_string(at[0].get<double>() + x) + ", " + std::to_string(at[1].get<double>()) + ", " +
                 std::to_string(at[2].get<double>() + z) + "]";
    }
    write(file, R"({"polyp_stroke": 1, "frame": "world", "samples": [)" + samples + "]}");
  };
  strokeAround("sway.json", tentacle[10], 1.0, false);
  strokeAround("tip.json", tentacle[20], 0.8, true);
  const auto stroke = [&](const std::string& in, const std::string& options, const std::string& input,
                          const std::string& out) {
    return run("stroke " + path(in).string() + " --part tentacle_0 " + options + " --input " +
               path(input).string() + " -o " + path(out).string());
  };
  ASSERT_EQ(stroke("a.polyp", "--effector 10 --deform bend", "sway.json", "s.polyp").code, 0);
  const Result made = stroke("s.polyp", "--effector 20 --pivot 10", "tip.json", "j.polyp");
  ASSERT_EQ(made.code, 0) << made.err;
  const Json info = Json::parse(run("info " + path("j.polyp").string() + " --json").out);
  const std::vector<Json> list = layers(part(info, "tentacle_0"), "per-joint");
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["pivot"], 10);
  EXPECT_EQ(list[0]["effector"], 20);
  EXPECT_EQ(part(info, "tentacle_0")["effector"], 10);
  EXPECT_NE(run("info " + path("j.polyp").string()).out.find("moves: bend+per-joint"), std::string::npos);

  // Up to the pivot the tentacle moves as its own motion alone does; past it, the tip goes its way.
  double inner = 0.0, tip = 0.0;
  for (const double t : {0.1, 0.35, 0.6}) {
    const Json own = poseAt("s.polyp", t), both = poseAt("j.polyp", t);
    for (int j = 0; j <= 10; ++j)
      inner = std::max(inner,
                       distance(part(own, "tentacle_0")["joints"][j], part(both, "tentacle_0")["joints"][j]));
    tip = std::max(tip,
                   distance(part(own, "tentacle_0")["joints"][20], part(both, "tentacle_0")["joints"][20]));
  }
  EXPECT_LT(inner, 1e-6);
  EXPECT_GT(tip, 1.0);

  // Refused, naming why, and nothing written.
  const Result past = stroke("s.polyp", "--effector 10 --pivot 12", "tip.json", "x.polyp");
  EXPECT_EQ(past.code, 1);
  EXPECT_NE(past.err.find("effector 10 does not lie past pivot joint 12"), std::string::npos) << past.err;
  const Result stretch =
      stroke("s.polyp", "--effector 20 --pivot 10 --deform stretch", "tip.json", "x.polyp");
  EXPECT_NE(stretch.err.find("a per-joint motion bends"), std::string::npos) << stretch.err;
  EXPECT_FALSE(fs::exists(path("x.polyp")));

  EXPECT_EQ(playsAsPosed("j.polyp", {0.0, 0.3, 0.7}, "tentacle_0_j"), 3 * 21);
}
