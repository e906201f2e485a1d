// polyp-cli export from outside: the Khronos validator accepts the glTF files, a re-read of them
// reproduces `polyp-cli pose` at the samples, the hierarchy survives, meshes come out per frame.

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_USE_CPP14
#include <tiny_gltf.h>

#include <Eigen/Geometry>

#include "../tools/node_tools.h"
#include "cli_fixture.h"

using namespace polyp_cli_test;

namespace {

Json validate(const fs::path& file) {
  return polyp_test::validateGltf(file);
}

tinygltf::Model load(const fs::path& file) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = file.extension() == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                                             : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
  if (!ok) throw std::runtime_error("tinygltf: " + err);
  return model;
}

template <class T>
const T* data(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors[static_cast<std::size_t>(accessor)];
  const auto& v = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  return reinterpret_cast<const T*>(m.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset +
                                    a.byteOffset);
}

/// World transforms of every node at animation sample `i` (the clip's own keyframe values).
std::vector<Eigen::Affine3d> worldAt(const tinygltf::Model& m, std::size_t i) {
  const std::size_t n = m.nodes.size();
  std::vector<Eigen::Vector3d> t(n, Eigen::Vector3d::Zero());
  std::vector<Eigen::Quaterniond> r(n, Eigen::Quaterniond::Identity());
  for (std::size_t k = 0; k < n; ++k) {
    const auto& node = m.nodes[k];
    if (node.translation.size() == 3) t[k] = {node.translation[0], node.translation[1], node.translation[2]};
    if (node.rotation.size() == 4)
      r[k] = {node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]};
  }
  if (!m.animations.empty()) {
    const auto& clip = m.animations[0];
    for (const auto& ch : clip.channels) {
      const auto& s = clip.samplers[static_cast<std::size_t>(ch.sampler)];
      const float* v = data<float>(m, s.output);
      const auto node = static_cast<std::size_t>(ch.target_node);
      if (ch.target_path == "rotation") r[node] = {v[4 * i + 3], v[4 * i], v[4 * i + 1], v[4 * i + 2]};
      if (ch.target_path == "translation") t[node] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    }
  }
  std::vector<int> parent(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    for (int c : m.nodes[k].children) parent[static_cast<std::size_t>(c)] = static_cast<int>(k);
  }
  std::vector<Eigen::Affine3d> world(n);
  std::vector<bool> done(n, false);
  const auto compute = [&](auto&& self, std::size_t k) -> void {
    if (done[k]) return;
    Eigen::Affine3d local = Eigen::Translation3d(t[k]) * r[k].normalized();
    if (parent[k] >= 0) {
      self(self, static_cast<std::size_t>(parent[k]));
      local = world[static_cast<std::size_t>(parent[k])] * local;
    }
    world[k] = local;
    done[k] = true;
  };
  for (std::size_t k = 0; k < n; ++k) compute(compute, k);
  return world;
}

