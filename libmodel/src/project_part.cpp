// A part in the project file: what project_part.h says.

#include "project_part.h"

#include <algorithm>

#include "polyp/anim/joint_motion.h"
#include "polyp/anim/sync.h"

namespace polyp::model::project_json {

using anim::Error;
using anim::message;

namespace {

// ---- writing -------------------------------------------------------------------------------

const char* loopName(anim::LoopMode mode) {
  switch (mode) {
    case anim::LoopMode::Closed:
      return "closed";
    case anim::LoopMode::PingPong:
      return "pingpong";
    case anim::LoopMode::Auto:
      break;
  }
  return "auto";
}

Json samplesJson(const anim::Stroke& stroke) {
  Json samples = Json::array();
  for (const auto& s : stroke.samples) samples.push_back({s.t, s.p.x(), s.p.y(), s.p.z()});
  return samples;
}

Json motionJson(const anim::Motion& m) {
  const Json samples = samplesJson(m.stroke);
  Json edits = Json::array();
  for (const auto& e : m.edits) {
    edits.push_back({{"kind", e.kind == anim::StrokeEdit::Kind::Redraw ? "redraw" : "continue"},
                     {"from", e.from},
                     {"samples", samplesJson(e.stroke)}});
  }
  return {{"effector", m.effector},
          {"deform", anim::deformName(m.deform)},
          {"start_time", m.startTime},
          {"processing",
           {{"smoothing", m.processing.smoothing},
            {"loop", loopName(m.processing.loop)},
            {"close_fraction", m.processing.closeFraction},
            {"clean_path", m.processing.cleanPath},
            {"cycles", m.processing.cycles == anim::CycleMode::Extract ? "extract" : "none"},
            {"speed", m.processing.speed}}},
          {"sync_to_parent", m.syncToParent},
          {"edits", edits},
          {"orientation", m.orientation},
          {"mirror", m.mirror ? Json::array({(*m.mirror)[0], (*m.mirror)[1], (*m.mirror)[2], (*m.mirror)[3]})
                              : Json(nullptr)},
          {"stroke", {{"samples", samples}}}};
}

std::string modelName(const anim::SecondarySettings& s) {
  if (s.model == anim::SecondaryModel::Plugin) return s.pluginModel;
  return s.model == anim::SecondaryModel::MassSpring ? "mass_spring" : "velocity_skinning";
}

Json secondaryJson(const anim::SecondarySettings& s) {
  return {{"enabled", s.enabled},          {"model", modelName(s)},   {"own_gain", s.ownGain},
          {"induced_gain", s.inducedGain}, {"blend_low", s.blendLow}, {"blend_high", s.blendHigh}};
}

Json keyframesJson(const anim::Keyframes& k) {
  std::vector<Eigen::Vector4d> rotations;
  for (const auto& q : k.rotations) rotations.push_back(q.coeffs());
  Json j = {{"joints", k.joints},
            {"sample_count", k.times.size()},
            {"encoding", "base64 little-endian"},
            {"times_f64", blob(k.times)},
            {"rotations_f64x4_xyzw", blob(rotations)},
            {"shifts_f64x3", blob(k.shifts)}};
  if (!k.stretches.empty()) j["stretches_f64"] = blob(k.stretches);  // version 9 on
  return j;
}

Json waveJson(const anim::TravellingWave& w) {
  return {{"amplitude_deg", w.amplitude * 180.0 / M_PI},
          {"wavelength", w.wavelength},
          {"period", w.period},
          {"decay", w.decay},
          {"start_time", w.startTime},
          {"axis", vec(w.axis)}};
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
                          {"offset", transform(p.attachment.offset)}};
  }
  if (p.paintStroke >= 0) part["paint_stroke"] = p.paintStroke;
  if (p.motion) part["motion"] = motionJson(*p.motion);
  if (p.keyframes) part["keyframes"] = keyframesJson(*p.keyframes);
  if (p.wave) part["wave"] = waveJson(*p.wave);
  if (p.travel) part["travel"] = motionJson(*p.travel);
  if (!p.jointMotions.empty()) {
    Json list = Json::array();
    for (const anim::Motion& m : p.jointMotions) {
      list.push_back(motionJson(m));
      list.back()["pivot"] = m.from;
    }
    part["joint_motions"] = list;
  }
  return part;
}

