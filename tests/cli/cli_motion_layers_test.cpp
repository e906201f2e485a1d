// The tools × kinds table of issue 27, from outside with polyp-cli only: a tentacle of the demo
// anemone given each kind (a bend, a per-joint stroke, a stretch, a wave, an imported clip), then
// info, paste to its siblings, random timing and random orientation over the eight. Every cell
// holds: info says it moves; the pasted siblings move by the same kind; timing shifts and
// orientation turns every part, whatever moves it.

#include "cli_fixture.h"

using namespace polyp_cli_test;

namespace {

double distance(const Json& p, const Json& q) {
  const auto d = sub(p, q);
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

/// The largest distance between a part's joints in two poses.
double moved(const Json& a, const Json& b, const std::string& name) {
  double d = 0.0;
  const Json& x = part(a, name)["joints"];
  const Json& y = part(b, name)["joints"];
  for (std::size_t j = 0; j < x.size(); ++j) d = std::max(d, distance(x[j], y[j]));
  return d;
}

}  // namespace

class MotionLayersCli : public Cli {
 protected:
  Json info(const std::string& file) {
    return Json::parse(run("info " + path(file).string() + " --json").out);
  }
  Json poseAt(const std::string& file, double t) {
    return Json::parse(run("pose " + path(file).string() + " --time " + std::to_string(t) + " --json").out);
  }
  std::string stroke(const std::string& in, const std::string& options, const std::string& samples,
                     const std::string& out) {
    write("k.json", R"({"polyp_stroke": 1, "frame": "part", "samples": [)" + samples + "]}");
    const Result r = run("stroke " + path(in).string() + " --part tentacle_0 " + options + " --input " +
                         path("k.json").string() + " -o " + path(out).string());
    EXPECT_EQ(r.code, 0) << r.err;
    return out;
  }
  /// tentacle_0 of the demo anemone moved by `kind`, saved as KIND.polyp.
  std::string given(const std::string& kind) {
    EXPECT_EQ(run("demo anemone -o " + path("a.polyp").string()).code, 0);
    const std::string sweep =
        "[0, -8, 22, 0], [200, -4, 22, 1], [400, 0, 22, 2], [600, 4, 21, 3], [800, 8, 20, 4]";
    if (kind == "bend") return stroke("a.polyp", "--effector 15 --deform bend", sweep, "bend.polyp");
    if (kind == "per-joint")
      return stroke("a.polyp", "--effector 20 --pivot 10",
                    "[0, 0, 30, 0], [250, 4, 30, 2], [500, 0, 30, 4], [750, -4, 30, 2], [1000, 0, 30, 0]",
                    "per-joint.polyp");
    if (kind == "stretch")
      return stroke("a.polyp", "--effector 20 --deform stretch",
                    "[0, 0, 30, 0], [200, 0, 28, 0], [400, 0, 25, 0], [600, 0, 22, 0], [800, 0, 20, 0]",
                    "stretch.polyp");
    if (kind == "wave") {
      EXPECT_EQ(run("wave " + path("a.polyp").string() +
                    " --part tentacle_0 --amplitude 25 --wavelength 0.7 --period 1.1 -o " +
                    path("wave.polyp").string())
                    .code,
                0);
      return "wave.polyp";
    }
    // An imported clip: the bend exported to glTF and imported.
    const std::string bend = given("bend");
    EXPECT_EQ(run("export " + path(bend).string() + " -o " + path("bend.glb").string()).code, 0);
    EXPECT_EQ(run("import " + path("bend.glb").string() + " -o " + path("clip.polyp").string()).code, 0);
    return "clip.polyp";
  }
};

TEST_F(MotionLayersCli, EveryToolTakesEveryKind) {
  const std::vector<std::string> tentacles = {"tentacle_0", "tentacle_1", "tentacle_2", "tentacle_3",
                                              "tentacle_4", "tentacle_5", "tentacle_6", "tentacle_7"};
  std::string all;
  for (const auto& t : tentacles) all += (all.empty() ? "" : ",") + t;
  for (const std::string kind : {"bend", "per-joint", "stretch", "wave", "clip"}) {
    const std::string file = given(kind);
    // info: it moves, by that kind, with a cycle.
    const Json i = info(file);
    EXPECT_EQ(part(i, "tentacle_0")["has_motion"], true) << kind;
    ASSERT_EQ(layers(part(i, "tentacle_0"), kind).size(), 1u) << kind << ": " << part(i, "tentacle_0").dump();
    EXPECT_GT(i["loop_seconds"].get<double>() + part(i, "tentacle_0")["cycle_seconds"].get<double>(), 0.5)
        << kind;

    // paste to siblings: each of the seven moves by the same kind, as tentacle_0 does.
    const Result pasted = run("paste " + path(file).string() + " --from tentacle_0 --to-siblings -o " +
                              path("p.polyp").string());
    ASSERT_EQ(pasted.code, 0) << kind << ": " << pasted.err;
    const Json p = info("p.polyp");
    const Json rest = poseAt("a.polyp", 0.45), now = poseAt("p.polyp", 0.45);
    for (const auto& t : tentacles) {
      EXPECT_EQ(layers(part(p, t), kind).size(), 1u) << kind << " on " << t;
      EXPECT_GT(moved(now, rest, t), 1.0) << kind << " on " << t;
    }

    // random timing over the eight: every start shifts, and so do the poses.
    ASSERT_EQ(run("timing " + path("p.polyp").string() + " --parts " + all + " --mode random --seed 3 -o " +
                  path("t.polyp").string())
                  .code,
              0)
        << kind;
    const Json timed = info("t.polyp");
    const Json shifted = poseAt("t.polyp", 0.45);
    int changed = 0;
    for (const auto& t : tentacles) {
      changed += part(timed, t)["start"] != part(p, t)["start"];
      EXPECT_GT(moved(shifted, now, t), 1e-3) << kind << " " << t;
    }
    EXPECT_GE(changed, 7) << kind;

    // random orientation over the eight: every part's layers turn, and what bends, waves or plays a
    // clip turns with them (a stretch along the rest axis looks the same turned).
    ASSERT_EQ(run("orient " + path("p.polyp").string() + " --parts " + all + " --mode random --seed 3 -o " +
                  path("o.polyp").string())
                  .code,
              0)
        << kind;
    const Json oriented = info("o.polyp");
    const Json turned = poseAt("o.polyp", 0.45);
    for (const auto& t : tentacles) {
      EXPECT_NE(layers(part(oriented, t), kind)[0]["orientation_deg"],
                layers(part(p, t), kind)[0]["orientation_deg"])
          << kind << " " << t;
      if (kind != "stretch") {
        EXPECT_GT(moved(turned, now, t), 0.5) << kind << " " << t;
      }
    }
  }
}

// One decision for a stroke (motion/from_stroke.h), the window's: drawn from a joint past the
// part's effector, without --pivot, it is that joint's own trajectory pivoting on the effector
// (before, polyp-cli replaced the part's own motion with it while the window made a per-joint
// motion); --pivot 0 asks for the part's own motion; --wave makes a wave.
TEST_F(MotionLayersCli, AStrokeMakesWhatTheWindowsWould) {
  const std::string sway = given("bend");  // tentacle_0 bends from joint 15
  stroke(sway, "--effector 20", "[0, 0, 30, 0], [250, 4, 30, 2], [500, 0, 30, 4], [750, -4, 30, 2]",
         "j.polyp");
  const Json joint = part(info("j.polyp"), "tentacle_0");
  ASSERT_EQ(layers(joint, "bend").size(), 1u) << joint.dump();
  ASSERT_EQ(layers(joint, "per-joint").size(), 1u) << joint.dump();
  EXPECT_EQ(layers(joint, "per-joint")[0]["pivot"], 15);
  EXPECT_EQ(layers(joint, "per-joint")[0]["effector"], 20);
  stroke(sway, "--effector 20 --pivot 0 --deform bend", "[0, 0, 30, 0], [250, 4, 30, 2], [500, 8, 29, 4]",
         "own.polyp");
  const Json own = part(info("own.polyp"), "tentacle_0");
  ASSERT_EQ(own["layers"].size(), 1u) << own.dump();
  EXPECT_EQ(layers(own, "bend")[0]["effector"], 20);
  std::string wavy;
  for (int k = 0; k <= 40; ++k)
    wavy += (k ? ", [" : "[") + std::to_string(25 * k) + ", " + std::to_string(3.0 * std::sin(k * 0.6)) +
            ", " + std::to_string(0.75 * k) + ", 0]";
  stroke("a.polyp", "--effector 5 --wave", wavy, "w.polyp");
  EXPECT_EQ(layers(part(info("w.polyp"), "tentacle_0"), "wave").size(), 1u);
}
