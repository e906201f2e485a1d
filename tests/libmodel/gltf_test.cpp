// glTF round trips (issue 7): Polyp's export re-imports to the same parts and the same poses; a
// skeleton without Polyp's names is split at its branch joints; bad files are refused, never a
// crash.

#include "polyp/model/io/gltf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/model/scenes/coral.h"
#include "polyp/model/scenes/demo_motion.h"

using namespace polyp;
using Json = nlohmann::json;

namespace {

anim::Scene animatedCoral() {
  anim::Scene scene;
  scene.creatures.push_back(model::buildCoral({.branches = 3, .polyps = 2}));
  model::addDemoMotions(scene);
  return scene;
}

std::vector<Eigen::Vector3f> skinned(const anim::Scene& scene, double t) {
  const anim::Creature& c = scene.creatures[0];
  anim::CreaturePose pose;
  anim::evaluateCreature(c, t, pose, scene.secondary);
  std::vector<Eigen::Vector3f> v(c.skin.vertexCount());
  anim::skin(c, pose, v);
  return v;
}

double size(const anim::Creature& c) {
  Eigen::Vector3f lo = c.skin.restVertices[0], hi = lo;
  for (const auto& v : c.skin.restVertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).norm();
}

/// The mesh deforms the same: every vertex within 1e-4 of the creature's size, at clip samples.
void expectSamePoses(const anim::Scene& a, const anim::Scene& b) {
  ASSERT_EQ(a.creatures[0].skin.vertexCount(), b.creatures[0].skin.vertexCount());
  const double tolerance = 1e-4 * size(a.creatures[0]);
  for (const double t : {0.0, 0.5, 1.0 + 1.0 / 3.0, 3.0, 5.9}) {
    const auto va = skinned(a, t), vb = skinned(b, t);
    double worst = 0.0;
    for (std::size_t v = 0; v < va.size(); ++v)
      worst = std::max(worst, static_cast<double>((va[v] - vb[v]).norm()));
    EXPECT_LT(worst, tolerance) << "t = " << t;
  }
}

}  // namespace

TEST(Gltf, PolypsExportReimportsToTheSamePartsAndPoses) {
  const anim::Scene original = animatedCoral();
  std::vector<std::string> notes;
  const anim::Scene back = model::importGltfBytes(model::gltfBytes(original, true), "coral", &notes);
  const anim::Creature& a = original.creatures[0];
  const anim::Creature& b = back.creatures[0];
  ASSERT_EQ(b.parts.size(), a.parts.size());
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    EXPECT_EQ(b.parts[i].name, a.parts[i].name);
    EXPECT_EQ(b.parts[i].parent, a.parts[i].parent);
    EXPECT_EQ(b.parts[i].jointCount(), a.parts[i].jointCount());
    EXPECT_EQ(b.parts[i].attachment.parentJoint, a.parts[i].attachment.parentJoint);
    ASSERT_TRUE(clipOf(b.parts[i]));
  }
  // Weights kept (renormalized in float).
  for (std::size_t v = 0; v < a.skin.vertexCount(); ++v) {
    for (std::size_t k = 0; k < 4; ++k) {
      if (a.skin.weights[v][k] == 0.0f) continue;
      EXPECT_EQ(b.skin.joints[v][k], a.skin.joints[v][k]);
      ASSERT_NEAR(b.skin.weights[v][k], a.skin.weights[v][k], 1e-6);
    }
  }
  EXPECT_FALSE(notes.empty());
  expectSamePoses(original, back);
  // Exported again, the imported creature gives the same clip (a second round trip).
  const anim::Scene again = model::importGltfBytes(model::gltfBytes(back, false));
  expectSamePoses(original, again);
}

