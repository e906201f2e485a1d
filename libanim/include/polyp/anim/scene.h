#pragma once
/// The scene: creatures and the scene clock.

#include <vector>

#include "polyp/anim/creature.h"
#include "polyp/anim/painting.h"

namespace polyp::anim {

struct Scene {
  std::vector<Creature> creatures;
  double loopLength = 0.0;  ///< seconds; 0 = no scene-wide loop yet
  SceneSecondary secondary;
  /// The strokes painted in Model mode, in order (the shape is derived from them).
  std::vector<PaintStroke> painting;

  int partCount() const;
  int jointCount() const;
  std::size_t vertexCount() const;
};

}  // namespace polyp::anim
