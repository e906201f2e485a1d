// Convolution surfaces (issue 6): closed manifold meshes whose sections match the radii, smooth
// blends where curves meet; and the rig of procedural creatures of known structure.

#include "polyp/model/shape/implicit.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "polyp/model/rig/rig.h"
#include "polyp/model/rig/skeleton.h"

using namespace polyp;
using anim::Vec3;
using model::SkeletonCurve;

namespace {
SkeletonCurve line(const Vec3& a, const Vec3& b, double ra, double rb, int points = 8) {
  SkeletonCurve c;
  for (int i = 0; i < points; ++i) {
    const double f = static_cast<double>(i) / (points - 1);
    c.push_back({a + f * (b - a), ra + f * (rb - ra)});
  }
  return c;
}

/// A body (radius 12, 50 tall) with k tentacles (radius 2.5, 30 long) leaning out: up to 8 in a
/// crown around its top; past 8 (they would touch there) the crown keeps half of them and the
/// others leave the side of the body lower down, between them.
std::vector<SkeletonCurve> anemone(int k) {
  std::vector<SkeletonCurve> curves{line({0, 0, 0}, {0, 50, 0}, 12, 12)};
  const int crown = k <= 8 ? k : (k + 1) / 2;
  for (int i = 0; i < crown; ++i) {
    const double a = 2.0 * M_PI * i / crown;
    const Vec3 out(std::cos(a), 0.0, std::sin(a));
    const Vec3 start = Vec3(0, 46, 0) + 6.0 * out;
    curves.push_back(line(start, start + 26.0 * out + Vec3(0, 18, 0), 2.5, 2.0));
  }
  for (int i = 0; i < k - crown; ++i) {
    const double a = 2.0 * M_PI * (i + 0.5) / (k - crown);
    const Vec3 out(std::cos(a), 0.0, std::sin(a));
    const Vec3 start = Vec3(0, 30, 0) + 9.0 * out;
    curves.push_back(line(start, start + 28.0 * out + Vec3(0, 12, 0), 2.5, 2.0));
  }
  return curves;
}

/// The half-width of the mesh in direction `d` at the plane y = h (max extent of vertices near it).
double halfWidth(const model::TriangleMesh& mesh, double h, const Vec3& d) {
  double w = 0.0;
  for (const auto& v : mesh.vertices) {
    if (std::abs(v.y() - h) < 1.0) w = std::max(w, v.dot(d));
  }
  return w;
}
}  // namespace

TEST(ConvolutionSurface, AStraightCurveGivesAClosedTubeOfItsRadius) {
  const auto mesh = model::convolutionSurface({line({0, -20, 0}, {0, 20, 0}, 4.0, 4.0)});
  const auto t = model::topology(mesh);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.eulerCharacteristic, 2);
  EXPECT_GT(model::signedVolume(mesh), 0.0);
  // The section at mid-length: radius 4 within 10%, in every direction.
  for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(Vec3(-1, 0, 1).normalized())}) {
    EXPECT_NEAR(halfWidth(mesh, 0.0, d), 4.0, 0.4) << d.transpose();
  }
}

TEST(ConvolutionSurface, ASinglePointIsASphere) {
  const auto mesh = model::convolutionSurface({{{Vec3(1, 2, 3), 5.0}}});
  for (const auto& v : mesh.vertices) EXPECT_NEAR((v - Vec3(1, 2, 3)).norm(), 5.0, 0.5);
}

TEST(ConvolutionSurface, CurvesThatMeetBlendIntoOnePieceWithoutACrease) {
  const auto mesh =
      model::convolutionSurface({line({0, 0, 0}, {0, 30, 0}, 6, 6), line({0, 20, 0}, {20, 30, 0}, 3, 3)});
  const auto t = model::topology(mesh);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1);
  // Smooth: no two neighbouring faces turn by more than 45° (a union of tubes would crease at 90°).
  EXPECT_LT(model::largestDihedralTurn(mesh) * 180.0 / M_PI, 45.0);
}

TEST(ConvolutionSurface, BadCurvesAreRefused) {
  EXPECT_THROW((void)model::convolutionSurface({}), anim::Error);
  EXPECT_THROW((void)model::convolutionSurface({{{Vec3(0, 0, 0), -1.0}}}), anim::Error);
  EXPECT_THROW((void)model::convolutionSurface({{{Vec3(0, std::nan(""), 0), 1.0}}}), anim::Error);
}

