// polyp-cli set: secondary-motion settings of parts and of the scene, as KEY=VALUE words.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.h"
#include "polyp/anim/group.h"
#include "polyp/anim/groups.h"
#include "polyp/anim/message.h"
#include "polyp/anim/secondary_model.h"
#include "polyp/anim/sync.h"
#include "polyp/anim/tools.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/io/stroke_file.h"

namespace polyp::cli {

using anim::Error;
using anim::message;

namespace {

double number(const std::string& key, const std::string& value, double lo) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
  if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(x) || x < lo) {
    throw Error(message(key, " expects a finite number >= ", lo, ", got \"", value, "\""));
  }
  return x;
}

bool onOff(const std::string& key, const std::string& value) {
  if (value == "on" || value == "true" || value == "1") return true;
  if (value == "off" || value == "false" || value == "0") return false;
  throw Error(message(key, " expects on or off, got \"", value, "\""));
}

void setSecondary(anim::SecondarySettings& s, const std::string& key, const std::string& value) {
  if (key == "secondary")
    s.enabled = onOff(key, value);
  else if (key == "own_gain")
    s.ownGain = number(key, value, 0.0);
  else if (key == "induced_gain")
    s.inducedGain = number(key, value, 0.0);
  else if (key == "blend_low")
    s.blendLow = number(key, value, 0.0);
  else if (key == "blend_high")
    s.blendHigh = number(key, value, 0.0);
  else if (key == "model") {
    if (!anim::setBuiltInSecondaryModel(s, value)) {
      if (!anim::findSecondaryModel(value)) {
        std::string known = anim::kBuiltInSecondaryModels;
        for (const auto& name : anim::secondaryModelNames()) known.append(", ").append(name);
        throw Error(message("model expects one of ", known, "; got \"", value, "\""));
      }
      s.model = anim::SecondaryModel::Plugin;
      s.pluginModel = value;
    }
  } else {
    throw Error(message("unknown part setting '", key,
                        "' (secondary, model, own_gain, induced_gain, blend_low, blend_high, inner)"));
  }
}

/// inner=on: the part is inside its parent (a nucleus), carried by the parent's skin.
void setPart(anim::Part& part, const std::string& key, const std::string& value) {
  if (key != "inner") return setSecondary(part.secondary, key, value);
  const bool inner = onOff(key, value);
  if (inner && part.parent < 0)
    throw Error(message("part '", part.name, "' is the root: it has no parent to be inside"));
  part.kind = inner ? anim::PartKind::Inner : anim::PartKind::Outer;
}

void setScene(anim::SceneSecondary& s, const std::string& key, const std::string& value) {
  if (key == "secondary")
    s.enabled = onOff(key, value);
  else if (key == "magnitude")
    s.magnitude = number(key, value, 0.0);
  else
    throw Error(message("unknown scene setting '", key, "' (secondary, magnitude)"));
}

std::vector<int> partList(const anim::Creature& creature, const std::string& names) {
  std::vector<int> out;
  for (const std::string& name : commaList(names)) {
    const int i = creature.findPart(name);
    if (i < 0) throw Error(message("unknown part '", name, "'"));
    out.push_back(i);
  }
  return out;
}

}  // namespace

anim::Vec3 vectorOption(const Args& args, const std::string& name, const anim::Vec3& fallback) {
  const auto v = args.value(name);
  if (!v) return fallback;
  anim::Vec3 out;
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = k < 2 ? v->find(',', start) : v->size();
    if (comma == std::string::npos) throw Error(message("--", name, " expects x,y,z, got \"", *v, "\""));
    out[k] = number("--" + name, v->substr(start, comma - start), -1e300);
    start = comma + 1;
  }
  return out;
}

int set(const Args& args) {
  args.allow({"part", "all", "scene", "o"});
  const auto& words = args.positional();
  if (words.size() < 2) throw Error("expected a project file and at least one KEY=VALUE");
  const int targets =
      (args.value("part") ? 1 : 0) + (args.flag("all") ? 1 : 0) + (args.flag("scene") ? 1 : 0);
  if (targets != 1) throw Error("say exactly one of --part NAME, --all or --scene");
  const std::string out = args.required("o");
  anim::Scene scene = model::loadProject(words[0]);

  std::vector<anim::Part*> parts;
  const std::vector<std::string> names =
      args.value("part") ? commaList(*args.value("part")) : std::vector<std::string>{};
  for (const auto& name : names) {
    bool found = false;
    for (auto& creature : scene.creatures) {
      for (auto& part : creature.parts) {
        if (part.name == name) parts.push_back(&part), found = true;
      }
    }
    if (!found) throw Error(message("unknown part '", name, "'"));
  }
  for (auto& creature : scene.creatures) {
    for (auto& part : creature.parts) {
      if (args.flag("all")) parts.push_back(&part);
    }
  }
  for (std::size_t i = 1; i < words.size(); ++i) {
    const auto eq = words[i].find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error(message("expected KEY=VALUE, got \"", words[i], "\""));
    const std::string key = words[i].substr(0, eq), value = words[i].substr(eq + 1);
    if (args.flag("scene")) setScene(scene.secondary, key, value);
    for (auto* s : parts) setPart(*s, key, value);
  }
  for (auto* p : parts) {
    if (p->secondary.blendHigh < p->secondary.blendLow) throw Error("blend_high must not be below blend_low");
  }
  model::saveProject(scene, out);
  return 0;
}

