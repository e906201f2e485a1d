#include "polyp/model/scenes/stroke_log.h"

#include <algorithm>
#include <cmath>

#include "core/json_read.h"
#include "polyp/anim/group.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/sync.h"
#include "polyp/model/core/atomic_file.h"
#include "polyp/model/scenes/prototype_scene.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using json_read::Json;
using json_read::Node;

namespace {

LogTarget readTarget(const Node& n, const anim::Creature& creature) {
  LogTarget t;
  const auto objects = static_cast<long long>(creature.parts.size());
  const Node object = n["objectIndex"];
  if (!object.value.is_number_integer() || object.value.get<long long>() < 0 ||
      object.value.get<long long>() >= objects) {
    object.fail(message("no object ", object.value.dump(), " in scene ", creature.name, " (objects 0..",
                        objects - 1, ")"));
  }
  t.object = static_cast<int>(object.value.get<long long>());
  const int joints = creature.parts[static_cast<std::size_t>(t.object)].jointCount();
  t.effector = static_cast<int>(n["linkIndex"].integer(0, joints - 1));
  return t;
}

}  // namespace

bool looksLikeStrokeLog(std::string_view bytes) {
  const Json doc = Json::parse(bytes, nullptr, false);
  return doc.is_object() && doc.contains("scene") && doc.contains("actions") &&
         !doc.contains("polyp_project");
}

StrokeLog parseStrokeLog(std::string_view bytes) {
  const Json doc = json_read::parseJson(bytes, "stroke log");
  const Node root{doc, ""};
  if (!doc.is_object() || !doc.contains("scene") || !doc.contains("actions"))
    throw Error("not a prototype stroke log (no \"scene\" and \"actions\")");
  StrokeLog log;
  log.scene = root["scene"].string();
  if (prototypeSceneName(log.scene).empty()) {
    root["scene"].fail(
        message("no prototype scene '", log.scene, "' (Polyp has ", prototypeSceneList(), ")"));
  }
  log.source = root.has("source") ? root["source"].string() : log.scene;
  // The scene's objects, to check every index against (their skeletons: no mesh is needed).
  const anim::Scene scene = buildPrototypeScene(log.scene, 0);
  const anim::Creature& creature = scene.creatures.front();

  const Node actions = root["actions"];
  std::vector<int> paths;  // action index of each path, in order
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const Node a = actions.item(i);
    LogAction action;
    if (a.has("path")) {
      action.kind = LogAction::Kind::Path;
      action.targets.push_back(readTarget(a["path"], creature));
      paths.push_back(static_cast<int>(i));
    } else if (a.has("paste") || a.has("delete")) {
      action.kind = a.has("paste") ? LogAction::Kind::Paste : LogAction::Kind::Delete;
      const Node list = a[a.has("paste") ? "paste" : "delete"];
      for (std::size_t k = 0; k < list.size(); ++k)
        action.targets.push_back(readTarget(list.item(k), creature));
      if (action.kind == LogAction::Kind::Paste && action.targets.size() < 2)
        list.fail("a paste needs its referent and at least one target");
    } else {
      a.fail("expected a \"path\", \"paste\" or \"delete\" action");
    }
    log.actions.push_back(std::move(action));
  }

  const Node strokes = root["strokes"];
  if (strokes.size() != paths.size()) {
    strokes.fail(message(strokes.size(), " strokes for ", paths.size(), " path actions (one each)"));
  }
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    const Node s = strokes.item(k);
    LogStroke stroke;
    stroke.actionIndex =
        static_cast<int>(s["action_index"].integer(0, static_cast<long long>(actions.size()) - 1));
    if (stroke.actionIndex != paths[k]) {
      s["action_index"].fail(message("stroke ", k, " belongs to path action ", paths[k]));
    }
    stroke.on = log.actions[static_cast<std::size_t>(paths[k])].targets.front();
    if (s["object"].integer(0, 1 << 20) != stroke.on.object ||
        s["effector"].integer(0, 1 << 20) != stroke.on.effector)
      s.fail("object and effector differ from those of its path action");
    if (s["frame"].string() != "root_bone_local") s["frame"].fail("expected \"root_bone_local\"");
    const Node samples = s["samples"];
    double first = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Node p = samples.item(i);
      if (!p.value.is_array() || p.value.size() != 4) p.fail("expected [t_ms, x, y, z]");
      const double t = p.item(0).finite() * 1e-3;
      if (i == 0) first = t;
      stroke.stroke.samples.push_back(
          {t - first, anim::Vec3(p.item(1).finite(), p.item(2).finite(), p.item(3).finite())});
    }
    stroke.startTime = first;
    log.strokes.push_back(std::move(stroke));
  }
  return log;
}

