// Skinned files in other formats through the built-in Assimp importer (issue 16): Blender's FBX
// and COLLADA exports of the test creature (tests/fixtures/rigs/make_rigs.py) import with the
// same parts as its glTF export and play the same clip: every joint within 1e-3 of the size of
// where the glTF file puts it. Files Assimp cannot read, or without bones, are refused with the
// reason and nothing written.

#include "cli_fixture.h"

using namespace polyp_cli_test;

namespace {

const fs::path kRigs = fs::path(POLYP_TEST_DATA) / ".." / "tests" / "fixtures" / "rigs";

/// Every joint of `polyp-cli pose` at t, parts in order.
std::vector<std::vector<std::vector<double>>> joints(const Json& pose) {
  std::vector<std::vector<std::vector<double>>> out;
  for (const auto& part : pose["parts"])
    out.push_back(part["joints"].get<std::vector<std::vector<double>>>());
  return out;
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

TEST_F(Cli, BlendersFbxAndColladaPlayAsItsGltfDoes) {
  ASSERT_EQ(run("import " + (kRigs / "creature.glb").string() + " -o " + path("gltf.polyp").string()).code,
            0);
  const Json gltfInfo = Json::parse(run("info " + path("gltf.polyp").string() + " --json").out);
  for (const char* name : {"creature.fbx", "creature.dae"}) {
    SCOPED_TRACE(name);
    const Result imported = run("import " + (kRigs / name).string() + " -o " + path("other.polyp").string());
    ASSERT_EQ(imported.code, 0) << imported.err;
    const Json info = Json::parse(run("info " + path("other.polyp").string() + " --json").out);
    ASSERT_EQ(info["parts"].size(), gltfInfo["parts"].size());
    for (std::size_t i = 0; i < info["parts"].size(); ++i) {
      EXPECT_EQ(info["parts"][i]["joints"], gltfInfo["parts"][i]["joints"]);
      EXPECT_EQ(info["parts"][i]["parent"].is_null(), gltfInfo["parts"][i]["parent"].is_null());
      EXPECT_GT(info["parts"][i]["vertices"].get<int>(), 100);
    }
    double size = 0.0, worst = 0.0;
    for (const double t : {0.0, 0.13, 0.37, 0.5, 0.81}) {
      const auto at = std::to_string(t);
      const auto a =
          joints(Json::parse(run("pose " + path("gltf.polyp").string() + " --time " + at + " --json").out));
      const auto b =
          joints(Json::parse(run("pose " + path("other.polyp").string() + " --time " + at + " --json").out));
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t p = 0; p < a.size(); ++p) {
        ASSERT_EQ(a[p].size(), b[p].size());
        for (std::size_t j = 0; j < a[p].size(); ++j) {
          size = std::max(size, distance(a[p][j], a[0][0]));
          worst = std::max(worst, distance(a[p][j], b[p][j]));
        }
      }
    }
    std::printf("%s: every joint within %.2g of the size of the glTF file's\n", name, worst / size);
    EXPECT_LT(worst, 1e-3 * size);
  }
}

TEST_F(Cli, FilesAssimpCannotUseAreRefusedWithTheReason) {
  write("broken.fbx", "Kaydara FBX Binary  \x00\x1a\x00 truncated");
  const Result broken = run("import " + path("broken.fbx").string() + " -o " + path("out.polyp").string());
  EXPECT_NE(broken.code, 0);
  EXPECT_NE(broken.err.find("Assimp could not read it"), std::string::npos) << broken.err;
  // A COLLADA file with a mesh and no bones: a shape to rig, not a rig.
  write("still.dae", R"(<?xml version="1.0"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <library_geometries><geometry id="g"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>)");
  const Result still = run("import " + path("still.dae").string() + " -o " + path("out.polyp").string());
  EXPECT_NE(still.code, 0);
  EXPECT_NE(still.err.find("no mesh in it is skinned"), std::string::npos) << still.err;
  EXPECT_FALSE(fs::exists(path("out.polyp")));
}

// A few bytes changed in a real COLLADA file (its positions claim two billion floats) must not
// take the machine down: the reader runs contained and the file is refused at the memory budget,
// quickly, with nothing written; the limits are checked.
TEST_F(Cli, AHostileFileIsRefusedAtTheReadersBudget) {
  std::ifstream in(kRigs / "creature.dae", std::ios::binary);
  std::string dae((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string honest = R"(id="body-mesh-positions-array" count="900")";
  const auto at = dae.find(honest);
  ASSERT_NE(at, std::string::npos);
  dae.replace(at, honest.size(), R"(id="body-mesh-positions-array" count="2000000900")");
  write("hostile.dae", dae);
  const Result hostile =
      run("import " + path("hostile.dae").string() + " -o " + path("out.polyp").string() + " --max-memory 1");
  EXPECT_NE(hostile.code, 0);
  EXPECT_NE(hostile.err.find("refused: reading it needed more than the memory limit of 1 GB"),
            std::string::npos)
      << hostile.err;
  EXPECT_FALSE(fs::exists(path("out.polyp")));
  const Result zero = run("import " + (kRigs / "creature.dae").string() + " -o " +
                          path("out.polyp").string() + " --max-seconds 0");
  EXPECT_NE(zero.code, 0);
  EXPECT_NE(zero.err.find("--max-seconds takes seconds"), std::string::npos) << zero.err;
}
