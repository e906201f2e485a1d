#include "polyp/anim/tools.h"

#include <cmath>

#include "polyp/anim/group.h"
#include "polyp/anim/message.h"

namespace polyp::anim {

namespace {
const MotionStack& layersOf(const Creature& creature, int part, const char* verb) {
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  if (p.layers.empty()) throw Error(message("part '", p.name, "' has no motion to ", verb));
  return p.layers;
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
      const MotionStack& layers = layersOf(creature, i, "orient");
      switch (tool.mode) {
        case OrientationMode::Local: {
          const Part* r =
              tool.reference >= 0 ? &creature.parts.at(static_cast<std::size_t>(tool.reference)) : nullptr;
          out.emplace_back(i, layers.turnedTo(r && r->layers.lead() ? r->layers.lead()->turn().angle : 0.0));
          break;
        }
        case OrientationMode::Random:
          out.emplace_back(i, layers.turnedTo(unitAngle));
          break;
        case OrientationMode::Target:
          out.emplace_back(i, layers.turnedTo(orientationToward(creature, i, tool.target)));
          break;
        case OrientationMode::Global:
          out.emplace_back(i, layers.turnedTo(globalOrientation(creature, tool.reference, i)));
          break;
        case OrientationMode::Mirror:
          out.emplace_back(i, mirroredLayers(creature, i, tool.normal, tool.point));
          break;
      }
    }
  }
  return out;
}

MotionChanges applyTiming(const Creature& creature, const std::vector<std::vector<int>>& units,
                          const TimingTool& tool) {
  if (units.empty() || units.front().empty()) return {};
  const int reference = tool.reference >= 0 ? tool.reference : units.front().front();
  const double base = layersOf(creature, reference, "time").lead()->start();
  if (tool.mode == TimingMode::Stroke && !tool.stroke) throw Error("stroke timing needs a gradient stroke");
  if (tool.mode == TimingMode::Anchor && !std::isfinite(tool.at))
    throw Error("the anchor time is not finite");
  MotionChanges out;
  for (const auto& unit : units) {
    if (unit.empty()) continue;
    double offset = 0.0;
    if (tool.mode == TimingMode::Random) {
      offset = randomTimingOffset(tool.seed, unit.front(),
                                  layersOf(creature, unit.front(), "time").lead()->playedPeriod());
    } else if (tool.mode == TimingMode::Stroke) {
      for (const int i : unit) offset += strokeTimingOffset(creature, i, *tool.stroke);
      offset /= static_cast<double>(unit.size());
    }
    for (const int i : unit) {
      const MotionStack& layers = layersOf(creature, i, "time");
      out.emplace_back(i, layers.startingAt(tool.mode == TimingMode::Anchor ? tool.at : base + offset));
    }
  }
  return out;
}

}  // namespace polyp::anim
