// Automatic rigging (issue 6) on the CGAL sample meshes and on procedural shapes of known
// structure: the parts, their hierarchy, their chains inside the mesh, the skin weights.

#include "polyp/model/rig/rig.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <set>

#include "polyp/anim/bend.h"
#include "polyp/model/io/mesh_io.h"
#include "polyp/model/io/regions_file.h"
#include "polyp/model/rig/skeleton.h"
#include "polyp/model/shape/mesh_repair.h"
#include "polyp/model/shape/paint.h"

using namespace polyp;

namespace {
model::TriangleMesh sample(const std::string& name) {
  return model::repairMesh(model::readMesh(std::string(POLYP_TEST_DATA) + "/meshes/" + name));
}

void expectValidRig(const anim::Creature& c, const model::TriangleMesh& mesh) {
  ASSERT_NO_THROW(c.validate());
  const model::SurfaceQueries surface(mesh);
  // Chains inside the mesh: every part's root, and all but a few joints (where a skeleton loop
  // was cut across a thin contact, such as a tusk touching the trunk, its end may graze the
  // surface).
  int joints = 0, outside = 0;
  for (const auto& part : c.parts) {
    EXPECT_TRUE(surface.inside(part.restFrame * part.restJoints.front())) << part.name;
    for (const auto& j : part.restJoints) {
      ++joints;
      outside += !surface.inside(part.restFrame * j);
    }
  }
  EXPECT_LE(outside, joints / 20) << outside << " of " << joints << " joints outside";
  for (std::size_t v = 0; v < c.skin.vertexCount(); ++v) {
    float sum = 0.0f;
    for (const float w : c.skin.weights[v]) {
      EXPECT_GE(w, 0.0f);
      sum += w;
    }
    EXPECT_NEAR(sum, 1.0f, 1e-6f);
  }
  // Every part has vertices of its own (issue 17: the skeleton path made empty ones).
  std::vector<int> vertices(c.parts.size(), 0);
  for (const int p : c.skin.vertexPart) ++vertices[static_cast<std::size_t>(p)];
  for (std::size_t p = 0; p < c.parts.size(); ++p)
    EXPECT_GT(vertices[p], 0) << c.parts[p].name << " has no vertex";
}

void print(const anim::Creature& c, const model::RigReport& report) {
  for (const auto& line : report.notes) std::cout << "  " << line << "\n";
  for (const auto& p : c.parts) {
    std::cout << "  " << p.name << " parent=" << p.parent << " joints=" << p.jointCount()
              << " length=" << p.chainLength() << " root=" << (p.restFrame * p.restJoints.front()).transpose()
              << " tip=" << (p.restFrame * p.restJoints.back()).transpose() << "\n";
  }
}

/// issue 14: a straight stroke from the tip of every rigged chain (curved, as the rigger makes
/// them) bends it so the tip lands on the root→target ray, at every point of the stroke.
void expectBendingLandsOnEveryPart(const anim::Creature& c) {
  for (const auto& part : c.parts) {
    if (part.jointCount() < 3) continue;
    const int tip = part.jointCount() - 1;
    const anim::Vec3 reach = part.restJoints.back() - part.restJoints.front();
    double worst = 0.0;
    for (const anim::Vec3& side :
         {reach.unitOrthogonal(), reach.cross(reach.unitOrthogonal()).normalized()}) {
      for (int k = 1; k <= 20; ++k) {
        const anim::Vec3 target = part.restJoints.back() + (0.06 * k * reach.norm()) * side;
        std::vector<anim::Vec3> joints(part.restJoints.size());
        std::vector<anim::Quat> rotations(part.restJoints.size());
        anim::bendChain(part.restJoints, tip, target, joints, rotations);
        const anim::Vec3 a = joints.back() - joints.front(), b = target - joints.front();
        worst = std::max(worst, std::atan2(a.cross(b).norm(), a.dot(b)));
      }
    }
    EXPECT_LT(worst * 180.0 / M_PI, 1e-6) << part.name << " of " << c.name;
  }
}
}  // namespace

/// The part of the mesh vertex nearest to a point.
int partAt(const anim::Creature& c, const anim::Vec3& p) {
  std::size_t best = 0;
  for (std::size_t v = 1; v < c.skin.vertexCount(); ++v) {
    if ((c.skin.restVertices[v].cast<double>() - p).norm() <
        (c.skin.restVertices[best].cast<double>() - p).norm())
      best = v;
  }
  return c.skin.vertexPart[best];
}

TEST(Rig, CactusIsATrunkWithTwoArms) {
  const auto mesh = sample("cactus.off");
  model::RigReport report;
  const anim::Creature c = model::rigMesh(mesh, "cactus", {}, &report);
  expectBendingLandsOnEveryPart(c);
  print(c, report);
  expectValidRig(c, mesh);
  // A trunk with two arms: the base (y −0.73) in the root; the two arm tips (x ≈ ±0.34,
  // y 0.36) in limbs, one each. The skeleton (CGAL's mean curvature flow) varies slightly from
  // run to run with memory layout, and may split the trunk at the arms' junctions: so 3 parts,
  // or up to 5 when the trunk is cut, in at most 3 levels.
  EXPECT_GE(c.parts.size(), 3u);
  EXPECT_LE(c.parts.size(), 5u);
  EXPECT_EQ(partAt(c, {0.0, -0.72, 0.0}), 0);
  const int left = partAt(c, {-0.36, 0.36, 0.0}), right = partAt(c, {0.37, 0.36, 0.0});
  EXPECT_NE(left, 0);
  EXPECT_NE(right, 0);
  EXPECT_NE(left, right);
  const auto depths = model::partDepths(c);
  EXPECT_LE(*std::max_element(depths.begin(), depths.end()), 2);
}

