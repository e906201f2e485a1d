#pragma once
/// A part's motion stack (issue 27): its layers in stage order, a value (copies copy the layers),
/// and the operations every tool uses on a whole part — so the layers of one part keep their
/// relative timing and turn whatever a tool does to it.

#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "polyp/anim/motion/layer.h"

namespace polyp::anim {

class MotionStack {
 public:
  MotionStack() = default;
  MotionStack(const MotionStack& other);
  MotionStack& operator=(const MotionStack& other);
  MotionStack(MotionStack&&) noexcept = default;
  MotionStack& operator=(MotionStack&&) noexcept = default;

  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = MotionLayer;
    using difference_type = std::ptrdiff_t;
    using pointer = const MotionLayer*;
    using reference = const MotionLayer&;
    explicit const_iterator(std::vector<std::unique_ptr<MotionLayer>>::const_iterator at) : at_(at) {}
    reference operator*() const { return **at_; }
    pointer operator->() const { return at_->get(); }
    const_iterator& operator++() {
      ++at_;
      return *this;
    }
    bool operator==(const const_iterator&) const = default;

   private:
    std::vector<std::unique_ptr<MotionLayer>>::const_iterator at_;
  };
  const_iterator begin() const { return const_iterator(layers_.begin()); }
  const_iterator end() const { return const_iterator(layers_.end()); }
  bool empty() const { return layers_.empty(); }
  std::size_t size() const { return layers_.size(); }
  const MotionLayer& operator[](std::size_t i) const { return *layers_[i]; }
  /// For what is derived from the scene (rates, synchronized cycles): refreshDerived.
  MotionLayer& layer(std::size_t i) { return *layers_[i]; }

  /// The base layer that plays (a drawn motion over an imported clip), or null.
  const MotionLayer* base() const;
  MotionLayer* base() { return const_cast<MotionLayer*>(std::as_const(*this).base()); }
  /// The layer that speaks for the part in the tools (whose start and turn they read and set):
  /// the base, else the first layer; null for an empty stack.
  const MotionLayer* lead() const;
  /// The layer in that place, or null.
  const MotionLayer* find(Stage stage, int slot = 0) const;
  /// Puts a layer in its place, replacing the one of the same stage and slot.
  void set(std::unique_ptr<MotionLayer> layer);
  /// Removes the layer of that stage and slot; false when there is none.
  bool remove(Stage stage, int slot = 0);
  void clear() { layers_.clear(); }

  // ---- Playing ---------------------------------------------------------------------------------
  /// Whether any of its layers moves the part.
  bool moves(const Part& part) const;
  /// The chain at scene time t, from rest through the stages up to `last` (per-joint motions only
  /// those pivoting short of `beforePivot`). The stretch is returned in pose.stretch, not applied.
  void pose(const Part& part, double t, ChainPose& pose, Stage last = Stage::Wave,
            int beforePivot = 1 << 30) const;
  /// Where the travel has moved the root at t (part frame; zero without one).
  Vec3 rootShift(double t) const;
  /// Whether secondary motion is laid over the part (not over an imported clip).
  bool takesSecondary() const;
  /// The part's own stroke when it plays (report eq. 6's own motion), or null.
  const MotionLayer* ownStroke(const Part& part) const;
  /// The joint the playing base drives toward its target (its drawn motion's effector), -1 for none.
  int effector() const;
  /// Whether a layer may scale the chain.
  bool stretches(const Part& part) const;
  /// Scene seconds the longest played cycle lasts (0 with none).
  double longestCycle() const;
  /// The periods of its cycles as made, before a scene loop retimes them.
  void madePeriods(std::vector<double>& out) const;
  /// Throws Error naming the layer and what is wrong.
  void validate(const Part& part) const;

  // ---- The tools, on every layer at once -------------------------------------------------------
  /// Every layer shifted in time by the same amount, so that the lead starts at `start`.
  MotionStack startingAt(double start) const;
  /// Every layer turned about the rest axis by the same amount, so the lead plays at `angle`.
  MotionStack turnedTo(double angle) const;
  /// Every layer mirrored across a plane of the part frame (unit normal, offset: n·p = d), or,
  /// mirrored across it already, mirrored back; throws Error when one is mirrored across another.
  MotionStack mirroredAcross(const Vec3& normal, double offset) const;
  /// The layers on another part (paste), scaled to it; those that cannot go there are left out,
  /// each with its reason in `refused`. Throws Error when none can (or there is none).
  MotionStack carriedTo(const Part& from, const Part& to, std::vector<std::string>* refused = nullptr) const;
  /// The layers on a part a rig edit made (ChainMap); those that cannot follow are left out, each
  /// with its reason in `dropped`.
  MotionStack remapped(const ChainMap& map, std::vector<std::string>* dropped = nullptr) const;

 private:
  std::vector<std::unique_ptr<MotionLayer>> layers_;  ///< stage order, then order within a stage
};

}  // namespace polyp::anim
