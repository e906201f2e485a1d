// The part's own drawn motion: bend, stretch or both (drawn.h).

#include "polyp/anim/motion/drawn.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

#include "polyp/anim/bend.h"
#include "polyp/anim/group.h"
#include "polyp/anim/message.h"
#include "polyp/anim/secondary.h"
#include "stroke_layer.h"

namespace polyp::anim {

namespace {

constexpr int kOwnMotionSlot = 1;  // in the base, over an imported clip (slot 0)

class DrawnLayer final : public StrokeLayer {
 public:
  using StrokeLayer::StrokeLayer;
  std::unique_ptr<MotionLayer> clone() const override { return std::make_unique<DrawnLayer>(*this); }
  LayerKind kind() const override { return LayerKind::Drawn; }
  Stage stage() const override { return Stage::Base; }
  int slot() const override { return kOwnMotionSlot; }

  void apply(const Part& part, double t, ChainPose& pose) const override {
    const Motion& m = motion_;
    if (part.rigid) {  // one turn of the whole chain: the effector onto the root→target axis
      const Vec3 from = part.restJoints[static_cast<std::size_t>(m.effector)] - part.restJoints[0];
      const Vec3 to = m.target(t) - part.restJoints[0];
      const Quat q = from.norm() > 0.0 && to.norm() > 0.0 ? Quat::FromTwoVectors(from, to) : Quat::Identity();
      for (std::size_t k = 0; k < part.restJoints.size(); ++k) {
        pose.positions[k] = part.restJoints[0] + q * (part.restJoints[k] - part.restJoints[0]);
        pose.rotations[k] = q;
      }
      pose.stretch = 1.0;
      return;
    }
    if (m.deform == Deform::Stretch) {
      std::copy(part.restJoints.begin(), part.restJoints.end(), pose.positions.begin());
      std::fill(pose.rotations.begin(), pose.rotations.end(), Quat::Identity());
    } else {
      bendChain(part.restJoints, m.effector, m.target(t), pose.positions, pose.rotations);
    }
    const auto e = static_cast<std::size_t>(m.effector);
    pose.stretch = stretchAt(part, m, t, (pose.positions[e] - pose.positions[0]).norm());
  }

  bool ownStroke() const override { return true; }
  int effector() const override { return motion_.effector; }

  bool angularVelocity(const Part& part, double t, double lag, std::span<Vec3> omega) const override {
    if (motion_.deform == Deform::Stretch) return false;
    // Joint k of a bend turns by base + (k+1)α about the bend axis: φ_k(t), a rotation vector
    // (first order in the axis' own turn). Its rate, averaged over the past (secondary.h), or the
    // central difference of it at t.
    const auto turnAt = [&](double at, double weight, bool first) {
      const BendAngle b = bendAngle(part.restJoints, motion_.effector, motion_.target(at));
      for (std::size_t k = 0; k < omega.size(); ++k) {
        const Vec3 phi = weight * b.turn(static_cast<int>(k)) * b.axis;
        omega[k] = first ? phi : Vec3(omega[k] + phi);
      }
    };
    if (lag <= 0.0) {
      turnAt(t + kVelocityStep, 1.0 / (2.0 * kVelocityStep), true);
      turnAt(t - kVelocityStep, -1.0 / (2.0 * kVelocityStep), false);
      return true;
    }
    turnAt(t, 1.0 / lag, true);
    for (std::size_t q = 0; q < kLaguerreNodes.size(); ++q)
      turnAt(t - lag * kLaguerreNodes[q], -kLaguerreWeights[q] / lag, false);
    return true;
  }

  std::unique_ptr<MotionLayer> synced(bool on) const override {
    Motion m = motion_;
    m.syncToParent = on;
    return with(std::move(m));
  }
  bool isSynced() const override { return motion_.syncToParent; }
  void setSyncedCycle(std::shared_ptr<const Trajectory> cycle, double start) override {
    motion_.synced = std::move(cycle);
    motion_.syncedStart = start;
  }

  std::unique_ptr<MotionLayer> carriedTo(const Part& from, const Part& to) const override {
    if (to.rigid && motion_.deform != Deform::Bend)
      throw Error(message(to.name, " is rigid: it cannot ",
                          motion_.deform == Deform::Stretch ? "stretch" : "bend and stretch"));
    return std::make_unique<DrawnLayer>(pastedMotion(motion_, from, to));
  }

  std::unique_ptr<MotionLayer> remapped(const ChainMap& map) const override {
    const int effector = remappedJoint(map, motion_.effector);
    if (effector < 1)
      throw Error(
          message("its effector, joint ", motion_.effector, ", is not on ", map.to.name, " any more"));
    Motion m = motion_;
    m.effector = effector;
    m.synced.reset();
    return with(std::move(m));
  }

  void validate(const Part& part) const override {
    if (motion_.effector < 1 || motion_.effector >= part.jointCount())
      throw Error(message("the drawn motion's effector ", motion_.effector, " does not exist"));
  }

