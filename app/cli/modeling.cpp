// polyp-cli model and rig: painted regions in, meshes out; meshes in, rigged creatures out.

#include <chrono>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "polyp/anim/message.h"
#include "polyp/model/io/mesh_io.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/io/regions_file.h"
#include "polyp/model/rig/repaint.h"
#include "polyp/model/rig/rig_pieces.h"
#include "polyp/model/rig/stroke_rig.h"
#include "polyp/model/shape/mesh_repair.h"

namespace polyp::cli {

using anim::Error;
using anim::message;

int model(const Args& args) {
  args.allow({"o"});
  if (args.positional().size() != 1) throw Error("expected one regions file (JSON)");
  const std::string out = args.required("o");
  auto strokes = model::loadRegionsFile(args.positional()[0]);
  model::numberStrokes(strokes);
  const auto start = std::chrono::steady_clock::now();
  const model::TriangleMesh mesh = model::paintedShape(strokes);
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::cerr << message("modelled ", strokes.size(), " strokes: ", mesh.vertices.size(), " vertices, ",
                       mesh.triangles.size(), " faces in ", seconds(), " s\n");
  if (!std::filesystem::path(out).extension().string().ends_with(".polyp")) {
    model::writeMesh(mesh, out);
    return 0;
  }
  // A project: the shape rigged from its strokes, one part per stroke, the strokes kept.
  model::RigReport report;
  anim::Scene scene;
  scene.painting = strokes;
  scene.creatures.push_back(
      model::rigPainted(strokes, mesh, std::filesystem::path(out).stem().string(), {}, &report));
  for (const auto& line : report.notes) std::cerr << "rig: " << line << "\n";
  model::saveProject(scene, out);
  std::cerr << message("rigged in ", seconds(), " s: ", scene.creatures[0].parts.size(), " parts\n");
  return 0;
}

namespace {

/// Stroke ids from "3,5".
std::vector<int> strokeIds(const std::string& list) {
  std::vector<int> ids;
  for (const std::string& item : commaList(list)) {
    char* end = nullptr;
    const long id = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || id < 0 || id > (1 << 30))
      throw Error("expected stroke ids like 3,5, not '" + list + "'");
    ids.push_back(static_cast<int>(id));
  }
  return ids;
}

/// The strokes of a regions file, placed against what is painted already (on_surface), with new ids.
std::vector<model::PaintStroke> addedStrokes(const std::vector<model::PaintStroke>& painting,
                                             const std::string& file) {
  std::vector<model::PaintStroke> added = model::loadRegionsFile(file, painting);
  std::vector<model::PaintStroke> all = painting;
  for (auto& s : added) s.id = -1;
  all.insert(all.end(), added.begin(), added.end());
  model::numberStrokes(all);
  return all;
}

}  // namespace

int repaint(const Args& args) {
  args.allow({"o", "remove", "add", "replace", "with"});
  if (args.positional().size() != 1) throw Error("expected one project (.polyp)");
  anim::Scene scene = model::loadProject(args.positional()[0]);
  const std::string out = args.required("o");
  if (scene.painting.empty()) throw Error("the project has no painted strokes to edit");
  if (scene.creatures.empty() ||
      std::none_of(scene.creatures[0].parts.begin(), scene.creatures[0].parts.end(),
                   [](const anim::Part& p) { return p.paintStroke >= 0; }))
    throw Error("the project's creature was not rigged from its strokes: rig it with polyp-cli model first");
  std::vector<model::PaintStroke> painting = scene.painting;
  if (const auto ids = args.value("remove")) painting = model::withoutStrokes(painting, strokeIds(*ids));
  if (const auto replace = args.value("replace")) {
    const std::vector<int> ids = strokeIds(*replace);
    if (ids.size() != 1) throw Error("--replace takes one stroke id");
    const auto at = std::find_if(painting.begin(), painting.end(),
                                 [&](const model::PaintStroke& s) { return s.id == ids[0]; });
    if (at == painting.end()) throw Error(message("no painted stroke has id ", ids[0]));
    const std::vector<model::PaintStroke> before(painting.begin(), at);  // what it was painted on
    std::vector<model::PaintStroke> with = model::loadRegionsFile(args.required("with"), before);
    if (with.size() != 1) throw Error("--with takes a regions file of one stroke");
    with[0].id = ids[0];
    *at = with[0];
  }
  if (const auto file = args.value("add")) painting = addedStrokes(painting, *file);
  const model::TriangleMesh mesh = model::paintedShape(painting);
  model::RigReport report;
  scene.creatures[0] = model::repaintCreature(scene.creatures[0], painting, mesh, &report);
  scene.painting = painting;
  for (const auto& line : report.notes) std::cerr << "rig: " << line << "\n";
  model::saveProject(scene, out);
  std::cerr << message("repainted: ", painting.size(), " strokes, ", scene.creatures[0].parts.size(),
                       " parts\n");
  return 0;
}

int rig(const Args& args) {
  args.allow({"o", "progress", "name", "max-hole"});
  if (args.positional().size() != 1) throw Error("expected one mesh file (OBJ, OFF, PLY or STL)");
  const std::string input = args.positional()[0];
  const std::string out = args.required("o");
  const bool verbose = args.flag("progress");
  const auto start = std::chrono::steady_clock::now();
  model::RepairOptions repairOptions;
  repairOptions.maxHoleEdges =
      static_cast<int>(args.integer("max-hole", repairOptions.maxHoleEdges, 0, 1000000));
  double shown = -1.0;
  const model::Progress progress = [&](double fraction, const char* stage) {
    if (verbose && fraction >= shown + 0.05) {
      std::cerr << "progress: " << static_cast<int>(fraction * 100) << "% " << stage << "\n";
      shown = fraction;
    }
    return true;
  };
  const std::string name = args.value("name").value_or(std::filesystem::path(input).stem().string());
  anim::Scene scene;  // one creature per separate piece of the mesh
  std::vector<std::string> notes;
  try {
    scene.creatures = model::rigPieces(model::readMesh(input), name, notes, repairOptions, {}, progress);
  } catch (const Error& e) {
    for (const auto& line : notes) std::cerr << line << "\n";
    const std::string what = e.what();
    throw Error(what.rfind(input, 0) == 0 ? what : input + ": " + what);
  }
  for (const auto& line : notes) std::cerr << line << "\n";
  model::saveProject(scene, out);
  if (verbose) {
    std::cerr << message("rigged ", scene.creatures.size(), " creature(s) in ",
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                         " s\n");
  }
  return 0;
}

}  // namespace polyp::cli
