#include "polyp/model/io/stroke_file.h"

#include "core/json_read.h"
#include "polyp/model/core/atomic_file.h"

namespace polyp::model {

using anim::Error;
using json_read::Json;
using json_read::Node;

StrokeFile parseStrokeFile(std::string_view bytes) {
  const Json doc = json_read::parseJson(bytes, "stroke file");
  if (!doc.is_object() || !doc.contains("polyp_stroke")) {
    throw Error("not a Polyp stroke file (no \"polyp_stroke\" key)");
  }
  const Node root{doc, ""};
  const auto version = root["polyp_stroke"].integer(1, 1 << 30);
  if (version > 1)
    throw Error(anim::message("stroke file version ", version, " is newer than this Polyp reads (1)"));
  StrokeFile file;
  const std::string& frame = root["frame"].string();
  if (frame != "part" && frame != "world") root["frame"].fail("expected \"part\" or \"world\"");
  file.frame = frame == "world" ? StrokeFrame::World : StrokeFrame::Part;
  const Node samples = root["samples"];
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Node s = samples.item(i);
    if (!s.value.is_array() || s.value.size() != 4) s.fail("expected [t_ms, x, y, z]");
    file.stroke.samples.push_back(
        {s.item(0).number() * 1e-3, anim::Vec3(s.item(1).number(), s.item(2).number(), s.item(3).number())});
  }
  anim::validateStroke(file.stroke);
  return file;
}

StrokeFile loadStrokeFile(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  try {
    return parseStrokeFile(bytes);
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
}

std::string serializeStrokeFile(const StrokeFile& file) {
  Json samples = Json::array();
  for (const auto& s : file.stroke.samples) samples.push_back({s.t * 1e3, s.p.x(), s.p.y(), s.p.z()});
  const Json doc = {{"polyp_stroke", 1},
                    {"frame", file.frame == StrokeFrame::World ? "world" : "part"},
                    {"samples", samples}};
  return doc.dump() + "\n";
}

anim::Stroke strokeInPartFrame(const StrokeFile& file, const anim::Creature& creature, int part) {
  anim::Stroke stroke = file.stroke;
  if (file.frame == StrokeFrame::World) {
    const anim::RigidTransform toPart = (creature.placement * creature.parts[part].restFrame).inverse();
    for (auto& s : stroke.samples) s.p = toPart * s.p;
  }
  return stroke;
}

}  // namespace polyp::model
