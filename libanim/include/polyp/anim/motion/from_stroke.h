#pragma once
/// Which layer a stroke makes (issue 27): the one decision the window, its drawing preview and
/// polyp-cli share. A stroke drawn with the Wave tool is a wave along the part; one drawn from the
/// root joint a travel of the creature; one from a joint past the part's effector that joint's own
/// trajectory (a per-joint motion); any other the part's own motion, which bends, stretches or
/// both as the stroke goes across or along the part.

#include <memory>
#include <optional>

#include "polyp/anim/motion/layer.h"
#include "polyp/anim/motion/motion.h"

namespace polyp::anim {

/// What a stroke was drawn for.
struct StrokeRequest {
  int joint = 1;           ///< the joint it was drawn from (0: the root)
  double startTime = 0.0;  ///< scene time it was drawn at: its cycle starts there
  StrokeProcessing processing;
  bool wave = false;  ///< drawn with the Wave tool
  /// The joint it pivots on: none to let the part's motions decide (pivotFor); 0 for the part's own.
  std::optional<int> pivot;
  std::optional<Deform> deform;  ///< none: from the stroke (chooseDeform), as seen along `view`
  Vec3 view = Vec3::Zero();      ///< the view's direction in the part frame (zero: not drawn in a view)
  /// Drawn on the part as posed at startTime (the window): a per-joint stroke is kept in its
  /// pivot's terms (pivotStroke), so it plays where it was drawn.
  bool onPosedPart = false;
};

enum class StrokeKind { Own, Joint, Travel, Wave };

/// The decision alone: what kind a stroke from that joint makes, and its pivot (Joint only).
struct StrokeChoice {
  StrokeKind kind = StrokeKind::Own;
  int pivot = 0;
};
StrokeChoice chooseStrokeKind(const Part& part, const StrokeRequest& request);
/// What a fix drawn from that joint (continue, redraw: Ctrl-drag) changes: the joint's own
/// trajectory when it has one, else the part's own motion.
StrokeChoice fixedStrokeKind(const Part& part, int joint);
/// The layer such a fix changes (the joint's own trajectory, else the part's lead when it was
/// drawn), or null when there is none with a stroke to fix.
const MotionLayer* fixedLayer(const Part& part, int joint);

/// The layer the stroke makes; throws Error naming what is wrong (a rigid part that cannot wave,
/// a detail that cannot travel, a degenerate stroke). Nothing is modified.
std::unique_ptr<MotionLayer> layerFromStroke(const Part& part, const Stroke& stroke,
                                             const StrokeRequest& request);

/// The part as the layer of a stroke being drawn would pose it now: the part's own motion or the
/// joint's own trajectory reaching for `point` (part frame, as drawn), the rest of its layers
/// kept. A travel or a wave changes nothing until the stroke is done (the stroke shows it).
void previewStroke(Part& part, const StrokeChoice& choice, int joint, const Vec3& point, double t);

}  // namespace polyp::anim
