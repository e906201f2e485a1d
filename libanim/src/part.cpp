#include "polyp/anim/part.h"

#include <cmath>

#include "polyp/anim/message.h"

namespace polyp::anim {

double Motion::cycleTime(double t) const {
  const double period = played().period();
  if (period <= 0.0) return 0.0;
  double r = std::fmod(t - (synced ? syncedStart : startTime), period);
  if (r < 0.0) r += period;
  return r >= period ? 0.0 : r;
}

double Part::chainLength() const {
  double length = 0.0;
  for (std::size_t i = 1; i < restJoints.size(); ++i) length += (restJoints[i] - restJoints[i - 1]).norm();
  return length;
}

Motion makeMotion(const Part& part, int effector, Stroke stroke, StrokeProcessing processing,
                  double startTime) {
  if (effector < 1 || effector >= part.jointCount()) {
    throw Error(message("effector ", effector, " is out of range: part '", part.name, "' has joints 1..",
                        part.jointCount() - 1, " (0 is its root)"));
  }
  if (!std::isfinite(startTime)) throw Error("stroke start time is NaN or infinite");
  Motion motion;
  motion.effector = effector;
  motion.trajectory = makeTrajectory(stroke, processing);
  motion.stroke = std::move(stroke);
  motion.processing = processing;
  motion.startTime = startTime;
  return motion;
}

}  // namespace polyp::anim
