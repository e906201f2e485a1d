#pragma once
// A test creature: one straight chain of unit bones along +y.

#include <string>

#include "polyp/anim/creature.h"

namespace polyp_anim_test {

/// A straight chain of `bones` unit bones along +y from the origin, alone in its creature.
inline polyp::anim::Creature straightChain(const std::string& name, int bones = 20) {
  polyp::anim::Creature c;
  c.name = name;
  polyp::anim::Part p;
  p.name = name;
  for (int k = 0; k <= bones; ++k) p.restJoints.push_back(polyp::anim::Vec3(0, k, 0));
  c.parts.push_back(p);
  return c;
}

}  // namespace polyp_anim_test