namespace {

// ---- reading -------------------------------------------------------------------------------

anim::LoopMode readLoop(const Node& n) {
  const std::string& s = n.string();
  if (s == "auto") return anim::LoopMode::Auto;
  if (s == "closed") return anim::LoopMode::Closed;
  if (s == "pingpong") return anim::LoopMode::PingPong;
  n.fail(message("unknown loop mode \"", s, "\" (auto, closed or pingpong)"));
}

anim::Stroke readSamples(const Node& samples) {
  anim::Stroke stroke;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector4d s = samples.item(i).vector<4>();
    stroke.samples.push_back({s[0], s.tail<3>()});
  }
  return stroke;
}

std::vector<anim::StrokeEdit> readEdits(const Node& n) {
  std::vector<anim::StrokeEdit> edits;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const Node e = n.item(i);
    const std::string& kind = e["kind"].string();
    if (kind != "redraw" && kind != "continue") e["kind"].fail("expected \"redraw\" or \"continue\"");
    edits.push_back({kind == "redraw" ? anim::StrokeEdit::Kind::Redraw : anim::StrokeEdit::Kind::Continue,
                     readSamples(e["samples"]), e["from"].finite()});
  }
  return edits;
}

/// What a motion read does: the part's own, its travel (effector 0, version 8 on) or a per-joint
/// one (on a pivot, version 9 on).
enum class Role { Own, Travel, Joint };

/// A drawn motion of that role.
anim::Motion readMotion(const Node& n, const anim::Part& part, long long version, Role role = Role::Own) {
  anim::Stroke stroke = readSamples(n["stroke"]["samples"]);
  const Node proc = n["processing"];
  anim::StrokeProcessing processing;
  processing.smoothing = static_cast<int>(proc["smoothing"].integer(0, 1000));
  processing.loop = readLoop(proc["loop"]);
  processing.closeFraction = proc["close_fraction"].finite();
  if (version >= 3) {
    processing.cleanPath = proc["clean_path"].boolean();
    const std::string& cycles = proc["cycles"].string();
    if (cycles != "none" && cycles != "extract") proc["cycles"].fail("expected \"none\" or \"extract\"");
    processing.cycles = cycles == "extract" ? anim::CycleMode::Extract : anim::CycleMode::None;
    processing.speed = proc["speed"].finite();
  }
  const Node effector = n["effector"];
  try {
    std::vector<anim::StrokeEdit> edits =
        version >= 3 ? readEdits(n["edits"]) : std::vector<anim::StrokeEdit>{};
    const bool travel = role == Role::Travel;
    if (travel && effector.integer(0, 1 << 20) != 0) effector.fail("a travel's effector is the root, 0");
    const double start = n["start_time"].finite();
    const auto e = static_cast<int>(effector.integer(0, 1 << 20));
    anim::Motion motion =
        travel ? anim::makeTravel(part, std::move(stroke), processing, start, std::move(edits))
        : role == Role::Joint
            ? anim::makeJointMotion(part, static_cast<int>(n["pivot"].integer(0, 1 << 20)), e,
                                    std::move(stroke), processing, start, std::move(edits))
            : anim::makeMotion(part, e, std::move(stroke), processing, start, std::move(edits));
    if (version >= 3) motion.syncToParent = n["sync_to_parent"].boolean();
    if (role == Role::Joint && motion.syncToParent)
      n["sync_to_parent"].fail("a per-joint motion is not synced");
    if (version >= 8 && n.has("deform")) {
      const std::optional<anim::Deform> deform = anim::deformNamed(n["deform"].string());
      if (!deform) n["deform"].fail("expected \"bend\", \"stretch\" or \"both\"");
      motion.deform = *deform;
      if (role == Role::Joint && *deform != anim::Deform::Bend) n["deform"].fail("a per-joint motion bends");
    }
    if (n.has("orientation")) motion.orientation = n["orientation"].finite();
    if (n.has("mirror") && !n["mirror"].value.is_null()) {
      const Eigen::Vector4d plane = n["mirror"].vector<4>();
      if (std::abs(plane.head<3>().norm() - 1.0) > 1e-6)
        n["mirror"].fail("the plane normal must be a unit vector");
      motion.mirror = plane;
    }
    return motion;
  } catch (const Error& e) {
    n.fail(e.what());
  }
}

