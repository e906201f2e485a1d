// Which layer a stroke makes (from_stroke.h): the one place that decides.

#include "polyp/anim/motion/from_stroke.h"

#include "polyp/anim/message.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/anim/part.h"

namespace polyp::anim {

StrokeChoice chooseStrokeKind(const Part& part, const StrokeRequest& request) {
  if (request.wave) return {StrokeKind::Wave, 0};
  if (request.joint == 0) return {StrokeKind::Travel, 0};  // from the root: the creature travels
  const int pivot = request.pivot ? *request.pivot : pivotFor(part, request.joint);
  return pivot > 0 ? StrokeChoice{StrokeKind::Joint, pivot} : StrokeChoice{StrokeKind::Own, 0};
}

StrokeChoice fixedStrokeKind(const Part& part, int joint) {
  if (const MotionLayer* own = part.layers.find(Stage::Joint, joint))
    return {StrokeKind::Joint, own->stroke()->from};
  return {StrokeKind::Own, 0};
}

const MotionLayer* fixedLayer(const Part& part, int joint) {
  const MotionLayer* layer = part.layers.find(Stage::Joint, joint);
  if (!layer) layer = part.layers.lead();
  return layer && layer->stroke() ? layer : nullptr;
}

std::unique_ptr<MotionLayer> layerFromStroke(const Part& part, const Stroke& stroke,
                                             const StrokeRequest& request) {
  const StrokeChoice choice = chooseStrokeKind(part, request);
  const bool bends = !request.deform || *request.deform == Deform::Bend;
  switch (choice.kind) {
    case StrokeKind::Wave:
      if (part.rigid) throw Error(message(part.name, " is rigid: it cannot wave"));
      return waveLayer(waveFromStroke(part.restJoints, stroke, request.startTime));
    case StrokeKind::Travel:
      if (request.deform) throw Error("a travel moves the root: it neither bends nor stretches");
      return travelLayer(makeTravel(part, stroke, request.processing, request.startTime));
    case StrokeKind::Joint: {
      if (!bends) throw Error("a per-joint motion bends");
      const Stroke drawn =
          request.onPosedPart ? pivotStroke(part, choice.pivot, request.startTime, stroke) : stroke;
      return jointLayer(
          makeJointMotion(part, choice.pivot, request.joint, drawn, request.processing, request.startTime));
    }
    case StrokeKind::Own:
      break;
  }
  Motion motion = makeMotion(part, request.joint, stroke, request.processing, request.startTime);
  // Along the part as seen stretches it, across bends it.
  motion.deform =
      request.deform ? *request.deform : chooseDeform(part, request.joint, motion.stroke, request.view);
  return drawnLayer(std::move(motion));
}

void previewStroke(Part& part, const StrokeChoice& choice, int joint, const Vec3& point, double t) {
  Motion follow;
  follow.effector = joint;
  follow.trajectory.points = {point};
  if (choice.kind == StrokeKind::Own && joint > 0) {
    part.layers.set(drawnLayer(std::move(follow)));
  } else if (choice.kind == StrokeKind::Joint && !part.rigid) {
    Stroke last;
    last.samples = {{0.0, point}};
    follow.from = choice.pivot;
    follow.trajectory.points = {pivotStroke(part, choice.pivot, t, last).samples[0].p};
    part.layers.set(jointLayer(std::move(follow)));
  }
}

}  // namespace polyp::anim