TEST(Rig, ElephantLoopsAreCutIntoATree) {
  const auto mesh = sample("elephant.off");
  model::RigReport report;
  const anim::Creature c = model::rigMesh(mesh, "elephant", {}, &report);
  expectBendingLandsOnEveryPart(c);
  print(c, report);
  expectValidRig(c, mesh);
  // Genus 3: three handles, so three loops cut, each reported with where it was cut.
  EXPECT_EQ(report.loopsCut, 3);
  int cuts = 0;
  for (const auto& line : report.notes) cuts += line.rfind("cut a skeleton loop at (", 0) == 0;
  EXPECT_EQ(cuts, 3);
  // A body with legs, trunk, tail and ears as parts: a landmark on each (the mesh points nearest
  // these places, found by bending each part in turn and looking — docs/rigging.md) lies in a part
  // of its own, none in the torso. The elephant rears up on its hind legs with its trunk raised.
  struct Landmark {
    const char* name;
    anim::Vec3 at;
  };
  const std::vector<Landmark> landmarks = {
      {"front foot", {0.11, -0.42, -0.06}}, {"raised front foot", {0.29, -0.28, -0.24}},
      {"hind foot", {-0.12, -0.44, -0.05}}, {"other hind foot", {-0.30, -0.39, -0.19}},
      {"tail", {-0.275, -0.255, -0.03}},    {"trunk tip", {0.183, 0.4985, 0.089}},
      {"near ear", {0.18, -0.05, 0.17}},    {"far ear", {0.07, 0.06, -0.07}}};
  std::vector<int> parts;
  for (const auto& l : landmarks) {
    const int part = partAt(c, l.at);
    EXPECT_NE(part, 0) << l.name << " is in the torso";
    for (std::size_t i = 0; i < parts.size(); ++i)
      EXPECT_NE(part, parts[i]) << l.name << " shares its part with the " << landmarks[i].name;
    parts.push_back(part);
  }
  // The legs and the tail hang from the torso.
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_EQ(c.parts[static_cast<std::size_t>(parts[i])].parent, 0) << landmarks[i].name;
  const auto depths = model::partDepths(c);
  EXPECT_LE(*std::max_element(depths.begin(), depths.end()), 3);
}

// issue 28: limbs short or thin beside their body still become parts (tests/fixtures/limbs,
// painted and rigged as meshes, and decimated by Blender to 471 vertices as a game model's). A
// hand's skeleton runs from the palm straight on into the thumb (the palm is in the thumb's
// chain, the most voluminous): the palm is the body, the thumb a finger like the others; a pig's
// short legs reach out of its fat body by less than half its radius, and its thin tail is a part,
// not the end of its body; a coarse mesh is remeshed finer for the skeleton.
TEST(Rig, ShortAndThinLimbsArePartsOfTheirOwn) {
  const std::string limbs = std::string(POLYP_TEST_DATA) + "/../tests/fixtures/limbs/";
  // pig_open: the coarse pig with 8 faces taken out here and there (open in places, as game
  // models are), repaired before rigging.
  const auto opened = [&](model::PolygonSoup soup) {
    for (std::size_t f = soup.polygons.size(); f-- > 0;)
      if (f % 97 == 0) soup.polygons.erase(soup.polygons.begin() + static_cast<std::ptrdiff_t>(f));
    return soup;
  };
  for (const std::string name : {"hand", "pig", "hand_coarse", "pig_coarse", "pig_open"}) {
    SCOPED_TRACE(name);
    const model::TriangleMesh mesh =
        name == "pig_open"          ? model::repairMesh(opened(model::readMesh(limbs + "pig_coarse.obj")))
        : name.ends_with("_coarse") ? model::repairMesh(model::readMesh(limbs + name + ".obj"))
                                    : model::paintedShape(model::loadRegionsFile(limbs + name + ".json"));
    const anim::Creature c = model::rigMesh(mesh, name);
    expectValidRig(c, mesh);
    ASSERT_EQ(c.parts.size(), 6u);  // the palm and five fingers; the body, four legs and a tail
    std::vector<int> vertices(c.parts.size(), 0);
    for (const int p : c.skin.vertexPart) ++vertices[static_cast<std::size_t>(p)];
    for (std::size_t p = 1; p < c.parts.size(); ++p) {
      EXPECT_EQ(c.parts[p].parent, 0) << c.parts[p].name;  // every limb on the body
      // A whole finger, leg or tail: a share of the vertices, less than the body's.
      EXPECT_GT(vertices[p], static_cast<int>(mesh.vertices.size()) / 60) << c.parts[p].name;
      EXPECT_LT(vertices[p], vertices[0]) << c.parts[p].name;
    }
  }
}
