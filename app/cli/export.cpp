// polyp-cli export and import: glTF (skeleton, weights and the loop) or the skinned mesh of
// frames out; a skinned glTF in.

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/message.h"
#include "polyp/model/gltf.h"
#include "polyp/model/mesh_io.h"
#include "polyp/model/project_file.h"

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

std::filesystem::path framePath(const std::filesystem::path& out, int frame) {
  char number[16];
  std::snprintf(number, sizeof number, "_%04d", frame);
  std::filesystem::path p = out;
  p.replace_filename(out.stem().string() + number + out.extension().string());
  return p;
}

model::TriangleMesh skinnedFrame(const anim::Scene& scene, double t) {
  model::TriangleMesh mesh;
  anim::CreaturePose pose;
  for (const auto& c : scene.creatures) {
    anim::evaluateCreature(c, t, pose, scene.secondary);
    std::vector<Eigen::Vector3f> v(c.skin.vertexCount());
    anim::skin(c, pose, v);
    const int base = static_cast<int>(mesh.vertices.size());
    for (const auto& p : v) mesh.vertices.push_back(p.cast<double>());
    for (const auto& t3 : c.skin.triangles) {
      mesh.triangles.push_back(
          {base + static_cast<int>(t3[0]), base + static_cast<int>(t3[1]), base + static_cast<int>(t3[2])});
    }
  }
  return mesh;
}

int exportScene(const Args& args) {
  args.allow({"o", "frames", "fps"});
  if (args.positional().size() != 1) throw Error("expected one project file");
  const std::filesystem::path out = args.required("o");
  const anim::Scene scene = model::loadProject(args.positional()[0]);
  const FrameRange frames = frameRange(args);
  const std::string ext = out.extension().string();
  if (ext == ".glb" || ext == ".gltf") {
    if (frames.range) throw Error("--frames is for mesh output; a glTF holds the whole loop");
    model::exportGltf(scene, out, {.fps = frames.fps, .clipLength = 0.0});
    const double length = model::clipLength(scene);
    std::cerr << message("exported ", out.string(), ": ", scene.jointCount(), " joints, ",
                         length > 0.0 ? message("a ", length, " s clip at ", frames.fps, " fps")
                                      : std::string("no clip (nothing moves)"),
                         "\n");
    return 0;
  }
  if (!model::isMeshFile(out)) {
    throw Error(message("cannot export '", out.string(), "': use .glb, .gltf, .obj, .ply or .stl"));
  }
  if (!frames.range) {
    model::writeMesh(skinnedFrame(scene, 0.0), out);
    return 0;
  }
  for (int f = frames.first; f <= frames.last; ++f)
    model::writeMesh(skinnedFrame(scene, f / frames.fps), framePath(out, f));
  std::cerr << message("exported frames ", frames.first, " to ", frames.last, " as ",
                       framePath(out, frames.first).string(), "…\n");
  return 0;
}

int importScene(const Args& args) {
  args.allow({"o"});
  if (args.positional().size() != 1) throw Error("expected one glTF file (.glb or .gltf)");
  std::vector<std::string> notes;
  const anim::Scene scene = model::importGltf(args.positional()[0], &notes);
  model::saveProject(scene, args.required("o"));
  for (const auto& n : notes) std::cerr << n << "\n";
  return 0;
}

}  // namespace polyp::cli
