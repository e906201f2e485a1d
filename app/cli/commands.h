#pragma once
// polyp-cli commands: each reads its arguments, does the work through the libraries, and
// returns the exit code. Errors are thrown as anim::Error and reported by main.

#include "args.h"

namespace polyp::cli {

int demo(const Args& args);
int info(const Args& args);
int stroke(const Args& args);
int pose(const Args& args);
int bench(const Args& args);
int set(const Args& args);
int sync(const Args& args);
int loop(const Args& args);
int paste(const Args& args);
int orient(const Args& args);
int timing(const Args& args);
int group(const Args& args);
int rig(const Args& args);
int model(const Args& args);

}  // namespace polyp::cli
