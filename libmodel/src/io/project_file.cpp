#include "polyp/model/io/project_file.h"
#include <algorithm>
#include <cctype>

#include <bit>
#include <cstring>

#include "core/base64.h"
#include "core/json_read.h"
#include "io/project_part.h"
#include "polyp/anim/sync.h"
#include "polyp/model/core/atomic_file.h"
#include "polyp/model/shape/paint.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using json_read::Json;
using json_read::Node;
using namespace project_json;  // a part's JSON, and the helpers

static_assert(std::endian::native == std::endian::little, "binary arrays are stored little-endian");

namespace {

// ---- writing -------------------------------------------------------------------------------

Json cameraJson(const anim::ViewCamera& c) {
  return {{"position", vec(c.position)},
          {"focal_point", vec(c.focalPoint)},
          {"view_up", vec(c.viewUp)},
          {"view_angle_degrees", c.viewAngle}};
}

Json meshJson(const anim::SkinBinding& s) {
  Json mesh = {{"vertex_count", s.vertexCount()},      {"triangle_count", s.triangles.size()},
               {"encoding", "base64 little-endian"},   {"positions_f32x3", blob(s.restVertices)},
               {"triangles_u32x3", blob(s.triangles)}, {"joints_u32x4", blob(s.joints)},
               {"weights_f32x4", blob(s.weights)},     {"parts_i32", blob(s.vertexPart)}};
  // Version 11 on: how the skin looks (only what it has).
  const anim::SkinLook& look = s.look;
  if (!look.colours.empty()) mesh["colours_f32x4"] = blob(look.colours);
  if (!look.image.empty()) {
    mesh["uvs_f32x2"] = blob(look.uvs);
    if (!look.textured.empty()) mesh["textured_u8"] = blob(look.textured);
    mesh["image"] = {{"type", look.imageType},
                     {"filter", look.nearest ? "nearest" : "linear"},
                     {"byte_count", look.image.size()},
                     {"bytes", blob(look.image)}};
  }
  return mesh;
}

// ---- reading -------------------------------------------------------------------------------

anim::ViewCamera readCamera(const Node& n) {
  anim::ViewCamera c;
  c.position = n["position"].vector<3>();
  c.focalPoint = n["focal_point"].vector<3>();
  c.viewUp = n["view_up"].vector<3>();
  c.viewAngle = n["view_angle_degrees"].finite();
  if (!(c.viewAngle > 0.0 && c.viewAngle < 180.0)) n["view_angle_degrees"].fail("must be between 0 and 180");
  if ((c.position - c.focalPoint).norm() < 1e-12) n["position"].fail("is the focal point: no view direction");
  if (c.viewUp.norm() < 1e-12) n["view_up"].fail("must not be zero");
  return c;
}

anim::SkinBinding readMesh(const Node& n) {
  anim::SkinBinding s;
  const auto vertices = static_cast<std::size_t>(n["vertex_count"].integer(0, 1LL << 28));
  const auto triangles = static_cast<std::size_t>(n["triangle_count"].integer(0, 1LL << 28));
  s.restVertices = readBlob<Eigen::Vector3f>(n["positions_f32x3"], vertices);
  s.triangles = readBlob<std::array<std::uint32_t, 3>>(n["triangles_u32x3"], triangles);
  s.joints = readBlob<std::array<std::uint32_t, 4>>(n["joints_u32x4"], vertices);
  s.weights = readBlob<std::array<float, 4>>(n["weights_f32x4"], vertices);
  s.vertexPart = readBlob<std::int32_t>(n["parts_i32"], vertices);
  anim::SkinLook& look = s.look;
  if (n.has("colours_f32x4")) look.colours = readBlob<Eigen::Vector4f>(n["colours_f32x4"], vertices);
  if (n.has("image")) {
    const Node image = n["image"];
    look.imageType = image["type"].string();
    const std::string filter = image["filter"].string();
    if (filter != "nearest" && filter != "linear") image["filter"].fail("must be \"nearest\" or \"linear\"");
    look.nearest = filter == "nearest";
    const auto bytes = static_cast<std::size_t>(image["byte_count"].integer(1, 1LL << 30));
    look.image = readBlob<std::uint8_t>(image["bytes"], bytes);
    look.uvs = readBlob<Eigen::Vector2f>(n["uvs_f32x2"], vertices);
    if (n.has("textured_u8")) look.textured = readBlob<std::uint8_t>(n["textured_u8"], vertices);
  }
  return s;
}

Json groupsJson(const anim::Creature& c) {
  Json groups = Json::array();
  for (const auto& g : c.groups) {
    Json parts = Json::array(), subgroups = Json::array();
    for (const int p : g.parts) parts.push_back(c.parts.at(static_cast<std::size_t>(p)).name);
    for (const int sub : g.groups) subgroups.push_back(c.groups.at(static_cast<std::size_t>(sub)).name);
    groups.push_back({{"name", g.name}, {"parts", parts}, {"groups", subgroups}});
  }
  return groups;
}

/// Version 4 on: groups name their parts and sub-groups (sub-groups may be listed later).
std::vector<anim::Group> readGroups(const Node& n, const anim::Creature& c) {
  std::vector<anim::Group> groups(n.size());
  for (std::size_t g = 0; g < groups.size(); ++g) groups[g].name = n.item(g)["name"].string();
  auto findGroup = [&groups](const std::string& name) {
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (groups[g].name == name) return static_cast<int>(g);
    }
    return -1;
  };
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const Node item = n.item(g);
    const Node parts = item["parts"], subgroups = item["groups"];
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const int p = c.findPart(parts.item(k).string());
      if (p < 0) parts.item(k).fail(message("no part named '", parts.item(k).string(), "'"));
      groups[g].parts.push_back(p);
    }
    for (std::size_t k = 0; k < subgroups.size(); ++k) {
      const int sub = findGroup(subgroups.item(k).string());
      if (sub < 0) subgroups.item(k).fail(message("no group named '", subgroups.item(k).string(), "'"));
      groups[g].groups.push_back(sub);
    }
  }
  return groups;
}

