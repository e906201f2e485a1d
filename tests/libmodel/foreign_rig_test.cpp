// Rigs made elsewhere (issue 16): Blender's own exports of a textured creature with an armature
// (tests/fixtures/rigs, made by make_rigs.py there) import whole, keep the armature's chains as
// parts with the bones' names, and play as three.js plays them: every bone within 1e-3 of the
// model's size of three.js's at several clip times, and every vertex skinned as three.js skins it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "../tools/node_tools.h"
#include "polyp/anim/evaluate.h"
#include "polyp/model/io/gltf.h"

using namespace polyp;
using Json = nlohmann::json;
using anim::Vec3;

namespace {

const std::filesystem::path kRigs =
    std::filesystem::path(POLYP_TEST_DATA) / ".." / "tests" / "fixtures" / "rigs";
constexpr double kTimes[] = {0.0, 0.13, 0.37, 0.5, 0.81, 1.0};
const std::vector<double> kAllTimes(std::begin(kTimes), std::end(kTimes));

Json threePose(const std::filesystem::path& file, const std::vector<double>& times = kAllTimes) {
  const Json three = polyp_test::threePose(file, times);
  if (three.contains("failed")) ADD_FAILURE() << "three.js did not play " << file << ":\n" << three["failed"];
  return three.contains("failed") ? Json{} : three;
}

/// The index of the point nearest to p.
template <class Points>
std::size_t nearest(const Points& points, const Vec3& p) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < points.size(); ++j)
    if ((points[j].template cast<double>() - p).norm() < (points[best].template cast<double>() - p).norm())
      best = j;
  return best;
}

Vec3 vec(const Json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

/// How far Polyp's playing of a file is from three.js's, as fractions of the model's size: the
/// largest distance over every bone (to the Polyp joint at its bind position) and over every 5th
/// vertex skinned (to the Polyp vertex at its rest position), at kTimes.
struct Errors {
  double joints = 1.0, vertices = 1.0;
};

Errors errorsAgainstThree(const std::filesystem::path& file, const std::vector<double>& times = kAllTimes) {
  const Json three = threePose(file, times);
  if (three.is_null()) return {};
  const anim::Scene scene = model::importGltf(file);
  const anim::Creature& c = scene.creatures.at(0);
  const double size = three["size"].get<double>();
  std::vector<Vec3> rest;
  for (std::size_t p = 0; p < c.parts.size(); ++p) {
    for (int j = 0; j < c.parts[p].jointCount(); ++j)
      rest.push_back(c.restJointFrame(static_cast<int>(p), j).translation);
  }
  std::vector<std::size_t> jointOf, vertexOf;
  for (const auto& bone : three["bones"]) {
    jointOf.push_back(nearest(rest, vec(bone["bind"])));
    EXPECT_LT((rest[jointOf.back()] - vec(bone["bind"])).norm(), 1e-6 * size)
        << bone["name"] << " has no joint";
  }
  for (const auto& v : three["vertices"]) {
    vertexOf.push_back(nearest(c.skin.restVertices, vec(v["rest"])));
    EXPECT_LT((c.skin.restVertices[vertexOf.back()].cast<double>() - vec(v["rest"])).norm(), 1e-6 * size);
  }
  Errors worst{0.0, 0.0};
  for (std::size_t k = 0; k < times.size(); ++k) {
    anim::CreaturePose pose;
    anim::evaluateCreature(c, times[k], pose, scene.secondary);
    std::vector<Eigen::Vector3f> skinned(c.skin.vertexCount());
    anim::skin(c, pose, skinned);
    for (std::size_t b = 0; b < jointOf.size(); ++b)
      worst.joints = std::max(worst.joints,
                              (pose.positions[jointOf[b]] - vec(three["bones"][b]["at"][k])).norm() / size);
    for (std::size_t v = 0; v < vertexOf.size(); ++v)
      worst.vertices =
          std::max(worst.vertices,
                   (skinned[vertexOf[v]].cast<double>() - vec(three["vertices"][v]["at"][k])).norm() / size);
  }
  return worst;
}

}  // namespace

// Blender's three glTF flavours (a .glb, a .gltf with its .bin and texture beside it, a .gltf with
// everything embedded) all import: the texture does not stop it, the buffer beside is found.
TEST(ForeignRig, BlendersThreeFlavoursImportWithTheirTentaclesAsParts) {
  for (const char* name : {"creature.glb", "creature_separate.gltf", "creature_embedded.gltf"}) {
    SCOPED_TRACE(name);
    const anim::Scene scene = model::importGltf(kRigs / name);
    ASSERT_EQ(scene.creatures.size(), 1u);
    const anim::Creature& c = scene.creatures[0];
    // The armature: a body bone and three tentacles of four bones each: four parts.
    ASSERT_EQ(c.parts.size(), 4u);
    EXPECT_EQ(c.parts[0].name, "Body");
    for (std::size_t i = 1; i < 4; ++i) {
      EXPECT_EQ(c.parts[i].name, std::string("Tentacle") + "ABC"[i - 1] + ".0");
      EXPECT_EQ(c.parts[i].parent, 0);
      EXPECT_EQ(c.parts[i].jointCount(), 4);
    }
    for (std::size_t i = 0; i < c.parts.size(); ++i)
      EXPECT_GT(std::count(c.skin.vertexPart.begin(), c.skin.vertexPart.end(), static_cast<int>(i)), 100);
  }
}

