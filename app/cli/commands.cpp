#include "commands.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "polyp/anim/collision.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/message.h"
#include "polyp/anim/motion/from_stroke.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/io/stroke_file.h"
#include "polyp/model/rig/rig.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/coral.h"
#include "polyp/model/scenes/demo_motion.h"
#include "polyp/model/scenes/prototype_scene.h"
#include "polyp/model/scenes/stroke_log.h"
#include "polyp/model/scenes/swimmers.h"

namespace polyp::cli {

using anim::Error;
using anim::message;
using Json = nlohmann::json;

namespace {

std::string onlyInput(const Args& args, const char* what) {
  if (args.positional().size() != 1) throw Error(message("expected one ", what));
  return args.positional()[0];
}

}  // namespace

int demo(const Args& args) {
  args.allow({"tentacles", "joints", "seed", "branches", "polyps", "count", "animated", "o"});
  const std::string kind = args.positional().size() == 1 ? args.positional()[0] : "";
  anim::Scene scene;
  if (kind == "anemone") {
    args.allow({"tentacles", "joints", "seed", "animated", "o"});
    model::AnemoneOptions options;
    options.tentacles = static_cast<int>(args.integer("tentacles", options.tentacles, 0, 100000));
    options.joints = static_cast<int>(args.integer("joints", options.joints, 2, 1000));
    options.seed = static_cast<unsigned>(args.integer("seed", options.seed, 0, 4294967295LL));
    scene.creatures.push_back(model::buildAnemone(options));
  } else if (kind == "coral") {
    args.allow({"branches", "polyps", "seed", "animated", "o"});
    model::CoralOptions options;
    options.branches = static_cast<int>(args.integer("branches", options.branches, 0, 10000));
    options.polyps = static_cast<int>(args.integer("polyps", options.polyps, 0, 1000));
    options.seed = static_cast<unsigned>(args.integer("seed", options.seed, 0, 4294967295LL));
    scene.creatures.push_back(model::buildCoral(options));
  } else if (kind == "euglena" || kind == "jellyfish") {
    args.allow({"animated", "o"});
    scene = kind == "euglena" ? model::buildEuglena(32, args.flag("animated"))
                              : model::buildJellyfish(32, args.flag("animated"));
  } else if (kind == "flowers") {
    args.allow({"count", "animated", "o"});
    scene = model::buildFlowerBed(static_cast<int>(args.integer("count", 3, 1, 12)));
  } else if (const std::string prototype = model::prototypeSceneName(kind); !prototype.empty()) {
    args.allow({"animated", "o"});
    scene = model::buildPrototypeScene(prototype);  // the report's scenes, as its prototype had them
  } else {
    throw Error(
        "unknown demo; available: anemone, coral, flowers, euglena, jellyfish, test1, test2, anemone-study, "
        "flower, pole, levels");
  }
  if (args.flag("animated") && kind != "euglena" && kind != "jellyfish") model::addDemoMotions(scene);
  model::saveProject(scene, args.required("o"));
  return 0;
}

int replay(const Args& args) {
  args.allow({"o", "polyp"});
  const model::StrokeLog log = model::loadStrokeLog(onlyInput(args, "stroke log"));
  model::ReplayReport report;
  const bool polyp = args.flag("polyp");
  const anim::Scene scene =
      model::replayStrokeLog(log, &report, polyp ? model::ReplayRules::Polyp : model::ReplayRules::Prototype);
  std::cout << log.source << " on " << log.scene << ": " << report.strokes << " strokes, " << report.pastes
            << " pastes, " << report.deletes << " deletes; " << report.animated.size() << " of "
            << scene.creatures.front().parts.size() << " parts animated, ";
  if (polyp)
    std::cout << "by Polyp's rules, loop " << scene.loopLength << " s\n";
  else
    std::cout
        << "as the prototype played it (each cycle on its own timeline; polyp-cli loop --auto fits them "
           "to one loop)\n";
  for (const auto& line : report.refused) std::cerr << "refused: " << line << "\n";
  if (const auto out = args.value("o")) model::saveProject(scene, *out);
  return 0;
}

namespace {

/// A layer in info --json: its kind, its cycle, the joints it drives and what else it tells.
Json layerJson(const anim::LayerInfo& info) {
  Json j = {
      {"kind", info.kind}, {"start", info.start}, {"cycle_seconds", info.cycle}, {"made_seconds", info.made}};
  if (info.effector >= 0) j["effector"] = info.effector;
  if (info.pivot >= 0) j["pivot"] = info.pivot;
  for (const auto& [name, value] : info.values) j[name] = value;
  j["summary"] = info.summary;
  return j;
}

}  // namespace

int info(const Args& args) {
  args.allow({"json"});
  const anim::Scene scene = model::loadProject(onlyInput(args, "project file"));
  Json parts = Json::array(), creatures = Json::array();
  for (const auto& c : scene.creatures) {
    creatures.push_back({{"name", c.name}, {"parts", c.parts.size()}});
    std::vector<std::size_t> vertices(c.parts.size(), 0);
    for (const auto p : c.skin.vertexPart) ++vertices[static_cast<std::size_t>(p)];
    const std::vector<int> depths = model::partDepths(c);
    for (std::size_t i = 0; i < c.parts.size(); ++i) {
      const auto& p = c.parts[i];
      Json layers = Json::array();
      for (const anim::MotionLayer& layer : p.layers) layers.push_back(layerJson(layer.info()));
      parts.push_back({{"name", p.name},
                       {"creature", c.name},
                       {"parent", p.parent < 0 ? Json(nullptr) : Json(c.parts[p.parent].name)},
                       {"joints", p.jointCount()},
                       {"vertices", vertices[i]},
                       {"has_motion", p.animated()},
                       {"inner", p.kind == anim::PartKind::Inner},
                       {"depth", depths[i]},
                       {"layers", layers}});
      if (const anim::MotionLayer* lead = p.layers.lead()) {  // what speaks for the part in the tools
        const anim::LayerInfo info = lead->info();
        parts.back()["start"] = info.start;
        parts.back()["cycle_seconds"] = info.cycle;
        if (info.effector >= 0) parts.back()["effector"] = info.effector;
      }
    }
  }
  Json groups = Json::array();
  for (const auto& c : scene.creatures) {
    for (const auto& g : c.groups) {
      Json members = Json::array(), subgroups = Json::array();
      for (const int p : g.parts) members.push_back(c.parts[static_cast<std::size_t>(p)].name);
      for (const int sub : g.groups) subgroups.push_back(c.groups[static_cast<std::size_t>(sub)].name);
      groups.push_back({{"name", g.name}, {"parts", members}, {"groups", subgroups}});
    }
  }
  if (args.flag("json")) {
    std::cout << Json{{"creatures", creatures},
                      {"parts", parts},
                      {"groups", groups},
                      {"loop_seconds", scene.loopLength}}
                     .dump()
              << "\n";
    return 0;
  }
  std::cout << scene.partCount() << " parts, " << scene.jointCount() << " joints, " << scene.vertexCount()
            << " vertices\n";
  std::string creature;
  for (const auto& p : parts) {
    if (scene.creatures.size() > 1 && p["creature"] != creature) {  // a heading per creature
      creature = p["creature"].get<std::string>();
      std::cout << creature << ":\n";
    }
    std::cout << std::string(2 * (1 + p["depth"].get<int>()), ' ') << p["name"].get<std::string>()
              << "  parent=" << (p["parent"].is_null() ? "-" : p["parent"].get<std::string>())
              << "  joints=" << p["joints"] << "  vertices=" << p["vertices"]
              << (p["inner"].get<bool>() ? "  inner" : "");
    const char* between = "  moves: ";  // what moves it: its layers' kinds, "bend+per-joint"
    for (const auto& layer : p["layers"]) {
      std::cout << between << layer["kind"].get<std::string>();
      between = "+";
    }
    std::cout << "\n";
  }
  return 0;
}

int stroke(const Args& args) {
  args.allow({"part", "effector", "pivot", "input", "at", "clean-path", "cycles", "loop", "speed",
              "translate", "wave", "deform", "o"});
  const std::string input = onlyInput(args, "project file");
  const std::string partName = args.required("part");
  const bool translate = args.flag("translate");
  if (!args.value("effector") && !translate) throw Error("missing option --effector (or --translate)");
  if (args.value("effector") && translate) throw Error("--translate moves the root: it takes no --effector");
  anim::StrokeRequest request;
  request.joint = translate ? 0 : static_cast<int>(args.integer("effector", -1, -1000000, 1000000));
  request.wave = args.flag("wave");
  const std::string strokePath = args.required("input");
  request.startTime = args.number("at", 0.0);
  request.processing.cleanPath = args.flag("clean-path");
  const std::string cycles = args.value("cycles").value_or("none");
  if (cycles != "none" && cycles != "extract")
    throw Error("--cycles expects extract or none, got \"" + cycles + "\"");
  request.processing.cycles = cycles == "extract" ? anim::CycleMode::Extract : anim::CycleMode::None;
  const std::string loop = args.value("loop").value_or("auto");
  if (loop == "auto")
    request.processing.loop = anim::LoopMode::Auto;
  else if (loop == "closed")
    request.processing.loop = anim::LoopMode::Closed;
  else if (loop == "pingpong")
    request.processing.loop = anim::LoopMode::PingPong;
  else
    throw Error("--loop expects auto, closed or pingpong, got \"" + loop + "\"");
  request.processing.speed = args.number("speed", 1.0);
  const std::string deform = args.value("deform").value_or("auto");
  request.deform = anim::deformNamed(deform);  // none: auto
  if (deform != "auto" && !request.deform)
    throw Error("--deform expects auto, bend, stretch or both, got \"" + deform + "\"");
  if (translate && args.value("deform")) throw Error("--translate moves the root: it takes no --deform");
  if (args.value("pivot")) {  // else as the window decides (motion/from_stroke.h); 0: the part's own
    request.pivot = static_cast<int>(args.integer("pivot", 0, 0, 1000000));
    if (translate) throw Error("--translate moves the root: it takes no --pivot");
  }
  if (request.wave && (translate || args.value("pivot") || args.value("deform")))
    throw Error("--wave makes a wave along the part: it takes no --translate, --pivot or --deform");
  const std::string out = args.required("o");

  anim::Scene scene = model::loadProject(input);
  for (auto& creature : scene.creatures) {
    const int part = creature.findPart(partName);
    if (part < 0) continue;
    const model::StrokeFile file = model::loadStrokeFile(strokePath);
    const anim::Stroke s = model::strokeInPartFrame(file, creature, part);
    anim::Part& target = creature.parts[static_cast<std::size_t>(part)];
    target.layers.set(anim::layerFromStroke(target, s, request));
    model::saveProject(scene, out);
    return 0;
  }
  throw Error(message("unknown part '", partName, "' in ", input));
}

int pose(const Args& args) {
  args.allow({"time", "json"});
  const anim::Scene scene = model::loadProject(onlyInput(args, "project file"));
  if (!args.value("time")) throw Error("missing option --time");
  const double t = args.number("time", 0.0);
  const anim::ScenePose pose = anim::evaluate(scene, t);
  Json parts = Json::array();
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    const auto& creature = scene.creatures[c];
    const std::vector<int> offsets = creature.jointOffsets();
    for (std::size_t i = 0; i < creature.parts.size(); ++i) {
      Json joints = Json::array();
      for (int j = 0; j < creature.parts[i].jointCount(); ++j) {
        const auto& p = pose.creatures[c].positions[static_cast<std::size_t>(offsets[i] + j)];
        joints.push_back({p.x(), p.y(), p.z()});
      }
      parts.push_back({{"name", creature.parts[i].name}, {"joints", joints}});
    }
  }
  if (args.flag("json")) {
    std::cout << Json{{"time", t}, {"parts", parts}}.dump() << "\n";
    return 0;
  }
  for (const auto& part : parts) {
    for (std::size_t j = 0; j < part["joints"].size(); ++j) {
      const auto& p = part["joints"][j];
      std::cout << part["name"].get<std::string>() << " " << j << " " << p[0] << " " << p[1] << " " << p[2]
                << "\n";
    }
  }
  return 0;
}