StrokeLog loadStrokeLog(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  try {
    return parseStrokeLog(bytes);
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
}

anim::Scene replayStrokeLog(const StrokeLog& log, ReplayReport* report, ReplayRules rules) {
  const bool prototype = rules == ReplayRules::Prototype;
  anim::StrokeProcessing processing;
  if (prototype) {
    processing.filter = anim::StrokeFilter::Prototype;
    processing.loop = anim::LoopMode::PingPong;
  }
  ReplayReport local;
  ReplayReport& r = report ? *report : local;
  r = {};
  anim::Scene scene = buildPrototypeScene(log.scene);
  anim::Creature& creature = scene.creatures.front();
  std::size_t stroke = 0;
  for (std::size_t i = 0; i < log.actions.size(); ++i) {
    const LogAction& action = log.actions[i];
    const std::string where = message("action ", i, " (", log.source, ")");
    switch (action.kind) {
      case LogAction::Kind::Path: {
        const LogStroke& s = log.strokes.at(stroke++);
        anim::Part& part = creature.parts[static_cast<std::size_t>(s.on.object)];
        try {
          anim::Stroke drawn = s.stroke;
          double start = s.startTime;
          if (prototype) {  // on the prototype's clock: its samples at the multiples of 16 ms
            start = std::ceil(s.startTime / anim::Trajectory::kStep - 1e-9) * anim::Trajectory::kStep;
            for (auto& sample : drawn.samples) sample.t += s.startTime - start;
          }
          anim::setOwnMotion(part, anim::makeMotion(part, s.on.effector, drawn, processing, start));
          ++r.strokes;
        } catch (const Error& e) {
          r.refused.push_back(message(where, ": the stroke on ", part.name, " was refused: ", e.what()));
        }
        break;
      }
      case LogAction::Kind::Paste: {
        const anim::Part& referent = creature.parts[static_cast<std::size_t>(action.targets.front().object)];
        if (!referent.animated()) {
          r.refused.push_back(message(where, ": nothing to paste, ", referent.name, " has no motion"));
          break;
        }
        for (std::size_t k = 1; k < action.targets.size(); ++k) {
          anim::Part& target = creature.parts[static_cast<std::size_t>(action.targets[k].object)];
          try {
            anim::setOwnMotion(target, anim::pasteMotion(referent, target, action.targets[k].effector));
          } catch (const Error& e) {
            r.refused.push_back(message(where, ": pasting onto ", target.name, " was refused: ", e.what()));
          }
        }
        ++r.pastes;
        break;
      }
      case LogAction::Kind::Delete:
        for (const LogTarget& t : action.targets)
          creature.parts[static_cast<std::size_t>(t.object)].layers.clear();
        ++r.deletes;
        break;
    }
  }
  if (prototype) {
    scene.loopLength = 0.0;
    for (auto& part : creature.parts) {
      part.secondary.model = anim::SecondaryModel::Prototype;
      if (part.parent >= 0) part.attachment.carriedBy = anim::Attachment::CarriedBy::Vertex;
    }
  } else {
    scene.loopLength = anim::fittingLoopLength(scene);
  }
  anim::refreshDerived(scene);
  for (const auto& part : creature.parts) {
    if (part.animated()) r.animated.push_back(part.name);
  }
  return scene;
}

}  // namespace polyp::model
