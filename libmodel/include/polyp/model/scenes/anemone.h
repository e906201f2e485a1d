#pragma once
/// The procedural demo anemone: a body and N tentacles, each a capped tube on a linear chain.

#include "polyp/anim/creature.h"

namespace polyp::model {

/// Defaults follow the report's prototype (tubes of 32 × 20 segments, 21 joints per chain,
/// body 75 units tall, tentacles about 0.4 of its height), so benchmarks compare like with like.
struct AnemoneOptions {
  int tentacles = 8;
  int joints = 21;    ///< per chain, body included
  unsigned seed = 1;  ///< placement jitter (angles, tilts)
  double bodyHeight = 75.0;
  double bodyRadius = 20.0;
  double tentacleLength = 30.0;  ///< 0.4 of the body height
  double tentacleRadius = 3.0;   ///< at the base; shrunk when many tentacles crowd the top
  int around = 32;
  int along = 20;
};

/// Body (part 0, "body", upright along +y from the origin) and tentacles "tentacle_0"… attached
/// to the body's top joint in concentric rings, leaning outward. Throws Error on bad options.
anim::Creature buildAnemone(const AnemoneOptions& options = {});

}  // namespace polyp::model
