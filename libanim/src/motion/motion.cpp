#include "polyp/anim/motion/motion.h"

#include <cmath>

#include "polyp/anim/message.h"

namespace polyp::anim {

const char* deformName(Deform deform) {
  return deform == Deform::Stretch ? "stretch" : deform == Deform::Both ? "both" : "bend";
}

std::optional<Deform> deformNamed(std::string_view name) {
  for (const Deform d : {Deform::Bend, Deform::Stretch, Deform::Both})
    if (name == deformName(d)) return d;
  return std::nullopt;
}

Vec3 Motion::unturned(const Vec3& p) const {
  if (!mirror) return p;
  const Vec3 n = mirror->head<3>();
  return p - 2.0 * (n.dot(p) - (*mirror)[3]) * n;
}

Vec3 Motion::oriented(const Vec3& p) const {
  const Vec3 q = unturned(p);
  return orientation == 0.0 ? q : Vec3(Eigen::AngleAxisd(orientation, Vec3::UnitY()) * q);
}

Motion assembleMotion(int effector, Stroke stroke, StrokeProcessing processing, double startTime,
                      std::vector<StrokeEdit> edits) {
  if (!std::isfinite(startTime)) throw Error("stroke start time is NaN or infinite");
  Motion motion;
  motion.effector = effector;
  motion.trajectory = makeTrajectory(stroke, processing, edits);
  motion.edits = std::move(edits);
  motion.stroke = std::move(stroke);
  motion.processing = processing;
  motion.startTime = startTime;
  return motion;
}

Motion restroked(const Motion& motion, Stroke stroke, std::vector<StrokeEdit> edits) {
  Motion again = assembleMotion(motion.effector, std::move(stroke), motion.processing, motion.startTime,
                                std::move(edits));
  again.from = motion.from;
  again.syncToParent = motion.syncToParent;
  again.orientation = motion.orientation;
  again.mirror = motion.mirror;
  again.deform = motion.deform;
  return again;
}

}  // namespace polyp::anim
