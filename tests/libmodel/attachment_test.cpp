// Details stay on their parent's skin (issue 29): a tentacle's root rides on the body's skin where
// it attaches, whatever moves the body (a bend, a stretch, a wave, a per-joint motion, a clip),
// with secondary motion on or off. Measured as a user sees it: the skin vertices of the body
// nearest the root at rest, fitted rigidly (Kabsch) from rest to pose, say where the root should
// be; it is there within 1% of the tentacle's length. Carried by the attachment joint alone (the
// law before), the root slides over and into the body by several per cent.

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <functional>

#include "motion_test_helpers.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/anim/sync.h"
#include "polyp/model/scenes/anemone.h"

using namespace polyp;
using anim::Vec3;

namespace {

using polyp_test::drawn;
using polyp_test::strokeOf;

/// What moves the body (75 tall along +y, 21 joints), one kind each.
struct Kind {
  const char* name;
  std::function<void(anim::Part&)> give;
};
const std::vector<Kind>& kinds() {
  static const std::vector<Kind> all = {
      {"bend",
       [](anim::Part& p) {
         p.layers.clear();
         anim::setOwnMotion(p, drawn(p, 20, anim::Deform::Bend, strokeOf(1.0, [](double f) {
                                       return Vec3(40 * std::sin(2 * M_PI * f), 62, 10 * f);
                                     })));
       }},
      {"stretch",
       [](anim::Part& p) {
         p.layers.clear();
         anim::setOwnMotion(p, drawn(p, 20, anim::Deform::Stretch,
                                     strokeOf(0.8, [](double f) { return Vec3(0.5 * f, 75 - 20 * f, 0); })));
       }},
      {"per-joint",
       [](anim::Part& p) {
         p.layers.clear();
         anim::setJointMotion(p, anim::makeJointMotion(p, 10, 20,
                                                       strokeOf(1.0,
                                                                [](double f) {
                                                                  const double a = 2 * M_PI * f;
                                                                  return Vec3(25 * std::sin(a), 70,
                                                                              10 * (1 - std::cos(a)));
                                                                }),
                                                       {}, 0.1));
       }},
      {"wave",
       [](anim::Part& p) {
         p.layers.clear();
         p.layers.set(anim::waveLayer({.amplitude = 0.3, .wavelength = 1.2, .period = 1.1, .decay = 1.0}));
       }},
      {"clip",
       [](anim::Part& p) {
         p.layers.clear();
         p.layers.set(anim::clipLayer(polyp_test::swayClip(p.jointCount(), 0.5), 0.0));
       }},
  };
  return all;
}

/// The largest drift of any tentacle's root from where the body's skin around it takes it, over
/// the given times, as a fraction of the tentacle's length.
double largestDrift(const anim::Scene& scene, bool secondary, const std::vector<double>& times) {
  const anim::Creature& c = scene.creatures[0];
  const anim::SkinBinding& skin = c.skin;
  const std::vector<int> offsets = c.jointOffsets();
  double worst = 0.0;
  std::vector<Eigen::Vector3f> posed(skin.vertexCount());
  for (const double t : times) {
    anim::CreaturePose pose;
    if (secondary)
      anim::evaluateCreature(c, t, pose, scene.secondary);
    else
      anim::evaluateBending(c, t, pose);
    anim::skin(c, pose, posed);
    for (std::size_t i = 1; i < c.parts.size(); ++i) {
      const anim::Part& part = c.parts[i];
      const Vec3 root = part.restFrame.translation;
      // The 8 body vertices nearest the root at rest.
      std::vector<std::pair<double, std::size_t>> near;
      for (std::size_t v = 0; v < skin.vertexCount(); ++v) {
        if (skin.vertexPart[v] == part.parent)
          near.push_back({(skin.restVertices[v].cast<double>() - root).norm(), v});
      }
      std::partial_sort(near.begin(), near.begin() + 8, near.end());
      Vec3 c0 = Vec3::Zero(), c1 = Vec3::Zero();
      for (int k = 0; k < 8; ++k) {
        c0 += skin.restVertices[near[k].second].cast<double>() / 8.0;
        c1 += posed[near[k].second].cast<double>() / 8.0;
      }
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 8; ++k)
        h += (skin.restVertices[near[k].second].cast<double>() - c0) *
             (posed[near[k].second].cast<double>() - c1).transpose();
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
      d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
      const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
      const Vec3 expected = c1 + r * (root - c0);
      // Where the skin itself does not move rigidly there (a stretch scales it along the body
      // and across), the fit is off at the vertices too: their mean miss is the skin's own.
      double unfit = 0.0;
      for (int k = 0; k < 8; ++k)
        unfit += (c1 + r * (skin.restVertices[near[k].second].cast<double>() - c0) -
                  posed[near[k].second].cast<double>())
                     .norm() /
                 8.0;
      worst = std::max(
          worst,
          std::max(0.0, (pose.positions[static_cast<std::size_t>(offsets[i])] - expected).norm() - unfit) /
              part.chainLength());
    }
  }
  return worst;
}

const std::vector<double> kLoop = {0.0, 0.13, 0.29, 0.41, 0.55, 0.68, 0.8, 0.93, 1.07, 1.2, 1.34, 1.5};

}  // namespace

TEST(Attachment, DetailsStayOnTheirParentsSkinForEveryKindOfMotion) {
  for (const Kind& kind : kinds()) {
    SCOPED_TRACE(kind.name);
    anim::Scene scene;
    scene.creatures.push_back(model::buildAnemone({.tentacles = 8}));
    kind.give(scene.creatures[0].parts[0]);
    anim::refreshDerived(scene);
    for (const bool secondary : {false, true}) {
      const double drift = largestDrift(scene, secondary, kLoop);
      std::printf("%s, secondary %s: roots within %.2g%% of a tentacle's length of the skin\n", kind.name,
                  secondary ? "on" : "off", 100.0 * drift);
      EXPECT_LT(drift, 0.01) << (secondary ? "secondary on" : "secondary off");
    }
    // The law before (the attachment joint alone): the roots slide off the skin by more.
    if (std::string(kind.name) == "bend" || std::string(kind.name) == "stretch") {
      for (auto& p : scene.creatures[0].parts) p.attachment.carriedBy = anim::Attachment::CarriedBy::Joint;
      const double before = largestDrift(scene, false, kLoop);
      std::printf("%s, carried by the joint: %.2g%%\n", kind.name, 100.0 * before);
      EXPECT_GT(before, 0.03);
    }
  }
}