int sync(const Args& args) {
  args.allow({"part", "off", "o"});
  if (args.positional().size() != 1) throw Error("expected one project file");
  const std::string name = args.required("part");
  const std::string out = args.required("o");
  anim::Scene scene = model::loadProject(args.positional()[0]);
  for (auto& creature : scene.creatures) {
    const int i = creature.findPart(name);
    if (i < 0) continue;
    anim::Part& part = creature.parts[static_cast<std::size_t>(i)];
    const anim::MotionLayer* base = part.layers.base();
    if (!base) throw Error(message("part '", name, "' has no motion to synchronize"));
    part.layers.set(base->synced(!args.flag("off")));
    anim::refreshDerived(scene);  // parents first, so the parent's own sync is in place
    anim::checkSync(creature, i);
    model::saveProject(scene, out);
    return 0;
  }
  throw Error(message("unknown part '", name, "'"));
}

int loop(const Args& args) {
  args.allow({"length", "auto", "o"});
  if (args.positional().size() != 1) throw Error("expected one project file");
  if (!args.value("length") && !args.flag("auto")) throw Error("missing option --length (or --auto)");
  if (args.value("length") && args.flag("auto")) throw Error("--length and --auto exclude each other");
  const double length = args.number("length", 0.0);
  if (length < 0.0 || length > 3600.0)
    throw Error(message("--length ", length, " is out of range 0..3600 s"));
  const std::string out = args.required("o");
  anim::Scene scene = model::loadProject(args.positional()[0]);
  scene.loopLength = args.flag("auto") ? anim::fittingLoopLength(scene) : length;
  if (args.flag("auto")) std::cout << "loop " << scene.loopLength << " s\n";
  anim::refreshDerived(scene);
  model::saveProject(scene, out);
  return 0;
}

int paste(const Args& args) {
  args.allow({"from", "to", "to-siblings", "to-similar", "with-secondary", "o"});
  if (args.positional().size() != 1) throw Error("expected one project file");
  const std::string from = args.required("from");
  const std::string out = args.required("o");
  const int targets =
      (args.value("to") ? 1 : 0) + (args.flag("to-siblings") ? 1 : 0) + (args.flag("to-similar") ? 1 : 0);
  if (targets != 1) throw Error("say exactly one of --to NAME[,NAME…], --to-siblings or --to-similar");
  anim::Scene scene = model::loadProject(args.positional()[0]);
  for (auto& creature : scene.creatures) {
    const int reference = creature.findPart(from);
    if (reference < 0) continue;
    std::vector<int> to;
    if (args.flag("to-siblings")) to = anim::siblingsOf(creature, reference);
    if (args.flag("to-similar")) to = anim::similarTo(creature, reference);
    if (const auto names = args.value("to")) to = partList(creature, *names);
    const anim::Part ref = creature.parts[static_cast<std::size_t>(reference)];
    for (const int i : to) {
      if (i == reference) continue;
      anim::Part& target = creature.parts[static_cast<std::size_t>(i)];
      std::vector<std::string> refused;
      target.layers = ref.layers.carriedTo(ref, target, &refused);
      for (const auto& why : refused) std::cerr << "not pasted: " << why << "\n";
      if (args.flag("with-secondary")) target.secondary = ref.secondary;
    }
    anim::refreshDerived(scene);
    model::saveProject(scene, out);
    return 0;
  }
  throw Error(message("unknown part '", from, "'"));
}

namespace {

/// The units a tool applies to: --parts A,B… (one unit per part) or --group NAME (per sub-group
/// for a group of groups).
std::vector<std::vector<int>> toolUnits(const Args& args, const anim::Creature& creature) {
  if (args.value("parts").has_value() == args.value("group").has_value())
    throw Error("say exactly one of --parts NAME[,NAME…] or --group NAME");
  if (const auto parts = args.value("parts")) return anim::singleUnits(partList(creature, *parts));
  const int g = creature.findGroup(*args.value("group"));
  if (g < 0) throw Error(message("unknown group '", *args.value("group"), "'"));
  return anim::groupUnits(creature, g);
}

int referencePart(const Args& args, const anim::Creature& creature) {
  return args.value("reference") ? partList(creature, *args.value("reference")).front() : -1;
}

std::uint64_t seedOption(const Args& args) {
  return static_cast<std::uint64_t>(args.integer("seed", 1, 0, 1LL << 62));
}

void applyChanges(anim::Scene& scene, const anim::MotionChanges& changes, const std::string& out) {
  for (const auto& [part, layers] : changes)
    scene.creatures[0].parts[static_cast<std::size_t>(part)].layers = layers;
  anim::refreshDerived(scene);
  model::saveProject(scene, out);
}

/// What orient and timing start from: the project (with a creature), the mode, the output.
struct ToolRun {
  anim::Scene scene;
  std::string mode, out;
};

ToolRun startTool(const Args& args) {
  if (args.positional().size() != 1) throw Error("expected one project file");
  ToolRun run{{}, args.required("mode"), args.required("o")};
  run.scene = model::loadProject(args.positional()[0]);
  if (run.scene.creatures.empty()) throw Error("the project has no creature");
  return run;
}

}  // namespace