TEST(ForeignRig, BlendersClipPlaysAsThreeJsPlaysIt) {
  // creature_draco.glb: creature.glb Draco-compressed (KHR_draco_mesh_compression) by
  // glTF-Transform (make_compressed.mjs); three.js decodes it with its own Draco decoder.
  for (const char* name : {"creature.glb", "creature_separate.gltf", "creature_embedded.gltf",
                           "creature_pieces.glb", "creature_moved.glb", "creature_draco.glb"}) {
    SCOPED_TRACE(name);
    const Errors worst = errorsAgainstThree(kRigs / name);
    std::printf("%s: joints within %.2g, vertices within %.2g of the size of three.js's\n", name,
                worst.joints, worst.vertices);
    EXPECT_LT(worst.joints, 1e-3);
    EXPECT_LT(worst.vertices, 1e-3);
  }
}

// issue 28: creature.glb packed by gltfpack -c (EXT_meshopt_compression with KHR_mesh_quantization:
// integer positions, its clip resampled) plays as three.js plays it: every bone, matched by where
// three.js puts it at the clip's start, within 1e-3 of the size at every time. A file requiring an
// extension Polyp does not read is refused, naming it.
TEST(ForeignRig, CompressedAndQuantizedFilesPlayAsThreeJsPlaysThem) {
  const auto file = kRigs / "creature_meshopt.glb";
  const Json three = threePose(file);
  ASSERT_FALSE(three.is_null());
  const anim::Scene scene = model::importGltf(file);
  const anim::Creature& c = scene.creatures.at(0);
  EXPECT_EQ(c.parts.size(), 4u);
  EXPECT_EQ(c.skin.vertexCount(), 1104u);
  const double size = three["size"].get<double>();
  std::vector<anim::CreaturePose> poses(std::size(kTimes));
  for (std::size_t k = 0; k < std::size(kTimes); ++k)
    anim::evaluateCreature(c, kTimes[k], poses[k], scene.secondary);
  double worst = 0.0;
  for (const auto& bone : three["bones"]) {
    const std::size_t j = nearest(poses[0].positions, vec(bone["at"][0]));
    for (std::size_t k = 0; k < std::size(kTimes); ++k)
      worst = std::max(worst, (poses[k].positions[j] - vec(bone["at"][k])).norm() / size);
  }
  std::printf("creature_meshopt.glb: joints within %.2g of the size of three.js's\n", worst);
  EXPECT_LT(worst, 1e-3);
  // An extension no reader here knows, required: refused by name.
  std::ifstream in(kRigs / "creature_embedded.gltf");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Json doc = Json::parse(text);
  doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
  try {
    (void)model::importGltfBytes(doc.dump());
    ADD_FAILURE() << "a file requiring EXT_mesh_gpu_instancing was read";
  } catch (const anim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("requires the glTF extension EXT_mesh_gpu_instancing"),
              std::string::npos)
        << e.what();
  }
}

// issue 28: the clip's other interpolations (make_interpolations.py): CUBICSPLINE follows the
// Hermite curve between the keys with their tangents, STEP holds each key until the next (away
// from the keys themselves, where a step is either value).
TEST(ForeignRig, CubicAndStepClipsPlayAsThreeJsPlaysThem) {
  for (const char* name : {"creature_cubic.glb", "creature_step.glb"}) {
    SCOPED_TRACE(name);
    const Errors worst = errorsAgainstThree(kRigs / name, {0.02, 0.13, 0.37, 0.52, 0.81, 0.97});
    std::printf("%s: joints within %.2g, vertices within %.2g of the size of three.js's\n", name,
                worst.joints, worst.vertices);
    EXPECT_LT(worst.joints, 1e-3);
    EXPECT_LT(worst.vertices, 1e-3);
  }
}

// Four meshes (a body and three tentacles) skinned to one armature: one creature, every vertex.
TEST(ForeignRig, SeveralMeshesOnOneArmatureAreOneCreature) {
  const anim::Scene whole = model::importGltf(kRigs / "creature.glb");
  const anim::Scene pieces = model::importGltf(kRigs / "creature_pieces.glb");
  ASSERT_EQ(pieces.creatures.size(), 1u);
  EXPECT_EQ(pieces.creatures[0].parts.size(), whole.creatures[0].parts.size());
  EXPECT_EQ(pieces.creatures[0].skin.vertexCount(), whole.creatures[0].skin.vertexCount());
}

