// What every layer kind does unless it says otherwise.

#include "polyp/anim/motion/layer.h"

#include "polyp/anim/message.h"
#include "polyp/anim/motion/motion.h"

namespace polyp::anim {

bool MotionLayer::plays(const Part&) const {
  return true;
}

Vec3 MotionLayer::rootShift(double) const {
  return Vec3::Zero();
}

bool MotionLayer::angularVelocity(const Part&, double, double, std::span<Vec3>) const {
  return false;
}

std::unique_ptr<MotionLayer> MotionLayer::synced(bool on) const {
  if (!on) return clone();
  throw Error(message(layerName(*this),
                      " has no turns of its own to meet its parent's: only a part's own drawn motion syncs"));
}

std::unique_ptr<MotionLayer> MotionLayer::withStroke(const Part&, Motion) const {
  throw Error(message(layerName(*this), " is not drawn: it has no stroke to fix or process"));
}

}  // namespace polyp::anim
