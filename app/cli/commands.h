#pragma once
// polyp-cli commands: each reads its arguments, does the work through the libraries, and
// returns the exit code. Errors are thrown as anim::Error and reported by main.

#include <filesystem>

#include "args.h"
#include "polyp/anim/types.h"

namespace polyp::cli {

int demo(const Args& args);
int replay(const Args& args);
int info(const Args& args);
int stroke(const Args& args);
int pose(const Args& args);
int bench(const Args& args);
int collisions(const Args& args);
int set(const Args& args);
int sync(const Args& args);
int wave(const Args& args);
int loop(const Args& args);
int paste(const Args& args);
int orient(const Args& args);
int timing(const Args& args);
int group(const Args& args);
int rig(const Args& args);
int model(const Args& args);
int repaint(const Args& args);
int exportScene(const Args& args);
int importScene(const Args& args);

/// Frames for mesh and image output: --frames A:B at --fps (default 30); none: frame 0 alone.
struct FrameRange {
  int first = 0, last = 0;
  bool range = false;
  double fps = 30.0;
};
FrameRange frameRange(const Args& args);
/// --NAME x,y,z, or `fallback` when absent.
anim::Vec3 vectorOption(const Args& args, const std::string& name, const anim::Vec3& fallback);
int plugins(const Args& args);
int render(const Args& args);

}  // namespace polyp::cli
