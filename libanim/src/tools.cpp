#include "polyp/anim/tools.h"

#include <cmath>

#include "polyp/anim/group.h"
#include "polyp/anim/message.h"

namespace polyp::anim {

namespace {
const Motion& motionOf(const Creature& creature, int part, const char* verb) {
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  if (!p.motion) throw Error(message("part '", p.name, "' has no motion to ", verb));
  return *p.motion;
}
}  // namespace

MotionChanges applyOrientation(const Creature& creature, const std::vector<std::vector<int>>& units,
                               const OrientationTool& tool) {
  if (tool.mode == OrientationMode::Global && tool.reference < 0) {
    throw Error("global orientation needs a reference part");
  }
  if (tool.mode == OrientationMode::Mirror && !(tool.normal.norm() > 1e-12 && tool.normal.allFinite())) {
    throw Error("the mirror plane needs a non-zero normal");
  }
  if (tool.mode == OrientationMode::Target && !tool.target.allFinite()) {
    throw Error("the target has a NaN or infinite coordinate");
  }
  MotionChanges out;
  for (const auto& unit : units) {
    if (unit.empty()) continue;
    const double unitAngle = randomOrientation(tool.seed, unit.front());
    for (const int i : unit) {
      Motion m = motionOf(creature, i, "orient");
      switch (tool.mode) {
        case OrientationMode::Local: {
          const Part* r =
              tool.reference >= 0 ? &creature.parts.at(static_cast<std::size_t>(tool.reference)) : nullptr;
          m.orientation = r && r->motion ? r->motion->orientation : 0.0;
          break;
        }
        case OrientationMode::Random:
          m.orientation = unitAngle;
          break;
        case OrientationMode::Target:
          m.orientation = orientationToward(creature, i, tool.target);
          break;
        case OrientationMode::Global:
          m.orientation = globalOrientation(creature, tool.reference, i);
          break;
        case OrientationMode::Mirror:
          mirrorMotion(creature, i, tool.normal, tool.point, m);
          break;
      }
      out.emplace_back(i, std::move(m));
    }
  }
  return out;
}

MotionChanges applyTiming(const Creature& creature, const std::vector<std::vector<int>>& units,
                          const TimingTool& tool) {
  if (units.empty() || units.front().empty()) return {};
  const int reference = tool.reference >= 0 ? tool.reference : units.front().front();
  const double base = motionOf(creature, reference, "time").startTime;
  if (tool.mode == TimingMode::Stroke && !tool.stroke) throw Error("stroke timing needs a gradient stroke");
  if (tool.mode == TimingMode::Anchor && !std::isfinite(tool.at))
    throw Error("the anchor time is not finite");
  MotionChanges out;
  for (const auto& unit : units) {
    if (unit.empty()) continue;
    double offset = 0.0;
    if (tool.mode == TimingMode::Random) {
      offset = randomTimingOffset(tool.seed, unit.front(),
                                  motionOf(creature, unit.front(), "time").played().period());
    } else if (tool.mode == TimingMode::Stroke) {
      for (const int i : unit) offset += strokeTimingOffset(creature, i, *tool.stroke);
      offset /= static_cast<double>(unit.size());
    }
    for (const int i : unit) {
      Motion m = motionOf(creature, i, "time");
      m.startTime = tool.mode == TimingMode::Anchor ? tool.at : base + offset;
      out.emplace_back(i, std::move(m));
    }
  }
  return out;
}

}  // namespace polyp::anim
