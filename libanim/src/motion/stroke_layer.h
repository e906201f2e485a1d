#pragma once
// What the three kinds made of one drawn stroke share (the part's own motion, a per-joint motion,
// a travel): their time, turn, reach and heading are the Motion's.

#include "polyp/anim/motion/layer.h"
#include "polyp/anim/part.h"

namespace polyp::anim {

class StrokeLayer : public MotionLayer {
 public:
  explicit StrokeLayer(Motion motion) : motion_(std::move(motion)) {}

  const Motion* stroke() const override { return &motion_; }
  Motion& motion() { return motion_; }
  const Motion& motion() const { return motion_; }

  double start() const override { return motion_.startTime; }
  double playedStart() const override { return motion_.playedStart(); }
  double madePeriod() const override { return motion_.trajectory.period(); }
  double playedPeriod() const override { return motion_.playedLength(); }
  void setRate(double rate) override { motion_.loopRate = rate; }
  std::unique_ptr<MotionLayer> startingAt(double t) const override;

  Turn turn() const override { return {motion_.orientation, motion_.mirror}; }
  std::unique_ptr<MotionLayer> turned(const Turn& turn) const override;
  /// The end of its stroke (mirrored, not turned).
  Vec3 reach(const Part& part) const override;
  /// Its stroke's first → last point (mirrored, not turned).
  Vec3 heading(const Part& part) const override;

 protected:
  /// The same kind of layer over another motion.
  virtual std::unique_ptr<MotionLayer> with(Motion motion) const = 0;
  /// The stroke (and its edits) scaled about the part's root, the mirror plane's offset too.
  static Motion scaled(const Motion& motion, double scale);
  /// The common part of info(): start, cycle, made period, effector.
  LayerInfo strokeInfo(std::string kind) const;

  Motion motion_;
};

}  // namespace polyp::anim
