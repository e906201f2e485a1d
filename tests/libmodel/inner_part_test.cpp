// Inner parts (issue 19): a part inside its parent (a nucleus) is carried by the parent's skin
// deformation, so it stays inside the parent's surface however the parent bends; carried by one
// attachment joint instead, the same part pokes out.

#include <gtest/gtest.h>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/model/rig/skeleton.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/swimmers.h"
#include "polyp/model/shape/tube.h"

using namespace polyp;
using anim::Vec3;

namespace {

/// A slim demo body (75 tall, radius 8) with a nucleus: a 6-joint chain from y = 20 to y = 55 on
/// its axis, hung on the body joint nearest its root, a tube of radius 2 round it.
anim::Creature bodyWithNucleus(anim::PartKind kind) {
  anim::Creature c = model::buildAnemone({.tentacles = 0, .bodyRadius = 8.0});
  anim::Part nucleus;
  nucleus.name = "nucleus";
  nucleus.parent = 0;
  nucleus.kind = kind;
  nucleus.restFrame.translation = Vec3(0, 20, 0);
  nucleus.restJoints = model::straightChain(6, 35.0);
  nucleus.attachment.parentJoint = 5;  // y = 18.75
  nucleus.attachment.offset = c.restJointFrame(0, 5).inverse() * nucleus.restFrame;
  c.parts.push_back(nucleus);
  model::appendTube(c, 1, {16, 10, [](double) { return 2.0; }, 0.0});
  return c;
}

/// A sweep of the body's top far to the side and back, in 1 s.
anim::Stroke sweep() {
  anim::Stroke s;
  for (int k = 0; k <= 40; ++k) {
    const double f = std::sin(M_PI * k / 40.0);
    s.samples.push_back({k / 40.0, Vec3(70 * f, 75 - 40 * f, 10 * f)});
  }
  return s;
}

/// The body's skinned surface at the pose (the triangles of its own vertices: a capped tube).
model::TriangleMesh bodySurface(const anim::Creature& c, const anim::CreaturePose& pose) {
  std::vector<Eigen::Vector3f> skinned(c.skin.vertexCount());
  anim::skin(c, pose, skinned);
  model::TriangleMesh m;
  for (const auto& v : skinned) m.vertices.push_back(v.cast<double>());
  for (const auto& t : c.skin.triangles) {
    if (c.skin.vertexPart[t[0]] == 0 && c.skin.vertexPart[t[1]] == 0 && c.skin.vertexPart[t[2]] == 0)
      m.triangles.push_back({static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2])});
  }
  return m;
}

/// How many of the nucleus's joints lie outside the body, over 11 times of the sweep.
int jointsOutside(anim::PartKind kind) {
  anim::Creature c = bodyWithNucleus(kind);
  setOwnMotion(c.parts[0], anim::makeMotion(c.parts[0], 20, sweep(), {}, 0.0));
  const auto offsets = c.jointOffsets();
  int outside = 0;
  anim::CreaturePose pose;
  for (int k = 0; k <= 10; ++k) {
    anim::evaluateCreature(c, k / 10.0, pose);
    const model::SurfaceQueries body(bodySurface(c, pose));
    for (int j = 0; j < c.parts[1].jointCount(); ++j)
      if (!body.inside(pose.positions[static_cast<std::size_t>(offsets[1] + j)])) ++outside;
  }
  return outside;
}

}  // namespace

TEST(InnerPart, StaysInsideItsParentHoweverItBends) {
  EXPECT_EQ(jointsOutside(anim::PartKind::Inner), 0);
  // Carried rigidly by its attachment joint, the same nucleus leaves the bent body.
  EXPECT_GT(jointsOutside(anim::PartKind::Outer), 3);
}

TEST(InnerPart, AtRestItIsWhereItWasBuilt) {
  const anim::Creature c = bodyWithNucleus(anim::PartKind::Inner);
  anim::CreaturePose pose;
  anim::evaluateCreature(c, 0.3, pose);
  const auto offsets = c.jointOffsets();
  for (int j = 0; j < 6; ++j) {
    EXPECT_LT((pose.positions[static_cast<std::size_t>(offsets[1] + j)] - c.restJointFrame(1, j).translation)
                  .norm(),
              1e-9);
    EXPECT_LT(pose.rotations[static_cast<std::size_t>(offsets[1] + j)].angularDistance(
                  c.parts[1].restFrame.rotation),
              1e-9);
  }
}

// The euglena demo: its nucleus and eyespot stay inside the body as it swims, sways and trails,
// over the whole loop; the loop is seamless.
TEST(InnerPart, TheEuglenasNucleusAndEyespotStayInsideAsItSwims) {
  const anim::Scene scene = model::buildEuglena();
  const anim::Creature& c = scene.creatures.at(0);
  ASSERT_EQ(c.parts.size(), 4u);
  EXPECT_EQ(c.parts[2].kind, anim::PartKind::Inner);
  EXPECT_EQ(c.parts[3].kind, anim::PartKind::Inner);
  ASSERT_TRUE((travelOf(c.parts[0]) != nullptr));
  ASSERT_TRUE((waveOf(c.parts[1]) != nullptr));
  const auto offsets = c.jointOffsets();
  anim::Vec3 start = anim::Vec3::Zero();
  double travelled = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double t = scene.loopLength * k / 40.0;
    const anim::ScenePose pose = anim::evaluate(scene, t);
    const anim::CreaturePose& p = pose.creatures[0];
    const model::SurfaceQueries body(bodySurface(c, p));
    for (const std::size_t part : {2u, 3u})
      for (int j = 0; j < c.parts[part].jointCount(); ++j)
        EXPECT_TRUE(body.inside(p.positions[static_cast<std::size_t>(offsets[part] + j)]))
            << c.parts[part].name << " joint " << j << " at t = " << t;
    if (k == 0) start = p.positions[0];
    travelled = std::max(travelled, (p.positions[0] - start).norm());
    const anim::ScenePose later = anim::evaluate(scene, t + scene.loopLength);
    for (std::size_t j = 0; j < p.positions.size(); ++j)
      EXPECT_LT((later.creatures[0].positions[j] - p.positions[j]).norm(), 1e-6) << j;
  }
  EXPECT_GT(travelled, 40.0);  // round a loop 80 wide and 30 deep, starting at its bottom
}
