#pragma once
/// The scene: creatures and the scene clock.

#include <vector>

#include "polyp/anim/creature.h"

namespace polyp::anim {

struct Scene {
  std::vector<Creature> creatures;
  double loopLength = 0.0;  ///< seconds; 0 = no scene-wide loop yet
  SceneSecondary secondary;

  int partCount() const;
  int jointCount() const;
  std::size_t vertexCount() const;
};

}  // namespace polyp::anim
