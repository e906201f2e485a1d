#include "polyp/model/scenes/demo_motion.h"

#include <cmath>

#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/sync.h"

namespace polyp::model {

namespace {

/// A stroke of `count` samples over `seconds`, point k at `at(k / (count - 1))`.
template <class F>
anim::Stroke sampled(double seconds, F at, int count = 61) {
  anim::Stroke s;
  for (int k = 0; k < count; ++k) {
    const double f = static_cast<double>(k) / (count - 1);
    s.samples.push_back({f * seconds, at(f)});
  }
  return s;
}

}  // namespace

void addDemoMotions(anim::Scene& scene) {
  for (auto& c : scene.creatures) {
    anim::Part& root = c.parts[0];
    const int tip = root.jointCount() - 1;
    const anim::Vec3 top = root.restJoints[static_cast<std::size_t>(tip)];
    const double sway = 0.3 * root.chainLength();
    anim::setOwnMotion(root,
                       anim::makeMotion(root, tip,
                                        sampled(1.0,
                                                [&](double f) {
                                                  const double s =
                                                      std::sin(M_PI * (f - 0.5));  // eased: slow at both ends
                                                  return anim::Vec3(top + anim::Vec3(sway * s, 0.0, 0.0));
                                                }),
                                        {}, 0.0));
    for (std::size_t i = 1; i < c.parts.size(); ++i) {
      anim::Part& detail = c.parts[i];
      if (detail.parent != 0) continue;
      const int end = detail.jointCount() - 1;
      const anim::Vec3 e = detail.restJoints[static_cast<std::size_t>(end)];
      const double r = 0.3 * detail.chainLength();
      anim::setOwnMotion(
          detail, anim::makeMotion(detail, end,
                                   sampled(1.5,
                                           [&](double f) {
                                             const double a = 2.0 * M_PI * f;
                                             return anim::Vec3(e + anim::Vec3(r * std::sin(a), 0.0,
                                                                              r * (1.0 - std::cos(a))));
                                           }),
                                   {}, 0.0));
      break;
    }
  }
  scene.loopLength = 6.0;
  anim::refreshDerived(scene);
}

}  // namespace polyp::model
