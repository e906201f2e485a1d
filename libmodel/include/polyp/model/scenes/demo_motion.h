#pragma once
/// Motions for the demo scenes, so that a fresh start, the render test and the export examples
/// have something that moves: the root swings side to side, its first detail circles.
#include "polyp/anim/scene.h"

namespace polyp::model {

/// Gives every creature's root a side-to-side swing (2 s back and forth) and its first detail a
/// circle (1.5 s), sets a 6 s scene loop and refreshes what derives from them.
void addDemoMotions(anim::Scene& scene);

}  // namespace polyp::model
