// What the part's own motion, a per-joint motion and a travel share (stroke_layer.h).

#include "stroke_layer.h"

#include "polyp/anim/message.h"

namespace polyp::anim {

std::unique_ptr<MotionLayer> StrokeLayer::startingAt(double t) const {
  if (!std::isfinite(t)) throw Error("the start time is not a finite number");
  Motion m = motion_;
  m.startTime = t;
  return with(std::move(m));
}

std::unique_ptr<MotionLayer> StrokeLayer::turned(const Turn& turn) const {
  if (!std::isfinite(turn.angle)) throw Error("the turn is not a finite angle");
  Motion m = motion_;
  m.orientation = turn.angle;
  m.mirror = turn.mirror;
  return with(std::move(m));
}

Vec3 StrokeLayer::reach(const Part&) const {
  return motion_.unturned(motion_.stroke.samples.back().p);
}

Vec3 StrokeLayer::heading(const Part&) const {
  return motion_.unturned(motion_.stroke.samples.back().p) -
         motion_.unturned(motion_.stroke.samples.front().p);
}

Motion StrokeLayer::scaled(const Motion& motion, double scale) {
  auto grown = [scale](Stroke s) {
    for (auto& sample : s.samples) sample.p *= scale;
    return s;
  };
  std::vector<StrokeEdit> edits = motion.edits;
  for (auto& e : edits) e.stroke = grown(std::move(e.stroke));
  Motion m = restroked(motion, grown(motion.stroke), std::move(edits));
  if (m.mirror) (*m.mirror)[3] *= scale;
  return m;
}

LayerInfo StrokeLayer::strokeInfo(std::string kind) const {
  LayerInfo info;
  info.kind = std::move(kind);
  info.start = motion_.playedStart();
  info.cycle = motion_.playedLength();
  info.made = motion_.trajectory.period();
  info.effector = motion_.effector;
  info.pivot = motion_.from;
  info.values = {{"orientation_deg", motion_.orientation * 180.0 / M_PI}};
  return info;
}

int remappedJoint(const ChainMap& map, int joint) {
  const auto& j = map.joints;
  const bool sameFrame = map.from.restFrame.rotation.angularDistance(map.to.restFrame.rotation) < 1e-9 &&
                         (map.from.restFrame.translation - map.to.restFrame.translation).norm() <=
                             1e-9 * std::max(1.0, map.from.chainLength());
  if (j.empty() || j[0] != 0 || !sameFrame)
    throw Error(message("its root is no longer the root of ", map.to.name, " (", map.to.name,
                        " starts elsewhere on the chain): draw it again"));
  if (joint < 0 || joint >= static_cast<int>(j.size())) return -1;
  if (j[static_cast<std::size_t>(joint)] >= 0) return j[static_cast<std::size_t>(joint)];
  int last = -1;
  for (int k = 0; k < joint; ++k) last = std::max(last, j[static_cast<std::size_t>(k)]);
  return last;
}

}  // namespace polyp::anim