int bench(const Args& args) {
  args.allow({"frames", "contact"});
  anim::Scene scene = model::loadProject(onlyInput(args, "project file"));
  if (args.flag("contact")) anim::enableContact(scene, 0.0);  // issue 30, experimental
  const auto frames = static_cast<int>(args.integer("frames", 200, 1, 1000000));
  std::vector<anim::CreaturePose> poses(scene.creatures.size());
  std::vector<anim::SkinMatrices> matrices(scene.creatures.size());
  std::vector<std::vector<Eigen::Vector3f>> vertices(scene.creatures.size());
  for (std::size_t c = 0; c < scene.creatures.size(); ++c)
    vertices[c].resize(scene.creatures[c].skin.vertexCount());
  std::vector<double> ms;
  for (int f = 0; f < frames; ++f) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
      anim::evaluateCreature(scene.creatures[c], f / 60.0, poses[c], scene.secondary);
      anim::skinMatrices(scene.creatures[c], poses[c], matrices[c]);
      anim::skin(scene.creatures[c].skin, matrices[c], vertices[c]);
    }
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  std::cout << "parts=" << scene.partCount() << " joints=" << scene.jointCount()
            << " vertices=" << scene.vertexCount() << " frames=" << frames << "\n";
  std::cout << "ms_per_frame=" << ms[ms.size() / 2] << "\n";
  return 0;
}

}  // namespace polyp::cli