// A rig from another tool: no Polyp names (here: every joint renamed "Bone.NNN"). The tree is cut
// into linear parts at each branch joint, each child starting a detail there.
// issue 16: keyframe reduction keeps only the samples linear interpolation needs; every joint of
// the re-imported clip stays within the tolerance (a fraction of the size) of the full clip's.
TEST(Gltf, KeyframeReductionKeepsEveryJointWithinTheTolerance) {
  const anim::Scene original = animatedCoral();
  const auto keys = [](const std::string& glb) {
    const Json doc = Json::parse(glb.substr(20, *reinterpret_cast<const std::uint32_t*>(glb.data() + 12)));
    std::size_t n = 0;
    for (const auto& sampler : doc["animations"][0]["samplers"])
      n += doc["accessors"][sampler["output"].get<std::size_t>()]["count"].get<std::size_t>();
    return n;
  };
  const std::string every = model::gltfBytes(original, true);
  const std::string reduced = model::gltfBytes(original, true, {.tolerance = 1e-3});
  EXPECT_LT(keys(reduced) * 10, keys(every) * 7) << keys(reduced) << " of " << keys(every);
  EXPECT_EQ(model::gltfBytes(original, true, {.tolerance = 0.0}), every);  // 0: every sample
  const anim::Scene a = model::importGltfBytes(every), b = model::importGltfBytes(reduced);
  const double tolerance = 1e-3 * size(original.creatures[0]);
  double worst = 0.0;
  for (int k = 0; k < 60; ++k) {  // at the samples and between them
    const double t = 0.0517 * k;
    const anim::ScenePose pa = anim::evaluate(a, t), pb = anim::evaluate(b, t);
    for (std::size_t j = 0; j < pa.creatures[0].positions.size(); ++j)
      worst = std::max(worst, (pa.creatures[0].positions[j] - pb.creatures[0].positions[j]).norm());
  }
  EXPECT_LT(worst, tolerance);
  EXPECT_GT(worst, 1e-3 * tolerance);  // it did drop keys that mattered a little
}

// A mesh no skin moves (a prop beside the creature) is not imported, and the notes say which.
TEST(Gltf, AMeshWithoutASkinIsReportedByName) {
  const anim::Scene original = animatedCoral();
  Json doc = Json::parse(model::gltfBytes(original, false));
  doc["nodes"].push_back({{"name", "rock"}, {"mesh", 0}, {"translation", {5.0, 0.0, 0.0}}});
  doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
  std::vector<std::string> notes;
  const anim::Scene back = model::importGltfBytes(doc.dump(), "coral", &notes);
  ASSERT_EQ(back.creatures.size(), 1u);
  EXPECT_EQ(back.creatures[0].skin.vertexCount(), original.creatures[0].skin.vertexCount());
  const bool said = std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("1 mesh(es) without a skin") != std::string::npos && n.find("rock") != std::string::npos;
  });
  EXPECT_TRUE(said);
  expectSamePoses(original, back);
}

// issue 28: a mesh without a skin that hangs under a joint (a shell on a polyp's tip joint, as a
// helmet hangs on a head bone) is kept, rigid on that joint: it moves with it, undeformed.
TEST(Gltf, AMeshWithoutASkinUnderAJointIsRigidOnIt) {
  const anim::Scene original = animatedCoral();
  Json doc = Json::parse(model::gltfBytes(original, false));
  const std::size_t tip = doc["skins"][0]["joints"].back().get<std::size_t>();
  doc["nodes"].push_back({{"name", "shell"}, {"mesh", 0}, {"scale", {0.2, 0.2, 0.2}}});
  doc["nodes"][tip]["children"].push_back(doc["nodes"].size() - 1);
  std::vector<std::string> notes;
  const anim::Scene back = model::importGltfBytes(doc.dump(), "coral", &notes);
  const anim::Creature& c = back.creatures.at(0);
  const std::size_t n = original.creatures[0].skin.vertexCount();
  ASSERT_EQ(c.skin.vertexCount(), 2 * n);
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& line) {
    return line.find("kept rigid on the joint they hang on: shell") != std::string::npos;
  })) << ::testing::PrintToString(notes);
  const std::uint32_t joint = c.skin.joints[n][0];
  for (std::size_t v = n; v < 2 * n; ++v) {
    EXPECT_EQ(c.skin.joints[v][0], joint);
    EXPECT_EQ(c.skin.weights[v][0], 1.0f);
  }
  anim::CreaturePose rest, moved;
  anim::evaluateCreature(c, 0.0, rest, back.secondary);
  anim::evaluateCreature(c, 1.3, moved, back.secondary);
  EXPECT_GT((moved.positions[joint] - rest.positions[joint]).norm(), 1e-3 * size(c));  // it moves
  std::vector<Eigen::Vector3f> a(c.skin.vertexCount()), b(c.skin.vertexCount());
  anim::skin(c, rest, a);
  anim::skin(c, moved, b);
  // Rigid, with its joint: every shell vertex keeps its distance to the joint and to the others.
  double worst = 0.0;
  for (std::size_t v = n; v < 2 * n; v += 7) {
    const double da = (a[v].cast<double>() - rest.positions[joint]).norm();
    const double db = (b[v].cast<double>() - moved.positions[joint]).norm();
    worst = std::max({worst, std::abs(da - db), std::abs((a[v] - a[n]).norm() - (b[v] - b[n]).norm()) * 1.0});
  }
  EXPECT_LT(worst, 1e-4 * size(c));
}