anim::Creature readCreature(const Node& n, long long version) {
  anim::Creature c;
  c.name = n["name"].string();
  c.placement = readTransform(n["placement"]);
  const Node parts = n["parts"];
  for (std::size_t i = 0; i < parts.size(); ++i) c.parts.push_back(readPart(parts.item(i), c, version));
  c.skin = readMesh(n["mesh"]);
  if (version >= 4) c.groups = readGroups(n["groups"], c);
  try {
    c.validate();
  } catch (const Error& e) {
    n.fail(e.what());
  }
  return c;
}

Json paintingJson(std::vector<anim::PaintStroke> strokes) {
  numberStrokes(strokes);  // a stroke not numbered yet gets the next free id
  Json out = Json::array();
  for (const auto& s : strokes) {
    Json points = Json::array();
    for (const auto& p : s.points) points.push_back({p.x(), p.y()});
    Json stroke = {{"id", s.id},
                   {"points_xy", points},
                   {"width", s.width},
                   {"outline", s.outline},
                   {"view", {{"origin", vec(s.origin)}, {"right", vec(s.right)}, {"up", vec(s.up)}}}};
    if (!s.widths.empty()) stroke["widths"] = s.widths;
    out.push_back(std::move(stroke));
  }
  return out;
}

/// Version 5 on: the painted strokes, each checked as the painter would (a bad one is refused);
/// version 7 on, with their ids (distinct) and widths along them; before, numbered in order.
std::vector<anim::PaintStroke> readPainting(const Node& n, long long version) {
  std::vector<anim::PaintStroke> strokes;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const Node item = n.item(i);
    anim::PaintStroke s;
    s.id = version >= 7 ? static_cast<int>(item["id"].integer(0, 1 << 30)) : static_cast<int>(i);
    for (const auto& other : strokes)
      if (other.id == s.id) item["id"].fail(message("stroke id ", s.id, " is used twice"));
    if (version >= 7 && item.has("widths")) {
      const Node widths = item["widths"];
      for (std::size_t k = 0; k < widths.size(); ++k) s.widths.push_back(widths.item(k).finite());
    }
    const Node points = item["points_xy"];
    for (std::size_t k = 0; k < points.size(); ++k) s.points.push_back(points.item(k).vector<2>());
    s.width = item["width"].finite();
    s.outline = item["outline"].boolean();
    s.origin = item["view"]["origin"].vector<3>();
    s.right = item["view"]["right"].vector<3>();
    s.up = item["view"]["up"].vector<3>();
    try {
      (void)strokeSkeleton(s);
    } catch (const Error& e) {
      item.fail(e.what());
    }
    strokes.push_back(std::move(s));
  }
  return strokes;
}

}  // namespace

