// A part in the project file: its chain, attachment and secondary settings (project_part.h);
// its layers are project_layers.cpp's.

#include "io/project_part.h"

#include <algorithm>

namespace polyp::model::project_json {

using anim::Error;
using anim::message;

namespace {

// ---- writing -------------------------------------------------------------------------------

const char* carriedByName(anim::Attachment::CarriedBy by) {
  using By = anim::Attachment::CarriedBy;
  return by == By::Skin ? "skin" : by == By::Joint ? "joint" : "vertex";
}

Json secondaryJson(const anim::SecondarySettings& s) {
  return {{"enabled", s.enabled},    {"model", anim::secondaryModelName(s)},
          {"own_gain", s.ownGain},   {"induced_gain", s.inducedGain},
          {"blend_low", s.blendLow}, {"blend_high", s.blendHigh}};
}

}  // namespace

Json partJson(const anim::Creature& c, const anim::Part& p) {
  Json joints = Json::array();
  for (const auto& j : p.restJoints) joints.push_back(vec(j));
  Json part = {{"name", p.name},
               {"parent", p.parent < 0 ? Json(nullptr) : Json(c.parts[p.parent].name)},
               {"kind", p.kind == anim::PartKind::Inner ? "inner" : "outer"},
               {"rigid", p.rigid},
               {"rest_frame", transform(p.restFrame)},
               {"joints", joints},
               {"secondary", secondaryJson(p.secondary)}};
  if (p.parent >= 0) {
    part["attachment"] = {{"parent_joint", p.attachment.parentJoint},
                          {"offset", transform(p.attachment.offset)},
                          {"carried_by", carriedByName(p.attachment.carriedBy)}};
  }
  if (p.paintStroke >= 0) part["paint_stroke"] = p.paintStroke;
  part["layers"] = layersJson(p);
  return part;
}

namespace {

// ---- reading -------------------------------------------------------------------------------

/// velocity_skinning, mass_spring, prototype, or the name of a plugin's model (kept when no
/// plugin has it).
void readModel(const Node& n, anim::SecondarySettings& settings) {
  const std::string& s = n.string();
  if (anim::setBuiltInSecondaryModel(settings, s)) return;
  const bool name = !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
  if (!name) {
    n.fail(message("unknown secondary-motion model \"", s, "\" (", anim::kBuiltInSecondaryModels,
                   ", or a plugin model's name)"));
  }
  settings.model = anim::SecondaryModel::Plugin;
  settings.pluginModel = s;
}

/// Version 2 on; version 1 files get the defaults.
anim::SecondarySettings readSecondary(const Node& n) {
  anim::SecondarySettings s;
  s.enabled = n["enabled"].boolean();
  readModel(n["model"], s);
  s.ownGain = n["own_gain"].finite();
  s.inducedGain = n["induced_gain"].finite();
  s.blendLow = n["blend_low"].finite();
  s.blendHigh = n["blend_high"].finite();
  if (s.ownGain < 0 || s.inducedGain < 0) n.fail("gains must not be negative");
  if (s.blendLow < 0 || s.blendHigh < s.blendLow)
    n.fail("blend speeds must satisfy 0 <= blend_low <= blend_high");
  return s;
}

}  // namespace

anim::Part readPart(const Node& n, const anim::Creature& c, long long version) {
  anim::Part p;
  p.name = n["name"].string();
  const Node parent = n["parent"];
  if (!parent.value.is_null()) {
    p.parent = c.findPart(parent.string());
    if (p.parent < 0) parent.fail(message("parent \"", parent.string(), "\" is not listed before this part"));
    p.attachment.parentJoint = static_cast<int>(n["attachment"]["parent_joint"].integer(0, 1 << 20));
    p.attachment.offset = readTransform(n["attachment"]["offset"]);
    // Version 11 on: carried by the parent's skin or by its joint; before, by the joint (the
    // files play as they did).
    p.attachment.carriedBy = anim::Attachment::CarriedBy::Joint;
    if (version >= 11) {
      const Node by = n["attachment"]["carried_by"];
      using By = anim::Attachment::CarriedBy;
      const std::string& name = by.string();
      if (name != "skin" && name != "joint" && name != "vertex")
        by.fail("must be \"skin\", \"joint\" or \"vertex\"");
      p.attachment.carriedBy = name == "skin" ? By::Skin : name == "joint" ? By::Joint : By::Vertex;
    }
  }
  const std::string& kind = n["kind"].string();
  if (kind != "outer" && kind != "inner") n["kind"].fail("expected \"outer\" or \"inner\"");
  if (version >= 5) p.rigid = n["rigid"].boolean();
  p.kind = kind == "inner" ? anim::PartKind::Inner : anim::PartKind::Outer;
  p.restFrame = readTransform(n["rest_frame"]);
  const Node joints = n["joints"];
  for (std::size_t i = 0; i < joints.size(); ++i) p.restJoints.push_back(joints.item(i).vector<3>());
  if (p.restJoints.size() < 2) joints.fail("a chain needs at least 2 joints");
  if (version >= 2) p.secondary = readSecondary(n["secondary"]);
  if (version >= 7 && n.has("paint_stroke"))
    p.paintStroke = static_cast<int>(n["paint_stroke"].integer(0, 1 << 30));
  readLayers(n, p, version);
  return p;
}

}  // namespace polyp::model::project_json