  LayerInfo info() const override {
    LayerInfo info = strokeInfo(deformName(motion_.deform));
    info.pivot = 0;
    info.name = message("the drawn motion (", info.kind, ")");
    info.summary = message("Drawn motion from joint ", motion_.effector, ": ",
                           motion_.deform == Deform::Bend      ? "bends"
                           : motion_.deform == Deform::Stretch ? "stretches"
                                                               : "bends and stretches",
                           motion_.syncToParent ? ", synced to its parent" : "");
    return info;
  }

  std::unique_ptr<MotionLayer> withStroke(const Part& part, Motion motion) const override {
    if (motion.effector < 1 || motion.effector >= part.jointCount())
      throw Error(message("effector ", motion.effector, " is out of range: part '", part.name,
                          "' has joints 1..", part.jointCount() - 1));
    return with(std::move(motion));
  }

  bool stretches(const Part& part) const override { return !part.rigid && motion_.deform != Deform::Bend; }

  using StrokeLayer::scaled;

 protected:
  std::unique_ptr<MotionLayer> with(Motion motion) const override {
    return std::make_unique<DrawnLayer>(std::move(motion));
  }
};

}  // namespace

Motion makeMotion(const Part& part, int effector, Stroke stroke, StrokeProcessing processing,
                  double startTime, std::vector<StrokeEdit> edits) {
  if (effector < 1 || effector >= part.jointCount()) {
    throw Error(message("effector ", effector, " is out of range: part '", part.name, "' has joints 1..",
                        part.jointCount() - 1, " (0 is its root)"));
  }
  return assembleMotion(effector, std::move(stroke), processing, startTime, std::move(edits));
}

Motion pastedMotion(const Motion& motion, const Part& from, const Part& to, int effector) {
  // report §3.4.1: trajectories are local to their part, so copying is scaling by the size ratio;
  // the effector goes to the same scaled distance, so the stroke drives the same place.
  const double scale = to.chainLength() / from.chainLength();
  if (effector < 0) effector = retargetedEffector(from, motion.effector, to, scale);
  if (effector < 1 || effector >= to.jointCount())
    throw Error(message("effector ", effector, " is out of range: part '", to.name, "' has joints 1..",
                        to.jointCount() - 1));
  Motion m = DrawnLayer::scaled(motion, scale);
  m.effector = effector;
  return m;
}

Motion pasteMotion(const Part& reference, const Part& target, int effector) {
  const Motion* m = ownMotion(reference);
  if (!m) throw Error(message("part '", reference.name, "' has no drawn motion to copy"));
  return pastedMotion(*m, reference, target, effector);
}

Deform chooseDeform(const Part& part, int effector, const Stroke& stroke, const Vec3& view) {
  if (effector < 1 || effector >= part.jointCount() || stroke.samples.size() < 2) return Deform::Bend;
  Vec3 axis = part.restJoints[static_cast<std::size_t>(effector)] - part.restJoints[0];
  if (view.norm() > 0.0) axis -= axis.dot(view.normalized()) * view.normalized();  // as seen
  Vec3 mean = Vec3::Zero();
  for (const auto& s : stroke.samples) mean += s.p;
  mean /= static_cast<double>(stroke.samples.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const auto& s : stroke.samples) spread += (s.p - mean) * (s.p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(spread);
  const Vec3 main = solver.eigenvectors().col(2);  // the largest spread
  if (!(axis.norm() > 0.0) || !main.allFinite()) return Deform::Bend;
  const double c = std::abs(main.dot(axis.normalized()));
  return c > std::cos(M_PI / 6.0) ? Deform::Stretch : c < std::cos(M_PI / 3.0) ? Deform::Bend : Deform::Both;
}

double stretchAt(const Part& part, const Motion& motion, double t, double bentReach) {
  if (motion.deform == Deform::Bend) return 1.0;
  const Vec3 rest = part.restJoints[static_cast<std::size_t>(motion.effector)] - part.restJoints[0];
  const double reach = rest.norm();
  if (!(reach > 0.0)) return 1.0;
  const Vec3 to = motion.target(t) - part.restJoints[0];
  const double s = motion.deform == Deform::Stretch ? to.dot(rest) / (reach * reach)
                                                    : to.norm() / (bentReach > 0.0 ? bentReach : reach);
  return std::isfinite(s) ? std::clamp(s, 0.25, 4.0) : 1.0;
}

Motion withEdit(const Motion& motion, StrokeEdit edit) {
  std::vector<StrokeEdit> edits = motion.edits;
  edits.push_back(std::move(edit));
  return restroked(motion, motion.stroke, std::move(edits));
}

std::unique_ptr<MotionLayer> drawnLayer(Motion motion) {
  motion.from = 0;
  return std::make_unique<DrawnLayer>(std::move(motion));
}

const Motion* ownMotion(const Part& part) {
  const MotionLayer* layer = part.layers.find(Stage::Base, kOwnMotionSlot);
  return layer ? layer->stroke() : nullptr;
}

Motion* ownMotion(Part& part) {
  return const_cast<Motion*>(ownMotion(std::as_const(part)));
}

void setOwnMotion(Part& part, Motion motion) {
  part.layers.set(drawnLayer(std::move(motion)));
}

bool removeOwnMotion(Part& part) {
  return part.layers.remove(Stage::Base, kOwnMotionSlot);
}

}  // namespace polyp::anim