int orient(const Args& args) {
  args.allow({"parts", "group", "mode", "seed", "target", "reference", "normal", "point", "o"});
  auto [scene, mode, out] = startTool(args);
  const anim::Creature& creature = scene.creatures[0];
  anim::OrientationTool tool;
  tool.reference = referencePart(args, creature);
  tool.seed = seedOption(args);
  if (mode == "local") {
    tool.mode = anim::OrientationMode::Local;
  } else if (mode == "random") {
    tool.mode = anim::OrientationMode::Random;
  } else if (mode == "target") {
    if (!args.value("target")) throw Error("--mode target needs --target x,y,z");
    tool.mode = anim::OrientationMode::Target;
    tool.target = vectorOption(args, "target", anim::Vec3::Zero());
  } else if (mode == "global") {
    if (tool.reference < 0) throw Error("--mode global needs --reference NAME");
    tool.mode = anim::OrientationMode::Global;
  } else if (mode == "mirror") {
    tool.mode = anim::OrientationMode::Mirror;
    tool.normal = vectorOption(args, "normal", anim::Vec3::UnitX());
    tool.point = vectorOption(args, "point", anim::Vec3::Zero());
  } else {
    throw Error(message("--mode expects local, random, target, global or mirror, got \"", mode, "\""));
  }
  applyChanges(scene, anim::applyOrientation(creature, toolUnits(args, creature), tool), out);
  return 0;
}

int timing(const Args& args) {
  args.allow({"parts", "group", "mode", "seed", "stroke", "reference", "at", "o"});
  auto [scene, mode, out] = startTool(args);
  const anim::Creature& creature = scene.creatures[0];
  anim::TimingTool tool;
  tool.reference = referencePart(args, creature);
  tool.seed = seedOption(args);
  if (mode == "same") {
    tool.mode = anim::TimingMode::Same;
  } else if (mode == "random") {
    tool.mode = anim::TimingMode::Random;
  } else if (mode == "stroke") {
    const model::StrokeFile file = model::loadStrokeFile(args.required("stroke"));
    if (file.frame != model::StrokeFrame::World) throw Error("--stroke must be a world-frame stroke file");
    tool.mode = anim::TimingMode::Stroke;
    tool.stroke = file.stroke;
  } else if (mode == "anchor") {
    // The parts start their cycles at the reference's current time.
    if (!args.value("at")) throw Error("--mode anchor needs --at SECONDS (the reference's current time)");
    tool.mode = anim::TimingMode::Anchor;
    tool.at = args.number("at", 0.0);
  } else {
    throw Error(message("--mode expects same, random, stroke or anchor, got \"", mode, "\""));
  }
  applyChanges(scene, anim::applyTiming(creature, toolUnits(args, creature), tool), out);
  return 0;
}

int group(const Args& args) {
  args.allow({"name", "parts", "groups", "remove", "o"});
  if (args.positional().size() != 1) throw Error("expected one project file");
  anim::Scene scene = model::loadProject(args.positional()[0]);
  if (scene.creatures.empty()) throw Error("the project has no creature");
  anim::Creature& creature = scene.creatures[0];
  if (!args.value("name") && !args.value("remove")) {
    // No edit: list the groups.
    for (std::size_t g = 0; g < creature.groups.size(); ++g) {
      std::string line = creature.groups[g].name + ":";
      for (const int p : creature.groups[g].parts)
        line += " " + creature.parts[static_cast<std::size_t>(p)].name;
      for (const int sub : creature.groups[g].groups)
        line += " [" + creature.groups[static_cast<std::size_t>(sub)].name + "]";
      std::printf("%s\n", line.c_str());
    }
    return 0;
  }
  const std::string out = args.required("o");
  if (const auto name = args.value("remove")) {
    const int g = creature.findGroup(*name);
    if (g < 0) throw Error(message("unknown group '", *name, "'"));
    creature.groups = anim::withoutGroup(creature, g);
  } else {
    anim::Group group;
    group.name = *args.value("name");
    if (!args.value("parts") && !args.value("groups")) throw Error("a group needs --parts and/or --groups");
    if (const auto parts = args.value("parts")) group.parts = partList(creature, *parts);
    if (const auto groups = args.value("groups")) {
      for (const std::string& sub : commaList(*groups)) {
        const int g = creature.findGroup(sub);
        if (g < 0) throw Error(message("unknown group '", sub, "'"));
        group.groups.push_back(g);
      }
    }
    creature.groups = anim::withGroup(creature, std::move(group));
  }
  model::saveProject(scene, out);
  return 0;
}

}  // namespace polyp::cli
