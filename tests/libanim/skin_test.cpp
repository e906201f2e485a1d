#include <gtest/gtest.h>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp::anim;

namespace {

Stroke swing(const Vec3& from, const Vec3& to) {
  Stroke s;
  for (int k = 0; k <= 30; ++k) s.samples.push_back({k * 0.02, from + (to - from) * (k / 30.0)});
  return s;
}

}  // namespace

TEST(Skin, RestPoseGivesTheRestMesh) {
  const Creature c = polyp::model::buildAnemone({});
  CreaturePose pose;
  evaluateCreature(c, 0.0, pose);
  std::vector<Eigen::Vector3f> out(c.skin.vertexCount());
  skin(c, pose, out);
  for (std::size_t v = 0; v < out.size(); ++v) EXPECT_LT((out[v] - c.skin.restVertices[v]).norm(), 1e-4f);
}

TEST(Skin, PlacementMovesTheWholeMeshRigidly) {
  Creature c = polyp::model::buildAnemone({});
  c.placement.rotation = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  c.placement.translation = Vec3(5, -3, 2);
  CreaturePose pose;
  evaluateCreature(c, 0.0, pose);
  std::vector<Eigen::Vector3f> out(c.skin.vertexCount());
  skin(c, pose, out);
  for (std::size_t v = 0; v < out.size(); ++v) {
    const Vec3 expected = c.placement * c.skin.restVertices[v].cast<double>();
    EXPECT_LT((out[v].cast<double>() - expected).norm(), 1e-3);
  }
}

TEST(Skin, BendingATentacleMovesOnlyItsVertices) {
  Creature c = polyp::model::buildAnemone({});
  setOwnMotion(c.parts[4], makeMotion(c.parts[4], 20, swing(Vec3(0, 30, 0), Vec3(20, 20, 0)), {}, 0.0));
  CreaturePose pose;
  evaluateCreature(c, 0.45, pose);
  std::vector<Eigen::Vector3f> out(c.skin.vertexCount());
  skin(c, pose, out);
  float moved = 0.0f;
  for (std::size_t v = 0; v < out.size(); ++v) {
    const float d = (out[v] - c.skin.restVertices[v]).norm();
    if (c.skin.vertexPart[v] == 4) {
      moved = std::max(moved, d);
    } else {
      EXPECT_LT(d, 1e-4f);
    }
  }
  EXPECT_GT(moved, 5.0f);
  // Skinned tip vertices stay near the bent tip joint (the tube follows its skeleton).
  const int tip = c.jointOffsets()[4] + 20;
  float nearest = 1e9f;
  for (std::size_t v = 0; v < out.size(); ++v) {
    if (c.skin.vertexPart[v] == 4)
      nearest = std::min(nearest, (out[v] - pose.positions[tip].cast<float>()).norm());
  }
  EXPECT_LT(nearest, 1e-3f);  // the tip cap's centre vertex
}

TEST(Skin, VertexNormalsPointOutOfEveryTube) {
  const Creature c = polyp::model::buildAnemone({});
  std::vector<Eigen::Vector3f> normals(c.skin.vertexCount());
  vertexNormals(c.skin.restVertices, c.skin.triangles, normals);
  int checked = 0;
  for (std::size_t v = 0; v < normals.size(); ++v) {
    const Part& part = c.parts[c.skin.vertexPart[v]];
    const Vec3 local = part.restFrame.inverse() * c.skin.restVertices[v].cast<double>();
    const Vec3 radial(local.x(), 0.0, local.z());
    if (radial.norm() < 1e-3) continue;  // cap centres
    const Vec3 n = part.restFrame.rotation.conjugate() * normals[v].cast<double>();
    EXPECT_NEAR(n.norm(), 1.0, 1e-5);
    EXPECT_GT(n.dot(radial.normalized()), 0.1) << "vertex " << v;
    ++checked;
  }
  EXPECT_GT(checked, 5000);
}

// A coarser drawing skins only the vertices it uses (issue 15): each one exactly as the whole mesh's.
TEST(Skin, SomeVerticesSkinAsTheWholeMeshDoes) {
  Creature c = polyp::model::buildAnemone({});
  setOwnMotion(c.parts[4], makeMotion(c.parts[4], 20, swing(Vec3(0, 30, 0), Vec3(20, 20, 0)), {}, 0.0));
  CreaturePose pose;
  evaluateCreature(c, 0.45, pose);
  SkinMatrices matrices;
  skinMatrices(c, pose, matrices);
  std::vector<Eigen::Vector3f> all(c.skin.vertexCount());
  skin(c.skin, matrices, std::span<Eigen::Vector3f>(all));
  std::vector<std::uint32_t> which;
  for (std::uint32_t v = 0; v < c.skin.vertexCount(); v += 7) which.push_back(v);
  which.push_back(static_cast<std::uint32_t>(c.skin.vertexCount() - 1));
  std::vector<Eigen::Vector3f> some(which.size());
  skin(c.skin, matrices, which, some);
  for (std::size_t i = 0; i < which.size(); ++i) EXPECT_EQ(some[i], all[which[i]]) << which[i];
  EXPECT_GT((all[which.back()] - c.skin.restVertices[which.back()]).norm() +
                (all[which[which.size() / 2]] - c.skin.restVertices[which[which.size() / 2]]).norm(),
            0.0f);
}
