#include "polyp/model/scenes/prototype_scene.h"

#include <algorithm>
#include <cctype>
#include <limits>

#include "core/json_read.h"
#include "polyp/model/shape/tube.h"

namespace polyp::model {

namespace prototype_data {
extern const char* const kScenesJson;
}

using anim::Quat;
using anim::Vec3;
using json_read::Json;
using json_read::Node;

namespace {

const Json& layout() {
  static const Json doc = json_read::parseJson(prototype_data::kScenesJson, "the prototype scene layout");
  return doc;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

/// What a child object is called in each scene (its index follows: "petal_3").
std::string childName(const std::string& scene, int parent) {
  if (scene == "Flower") return "petal_";
  if (scene == "Pole") return "branch_";
  if (scene == "Levels") return parent == 0 ? "branch_" : "leaf_";
  return "tentacle_";
}

}  // namespace

const std::vector<std::string>& prototypeSceneNames() {
  static const std::vector<std::string> names{"Test1", "Test2", "Anemone", "Flower", "Pole", "Levels"};
  return names;
}

std::string prototypeSceneList() {
  std::string list;
  for (const auto& scene : prototypeSceneNames()) list += (list.empty() ? "" : ", ") + scene;
  return list;
}

std::string prototypeDemoName(std::string_view scene) {
  const std::string name = prototypeSceneName(scene);
  if (name.empty()) return {};
  return name == "Anemone" ? "anemone-study" : lower(name);
}

std::string prototypeSceneName(std::string_view name) {
  const std::string wanted = lower(name);
  for (const auto& scene : prototypeSceneNames()) {
    if (lower(scene) == wanted || (scene == "Anemone" && wanted == "anemone-study")) return scene;
  }
  return {};
}

anim::Scene buildPrototypeScene(std::string_view requested, int around) {
  const std::string name = prototypeSceneName(requested);
  if (name.empty())
    throw anim::Error(
        anim::message("no prototype scene '", requested, "' (there are ", prototypeSceneList(), ")"));
  const Node objects = Node{layout(), ""}[name.c_str()]["objects"];
  anim::Creature creature;
  creature.name = lower(name);
  std::vector<double> radiusTop, radiusBottom;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const Node o = objects.item(k);
    if (o["index"].integer(0, 1 << 20) != static_cast<long long>(k)) o["index"].fail("objects out of order");
    anim::Part part;
    const bool root = o["parent"].value.is_null();
    part.parent = root ? -1 : static_cast<int>(o["parent"].integer(0, static_cast<long long>(k) - 1));
    part.name = root ? (name == "Flower" ? "stem" : "body") : anim::message(childName(name, part.parent), k);
    // The prototype's cylinders: bones[0] is the root frame, bones[1..] the joints, one bone
    // length apart from the root.
    const auto joints = static_cast<int>(o["bones"].integer(3, 1000)) - 1;
    part.restJoints = straightChain(joints, o["height"].finite());
    const Eigen::Vector4d q = o["root_quaternion_xyzw"].vector<4>();
    part.restFrame.rotation = Quat(q[3], q[0], q[1], q[2]).normalized();
    part.restFrame.translation = o["root"].vector<3>();
    if (!root) {
      // Carried by the parent joint nearest its root (the prototype re-poses the child's root
      // bone on its parent's deformed shape every frame).
      const anim::Part& parent = creature.parts[static_cast<std::size_t>(part.parent)];
      double best = std::numeric_limits<double>::infinity();
      for (int j = 0; j < parent.jointCount(); ++j) {
        const double d = (parent.restFrame * parent.restJoints[j] - part.restFrame.translation).norm();
        if (d < best) best = d, part.attachment.parentJoint = j;
      }
      part.attachment.offset =
          creature.restJointFrame(part.parent, part.attachment.parentJoint).inverse() * part.restFrame;
    }
    creature.parts.push_back(std::move(part));
    radiusTop.push_back(o["radius_top"].finite());
    radiusBottom.push_back(o["radius_bottom"].finite());
  }
  for (int i = 0; around > 0 && i < static_cast<int>(creature.parts.size()); ++i) {
    const double top = radiusTop[i], bottom = radiusBottom[i];
    const auto radius = [top, bottom](double s) { return bottom + (top - bottom) * s; };
    // A child's tube starts inside its parent, so the junction never opens as they bend.
    const double buried = creature.parts[i].parent < 0 ? 0.0 : bottom;
    appendTube(creature, i, {around, 20, radius, buried});
  }
  creature.validate();
  anim::Scene scene;
  scene.creatures.push_back(std::move(creature));
  anim::ViewCamera camera;
  camera.position = Vec3(0.0, 0.0, 350.0);
  scene.camera = camera;
  return scene;
}

anim::Scene buildFlowerBed(int flowers, int around) {
  if (flowers < 1 || flowers > 12)
    throw anim::Error(anim::message("a bed has 1 to 12 flowers, not ", flowers));
  const anim::Creature flower = buildPrototypeScene("Flower", 0).creatures.front();
  const double spacing = 80.0, length = spacing * flowers;
  anim::Creature bed;
  bed.name = "flowers";
  anim::Part ground;
  ground.name = "bed";
  ground.restJoints = straightChain(4 * flowers + 1, length);
  // Along +x, just below the stems' roots, with the first flower at x = 0.
  ground.restFrame.rotation = Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitX());
  ground.restFrame.translation = flower.parts[0].restFrame.translation - Vec3(0.5 * spacing, 2.0, 0.0);
  bed.parts.push_back(ground);
  for (int f = 0; f < flowers; ++f) {
    const int first = static_cast<int>(bed.parts.size());
    const Vec3 shift(spacing * f, 0.0, 0.0);
    for (std::size_t k = 0; k < flower.parts.size(); ++k) {
      anim::Part part = flower.parts[k];
      part.name = k == 0 ? anim::message("stem_", f) : anim::message("petal_", f, "_", k);
      part.restFrame.translation += shift;
      if (k == 0) {
        part.parent = 0;
        part.attachment.parentJoint = 4 * f + 2;  // the bed joint under the stem
      } else {
        part.parent = first;  // petals on their stem, as in the Flower scene
      }
      bed.parts.push_back(std::move(part));
    }
    anim::Part& stem = bed.parts[static_cast<std::size_t>(first)];
    stem.attachment.offset = bed.restJointFrame(0, stem.attachment.parentJoint).inverse() * stem.restFrame;
  }
  std::vector<double> top(bed.parts.size(), 4.0), bottom(bed.parts.size(), 4.0);
  const Node objects = Node{layout(), ""}["Flower"]["objects"];
  for (std::size_t i = 1; i < bed.parts.size(); ++i) {
    const std::size_t k = (i - 1) % flower.parts.size();
    top[i] = objects.item(k)["radius_top"].finite();
    bottom[i] = objects.item(k)["radius_bottom"].finite();
  }
  for (int i = 0; around > 0 && i < static_cast<int>(bed.parts.size()); ++i) {
    const double t = top[static_cast<std::size_t>(i)], b = bottom[static_cast<std::size_t>(i)];
    appendTube(bed, i, {around, 20, [t, b](double s) { return b + (t - b) * s; }, i == 0 ? 0.0 : b});
  }
  bed.validate();
  anim::Scene scene;
  scene.creatures.push_back(std::move(bed));
  anim::ViewCamera camera;
  camera.focalPoint = Vec3(spacing * (flowers - 1) / 2.0, 0.0, 0.0);
  camera.position = camera.focalPoint + Vec3(0.0, 60.0, 120.0 + 110.0 * flowers);
  scene.camera = camera;
  return scene;
}

}  // namespace polyp::model
