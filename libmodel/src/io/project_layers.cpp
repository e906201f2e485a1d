// What moves a part, in the project file (project_part.h): its motion layers — version 10's
// `layers`, one object a layer with its "kind" — and, read into layers, the slots versions 1–9
// kept them in (`motion`, `keyframes`, `wave`, `travel`, `joint_motions`).

#include <algorithm>

#include "io/project_part.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/motion/wave.h"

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

Json mirrorJson(const std::optional<Eigen::Vector4d>& mirror) {
  return mirror ? Json::array({(*mirror)[0], (*mirror)[1], (*mirror)[2], (*mirror)[3]}) : Json(nullptr);
}

Json motionJson(const anim::Motion& m) {
  const Json samples = samplesJson(m.stroke);
  Json edits = Json::array();
  for (const auto& e : m.edits) {
    edits.push_back({{"kind", e.kind == anim::StrokeEdit::Kind::Redraw ? "redraw" : "continue"},
                     {"from", e.from},
                     {"samples", samplesJson(e.stroke)}});
  }
  Json processing = {{"smoothing", m.processing.smoothing},
                     {"loop", loopName(m.processing.loop)},
                     {"close_fraction", m.processing.closeFraction},
                     {"clean_path", m.processing.cleanPath},
                     {"cycles", m.processing.cycles == anim::CycleMode::Extract ? "extract" : "none"},
                     {"speed", m.processing.speed}};
  if (m.processing.filter == anim::StrokeFilter::Prototype) processing["filter"] = "prototype";
  return {{"effector", m.effector},           {"deform", anim::deformName(m.deform)},
          {"start_time", m.startTime},        {"processing", processing},
          {"sync_to_parent", m.syncToParent}, {"edits", edits},
          {"orientation", m.orientation},     {"mirror", mirrorJson(m.mirror)},
          {"stroke", {{"samples", samples}}}};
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

/// A layer's object in `layers` (version 10): its kind, then what that kind keeps.
Json layerJson(const anim::MotionLayer& layer) {
  Json j;
  const char* kind = "";
  switch (layer.kind()) {
    case anim::LayerKind::Drawn:
      kind = "drawn";
      j = motionJson(*layer.stroke());
      break;
    case anim::LayerKind::Joint:
      kind = "per_joint";
      j = motionJson(*layer.stroke());
      j["pivot"] = layer.stroke()->from;
      break;
    case anim::LayerKind::Travel:
      kind = "travel";
      j = motionJson(*layer.stroke());
      break;
    case anim::LayerKind::Wave:
      kind = "wave";
      j = waveJson(*anim::waveOf(layer));
      break;
    case anim::LayerKind::Clip:
      kind = "clip";
      j = keyframesJson(*anim::clipOf(layer));
      j["start_time"] = layer.start();
      break;
  }
  if (layer.kind() == anim::LayerKind::Wave || layer.kind() == anim::LayerKind::Clip) {
    j["orientation"] = layer.turn().angle;
    j["mirror"] = mirrorJson(layer.turn().mirror);
  }
  j["kind"] = kind;
  return j;
}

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

/// A mirror plane (a unit normal and an offset), or none for null.
std::optional<Eigen::Vector4d> readMirror(const Node& n) {
  if (n.value.is_null()) return std::nullopt;
  const Eigen::Vector4d plane = n.vector<4>();
  if (std::abs(plane.head<3>().norm() - 1.0) > 1e-6) n.fail("the plane normal must be a unit vector");
  return plane;
}

/// What a motion read does: the part's own, its travel (effector 0, version 8 on) or a per-joint
/// one (on a pivot, version 9 on).
enum class Role { Own, Travel, Joint };

/// A drawn motion of that role, as a layer.
std::unique_ptr<anim::MotionLayer> readMotion(const Node& n, const anim::Part& part, long long version,
                                              Role role = Role::Own) {
  anim::Stroke stroke = readSamples(n["stroke"]["samples"]);
  const Node proc = n["processing"];
  anim::StrokeProcessing processing;
  processing.smoothing = static_cast<int>(proc["smoothing"].integer(0, 1000));
  processing.loop = readLoop(proc["loop"]);
  processing.closeFraction = proc["close_fraction"].finite();
  if (proc.has("filter")) {  // absent: centred (a prototype's filter is written, version 11 on)
    const std::string& filter = proc["filter"].string();
    if (filter != "centred" && filter != "prototype")
      proc["filter"].fail("expected \"centred\" or \"prototype\"");
    processing.filter = filter == "prototype" ? anim::StrokeFilter::Prototype : anim::StrokeFilter::Centred;
  }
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
    if (n.has("mirror")) motion.mirror = readMirror(n["mirror"]);
    return travel                ? anim::travelLayer(std::move(motion))
           : role == Role::Joint ? anim::jointLayer(std::move(motion))
                                 : anim::drawnLayer(std::move(motion));
  } catch (const Error& e) {
    n.fail(e.what());
  }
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

/// The turn of a wave or a clip (version 10).
anim::Turn readTurn(const Node& n) {
  return {n["orientation"].finite(), readMirror(n["mirror"])};
}

/// Per-joint motions are kept on a part made rigid after they were drawn (they do not play while
/// it is rigid): read them on the part as if flexible.
anim::Part flexible(const anim::Part& p) {
  anim::Part f = p;
  f.rigid = false;
  return f;
}

/// One layer of version 10's `layers`.
std::unique_ptr<anim::MotionLayer> readLayer(const Node& n, const anim::Part& p, long long version) {
  const std::string& kind = n["kind"].string();
  if (kind == "drawn") return readMotion(n, p, version);
  if (kind == "per_joint") return readMotion(n, flexible(p), version, Role::Joint);
  if (kind == "travel") return readMotion(n, p, version, Role::Travel);
  if (kind == "wave") return anim::waveLayer(readWave(n), readTurn(n));
  if (kind == "clip") return anim::clipLayer(readKeyframes(n), n["start_time"].finite(), readTurn(n));
  n["kind"].fail(message("unknown layer kind \"", kind, "\" (drawn, per_joint, travel, wave or clip)"));
}

/// Puts a layer read at `n` on the part, refusing a second one in the same place.
void add(anim::Part& p, std::unique_ptr<anim::MotionLayer> layer, const Node& n) {
  if (p.layers.find(layer->stage(), layer->slot()))
    n.fail(message("the part has ", anim::layerName(*layer), " twice"));
  p.layers.set(std::move(layer));
}

}  // namespace