TEST(Gltf, AForeignSkeletonIsSplitAtItsBranches) {
  const anim::Scene original = animatedCoral();
  Json doc = Json::parse(model::gltfBytes(original, false));
  const auto& skinJoints = doc["skins"][0]["joints"];
  std::size_t renamed = 0;
  for (const auto& j : skinJoints) {
    doc["nodes"][j.get<std::size_t>()]["name"] = "Bone." + std::to_string(renamed++);
  }
  // Expected parts: the root chain, one per child of every branch joint, and up to one per detail
  // alone at its parent's tip: its root rides on the parent's skin (issue 29), and where the clip
  // slides it off the line of the parent's last bone it cannot continue that chain.
  std::size_t expected = 1;
  for (const auto& j : skinJoints) {
    const auto& node = doc["nodes"][j.get<std::size_t>()];
    if (node.contains("children") && node["children"].size() >= 2) expected += node["children"].size();
  }
  const anim::Creature& a = original.creatures[0];
  std::size_t alone = 0;
  for (std::size_t i = 1; i < a.parts.size(); ++i) {
    const anim::Part& parent = a.parts[static_cast<std::size_t>(a.parts[i].parent)];
    const int tip = parent.jointCount() - 1;
    const auto atTip = std::count_if(a.parts.begin(), a.parts.end(), [&](const anim::Part& p) {
      return p.parent == a.parts[i].parent && p.attachment.parentJoint == tip;
    });
    if (a.parts[i].attachment.parentJoint == tip && atTip == 1) ++alone;
  }
  const anim::Scene back = model::importGltfBytes(doc.dump());
  const anim::Creature& b = back.creatures[0];
  EXPECT_GE(b.parts.size(), expected);
  EXPECT_LE(b.parts.size(), expected + alone);
  EXPECT_GT(b.parts.size(), original.creatures[0].parts.size());  // the body is cut where branches sit
  EXPECT_EQ(b.jointCount(), original.creatures[0].jointCount());  // no joint lost, none made up
  EXPECT_EQ(b.parts[0].name, "Bone.0");
  expectSamePoses(original, back);
}

// issue 28: engines and sample sets write joints without names, or all with one name
// (CesiumMan's): every part gets a unique, readable name — the joint's, numbered where it
// repeats, else "part", numbered — and the creature plays as it was exported.
TEST(Gltf, UnnamedOrEquallyNamedJointsGiveUniquePartNames) {
  const anim::Scene original = animatedCoral();
  for (const std::string name : {"", "Bone"}) {
    Json doc = Json::parse(model::gltfBytes(original, false));
    for (auto& node : doc["nodes"]) {
      if (name.empty())
        node.erase("name");
      else
        node["name"] = name;
    }
    const anim::Scene back = model::importGltfBytes(doc.dump());
    const anim::Creature& b = back.creatures[0];
    EXPECT_NO_THROW(b.validate());
    const std::string stem = name.empty() ? "part" : name;
    EXPECT_EQ(b.parts[0].name, stem);
    for (std::size_t i = 1; i < b.parts.size(); ++i)
      EXPECT_EQ(b.parts[i].name, stem + "_" + std::to_string(i + 1));
    EXPECT_EQ(b.jointCount(), original.creatures[0].jointCount());
    expectSamePoses(original, back);
  }
}

namespace {

/// A .glb's JSON and binary chunks.
std::pair<Json, std::string> splitGlb(const std::string& glb) {
  auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, glb.data() + at, 4);
    return static_cast<std::size_t>(v);
  };
  const std::size_t jsonLength = u32(12);
  const Json doc = Json::parse(glb.substr(20, jsonLength));
  const std::size_t bin = 20 + jsonLength;
  return {doc, glb.substr(bin + 8, u32(bin))};
}

