// polyp-cli render: frames of a project rendered offscreen (PNG), or a video through ffmpeg.

#include <cstdio>
#include <iostream>

#include "commands.h"
#include "offscreen.h"
#include "polyp/anim/message.h"
#include "polyp/model/io/project_file.h"

namespace polyp::cli {

using anim::Error;
using anim::message;

int render(const Args& args) {
  args.allow({"o", "frames", "fps", "size", "view"});
  if (args.positional().size() != 1) throw Error("expected one project file");
  const std::filesystem::path out = args.required("o");
  const anim::Scene scene = model::loadProject(args.positional()[0]);
  const FrameRange frames = frameRange(args);
  app::RenderOptions options;
  options.fps = frames.fps;
  options.frameRange = frames.range;
  options.first = frames.first;
  options.last = frames.last;
  if (const auto size = args.value("size")) {
    char extra = 0;
    if (std::sscanf(size->c_str(), "%dx%d%c", &options.width, &options.height, &extra) != 2)
      throw Error(message("--size takes WxH, e.g. 640x480 (got '", *size, "')"));
  }
  if (const auto view = args.value("view")) {
    anim::Vec3 v;
    char extra = 0;
    if (std::sscanf(view->c_str(), "%lf,%lf,%lf%c", &v.x(), &v.y(), &v.z(), &extra) != 3 || v.norm() == 0.0)
      throw Error(message("--view takes a direction x,y,z (got '", *view, "')"));
    options.view = v;
  }
  const std::size_t rendered = app::renderTo(scene, out, options);
  if (app::isVideo(out)) {
    std::cerr << message("rendered ", rendered, " frames into ", out.string(), "\n");
  } else {
    std::cerr << message("rendered ", rendered, " frames (", options.width, "×", options.height, ") into ",
                         out.string(), "\n");
  }
  return 0;
}

}  // namespace polyp::cli
