#include "polyp/model/scenes/anemone.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "polyp/anim/message.h"
#include "polyp/model/shape/tube.h"

namespace polyp::model {

using anim::Quat;
using anim::Vec3;

namespace {

struct Ring {
  double radius;
  int count;
};

/// Concentric rings on the top disc, outermost first, counts proportional to circumference.
std::vector<Ring> layoutRings(int tentacles, double discRadius) {
  const int rings = std::max(1, static_cast<int>(std::lround(std::sqrt(tentacles / 8.0))));
  std::vector<Ring> layout;
  double circumference = 0.0;
  for (int k = 0; k < rings; ++k) {
    layout.push_back({discRadius * (1.0 - static_cast<double>(k) / rings), 0});
    circumference += layout.back().radius;
  }
  int placed = 0;
  for (auto& ring : layout) {
    ring.count = static_cast<int>(std::floor(tentacles * ring.radius / circumference));
    placed += ring.count;
  }
  for (int k = 0; placed < tentacles; k = (k + 1) % rings, ++placed) ++layout[k].count;
  return layout;
}

}  // namespace

anim::Creature buildAnemone(const AnemoneOptions& o) {
  if (o.tentacles < 0 || o.tentacles > 100000) {
    throw anim::Error(anim::message("tentacle count ", o.tentacles, " is out of range 0..100000"));
  }
  if (o.joints < 2 || o.joints > 1000) {
    throw anim::Error(anim::message("joints per chain ", o.joints, " is out of range 2..1000"));
  }
  if (!(o.bodyHeight > 0 && o.bodyRadius > 0 && o.tentacleLength > 0 && o.tentacleRadius > 0) ||
      o.around < 3 || o.along < 1) {
    throw anim::Error("anemone sizes and segment counts must be positive");
  }

  anim::Creature creature;
  creature.name = "anemone";
  anim::Part body;
  body.name = "body";
  body.restJoints = straightChain(o.joints, o.bodyHeight);
  creature.parts.push_back(body);

  const double disc = 0.85 * o.bodyRadius;
  const std::vector<Ring> rings = layoutRings(o.tentacles, disc);
  // Crowded tops get thinner tentacles: at most 40% of the gap to the nearest neighbour.
  double spacing = disc / static_cast<double>(rings.size());
  for (const auto& ring : rings) {
    if (ring.count > 1) spacing = std::min(spacing, 2.0 * M_PI * ring.radius / ring.count);
  }
  const double tentacleRadius = std::min(o.tentacleRadius, 0.4 * spacing);

  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  const anim::RigidTransform top = creature.restJointFrame(0, o.joints - 1);
  int index = 0;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const Ring& ring = rings[k];
    const double tiltBase = (15.0 + 45.0 * ring.radius / disc) * M_PI / 180.0;
    const double phase = 0.5 * static_cast<double>(k);  // rings interleave
    for (int i = 0; i < ring.count; ++i, ++index) {
      const double phi = phase + 2.0 * M_PI * (i + 0.2 * jitter(rng)) / ring.count;
      const double tilt = tiltBase + 5.0 * M_PI / 180.0 * jitter(rng);
      const Vec3 radial(std::cos(phi), 0.0, std::sin(phi));
      const Vec3 direction = std::cos(tilt) * Vec3::UnitY() + std::sin(tilt) * radial;

      anim::Part tentacle;
      tentacle.name = anim::message("tentacle_", index);
      tentacle.parent = 0;
      tentacle.restFrame.translation = Vec3(0.0, o.bodyHeight, 0.0) + ring.radius * radial;
      tentacle.restFrame.rotation = Quat::FromTwoVectors(Vec3::UnitY(), direction);
      tentacle.restJoints = straightChain(o.joints, o.tentacleLength);
      tentacle.attachment.parentJoint = o.joints - 1;
      tentacle.attachment.offset = top.inverse() * tentacle.restFrame;
      creature.parts.push_back(std::move(tentacle));
    }
  }

  appendTube(creature, 0, {o.around, o.along, [r = o.bodyRadius](double) { return r; }, 0.0});
  for (int i = 1; i < static_cast<int>(creature.parts.size()); ++i) {
    const auto taper = [r = tentacleRadius](double s) { return r * (1.0 - 0.8 * s); };
    appendTube(creature, i, {o.around, o.along, taper, tentacleRadius});
  }
  return creature;
}

}  // namespace polyp::model
