// polyp-cli model and rig from outside: paint → mesh → rig → animate, and the refusals.

#include "cli_fixture.h"

using namespace polyp_cli_test;

TEST_F(Cli, ModelRigAndAnimateAPaintedCreature) {
  write("regions.json", R"({"polyp_regions": 1, "strokes": [
    {"points": [[0, 0], [0, 50]], "width": 24},
    {"points": [[0, 44], [20, 64], [30, 84]], "width": 5, "on_surface": true,
     "view": {"origin": [0, 0, 40], "right": [1, 0, 0], "up": [0, 1, 0]}},
    {"points": [[0, 44], [-20, 64], [-30, 84]], "width": 5, "on_surface": true,
     "view": {"origin": [0, 0, 40], "right": [1, 0, 0], "up": [0, 1, 0]}}]})");
  const Result model = run("model " + path("regions.json").string() + " -o " + path("shape.obj").string());
  ASSERT_EQ(model.code, 0) << model.err;
  EXPECT_NE(model.err.find("modelled 3 strokes"), std::string::npos) << model.err;
  const Result rig =
      run("rig " + path("shape.obj").string() + " --progress -o " + path("rigged.polyp").string());
  ASSERT_EQ(rig.code, 0) << rig.err;
  EXPECT_NE(rig.err.find("progress: "), std::string::npos);
  EXPECT_NE(rig.err.find("rig: 3 parts, 2 levels"), std::string::npos) << rig.err;
  // info shows the hierarchy, indented by depth.
  const Result info = run("info " + path("rigged.polyp").string());
  EXPECT_NE(info.out.find("\n  body  parent=-"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("\n    limb_0  parent=body"), std::string::npos) << info.out;
  // Animate a limb like any part: its tip moves, the body stays.
  write(
      "s.json",
      R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 20, 0], [300, 8, 18, 0], [600, 14, 14, 3]]})");
  ASSERT_EQ(run("stroke " + path("rigged.polyp").string() + " --part limb_0 --effector 3 --input " +
                path("s.json").string() + " -o " + path("animated.polyp").string())
                .code,
            0);
  const Json rest = Json::parse(run("pose " + path("rigged.polyp").string() + " --time 0.3 --json").out);
  const Json moved = Json::parse(run("pose " + path("animated.polyp").string() + " --time 0.3 --json").out);
  EXPECT_EQ(part(rest, "body")["joints"], part(moved, "body")["joints"]);
  EXPECT_NE(part(rest, "limb_0")["joints"].back(), part(moved, "limb_0")["joints"].back());
}

TEST_F(Cli, RigRefusesBrokenMeshesAndWritesNothing) {
  const std::string meshes = std::string(POLYP_TEST_DATA) + "/meshes/";
  const Result degenerate = run("rig " + meshes + "all_degen.off -o " + path("x.polyp").string());
  EXPECT_EQ(degenerate.code, 1);
  EXPECT_NE(degenerate.err.find("all_degen.off: no surface: every face is degenerate (zero area)"),
            std::string::npos)
      << degenerate.err;
  const Result nonManifold =
      run("rig " + meshes + "non_manifold_face_graph.off -o " + path("x.polyp").string());
  EXPECT_NE(nonManifold.err.find("mesh is non-manifold at edge"), std::string::npos) << nonManifold.err;
  const Result strict = run("rig " + meshes + "mushroom.off --max-hole 10 -o " + path("x.polyp").string());
  EXPECT_NE(strict.err.find("a hole of 64 edges is too large to close"), std::string::npos) << strict.err;
  EXPECT_FALSE(fs::exists(path("x.polyp")));
  // Repaired: the mushroom's hole is closed, and it rigs.
  const Result mushroom = run("rig " + meshes + "mushroom.off -o " + path("m.polyp").string());
  EXPECT_EQ(mushroom.code, 0) << mushroom.err;
  EXPECT_NE(mushroom.err.find("repair: closed 1 holes (largest 64 edges)"), std::string::npos)
      << mushroom.err;
  const Result badRegions = run("model " + path("nope.json").string() + " -o " + path("y.obj").string());
  EXPECT_EQ(badRegions.code, 1);
  EXPECT_FALSE(fs::exists(path("y.obj")));
}

// issue 28: a mesh of five separate closed bones (tests/fixtures/pieces/make_pieces.py) gives
// five creatures, by rig and by import, each named and said, none dropped.
TEST_F(Cli, EverySeparatePieceOfAMeshIsACreature) {
  const std::string bones = std::string(POLYP_TEST_DATA) + "/../tests/fixtures/pieces/bones.obj";
  for (const std::string command : {"rig ", "import "}) {
    SCOPED_TRACE(command);
    const Result r = run(command + bones + " -o " + path("bones.polyp").string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("repair: 5 separate pieces"), std::string::npos) << r.err;
    const Json info = Json::parse(run("info " + path("bones.polyp").string() + " --json").out);
    ASSERT_EQ(info["creatures"].size(), 5u) << info.dump();
    for (std::size_t k = 0; k < 5; ++k)
      EXPECT_EQ(info["creatures"][k]["name"], "bones_" + std::to_string(k + 1));
  }
}
