#pragma once
/// Capped tubes skinned to a straight chain: the building block of the procedural creatures.

#include <functional>

#include "polyp/anim/creature.h"

namespace polyp::model {

struct TubeShape {
  int around = 32;  ///< segments around
  int along = 20;   ///< segments along
  /// Radius at fraction s ∈ [0, 1] of the chain length.
  std::function<double(double)> radius = [](double) { return 1.0; };
  /// Length the tube starts before the root (buried in the parent, hides the junction).
  double rootExtension = 0.0;
};

/// Appends to `creature.skin` a capped tube around part `partIndex`, whose rest joints must lie on
/// its frame's +y axis at equal spacing. Weights blend the two nearest bones (hat functions
/// centred on bone midpoints), so each tube bends smoothly with its own chain only.
void appendTube(anim::Creature& creature, int partIndex, const TubeShape& shape);

/// `count` joints from the origin along +y, equally spaced over `length`.
std::vector<anim::Vec3> straightChain(int count, double length);

}  // namespace polyp::model
