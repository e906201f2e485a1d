#pragma once
/// The procedural demo coral: three levels (body → branches → polyps), for hierarchy tests.

#include "polyp/anim/creature.h"

namespace polyp::model {

struct CoralOptions {
  int branches = 6;  ///< on the body, in a spiral over its upper half
  int polyps = 4;    ///< on each branch, over its outer half
  unsigned seed = 1;
  int around = 16;  ///< tube segments around (the coral has many small parts)
  int along = 10;
};

/// "body" (21 joints, upright), "branch_i" (11 joints) attached along it, "polyp_i_j" (6 joints)
/// attached along each branch. Throws Error on bad options.
anim::Creature buildCoral(const CoralOptions& options = {});

}  // namespace polyp::model
