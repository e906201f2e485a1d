// Contraction–dilatation (issue 19): a stroke along a part stretches and shortens it, the skin's
// section scaling by 1/√s so the volume is kept; a diagonal stroke bends and stretches; the rule
// that reads a stroke's direction; details ride on the stretched parent.

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "../tools/node_tools.h"

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/io/gltf.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/swimmers.h"
#include "polyp/model/shape/tube.h"

using namespace polyp;
using anim::Vec3;

namespace {

/// One straight part, 21 joints over 60 units along +y, in a capped tube of radius 6.
anim::Creature tube() {
  anim::Creature c;
  c.name = "tube";
  anim::Part p;
  p.name = "tube";
  p.restJoints = model::straightChain(21, 60.0);
  c.parts.push_back(p);
  model::appendTube(c, 0, {32, 40, [](double) { return 6.0; }});
  return c;
}

/// A stroke from `from` to `to` in one second.
anim::Stroke line(const Vec3& from, const Vec3& to) {
  anim::Stroke s;
  for (int k = 0; k <= 20; ++k) s.samples.push_back({k / 20.0, from + (to - from) * (k / 20.0)});
  return s;
}

double volume(const anim::Creature& c, const anim::CreaturePose& pose) {
  std::vector<Eigen::Vector3f> v(c.skin.vertexCount());
  anim::skin(c, pose, v);
  double sum = 0.0;
  for (const auto& t : c.skin.triangles)
    sum += v[t[0]].cast<double>().dot(v[t[1]].cast<double>().cross(v[t[2]].cast<double>())) / 6.0;
  return sum;
}

}  // namespace

TEST(Stretch, TheVolumeIsKeptWhileTheLengthChangesBy30Percent) {
  anim::Creature c = tube();
  anim::CreaturePose pose;
  anim::evaluateCreature(c, 0.0, pose);
  const double rest = volume(c, pose);
  for (const double s : {1.3, 0.7}) {
    anim::Part& p = c.parts[0];
    setOwnMotion(p, anim::makeMotion(p, 20, line(Vec3(0, 60, 0), Vec3(0, 60 * s, 0)), {}, 0.0));
    ownMotion(p)->deform = anim::Deform::Stretch;
    anim::evaluateCreature(c, 0.999, pose);  // the stroke's end
    const double length = (pose.positions[20] - pose.positions[0]).norm();
    EXPECT_NEAR(length / 60.0, s, 0.01);
    EXPECT_NEAR(volume(c, pose) / rest, 1.0, 0.02) << "s = " << s;
    // The section narrows by 1/√s: a vertex at mid-length is that far from the axis.
    std::vector<Eigen::Vector3f> v(c.skin.vertexCount());
    anim::skin(c, pose, v);
    double widest = 0.0;
    for (const auto& x : v)
      if (std::abs(x.y() - 30.0 * s) < 2.0)
        widest = std::max(widest, std::hypot(double(x.x()), double(x.z())));
    EXPECT_NEAR(widest, 6.0 / std::sqrt(s), 0.05) << "s = " << s;
  }
}

TEST(Stretch, ADiagonalStrokeBendsAndReachesItsTarget) {
  anim::Creature c = tube();
  anim::Part& p = c.parts[0];
  const Vec3 target(25, 70, 5);
  setOwnMotion(p, anim::makeMotion(p, 20, line(Vec3(0, 60, 0), target), {}, 0.0));
  ownMotion(p)->deform = anim::Deform::Both;
  anim::CreaturePose pose;
  anim::evaluateBending(c, 0.999, pose);
  const Vec3 played = ownMotion(p)->target(0.999);
  EXPECT_LT((pose.positions[20] - played).norm(), 1e-6 * 60);  // on the target, not only its ray
  EXPECT_GT((played - Vec3(0, 60, 0)).norm(), 20.0);
}

TEST(Stretch, AutoReadsTheStrokesDirection) {
  const anim::Creature c = tube();
  const anim::Part& p = c.parts[0];
  EXPECT_EQ(anim::chooseDeform(p, 20, line(Vec3(0, 50, 0), Vec3(2, 70, 0))), anim::Deform::Stretch);
  EXPECT_EQ(anim::chooseDeform(p, 20, line(Vec3(-15, 60, 0), Vec3(15, 58, 3))), anim::Deform::Bend);
  EXPECT_EQ(anim::chooseDeform(p, 20, line(Vec3(0, 60, 0), Vec3(15, 75, 0))), anim::Deform::Both);
}

TEST(Stretch, DetailsRideOnTheStretchedParent) {
  anim::Creature c = model::buildAnemone({.tentacles = 4});
  anim::Part& body = c.parts[0];
  setOwnMotion(body, anim::makeMotion(body, 20, line(Vec3(0, 75, 0), Vec3(0, 97.5, 0)), {}, 0.0));
  ownMotion(body)->deform = anim::Deform::Stretch;
  anim::CreaturePose pose;
  anim::evaluateCreature(c, 0.999, pose);
  const auto offsets = c.jointOffsets();
  const int top = offsets[0] + 20;
  EXPECT_NEAR(pose.positions[top].y(), 97.5, 0.5);
  const anim::RigidTransform frame{pose.rotations[top], pose.positions[top]};
  for (std::size_t i = 1; i < c.parts.size(); ++i)
    EXPECT_LT((pose.positions[offsets[i]] - (frame * c.parts[i].attachment.offset).translation).norm(), 1e-9);
}

