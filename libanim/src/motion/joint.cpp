// Per-joint motions (joint.h): a joint's own trajectory, pivoting on an effector nearer the root.

#include "polyp/anim/motion/joint.h"

#include <algorithm>

#include "polyp/anim/bend.h"
#include "polyp/anim/group.h"
#include "polyp/anim/message.h"
#include "stroke_layer.h"

namespace polyp::anim {

namespace {

class JointLayer final : public StrokeLayer {
 public:
  using StrokeLayer::StrokeLayer;
  std::unique_ptr<MotionLayer> clone() const override { return std::make_unique<JointLayer>(*this); }
  LayerKind kind() const override { return LayerKind::Joint; }
  Stage stage() const override { return Stage::Joint; }
  int slot() const override { return motion_.effector; }
  int order() const override { return motion_.from; }
  bool plays(const Part& part) const override { return !part.rigid; }

  void apply(const Part& part, double t, ChainPose& pose) const override {
    thread_local std::vector<Vec3> local, bent;
    thread_local std::vector<Quat> turns;
    const Motion& m = motion_;
    const auto j = static_cast<std::size_t>(m.from);
    const std::size_t n = pose.positions.size() - j;
    const Vec3 pivot = pose.positions[j];
    const Quat r = pose.rotations[j], back = r.conjugate();
    local.resize(n);
    bent.resize(n);
    turns.resize(n);
    for (std::size_t k = 0; k < n; ++k) local[k] = back * (pose.positions[j + k] - pivot);
    // The chain past the pivot, as posed, in the pivot's frame: bend it toward the carried target.
    bendChain(local, m.effector - m.from, m.target(t) - part.restJoints[j], bent, turns);
    for (std::size_t k = 0; k < n; ++k) {
      pose.positions[j + k] = pivot + r * bent[k];
      pose.rotations[j + k] = (r * turns[k] * back * pose.rotations[j + k]).normalized();
    }
  }

  std::unique_ptr<MotionLayer> carriedTo(const Part& from, const Part& to) const override {
    if (to.rigid) throw Error(message(to.name, " is rigid: its joints cannot move on their own"));
    const double scale = to.chainLength() / from.chainLength();
    const int pivot = retargetedEffector(from, motion_.from, to, scale);
    const int effector = retargetedEffector(from, motion_.effector, to, scale);
    if (!(pivot < effector) || pivot < 1 || effector >= to.jointCount())
      throw Error(message("joints ", motion_.from, " and ", motion_.effector, " fall on one joint of ",
                          to.name, " (", to.jointCount(), " joints)"));
    Motion m = scaled(motion_, scale);
    m.from = pivot;
    m.effector = effector;
    m.syncToParent = false;
    return std::make_unique<JointLayer>(std::move(m));
  }

  std::unique_ptr<MotionLayer> remapped(const ChainMap& map) const override {
    const int pivot = remappedJoint(map, motion_.from);
    const int effector = remappedJoint(map, motion_.effector);
    if (pivot < 1 || map.joints[static_cast<std::size_t>(motion_.from)] != pivot || effector <= pivot)
      throw Error(message("its joints ", motion_.from, " to ", motion_.effector, " are not on ", map.to.name,
                          " any more"));
    Motion m = motion_;
    m.from = pivot;
    m.effector = effector;
    return with(std::move(m));
  }

  void validate(const Part& part) const override {
    const Motion& m = motion_;
    if (m.from < 1 || m.from >= m.effector || m.effector >= part.jointCount())
      throw Error(message("a per-joint motion from joint ", m.from, " to ", m.effector, " does not fit"));
    if (m.syncToParent) throw Error("a per-joint motion is not synced");
    if (m.deform != Deform::Bend) throw Error("a per-joint motion bends");
  }

  LayerInfo info() const override {
    LayerInfo info = strokeInfo("per-joint");
    info.name = message("the per-joint motion of joint ", motion_.effector);
    info.summary = message("Joint ", motion_.effector, ": its own stroke, pivoting on joint ", motion_.from);
    return info;
  }

  std::unique_ptr<MotionLayer> withStroke(const Part& part, Motion motion) const override {
    if (motion.deform != Deform::Bend) throw Error("a per-joint motion bends");
    Motion m = makeJointMotion(part, motion_.from, motion.effector, motion.stroke, motion.processing,
                               motion.startTime, motion.edits);
    m.orientation = motion.orientation;
    m.mirror = motion.mirror;
    return jointLayer(std::move(m));
  }

 protected:
  std::unique_ptr<MotionLayer> with(Motion motion) const override {
    return std::make_unique<JointLayer>(std::move(motion));
  }
};

}  // namespace

Motion makeJointMotion(const Part& part, int from, int effector, Stroke stroke, StrokeProcessing processing,
                       double startTime, std::vector<StrokeEdit> edits) {
  if (part.rigid)
    throw Error(message("part '", part.name, "' is rigid: its joints cannot move on their own"));
  if (from < 1 || from >= part.jointCount() - 1) {
    throw Error(message("pivot joint ", from, " is out of range: part '", part.name, "' has joints 1..",
                        part.jointCount() - 2, " to pivot on (0 is its root, where its own motion pivots)"));
  }
  if (effector <= from || effector >= part.jointCount()) {
    throw Error(message("effector ", effector, " does not lie past pivot joint ", from, ": part '", part.name,
                        "' has joints ", from + 1, "..", part.jointCount() - 1, " past it"));
  }
  Motion motion = assembleMotion(effector, std::move(stroke), processing, startTime, std::move(edits));
  motion.from = from;
  return motion;
}

int pivotFor(const Part& part, int effector) {
  int pivot = 0;
  for (const MotionLayer& layer : part.layers) {
    const Motion* m = layer.stroke();
    if (m && layer.stage() != Stage::Travel && m->effector < effector) pivot = std::max(pivot, m->effector);
  }
  return pivot;
}

std::unique_ptr<MotionLayer> jointLayer(Motion motion) {
  return std::make_unique<JointLayer>(std::move(motion));
}

void setJointMotion(Part& part, Motion motion) {
  part.layers.set(jointLayer(std::move(motion)));
}

bool removeJointMotion(Part& part, int effector) {
  return part.layers.remove(Stage::Joint, effector);
}

std::vector<const Motion*> jointMotions(const Part& part) {
  std::vector<const Motion*> out;
  for (const MotionLayer& layer : part.layers)
    if (layer.stage() == Stage::Joint) out.push_back(layer.stroke());
  return out;
}

Stroke pivotStroke(const Part& part, int from, double t, const Stroke& drawn) {
  if (from < 0 || from >= part.jointCount())
    throw Error(message("no joint ", from, " in part '", part.name, "'"));
  std::vector<Vec3> positions(part.restJoints.size());
  std::vector<Quat> rotations(part.restJoints.size());
  ChainPose pose{positions, rotations};
  part.layers.pose(part, t, pose, Stage::Joint, from);
  const auto j = static_cast<std::size_t>(from);
  const Quat back = rotations[j].conjugate();
  Stroke out = drawn;
  for (auto& s : out.samples) s.p = part.restJoints[j] + back * (s.p - positions[j]);
  return out;
}

}  // namespace polyp::anim