namespace {

/// The diagonal of a creature's rest mesh's box.
double diagonal(const anim::Creature& c) {
  Eigen::Vector3f lo = c.skin.restVertices[0], hi = lo;
  for (const auto& v : c.skin.restVertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return static_cast<double>((hi - lo).norm());
}

/// The largest distance between two scenes' first creatures' joints and skinned vertices over a
/// loop (at 97 times, none on a key), as a fraction of the size.
double largestDifference(const anim::Scene& a, const anim::Scene& b, double size) {
  const anim::Creature &ca = a.creatures.at(0), &cb = b.creatures.at(0);
  EXPECT_EQ(ca.jointCount(), cb.jointCount());
  EXPECT_EQ(ca.skin.vertexCount(), cb.skin.vertexCount());
  if (ca.jointCount() != cb.jointCount() || ca.skin.vertexCount() != cb.skin.vertexCount()) return 1.0;
  double worst = 0.0;
  std::vector<Eigen::Vector3f> va(ca.skin.vertexCount()), vb(cb.skin.vertexCount());
  for (int i = 0; i < 97; ++i) {
    const double t = 1.3 * i / 96.0 + 0.0037;
    anim::CreaturePose pa, pb;
    anim::evaluateCreature(ca, t, pa, a.secondary);
    anim::evaluateCreature(cb, t, pb, b.secondary);
    for (std::size_t j = 0; j < pa.positions.size(); ++j)
      worst = std::max(worst, (pa.positions[j] - pb.positions[j]).norm() / size);
    anim::skin(ca, pa, va);
    anim::skin(cb, pb, vb);
    for (std::size_t v = 0; v < va.size(); ++v)
      worst = std::max(worst, static_cast<double>((va[v] - vb[v]).norm()) / size);
  }
  return worst;
}

/// Blender (Debian's package, headless) imports the file with one bone per joint of the creature:
/// the export's joint names, the joint tree as bone parents, heads at the rest joints.
void expectBlenderSeesTheJoints(const std::filesystem::path& glb, const anim::Creature& c) {
  const std::string cmd = "blender -b --factory-startup --python " + std::string(POLYP_BLENDER_BONES) +
                          " -- '" + glb.string() + "' 2>&1";
  const std::string out = polyp_test::runCommand(cmd).second;
  const auto at = out.find("BONES ");
  ASSERT_NE(at, std::string::npos) << "Blender did not import " << glb << ":\n" << out;
  const Json bones = Json::parse(out.substr(at + 6, out.find('\n', at) - at - 6));
  ASSERT_EQ(bones.size(), static_cast<std::size_t>(c.jointCount()));
  std::map<std::string, Json> byName;
  for (const auto& b : bones) byName[b["name"]] = b;
  const double tolerance = 1e-5 * diagonal(c);
  for (std::size_t p = 0; p < c.parts.size(); ++p) {
    for (int j = 0; j < c.parts[p].jointCount(); ++j) {
      const std::string name = model::gltfJointName(c, static_cast<int>(p), j);
      ASSERT_TRUE(byName.count(name)) << name;
      const Json& bone = byName[name];
      EXPECT_LT((vec(bone["head"]) - c.restJointFrame(static_cast<int>(p), j).translation).norm(), tolerance)
          << name;
      const int parent = c.parts[p].parent;
      const std::string parentName = j > 0 ? model::gltfJointName(c, static_cast<int>(p), j - 1)
                                     : parent >= 0
                                         ? model::gltfJointName(c, parent, c.parts[p].attachment.parentJoint)
                                         : std::string();
      EXPECT_EQ(bone["parent"].is_null() ? std::string() : bone["parent"].get<std::string>(), parentName)
          << name;
    }
  }
}

}  // namespace

// An imported rig exports again: the validator passes the .glb, three.js plays it as Polyp does,
// Blender imports it with a bone per joint where the joints are, and importing it gives the same
// parts and the same poses within 1e-6 of the size.
TEST(ForeignRig, AnImportedRigExportsAndComesBackTheSame) {
  const auto out = std::filesystem::temp_directory_path() / "polyp_foreign_round_trip";
  std::filesystem::create_directories(out);
  for (const char* name : {"creature.glb", "creature_moved.glb"}) {
    SCOPED_TRACE(name);
    const anim::Scene imported = model::importGltf(kRigs / name);
    const auto glb = out / name;
    model::exportGltf(imported, glb);
    const Json report = polyp_test::validateGltf(glb);
    ASSERT_FALSE(report.contains("failed")) << report.dump();
    EXPECT_EQ(report["numErrors"], 0) << report.dump(1);
    const anim::Scene back = model::importGltf(glb);
    const anim::Creature &a = imported.creatures[0], &b = back.creatures[0];
    ASSERT_EQ(b.parts.size(), a.parts.size());
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
      EXPECT_EQ(b.parts[i].name, a.parts[i].name);
      EXPECT_EQ(b.parts[i].parent, a.parts[i].parent);
    }
    const double difference = largestDifference(imported, back, diagonal(a));
    std::printf("%s: import -> export -> import within %.2g of the size\n", name, difference);
    EXPECT_LT(difference, 1e-6);
    const Errors three = errorsAgainstThree(glb);
    EXPECT_LT(three.joints, 1e-3);
    EXPECT_LT(three.vertices, 1e-3);
    expectBlenderSeesTheJoints(glb, a);
  }
}
