// A travel: the creature's journey, drawn from its root (travel.h).

#include "polyp/anim/motion/travel.h"

#include "polyp/anim/message.h"
#include "stroke_layer.h"

namespace polyp::anim {

namespace {

std::string travelsOnlyARoot(const Part& part) {
  return message("a travel moves a whole creature from its root, and ", part.name,
                 " hangs on another part: only a root part travels (its details follow)");
}

class TravelLayer final : public StrokeLayer {
 public:
  using StrokeLayer::StrokeLayer;
  std::unique_ptr<MotionLayer> clone() const override { return std::make_unique<TravelLayer>(*this); }
  LayerKind kind() const override { return LayerKind::Travel; }
  Stage stage() const override { return Stage::Travel; }

  void apply(const Part&, double, ChainPose&) const override {}  // it moves the root, not the chain
  Vec3 rootShift(double t) const override {
    return motion_.target(t) - motion_.oriented(motion_.played().sample(0.0));
  }
  bool movesCreature() const override { return true; }

  std::unique_ptr<MotionLayer> carriedTo(const Part& from, const Part& to) const override {
    if (to.parent >= 0) throw Error(travelsOnlyARoot(to));
    return with(scaled(motion_, to.chainLength() / from.chainLength()));
  }

  /// To the creature's root, wherever a rig edit put it: the same journey, its path turned into the
  /// new root's frame.
  std::unique_ptr<MotionLayer> remapped(const ChainMap& map) const override {
    if (map.to.parent >= 0) throw Error(travelsOnlyARoot(map.to));
    const Quat turn = map.to.restFrame.rotation.conjugate() * map.from.restFrame.rotation;
    if (turn.angularDistance(Quat::Identity()) < 1e-12) return clone();
    if (motion_.orientation != 0.0 || motion_.mirror)
      throw Error(message("its path is turned or mirrored in the frame of ", map.from.name,
                          ", which is no longer the root: draw it again from ", map.to.name));
    auto turned = [&turn](Stroke s) {
      for (auto& sample : s.samples) sample.p = turn * sample.p;
      return s;
    };
    std::vector<StrokeEdit> edits = motion_.edits;
    for (auto& e : edits) e.stroke = turned(std::move(e.stroke));
    return with(restroked(motion_, turned(motion_.stroke), std::move(edits)));
  }

  void validate(const Part& part) const override {
    if (part.parent >= 0) throw Error(travelsOnlyARoot(part));
    if (motion_.effector != 0) throw Error("a travel's effector is the root, 0");
  }

  LayerInfo info() const override {
    LayerInfo info = strokeInfo("travel");
    info.name = "the travel";
    info.summary = "Travels along its stroke (its details trail)";
    return info;
  }

  std::unique_ptr<MotionLayer> withStroke(const Part& part, Motion motion) const override {
    if (part.parent >= 0) throw Error(travelsOnlyARoot(part));
    motion.effector = 0;
    return with(std::move(motion));
  }

 protected:
  std::unique_ptr<MotionLayer> with(Motion motion) const override {
    return std::make_unique<TravelLayer>(std::move(motion));
  }
};

}  // namespace

Motion makeTravel(const Part& part, Stroke stroke, StrokeProcessing processing, double startTime,
                  std::vector<StrokeEdit> edits) {
  if (part.parent >= 0) {
    throw Error(message("part '", part.name,
                        "' hangs on another part: only a root part travels (its details follow)"));
  }
  return assembleMotion(0, std::move(stroke), processing, startTime, std::move(edits));
}

std::unique_ptr<MotionLayer> travelLayer(Motion motion) {
  motion.effector = 0;
  return std::make_unique<TravelLayer>(std::move(motion));
}

const Motion* travelOf(const Part& part) {
  const MotionLayer* layer = part.layers.find(Stage::Travel);
  return layer ? layer->stroke() : nullptr;
}

}  // namespace polyp::anim