/// velocity_skinning, mass_spring, or the name of a plugin's model (kept when no plugin has it).
void readModel(const Node& n, anim::SecondarySettings& settings) {
  const std::string& s = n.string();
  if (s == "velocity_skinning") {
    settings.model = anim::SecondaryModel::VelocitySkinning;
    return;
  }
  if (s == "mass_spring") {
    settings.model = anim::SecondaryModel::MassSpring;
    return;
  }
  const bool name = !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
  if (!name) {
    n.fail(message("unknown secondary-motion model \"", s,
                   "\" (velocity_skinning, mass_spring, or a plugin model's name)"));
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

std::shared_ptr<const anim::Keyframes> readKeyframes(const Node& n) {
  auto k = std::make_shared<anim::Keyframes>();
  k->joints = static_cast<int>(n["joints"].integer(2, 1 << 20));
  const auto count = static_cast<std::size_t>(n["sample_count"].integer(1, 1 << 24));
  k->times = readBlob<double>(n["times_f64"], count);
  for (const auto& q :
       readBlob<Eigen::Vector4d>(n["rotations_f64x4_xyzw"], count * static_cast<std::size_t>(k->joints)))
    k->rotations.emplace_back(q[3], q[0], q[1], q[2]);
  k->shifts = readBlob<anim::Vec3>(n["shifts_f64x3"], count);
  if (n.has("stretches_f64")) k->stretches = readBlob<double>(n["stretches_f64"], count);
  try {
    k->validate();
  } catch (const Error& e) {
    n.fail(e.what());
  }
  return k;
}

/// Version 8 on.
anim::TravellingWave readWave(const Node& n) {
  anim::TravellingWave w;
  w.amplitude = n["amplitude_deg"].finite() * M_PI / 180.0;
  w.wavelength = n["wavelength"].finite();
  w.period = n["period"].finite();
  w.decay = n["decay"].finite();
  w.startTime = n["start_time"].finite();
  w.axis = n["axis"].vector<3>();
  try {
    anim::checkWave(w);
  } catch (const Error& e) {
    n.fail(e.what());
  }
  w.axis.normalize();
  return w;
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
  }
  const std::string& kind = n["kind"].string();
  if (kind != "outer" && kind != "inner") n["kind"].fail("expected \"outer\" or \"inner\"");
  if (version >= 5) p.rigid = n["rigid"].boolean();
  p.kind = kind == "inner" ? anim::PartKind::Inner : anim::PartKind::Outer;
  p.restFrame = readTransform(n["rest_frame"]);
  const Node joints = n["joints"];
  for (std::size_t i = 0; i < joints.size(); ++i) p.restJoints.push_back(joints.item(i).vector<3>());
  if (p.restJoints.size() < 2) joints.fail("a chain needs at least 2 joints");
  if (n.has("motion")) p.motion = readMotion(n["motion"], p, version);
  if (version >= 6 && n.has("keyframes")) p.keyframes = readKeyframes(n["keyframes"]);
  if (version >= 2) p.secondary = readSecondary(n["secondary"]);
  if (version >= 7 && n.has("paint_stroke"))
    p.paintStroke = static_cast<int>(n["paint_stroke"].integer(0, 1 << 30));
  if (version >= 8 && n.has("wave")) p.wave = readWave(n["wave"]);
  if (version >= 8 && n.has("travel")) p.travel = readMotion(n["travel"], p, version, Role::Travel);
  if (version >= 9 && n.has("joint_motions")) {
    const Node list = n["joint_motions"];
    // Kept on a part made rigid after they were drawn (they do not play while it is rigid).
    anim::Part flexible = p;
    flexible.rigid = false;
    for (std::size_t i = 0; i < list.size(); ++i) {
      anim::Motion m = readMotion(list.item(i), flexible, version, Role::Joint);
      if (std::any_of(p.jointMotions.begin(), p.jointMotions.end(),
                      [&](const anim::Motion& o) { return o.effector == m.effector; }))
        list.item(i)["effector"].fail("another per-joint motion moves this joint");
      anim::setJointMotion(p, std::move(m));
    }
  }
  return p;
}

}  // namespace polyp::model::project_json