// glTF carries the stretch whole (issue 19: "scale on joints for stretch"): the jellyfish's bell,
// contracting and dilating, exported, passes the Khronos validator, and three.js skins it where
// Polyp does — its section scaled by 1/√s as well as its joints moved apart — and a re-import
// reads the sections back as the joints they belong to.
TEST(Stretch, TheSkinsStretchExportsToGltfAsItPlays) {
  const anim::Scene scene = model::buildJellyfish(16, true);
  const anim::Creature& c = scene.creatures.at(0);
  const auto dir = std::filesystem::temp_directory_path() / "polyp_stretch_gltf";
  std::filesystem::create_directories(dir);
  const auto file = dir / "jellyfish.glb";
  model::exportGltf(scene, file);
  const auto report = polyp_test::validateGltf(file);
  ASSERT_FALSE(report.contains("failed")) << report.dump();
  EXPECT_EQ(report["numErrors"], 0) << report.dump();
  EXPECT_EQ(report["numWarnings"], 0) << report.dump();
  const std::vector<double> times{0.3, 1.1, 2.0, 3.3};
  const auto three = polyp_test::threePose(file, times);
  ASSERT_FALSE(three.contains("failed")) << three.dump();
  const double size = three["size"].get<double>();
  std::vector<std::size_t> vertexOf;
  for (const auto& v : three["vertices"]) {
    const Vec3 rest(v["rest"][0].get<double>(), v["rest"][1].get<double>(), v["rest"][2].get<double>());
    std::size_t best = 0;
    for (std::size_t i = 1; i < c.skin.vertexCount(); ++i)
      if ((c.skin.restVertices[i].cast<double>() - rest).squaredNorm() <
          (c.skin.restVertices[best].cast<double>() - rest).squaredNorm())
        best = i;
    ASSERT_LT((c.skin.restVertices[best].cast<double>() - rest).norm(), 1e-6 * size);
    vertexOf.push_back(best);
  }
  double worst = 0.0, unscaled = 0.0, stretch = 1.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    anim::CreaturePose pose;
    anim::evaluateCreature(c, times[k], pose, scene.secondary);
    std::vector<Eigen::Vector3f> skinned(c.skin.vertexCount()), joints(c.skin.vertexCount());
    anim::skin(c, pose, skinned);
    for (const double s : pose.stretches) stretch = std::abs(s - 1.0) > std::abs(stretch - 1.0) ? s : stretch;
    std::fill(pose.stretches.begin(), pose.stretches.end(), 1.0);  // the joints moved apart, no section scale
    anim::skin(c, pose, joints);
    for (std::size_t v = 0; v < vertexOf.size(); ++v) {
      const auto& at = three["vertices"][v]["at"][k];
      const Vec3 got(at[0].get<double>(), at[1].get<double>(), at[2].get<double>());
      worst = std::max(worst, (skinned[vertexOf[v]].cast<double>() - got).norm() / size);
      unscaled = std::max(unscaled, (joints[vertexOf[v]].cast<double>() - got).norm() / size);
    }
  }
  RecordProperty("worst_vertex_error", std::to_string(worst));
  std::cout << "three.js vs Polyp: every sampled vertex within " << worst
            << " of the size (without the section scale: " << unscaled << "; stretch up to " << stretch
            << ")\n";
  EXPECT_GT(std::abs(stretch - 1.0), 0.15);  // the bell really contracts and dilates
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(unscaled, 10 * worst);  // the section's scale is what three.js follows

  const anim::Scene back = model::importGltf(file);
  ASSERT_EQ(back.creatures.size(), 1u);
  EXPECT_EQ(back.creatures[0].parts.size(), c.parts.size());
  EXPECT_EQ(back.creatures[0].jointCount(), c.jointCount());
  // The clip read back plays the stretch: joints and skin where they played.
  double joints = 0.0, vertices = 0.0;
  for (const double t : times) {
    anim::CreaturePose a, b;
    anim::evaluateCreature(c, t, a, scene.secondary);
    anim::evaluateCreature(back.creatures[0], t, b, back.secondary);
    for (std::size_t j = 0; j < a.positions.size(); ++j)
      joints = std::max(joints, (a.positions[j] - b.positions[j]).norm() / size);
    std::vector<Eigen::Vector3f> va(c.skin.vertexCount()), vb(back.creatures[0].skin.vertexCount());
    anim::skin(c, a, va);
    anim::skin(back.creatures[0], b, vb);
    for (const std::size_t v : vertexOf)  // the file keeps the vertices in order
      vertices = std::max(vertices, static_cast<double>((va[v] - vb[v]).norm()) / size);
  }
  std::cout << "re-imported: every joint within " << joints << ", every sampled vertex within " << vertices
            << " of the size\n";
  EXPECT_LT(joints, 1e-5);
  EXPECT_LT(vertices, 1e-5);
  // Exported again, the stretching clip keeps its sections.
  EXPECT_NE(model::gltfBytes(back, false).find(std::string("bell_j3") + model::kGltfSectionSuffix),
            std::string::npos);
  std::filesystem::remove_all(dir);
}
