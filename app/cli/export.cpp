// polyp-cli export, import and plugins: files go in and out through the plugins (the built-in
// glTF and mesh-file ones, or any found in a plugin folder), chosen by the file's extension.

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "polyp/anim/message.h"
#include "polyp/anim/sync.h"
#include "polyp/model/io/gltf.h"
#include "polyp/model/io/project_file.h"
#include "polyp/plugin/contained_read.h"
#include "polyp/plugin/registry.h"

namespace polyp::cli {

using anim::Error;
using anim::message;

FrameRange frameRange(const Args& args) {
  FrameRange r;
  r.fps = args.number("fps", 30.0);
  if (!(r.fps > 0.0 && r.fps <= 1000.0)) throw Error("--fps must be between 0 and 1000");
  const auto text = args.value("frames");
  if (!text) return r;
  int a = 0, b = 0;
  char extra = 0;
  if (std::sscanf(text->c_str(), "%d:%d%c", &a, &b, &extra) != 2 || a < 0 || b < a || b - a > 100000) {
    throw Error(message("--frames takes A:B with 0 <= A <= B (got '", *text, "')"));
  }
  r.first = a;
  r.last = b;
  r.range = true;
  return r;
}

int exportScene(const Args& args) {
  args.allow({"o", "frames", "fps", "tolerance"});
  if (args.positional().size() != 1) throw Error("expected one project file");
  const std::filesystem::path out = args.required("o");
  const plugin::Exporter& exporter = plugin::exporterFor(out);
  const anim::Scene scene = model::loadProject(args.positional()[0]);
  const FrameRange frames = frameRange(args);
  const double tolerance = args.number("tolerance", 0.0);
  if (!(tolerance >= 0.0 && tolerance <= 0.1))
    throw Error("--tolerance takes a fraction of the creature's size from 0 to 0.1 (e.g. 0.001)");
  exporter.write(scene, out,
                 {.fps = frames.fps,
                  .frameRange = frames.range,
                  .first = frames.first,
                  .last = frames.last,
                  .tolerance = tolerance});
  const double length = anim::sceneLength(scene);
  std::cerr << message(
      "exported ", out.string(), " (", exporter.description(), "): ", scene.jointCount(), " joints; ",
      frames.range   ? message("frames ", frames.first, " to ", frames.last, " at ", frames.fps, " fps")
      : length > 0.0 ? message("the ", length, " s loop at ", frames.fps, " fps")
                     : std::string("nothing moves"),
      "\n");
  return 0;
}

int importScene(const Args& args) {
  args.allow({"o", "max-memory", "max-seconds"});
  if (args.positional().size() != 1) throw Error("expected one file to import");
  const std::filesystem::path in = args.positional()[0];
  const plugin::ReadLimits limits{.memoryGB = args.number("max-memory", plugin::ReadLimits{}.memoryGB),
                                  .seconds = args.number("max-seconds", plugin::ReadLimits{}.seconds)};
  if (!(limits.memoryGB > 0.0 && limits.memoryGB <= 1024.0))
    throw Error("--max-memory takes gigabytes from 0 to 1024 (e.g. 4)");
  if (!(limits.seconds > 0.0 && limits.seconds <= 86400.0))
    throw Error("--max-seconds takes seconds from 0 to 86400 (e.g. 60)");
  std::vector<std::string> notes;
  const anim::Scene scene = plugin::readScene(in, notes, {}, limits);
  model::saveProject(scene, args.required("o"));
  for (const auto& n : notes) std::cerr << n << "\n";
  return 0;
}

int plugins(const Args& args) {
  args.allow({"load"});
  plugin::Registry& registry = plugin::Registry::instance();
  if (const auto extra = args.value("load")) registry.loadFolder(*extra);
  for (const auto& p : registry.plugins()) {
    std::string capabilities;
    for (const auto& c : p.capabilities) capabilities.append(capabilities.empty() ? "" : ", ").append(c);
    std::cout << (p.loaded ? "loaded   " : "REFUSED  ") << p.name << " [" << capabilities << "] " << p.file;
    if (!p.loaded) std::cout << ": " << p.error;
    std::cout << "\n";
  }
  std::cout << "plugin folders:";
  for (const auto& f : plugin::Registry::defaultFolders()) std::cout << " " << f.string();
  std::cout << "\n";
  return 0;
}

}  // namespace polyp::cli