int nodeNamed(const tinygltf::Model& m, const std::string& name) {
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    if (m.nodes[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace

// The validator reports no error and no warning (so none of the skin or animation ones) for the
// animated demo anemone (.glb and .gltf), the animated 3-level coral and a rigged sample mesh.
TEST_F(Cli, TheKhronosValidatorAcceptsTheExports) {
  ASSERT_EQ(run("demo anemone --animated -o " + path("a.polyp").string()).code, 0);
  ASSERT_EQ(run("demo coral --animated -o " + path("c.polyp").string()).code, 0);
  ASSERT_EQ(
      run("rig " + std::string(POLYP_TEST_DATA) + "/meshes/cactus.off -o " + path("r.polyp").string()).code,
      0);
  write(
      "s.json",
      R"({"polyp_stroke": 1, "frame": "part", "samples": [[0, 0, 10, 0], [300, 4, 9, 0], [600, 8, 7, 2]]})");
  ASSERT_EQ(run("stroke " + path("r.polyp").string() + " --part limb_0 --effector 3 --input " +
                path("s.json").string() + " -o " + path("r.polyp").string())
                .code,
            0);
  for (const auto& [project, out] : std::vector<std::pair<std::string, std::string>>{
           {"a.polyp", "a.glb"}, {"a.polyp", "a.gltf"}, {"c.polyp", "c.glb"}, {"r.polyp", "r.glb"}}) {
    const Result r = run("export " + path(project).string() + " -o " + path(out).string());
    ASSERT_EQ(r.code, 0) << r.err;
    const Json report = validate(path(out));
    ASSERT_FALSE(report.contains("failed")) << report.dump();
    EXPECT_EQ(report["numErrors"], 0) << out << ": " << report["messages"].dump(1);
    EXPECT_EQ(report["numWarnings"], 0) << out << ": " << report["messages"].dump(1);
    const tinygltf::Model m = load(path(out));
    EXPECT_EQ(m.animations.size(), 1u) << out;  // every one of them moves
    EXPECT_EQ(m.skins.size(), 1u) << out;
  }
  // With keyframe reduction (issue 16): channels with their own key times, still valid.
  const Result r = run("export " + path("a.polyp").string() + " -o " + path("a_reduced.glb").string() +
                       " --tolerance 0.001");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json report = validate(path("a_reduced.glb"));
  EXPECT_EQ(report["numErrors"], 0) << report["messages"].dump(1);
  EXPECT_EQ(report["numWarnings"], 0) << report["messages"].dump(1);
  EXPECT_LT(std::filesystem::file_size(path("a_reduced.glb")), std::filesystem::file_size(path("a.glb")));
  EXPECT_NE(run("export " + path("a.polyp").string() + " -o " + path("x.glb").string() + " --tolerance 1")
                .err.find("--tolerance takes a fraction"),
            std::string::npos);
}

// Re-read with tinygltf, the joints' world positions from the clip's keyframes equal what
// `polyp-cli pose` says at those times (within 1e-4 of the creature's size), and the coral's
// three levels survive: a polyp's root joint hangs from its branch's joint, the branch's from the
// body's.
TEST_F(Cli, AReReadExportPosesLikePolypCliPose) {
  ASSERT_EQ(run("demo coral --animated -o " + path("c.polyp").string()).code, 0);
  ASSERT_EQ(run("export " + path("c.polyp").string() + " -o " + path("c.glb").string() + " --fps 30").code,
            0);
  const tinygltf::Model m = load(path("c.glb"));
  ASSERT_EQ(m.animations.size(), 1u);
  const auto& input = m.accessors[static_cast<std::size_t>(m.animations[0].samplers[0].input)];
  ASSERT_EQ(input.count, 181u);  // 6 s at 30 fps, both ends
  EXPECT_FLOAT_EQ(static_cast<float>(input.maxValues[0]), 6.0f);
  const float* times = data<float>(m, m.animations[0].samplers[0].input);
  // Hierarchy: polyp_0_0_j0 → branch_0_j<k> → … → body_j<k>.
  const auto parentOf = [&](int node) {
    for (std::size_t k = 0; k < m.nodes.size(); ++k) {
      for (int c : m.nodes[k].children)
        if (c == node) return static_cast<int>(k);
    }
    return -1;
  };
  const int polyp = nodeNamed(m, "polyp_0_0_j0");
  ASSERT_GE(polyp, 0);
  const std::string onBranch = m.nodes[static_cast<std::size_t>(parentOf(polyp))].name;
  EXPECT_EQ(onBranch.rfind("branch_0_j", 0), 0u) << onBranch;
  const int branchRoot = nodeNamed(m, "branch_0_j0");
  const std::string onBody = m.nodes[static_cast<std::size_t>(parentOf(branchRoot))].name;
  EXPECT_EQ(onBody.rfind("body_j", 0), 0u) << onBody;
  EXPECT_EQ(parentOf(nodeNamed(m, "body_j0")), -1);

  double size = 0.0;
  {
    const auto& pos =
        m.accessors[static_cast<std::size_t>(m.meshes[0].primitives[0].attributes.at("POSITION"))];
    for (int a = 0; a < 3; ++a) size += std::pow(pos.maxValues[a] - pos.minValues[a], 2);
    size = std::sqrt(size);
  }
  for (const std::size_t i : {0u, 17u, 45u, 100u, 180u}) {
    const auto world = worldAt(m, i);
    const Result r = run("pose " + path("c.polyp").string() + " --json --time " + std::to_string(times[i]));
    ASSERT_EQ(r.code, 0) << r.err;
    const Json pose = Json::parse(r.out);
    double worst = 0.0;
    int joints = 0;
    for (const auto& p : pose["parts"]) {
      for (std::size_t j = 0; j < p["joints"].size(); ++j) {
        const int node = nodeNamed(m, p["name"].get<std::string>() + "_j" + std::to_string(j));
        ASSERT_GE(node, 0) << p["name"] << " " << j;
        const Eigen::Vector3d at = world[static_cast<std::size_t>(node)].translation();
        const Eigen::Vector3d want(p["joints"][j][0].get<double>(), p["joints"][j][1].get<double>(),
                                   p["joints"][j][2].get<double>());
        worst = std::max(worst, (at - want).norm());
        ++joints;
      }
    }
    EXPECT_EQ(joints, 231);
    EXPECT_LT(worst, 1e-4 * size) << "sample " << i << " at t = " << times[i];
  }
  // The clip really moves the coral: the body's tip is elsewhere half a swing later.
  EXPECT_GT((worldAt(m, 0)[static_cast<std::size_t>(nodeNamed(m, "body_j20"))].translation() -
             worldAt(m, 15)[static_cast<std::size_t>(nodeNamed(m, "body_j20"))].translation())
                .norm(),
            0.1 * size);
}

// glTF in: the export comes back as a project with the same parts, posing as polyp-cli pose said.
TEST_F(Cli, ImportBringsAnExportBack) {
  ASSERT_EQ(run("demo anemone --animated --tentacles 3 -o " + path("a.polyp").string()).code, 0);
  ASSERT_EQ(run("export " + path("a.polyp").string() + " -o " + path("a.glb").string()).code, 0);
  const Result r = run("import " + path("a.glb").string() + " -o " + path("b.polyp").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("4 linear parts"), std::string::npos) << r.err;
  const Json a = Json::parse(run("pose " + path("a.polyp").string() + " --json --time 1.5").out);
  const Json b = Json::parse(run("pose " + path("b.polyp").string() + " --json --time 1.5").out);
  ASSERT_EQ(a["parts"].size(), b["parts"].size());
  for (std::size_t p = 0; p < a["parts"].size(); ++p) {
    EXPECT_EQ(a["parts"][p]["name"], b["parts"][p]["name"]);
    for (std::size_t j = 0; j < a["parts"][p]["joints"].size(); ++j) {
      const auto d = sub(a["parts"][p]["joints"][j], b["parts"][p]["joints"][j]);
      EXPECT_LT(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1e-3) << p << " " << j;
    }
  }
  write("junk.glb", "glTF but not really");
  const Result junk = run("import " + path("junk.glb").string() + " -o " + path("c.polyp").string());
  EXPECT_NE(junk.code, 0);
  EXPECT_NE(junk.err.find("not a readable glTF file"), std::string::npos) << junk.err;
  EXPECT_FALSE(fs::exists(path("c.polyp")));
}

// Mesh output: the skinned shape of one frame, or one file per frame of a range; glTF refuses a
// frame range; an unknown extension is refused with the list of formats.
TEST_F(Cli, MeshFramesAreWrittenOnePerFrame) {
  ASSERT_EQ(run("demo anemone --animated --tentacles 3 -o " + path("a.polyp").string()).code, 0);
  ASSERT_EQ(run("export " + path("a.polyp").string() + " -o " + path("still.obj").string()).code, 0);
  EXPECT_TRUE(fs::exists(path("still.obj")));
  const Result range =
      run("export " + path("a.polyp").string() + " -o " + path("f.stl").string() + " --frames 3:5");
  ASSERT_EQ(range.code, 0) << range.err;
  for (const char* f : {"f_0003.stl", "f_0004.stl", "f_0005.stl"}) EXPECT_TRUE(fs::exists(path(f))) << f;
  EXPECT_FALSE(fs::exists(path("f_0006.stl")));
  EXPECT_NE(slurp(path("f_0003.stl")), slurp(path("f_0005.stl")));  // it moved between them
  ASSERT_EQ(
      run("export " + path("a.polyp").string() + " -o " + path("f.ply").string() + " --frames 0:0").code, 0);
  EXPECT_TRUE(fs::exists(path("f_0000.ply")));
  const Result glbRange =
      run("export " + path("a.polyp").string() + " -o " + path("x.glb").string() + " --frames 1:2");
  EXPECT_NE(glbRange.code, 0);
  EXPECT_NE(glbRange.err.find("a glTF file holds the whole loop"), std::string::npos) << glbRange.err;
  const Result bad = run("export " + path("a.polyp").string() + " -o " + path("x.fbx").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("no exporter for '.fbx' (there are: .glb, .gltf, .obj, .ply, .stl, .off"),
            std::string::npos)
      << bad.err;
  const Result backwards =
      run("export " + path("a.polyp").string() + " -o " + path("f.obj").string() + " --frames 5:3");
  EXPECT_NE(backwards.code, 0);
  EXPECT_FALSE(fs::exists(path("x.glb")));
}
