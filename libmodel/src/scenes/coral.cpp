#include "polyp/model/scenes/coral.h"

#include <cmath>
#include <random>

#include "polyp/anim/message.h"
#include "polyp/model/shape/tube.h"

namespace polyp::model {

using anim::Quat;
using anim::Vec3;

namespace {

constexpr double kBodyHeight = 60.0, kBodyRadius = 6.0;
constexpr double kBranchLength = 30.0, kBranchRadius = 2.5;
constexpr double kPolypLength = 8.0, kPolypRadius = 1.0;

/// Adds a child part on `parent`'s joint `joint`, leaning `tilt` off the parent's axis toward
/// `azimuth` (radians about that axis), its root pushed out to the parent's surface.
int attach(anim::Creature& c, int parent, int joint, double tilt, double azimuth, double surface,
           double length, int joints, std::string name) {
  const anim::RigidTransform at = c.restJointFrame(parent, joint);
  const Vec3 side = at.rotation * Vec3(std::cos(azimuth), 0.0, std::sin(azimuth));
  const Vec3 axis = at.rotation * Vec3::UnitY();
  const Vec3 direction = std::cos(tilt) * axis + std::sin(tilt) * side;
  anim::Part part;
  part.name = std::move(name);
  part.parent = parent;
  part.restFrame.translation = at.translation + surface * 0.8 * side;
  part.restFrame.rotation = Quat::FromTwoVectors(Vec3::UnitY(), direction);
  part.restJoints = straightChain(joints, length);
  part.attachment = {joint, at.inverse() * part.restFrame};
  c.parts.push_back(std::move(part));
  return static_cast<int>(c.parts.size()) - 1;
}

}  // namespace

anim::Creature buildCoral(const CoralOptions& o) {
  if (o.branches < 0 || o.branches > 10000 || o.polyps < 0 || o.polyps > 1000) {
    throw anim::Error(anim::message("coral needs 0..10000 branches and 0..1000 polyps per branch, got ",
                                    o.branches, " and ", o.polyps));
  }
  if (o.around < 3 || o.along < 1) throw anim::Error("coral tube segment counts must be positive");
  anim::Creature c;
  c.name = "coral";
  anim::Part body;
  body.name = "body";
  body.restJoints = straightChain(21, kBodyHeight);
  c.parts.push_back(body);

  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int b = 0; b < o.branches; ++b) {
    const double f = o.branches > 1 ? static_cast<double>(b) / (o.branches - 1) : 1.0;
    const int joint = 10 + static_cast<int>(std::lround(10.0 * f));
    const int branch =
        attach(c, 0, joint, (55.0 + 8.0 * jitter(rng)) * M_PI / 180.0, b * golden + 0.1 * jitter(rng),
               kBodyRadius, kBranchLength, 11, anim::message("branch_", b));
    for (int p = 0; p < o.polyps; ++p) {
      const double g = o.polyps > 1 ? static_cast<double>(p) / (o.polyps - 1) : 1.0;
      attach(c, branch, 5 + static_cast<int>(std::lround(5.0 * g)),
             (60.0 + 10.0 * jitter(rng)) * M_PI / 180.0,
             p * 2.0 * M_PI / std::max(1, o.polyps) + 0.3 * jitter(rng), kBranchRadius, kPolypLength, 6,
             anim::message("polyp_", b, "_", p));
    }
  }
  // Branches and polyps come depth-first after their parent; parents are always listed first.
  for (int i = 0; i < static_cast<int>(c.parts.size()); ++i) {
    const double radius = i == 0 ? kBodyRadius : (c.parts[i].parent == 0 ? kBranchRadius : kPolypRadius);
    const double taper = i == 0 ? 0.3 : 0.6;
    appendTube(
        c, i,
        {o.around, o.along, [=](double s) { return radius * (1.0 - taper * s); }, i == 0 ? 0.0 : radius});
  }
  return c;
}

}  // namespace polyp::model
