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
#include "polyp/model/io/project_file.h"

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

namespace {

/// How far Polyp's texture coordinates are from three.js's (its map's, transform applied) over
/// every 5th vertex three.js maps, matched by where both put it at the clip's start (of the Polyp
/// vertices there, seams' copies included, the nearest in uv); -1 when three.js maps a vertex
/// that Polyp's image does not cover. `mapped`: how many of three.js's vertices it maps, of all.
double uvErrorAgainstThree(const std::filesystem::path& file, const anim::Scene& scene,
                           std::pair<int, int>* mapped = nullptr) {
  const Json three = threePose(file, {0.0});
  if (three.is_null()) return -1.0;
  const anim::Creature& c = scene.creatures.at(0);
  const double size = three["size"].get<double>();
  anim::CreaturePose pose;
  anim::evaluateCreature(c, 0.0, pose, scene.secondary);
  std::vector<Eigen::Vector3f> skinned(c.skin.vertexCount());
  anim::skin(c, pose, skinned);
  const anim::SkinLook& look = c.skin.look;
  double worst = 0.0;
  for (const auto& v : three["vertices"]) {
    const Vec3 at = vec(v["at"][0]);
    double best = INFINITY;
    bool covered = false, there = false;
    for (std::size_t i = 0; i < skinned.size(); ++i) {
      if ((skinned[i].cast<double>() - at).norm() > 1e-5 * size) continue;
      there = true;
      covered = covered || look.covers(i);
      if (look.covers(i) && v["uv"].is_array())
        best = std::min(best, (look.uvs[i].cast<double>() -
                               Eigen::Vector2d(v["uv"][0].get<double>(), v["uv"][1].get<double>()))
                                  .norm());
    }
    EXPECT_TRUE(there) << "no Polyp vertex where three.js has one";
    if (mapped) {
      mapped->first += v["map"].is_string();
      ++mapped->second;
    }
    if (!v["map"].is_string()) continue;
    if (!covered) return -1.0;
    worst = std::max(worst, best);
  }
  return worst;
}

std::string fileBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

// issue 28: a base-colour texture comes in with the creature from every flavour Blender, gltfpack
// and glTF-Transform write (the image in the buffer, embedded, beside the file; Draco; meshopt
// with quantized, transformed texture coordinates): the image's own PNG bytes, NEAREST kept (the
// checker is drawn pixel by pixel), and every vertex's texture coordinates as three.js maps them.
TEST(ForeignRig, BaseColourTexturesComeInAsThreeJsMapsThem) {
  const std::string png = fileBytes(kRigs / "skin.png");
  for (const char* name : {"creature.glb", "creature_separate.gltf", "creature_embedded.gltf",
                           "creature_draco.glb", "creature_meshopt.glb", "creature_pieces.glb"}) {
    SCOPED_TRACE(name);
    std::vector<std::string> notes;
    const anim::Scene scene = model::importGltf(kRigs / name, &notes);
    const anim::SkinLook& look = scene.creatures.at(0).skin.look;
    ASSERT_FALSE(look.image.empty());
    EXPECT_EQ(look.imageType, "image/png");
    EXPECT_EQ(std::string(look.image.begin(), look.image.end()), png);
    EXPECT_TRUE(look.nearest);
    EXPECT_TRUE(look.textured.empty());  // the image covers every vertex
    EXPECT_TRUE(std::any_of(notes.begin(), notes.end(),
                            [](const std::string& n) { return n.find("base-colour texture") == 0; }));
    std::pair<int, int> mapped{0, 0};
    const double error = uvErrorAgainstThree(kRigs / name, scene, &mapped);
    std::printf("%s: texture coordinates within %.2g of three.js's\n", name, error);
    EXPECT_EQ(mapped.first, mapped.second) << "three.js maps every vertex";
    EXPECT_GE(error, 0.0) << "three.js and Polyp disagree on which vertices the texture covers";
    EXPECT_LT(error, 1e-5);
  }
}

// The look goes out with the export and comes back: the Khronos validator passes, three.js maps
// the same texture coordinates, a second import gives the same look bit for bit; the project file
// keeps it too. Where the image covers only some vertices (a body textured, its tentacles in
// their material's colour), the export has two primitives and three.js maps only the body.
TEST(ForeignRig, TheLookIsExportedAndSaved) {
  anim::Scene scene = model::importGltf(kRigs / "creature.glb");
  const auto folder = std::filesystem::temp_directory_path() / "polyp_look";
  std::filesystem::create_directories(folder);
  for (const bool partly : {false, true}) {
    SCOPED_TRACE(partly ? "the body textured, the tentacles coloured" : "all textured");
    anim::SkinBinding& skin = scene.creatures[0].skin;
    if (partly) {  // the body's triangles textured, the rest green
      skin.look.textured.assign(skin.vertexCount(), 0);
      skin.look.colours.assign(skin.vertexCount(), Eigen::Vector4f(0.2f, 0.6f, 0.3f, 1.0f));
      for (const auto& t : skin.triangles) {
        if (std::all_of(t.begin(), t.end(), [&](std::uint32_t v) { return skin.vertexPart[v] == 0; })) {
          for (const std::uint32_t v : t) {
            skin.look.textured[v] = 1;
            skin.look.colours[v] = Eigen::Vector4f::Ones();
          }
        }
      }
      for (std::size_t v = 0; v < skin.vertexCount(); ++v) {
        if (!skin.look.textured[v]) skin.look.uvs[v] = Eigen::Vector2f::Zero();
      }
    }
    const auto file = folder / (partly ? "partly.glb" : "whole.glb");
    model::exportGltf(scene, file);
    const Json report = polyp_test::validateGltf(file);
    ASSERT_FALSE(report.contains("failed")) << report["failed"];
    EXPECT_EQ(report["numErrors"], 0) << report.dump(1);
    const anim::Scene back = model::importGltf(file);
    const anim::SkinLook& again = back.creatures.at(0).skin.look;
    EXPECT_TRUE(again == skin.look);
    std::pair<int, int> mapped{0, 0};
    const double error = uvErrorAgainstThree(file, back, &mapped);
    EXPECT_GE(error, 0.0) << "three.js maps vertices Polyp does not cover";
    // Partly: three.js draws the body's primitive with the map, the other without.
    EXPECT_GT(mapped.first, 0);
    if (partly)
      EXPECT_LT(mapped.first, mapped.second);
    else
      EXPECT_EQ(mapped.first, mapped.second);
    EXPECT_LT(error, 1e-6);
    const anim::Scene saved = model::parseProject(model::serializeProject(scene));
    EXPECT_TRUE(saved.creatures.at(0).skin.look == skin.look);
  }
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(folder);
}

// What cannot be shown is said, and the creature still comes in: an image that is no PNG or JPEG,
// an image whose buffer view runs past its buffer, a textured primitive without texture
// coordinates.
TEST(ForeignRig, ATextureThatCannotBeShownIsSaid) {
  const Json doc = Json::parse(fileBytes(kRigs / "creature_embedded.gltf"));
  const auto noted = [](const Json& d, const std::string& expected) {
    std::vector<std::string> notes;
    const anim::Scene scene = model::importGltfBytes(d.dump(), "creature", &notes);
    EXPECT_TRUE(scene.creatures.at(0).skin.look.image.empty());
    EXPECT_TRUE(std::any_of(notes.begin(), notes.end(),
                            [&](const std::string& n) { return n.find(expected) != std::string::npos; }))
        << "no note says " << expected;
  };
  Json gif = doc;
  gif["images"][0] = {{"uri", "data:image/gif;base64,R0lGODlhAQABAAAAACw="}};
  noted(gif, "neither PNG nor JPEG");
  Json past = doc;
  past["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 16}, {"byteLength", 1 << 30}});
  past["images"][0].erase("uri");
  past["images"][0]["bufferView"] = past["bufferViews"].size() - 1;
  past["images"][0]["mimeType"] = "image/png";
  noted(past, "reaches past the end of its buffer");
  Json bare = doc;
  for (auto& mesh : bare["meshes"])
    for (auto& primitive : mesh["primitives"]) primitive["attributes"].erase("TEXCOORD_0");
  noted(bare, "no TEXCOORD");
}