/// A .glb of a JSON document and a binary chunk (both padded to 4 bytes).
std::string packGlb(const Json& doc, std::string bin) {
  std::string json = doc.dump();
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin += '\0';
  auto u32 = [](std::size_t v) {
    const auto x = static_cast<std::uint32_t>(v);
    return std::string(reinterpret_cast<const char*>(&x), 4);
  };
  return "glTF" + u32(2) + u32(12 + 8 + json.size() + 8 + bin.size()) + u32(json.size()) + "JSON" + json +
         u32(bin.size()) + std::string("BIN\0", 4) + bin;
}

/// A base-colour texture on the mesh, its image as the given glTF image object.
void addTexture(Json& doc, const Json& image) {
  doc["images"] = Json::array({image});
  doc["textures"] = Json::array({{{"source", 0}}});
  doc["materials"] = Json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  for (auto& mesh : doc["meshes"])
    for (auto& primitive : mesh["primitives"]) primitive["material"] = 0;
}

const char* kOnePixelPng =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8BQDwAEhQGAhKmMIQAAAABJRU5ErkJggg==";

}  // namespace

// issue 16: what Blender and engines write — a textured mesh (the image embedded, in a buffer
// view, or beside the file) and the buffer in a .bin beside the .gltf — imports whole; a texture
// that cannot be shown (its file missing) is said (issue 28 shows the ones that can be:
// ForeignRig.BaseColourTexturesComeInAsThreeJsMapsThem).
TEST(Gltf, BuffersBesideTheFileAreReadAndAMissingTextureIsSaid) {
  const anim::Scene original = animatedCoral();
  auto [doc, bin] = splitGlb(model::gltfBytes(original, true));
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "polyp_gltf_separate";
  std::filesystem::create_directories(folder);
  // Blender's "separate" flavour: .gltf + .bin, the texture a file beside them.
  Json separate = doc;
  separate["buffers"][0]["uri"] = "creature.bin";
  addTexture(separate, {{"uri", "skin.png"}});
  std::ofstream(folder / "creature.gltf") << separate.dump();
  std::ofstream(folder / "creature.bin", std::ios::binary) << bin;
  std::vector<std::string> notes;
  const anim::Scene fromFiles = model::importGltf(folder / "creature.gltf", &notes);
  EXPECT_EQ(fromFiles.creatures[0].parts.size(), original.creatures[0].parts.size());
  expectSamePoses(original, fromFiles);
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("skin.png' is not there") != std::string::npos;
  }));
  // From bytes alone there is no folder: the buffer beside is not found, and the error names it.
  try {
    (void)model::importGltfBytes(separate.dump());
    ADD_FAILURE() << "a buffer in another file was read without a folder";
  } catch (const anim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("creature.bin"), std::string::npos) << e.what();
  }
  // The embedded flavour: the image as a data URI.
  Json embedded = doc;
  embedded["buffers"][0].erase("uri");
  addTexture(embedded,
             {{"uri", std::string("data:image/png;base64,") + kOnePixelPng}, {"mimeType", "image/png"}});
  expectSamePoses(original, model::importGltfBytes(packGlb(embedded, bin)));
  // The .glb flavour: the image in a buffer view (here over the first 64 bytes of the buffer).
  Json packed = doc;
  packed["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 64}});
  addTexture(packed, {{"bufferView", packed["bufferViews"].size() - 1}, {"mimeType", "image/png"}});
  expectSamePoses(original, model::importGltfBytes(packGlb(packed, bin)));
  std::filesystem::remove_all(folder);
}