Json layersJson(const anim::Part& p) {
  Json list = Json::array();
  for (const anim::MotionLayer& layer : p.layers) list.push_back(layerJson(layer));
  return list;
}

void readLayers(const Node& n, anim::Part& p, long long version) {
  if (version >= 10) {
    const Node list = n["layers"];
    for (std::size_t i = 0; i < list.size(); ++i) add(p, readLayer(list.item(i), p, version), list.item(i));
    return;
  }
  if (version >= 6 && n.has("keyframes")) p.layers.set(anim::clipLayer(readKeyframes(n["keyframes"])));
  if (n.has("motion")) p.layers.set(readMotion(n["motion"], p, version));
  if (version >= 8 && n.has("wave")) p.layers.set(anim::waveLayer(readWave(n["wave"])));
  if (version >= 8 && n.has("travel")) p.layers.set(readMotion(n["travel"], p, version, Role::Travel));
  if (version >= 9 && n.has("joint_motions")) {
    const Node list = n["joint_motions"];
    const anim::Part f = flexible(p);
    for (std::size_t i = 0; i < list.size(); ++i) {
      auto layer = readMotion(list.item(i), f, version, Role::Joint);
      if (p.layers.find(layer->stage(), layer->slot()))
        list.item(i)["effector"].fail("another per-joint motion moves this joint");
      p.layers.set(std::move(layer));
    }
  }
}

}  // namespace polyp::model::project_json
