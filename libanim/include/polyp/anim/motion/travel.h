#pragma once
/// A travel (issue 19; the report's §5: "the objects can't be translated"): a cyclic journey of the
/// whole creature, on its root part only — the path its root joint follows, drawn from it (a
/// motion with effector 0, never bending). Velocity skinning feels it: the details trail.

#include <memory>
#include <vector>

#include "polyp/anim/motion/layer.h"
#include "polyp/anim/motion/motion.h"

namespace polyp::anim {

/// A travel from a stroke drawn from the part's root; throws Error when the part is not a root or
/// the stroke is degenerate.
Motion makeTravel(const Part& part, Stroke stroke, StrokeProcessing processing, double startTime,
                  std::vector<StrokeEdit> edits = {});

/// A travel as a layer.
std::unique_ptr<MotionLayer> travelLayer(Motion motion);

/// The part's travel, or null.
const Motion* travelOf(const Part& part);

}  // namespace polyp::anim
