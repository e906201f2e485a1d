// An example secondary-motion plugin (docs/plugins.md): the part replays its own drawn bending a
// quarter of a second late, baked over the loop like any stateful model.

#include <QObject>
#include <cmath>

#include "polyp/anim/bend.h"
#include "polyp/plugin/api.h"

namespace {

class DelayedModel : public polyp::anim::SecondaryMotionModel {
 public:
  static constexpr double kDelay = 0.25;  // seconds
  std::string name() const override { return "delayed"; }
  polyp::anim::BakedMotion bake(const polyp::anim::Creature& creature, int index,
                                double loop) const override {
    const polyp::anim::Part& part = creature.parts.at(static_cast<std::size_t>(index));
    polyp::anim::BakedMotion baked;
    baked.loop = loop;
    baked.joints = part.jointCount();
    const int frames = std::max(2, static_cast<int>(std::ceil(loop / 0.016)));
    std::vector<polyp::anim::Vec3> positions(static_cast<std::size_t>(baked.joints));
    std::vector<polyp::anim::Quat> rotations(static_cast<std::size_t>(baked.joints));
    for (int f = 0; f < frames; ++f) {
      const double t = loop * f / frames - kDelay;
      polyp::anim::ChainPose pose{positions, rotations};
      part.layers.pose(part, t, pose);  // whatever moves the part, a moment late
      baked.rotations.insert(baked.rotations.end(), rotations.begin(), rotations.end());
    }
    return baked;
  }
};

}  // namespace

class DelayedModelPlugin : public QObject, public polyp::plugin::SecondaryModelProvider {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID POLYP_SECONDARY_MODEL_IID FILE "manifest.json")
  Q_INTERFACES(polyp::plugin::SecondaryModelProvider)

 public:
  std::shared_ptr<const polyp::anim::SecondaryMotionModel> model() const override {
    return std::make_shared<DelayedModel>();
  }
};

#include "delayed_model.moc"
