#include "polyp/model/io/regions_file.h"

#include <optional>

#include "core/json_read.h"
#include "polyp/model/core/atomic_file.h"

namespace polyp::model {

using anim::Error;
using anim::Vec3;
using json_read::Json;
using json_read::Node;

std::vector<PaintStroke> parseRegionsFile(std::string_view bytes, const std::vector<PaintStroke>& existing) {
  const Json doc = json_read::parseJson(bytes, "regions file");
  if (!doc.is_object() || !doc.contains("polyp_regions")) {
    throw Error("not a Polyp regions file (no \"polyp_regions\" key)");
  }
  const Node root{doc, ""};
  const auto version = root["polyp_regions"].integer(1, 1 << 30);
  if (version > 1)
    throw Error(anim::message("regions file version ", version, " is newer than this Polyp reads (1)"));
  std::vector<PaintStroke> strokes;
  const Node list = root["strokes"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Node n = list.item(i);
    PaintStroke s;
    const Node points = n["points"];
    for (std::size_t k = 0; k < points.size(); ++k) s.points.push_back(points.item(k).vector<2>());
    s.outline = n.has("outline") && n["outline"].boolean();
    if (!s.outline) s.width = n["width"].finite();
    if (n.has("widths")) {
      const Node widths = n["widths"];
      for (std::size_t k = 0; k < widths.size(); ++k) s.widths.push_back(widths.item(k).finite());
    }
    if (n.has("view")) {
      s.origin = n["view"]["origin"].vector<3>();
      s.right = n["view"]["right"].vector<3>();
      s.up = n["view"]["up"].vector<3>();
    }
    try {
      if (n.has("on_surface") && n["on_surface"].boolean()) {
        std::vector<PaintStroke> there = existing;
        there.insert(there.end(), strokes.begin(), strokes.end());
        s = placedOnSurface(there, std::move(s));
      }
      (void)strokeSkeleton(s);  // refuse a bad stroke here, with its place
    } catch (const Error& e) {
      n.fail(e.what());
    }
    s.id = static_cast<int>(strokes.size());
    // Mirror painting: the stroke's twin across a plane (x = 0 unless given), a part of its own.
    std::optional<PaintStroke> twin;
    if (n.has("mirror")) {
      const Node m = n["mirror"];
      if (m.value.is_boolean()) {
        if (m.boolean()) twin = mirroredStroke(s);
      } else {
        try {
          twin = mirroredStroke(s, m["normal"].vector<3>(),
                                m.has("point") ? m["point"].vector<3>() : Vec3::Zero());
        } catch (const Error& e) {
          m.fail(e.what());
        }
      }
    }
    strokes.push_back(std::move(s));
    if (twin) {
      twin->id = static_cast<int>(strokes.size());
      strokes.push_back(std::move(*twin));
    }
  }
  if (strokes.empty()) root["strokes"].fail("no stroke to model");
  return strokes;
}

std::vector<PaintStroke> loadRegionsFile(const std::filesystem::path& path,
                                         const std::vector<PaintStroke>& existing) {
  const std::string bytes = readFile(path);
  try {
    return parseRegionsFile(bytes, existing);
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
}

}  // namespace polyp::model