// Procedural shapes of known structure: k tentacles give k + 1 parts, the body the root.
TEST(RigProcedural, BodyWithKTentaclesGivesKPlusOneParts) {
#ifdef __SANITIZE_ADDRESS__
  const std::vector<int> counts{1, 6, 12};  // the sanitizers watch the same code at a tenth the speed
#else
  std::vector<int> counts(12);
  std::iota(counts.begin(), counts.end(), 1);
#endif
  for (const int k : counts) {
    const auto mesh = model::convolutionSurface(anemone(k));
    model::RigReport report;
    const anim::Creature c = model::rigMesh(mesh, "anemone", {}, &report);
    if (c.parts.size() != static_cast<std::size_t>(k + 1)) {
      for (const auto& line : report.notes) std::cout << line << "\n";
      for (const auto& p : c.parts)
        std::cout << p.name << " " << p.parent << " " << (p.restFrame * p.restJoints.front()).transpose()
                  << " -> " << (p.restFrame * p.restJoints.back()).transpose() << "\n";
    }
    ASSERT_EQ(c.parts.size(), static_cast<std::size_t>(k + 1)) << "k = " << k;
    // The root is the body: the part with the base in it, and every tentacle is its child.
    const model::SurfaceQueries surface(mesh);
    for (std::size_t i = 1; i < c.parts.size(); ++i) EXPECT_EQ(c.parts[i].parent, 0) << "k = " << k;
    EXPECT_LT((c.parts[0].restFrame * c.parts[0].restJoints.front()).y(), 25.0) << "k = " << k;
    for (const auto& p : c.parts) {
      for (const auto& j : p.restJoints) EXPECT_TRUE(surface.inside(p.restFrame * j)) << p.name << " k=" << k;
    }
  }
}

TEST(RigProcedural, BranchesOnBranchesGiveThreeLevels) {
  // A coral: a trunk with a crown of three branches, each forking into two twigs near its end.
  std::vector<SkeletonCurve> curves{line({0, 0, 0}, {0, 40, 0}, 6, 5)};
  for (int b = 0; b < 3; ++b) {
    const double a = 2.0 * M_PI * b / 3;
    const Vec3 out(std::cos(a), 0.0, std::sin(a));
    const Vec3 start(0, 36, 0);
    const Vec3 end = start + 26.0 * out + Vec3(0, 16, 0);
    curves.push_back(line(start, end, 3.0, 2.6));
    for (int t = 0; t < 2; ++t) {
      const Vec3 side = out.cross(Vec3::UnitY()) * (t == 0 ? 1.0 : -1.0);
      curves.push_back(line(end, end + 12.0 * side + 6.0 * out + Vec3(0, 8, 0), 1.5, 1.3));
    }
  }
  const auto mesh = model::convolutionSurface(curves);
  const anim::Creature c = model::rigMesh(mesh, "coral");
  const auto depths = model::partDepths(c);
  EXPECT_EQ(c.parts.size(), 10u);
  EXPECT_EQ(*std::max_element(depths.begin(), depths.end()), 2);
  EXPECT_EQ(std::count(depths.begin(), depths.end(), 1), 3);
  EXPECT_EQ(std::count(depths.begin(), depths.end(), 2), 6);
}

TEST(RigProcedural, ATentacleTipIsDrivenByThatTentacleOnly) {
  const auto mesh = model::convolutionSurface(anemone(4));
  const anim::Creature c = model::rigMesh(mesh, "anemone");
  ASSERT_EQ(c.parts.size(), 5u);
  const auto offsets = c.jointOffsets();
  for (std::size_t p = 1; p < c.parts.size(); ++p) {
    const anim::Part& part = c.parts[p];
    const Vec3 tip = part.restFrame * part.restJoints.back();
    // The mesh vertex nearest the tentacle's tip: all its weight on that tentacle's joints.
    std::size_t nearest = 0;
    for (std::size_t v = 1; v < c.skin.vertexCount(); ++v) {
      if ((c.skin.restVertices[v].cast<double>() - tip).norm() <
          (c.skin.restVertices[nearest].cast<double>() - tip).norm())
        nearest = v;
    }
    float own = 0.0f;
    for (int k = 0; k < 4; ++k) {
      const auto j = static_cast<int>(c.skin.joints[nearest][static_cast<std::size_t>(k)]);
      if (j >= offsets[p] && j < offsets[p] + part.jointCount())
        own += c.skin.weights[nearest][static_cast<std::size_t>(k)];
    }
    EXPECT_GT(own, 0.999f) << part.name;
    EXPECT_EQ(c.skin.vertexPart[nearest], static_cast<int>(p));
  }
}