// issue 16: every skinned mesh of the file is kept — several meshes on one skeleton make one
// creature (a scene of 59 meshes sharing a skeleton imported its first mesh only), each skeleton
// a creature of its own.
TEST(Gltf, EverySkinnedMeshIsKeptOneCreaturePerSkeleton) {
  anim::Scene two = animatedCoral();
  two.creatures.push_back(two.creatures[0]);
  two.creatures[1].name = "second";
  two.creatures[1].placement.translation = anim::Vec3(80, 0, 0);
  const anim::Scene back = model::importGltfBytes(model::gltfBytes(two, true), "pair");
  ASSERT_EQ(back.creatures.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(back.creatures[c].parts.size(), two.creatures[c].parts.size());
    EXPECT_EQ(back.creatures[c].skin.vertexCount(), two.creatures[c].skin.vertexCount());
  }
  // The same mesh skinned twice to one skeleton (as a body split into several meshes is): one
  // creature with every vertex of both.
  auto [doc, bin] = splitGlb(model::gltfBytes(animatedCoral(), true));
  std::size_t meshNode = 0;
  while (!doc["nodes"][meshNode].contains("skin")) ++meshNode;
  Json copy = doc["nodes"][meshNode];
  copy["name"] = "second piece";
  doc["nodes"].push_back(copy);
  doc["scenes"][0]["nodes"].push_back(doc["nodes"].size() - 1);
  std::vector<std::string> notes;
  const anim::Scene joined = model::importGltfBytes(packGlb(doc, bin), "joined", &notes);
  ASSERT_EQ(joined.creatures.size(), 1u);
  const std::size_t one = animatedCoral().creatures[0].skin.vertexCount();
  EXPECT_EQ(joined.creatures[0].skin.vertexCount(), 2 * one);
  EXPECT_EQ(joined.creatures[0].skin.triangles.size(),
            2 * animatedCoral().creatures[0].skin.triangles.size());
  EXPECT_NO_THROW(joined.creatures[0].validate());
}

TEST(Gltf, BadFilesAreRefusedWithTheReason) {
  const anim::Scene original = animatedCoral();
  const std::string text = model::gltfBytes(original, false);
  const auto refused = [](const std::string& bytes) -> std::string {
    try {
      (void)model::importGltfBytes(bytes);
    } catch (const anim::Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(refused("hello").find("not a readable glTF file"), std::string::npos);
  EXPECT_NE(refused(model::gltfBytes(original, true).substr(0, 5000)).find("not a readable glTF file"),
            std::string::npos);
  Json noSkin = Json::parse(text);
  for (auto& n : noSkin["nodes"]) n.erase("skin");
  EXPECT_NE(refused(noSkin.dump()).find("has no skin"), std::string::npos) << refused(noSkin.dump());
  // Morph targets only (blend shapes, no skeleton): refused saying so (issue 28).
  Json morphOnly = noSkin;
  const int position = morphOnly["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>();
  morphOnly["meshes"][0]["primitives"][0]["targets"] = Json::array({{{"POSITION", position}}});
  EXPECT_NE(refused(morphOnly.dump()).find("it moves by morph targets (blend shapes) only"),
            std::string::npos)
      << refused(morphOnly.dump());
  Json overrun = Json::parse(text);
  overrun["accessors"][0]["count"] = 100000000;
  EXPECT_NE(refused(overrun.dump()), "");
  Json badIndex = Json::parse(text);
  badIndex["skins"][0]["joints"][1] = 999999;
  EXPECT_NE(refused(badIndex.dump()).find("skin joint 1 is not a node"), std::string::npos)
      << refused(badIndex.dump());
}

// Random damage to the JSON and to the binary: refused or read, never a crash (also under ASan).
TEST(Gltf, FuzzedFilesNeverCrash) {
  const anim::Scene original = [] {
    anim::Scene s;
    s.creatures.push_back(model::buildCoral({.branches = 1, .polyps = 1}));
    model::addDemoMotions(s);
    return s;
  }();
  const std::string text = model::gltfBytes(original, false, {.fps = 4.0, .clipLength = 0.0});
  const std::string binary = model::gltfBytes(original, true, {.fps = 4.0, .clipLength = 0.0});
  std::mt19937 random(7);
  int refused = 0, read = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string bytes = trial % 2 ? text : binary;
    if (trial % 3 == 0) {
      bytes.resize(std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(random));
    } else {
      for (int k = 0; k < 4; ++k) {
        const std::size_t at = std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(random);
        bytes[at] = static_cast<char>(std::uniform_int_distribution<int>(32, 126)(random));
      }
    }
    try {
      const anim::Scene s = model::importGltfBytes(bytes);
      for (const auto& c : s.creatures) c.validate();
      ++read;
    } catch (const anim::Error&) {
      ++refused;
    }
  }
  EXPECT_EQ(read + refused, 300);
  EXPECT_GT(refused, 50);
}