std::string serializeProject(const anim::Scene& scene) {
  Json creatures = Json::array();
  for (const auto& c : scene.creatures) {
    Json parts = Json::array();
    for (const auto& p : c.parts) parts.push_back(partJson(c, p));
    creatures.push_back({{"name", c.name},
                         {"placement", transform(c.placement)},
                         {"parts", parts},
                         {"mesh", meshJson(c.skin)},
                         {"groups", groupsJson(c)}});
  }
  const Json secondary = {{"enabled", scene.secondary.enabled}, {"magnitude", scene.secondary.magnitude}};
  const Json doc = {{"format", "polyp"},
                    {"version", kProjectVersion},
                    {"scene",
                     {{"loop_length", scene.loopLength},
                      {"secondary", secondary},
                      {"creatures", creatures},
                      {"camera", scene.camera ? cameraJson(*scene.camera) : Json(nullptr)},
                      {"tools",
                       {{"brush_width", scene.tools.brushWidth},
                        {"paint_outline", scene.tools.paintOutline},
                        {"export_fps", scene.tools.exportFps}}},
                      {"painting", paintingJson(scene.painting)}}}};
  return doc.dump(1) + "\n";
}

anim::Scene parseProject(std::string_view bytes) {
  const Json doc = json_read::parseJson(bytes, "project file");
  const Node root{doc, ""};
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != "polyp") {
    throw Error("not a Polyp project (no \"format\": \"polyp\")");
  }
  const auto version = root["version"].integer(1, 1 << 30);
  if (version > kProjectVersion) {
    throw Error(message("version ", version, " was written by a newer Polyp; this one reads up to ",
                        kProjectVersion));
  }
  anim::Scene scene;
  const Node s = root["scene"];
  scene.loopLength = s["loop_length"].finite();
  if (scene.loopLength < 0) s["loop_length"].fail("must not be negative");
  if (version >= 2) {
    scene.secondary.enabled = s["secondary"]["enabled"].boolean();
    scene.secondary.magnitude = s["secondary"]["magnitude"].finite();
    if (scene.secondary.magnitude < 0) s["secondary"]["magnitude"].fail("must not be negative");
  }
  if (version >= 5) scene.painting = readPainting(s["painting"], version);
  if (version >= 6 && !s["camera"].value.is_null()) scene.camera = readCamera(s["camera"]);
  if (version >= 6) {
    const Node tools = s["tools"];
    scene.tools.brushWidth = tools["brush_width"].finite();
    if (!(scene.tools.brushWidth > 0.0)) tools["brush_width"].fail("must be positive");
    scene.tools.paintOutline = tools["paint_outline"].boolean();
    scene.tools.exportFps = tools["export_fps"].finite();
    if (!(scene.tools.exportFps > 0.0 && scene.tools.exportFps <= 1000.0))
      tools["export_fps"].fail("must be between 0 and 1000");
  }
  const Node creatures = s["creatures"];
  for (std::size_t i = 0; i < creatures.size(); ++i)
    scene.creatures.push_back(readCreature(creatures.item(i), version));
  try {
    anim::refreshDerived(scene);  // derived, never stored: syncs and stateful secondary motion
  } catch (const Error& e) {
    throw Error(message("scene: ", e.what()));
  }
  return scene;
}

void saveProject(const anim::Scene& scene, const std::filesystem::path& path) {
  writeFileAtomically(path, serializeProject(scene));
}

anim::Scene loadProject(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  try {
    return parseProject(bytes);
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
}

}  // namespace polyp::model
