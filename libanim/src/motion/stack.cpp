// A part's motion stack (stack.h).

#include "polyp/anim/motion/stack.h"

#include <algorithm>

#include "polyp/anim/message.h"
#include "polyp/anim/part.h"

namespace polyp::anim {

namespace {
/// Where a layer goes: by stage, then order within it.
bool before(const MotionLayer& a, const MotionLayer& b) {
  if (a.stage() != b.stage()) return a.stage() < b.stage();
  return a.order() < b.order();
}
}  // namespace

MotionStack::MotionStack(const MotionStack& other) {
  layers_.reserve(other.layers_.size());
  for (const auto& l : other.layers_) layers_.push_back(l->clone());
}

MotionStack& MotionStack::operator=(const MotionStack& other) {
  if (this != &other) *this = MotionStack(other);
  return *this;
}

const MotionLayer* MotionStack::base() const {
  const MotionLayer* top = nullptr;
  for (const auto& l : layers_)
    if (l->stage() == Stage::Base) top = l.get();
  return top;
}

const MotionLayer* MotionStack::lead() const {
  if (const MotionLayer* b = base()) return b;
  return layers_.empty() ? nullptr : layers_.front().get();
}

const MotionLayer* MotionStack::find(Stage stage, int slot) const {
  for (const auto& l : layers_)
    if (l->stage() == stage && l->slot() == slot) return l.get();
  return nullptr;
}

void MotionStack::set(std::unique_ptr<MotionLayer> layer) {
  if (!layer) return;
  remove(layer->stage(), layer->slot());
  const auto at =
      std::find_if(layers_.begin(), layers_.end(), [&](const auto& l) { return before(*layer, *l); });
  layers_.insert(at, std::move(layer));
}

bool MotionStack::remove(Stage stage, int slot) {
  return std::erase_if(layers_, [&](const auto& l) { return l->stage() == stage && l->slot() == slot; }) > 0;
}

bool MotionStack::moves(const Part& part) const {
  return std::any_of(layers_.begin(), layers_.end(), [&](const auto& l) { return l->plays(part); });
}

void MotionStack::pose(const Part& part, double t, ChainPose& pose, Stage last, int beforePivot) const {
  std::copy(part.restJoints.begin(), part.restJoints.end(), pose.positions.begin());
  std::fill(pose.rotations.begin(), pose.rotations.end(), Quat::Identity());
  pose.stretch = 1.0;
  const MotionLayer* top = base();
  for (const auto& l : layers_) {
    const Stage stage = l->stage();
    if (stage > last) break;
    if ((stage == Stage::Base && l.get() != top) || (stage == Stage::Joint && l->order() >= beforePivot))
      continue;
    if (l->plays(part)) l->apply(part, t, pose);
  }
}

Vec3 MotionStack::rootShift(double t) const {
  Vec3 shift = Vec3::Zero();
  for (const auto& l : layers_) shift += l->rootShift(t);
  return shift;
}

bool MotionStack::takesSecondary() const {
  const MotionLayer* b = base();
  return !b || b->takesSecondary();
}

const MotionLayer* MotionStack::ownStroke(const Part& part) const {
  const MotionLayer* b = base();
  return b && b->ownStroke() && b->plays(part) ? b : nullptr;
}

int MotionStack::effector() const {
  const MotionLayer* b = base();
  return b ? b->effector() : -1;
}

bool MotionStack::stretches(const Part& part) const {
  const MotionLayer* b = base();
  return b && b->stretches(part);
}

double MotionStack::longestCycle() const {
  double longest = 0.0;
  const MotionLayer* top = base();
  for (const auto& l : layers_)
    if (l->stage() != Stage::Base || l.get() == top) longest = std::max(longest, l->playedPeriod());
  return longest;
}

void MotionStack::madePeriods(std::vector<double>& out) const {
  const MotionLayer* top = base();
  for (const auto& l : layers_)
    if (l->stage() != Stage::Base || l.get() == top) out.push_back(l->madePeriod());
}

void MotionStack::validate(const Part& part) const {
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const MotionLayer& l = *layers_[i];
    try {
      l.validate(part);
    } catch (const Error& e) {
      throw Error(message(layerName(l), ": ", e.what()));
    }
    for (std::size_t k = 0; k < i; ++k)
      if (layers_[k]->stage() == l.stage() && layers_[k]->slot() == l.slot())
        throw Error(message(layerName(l), ": the part has two in one place"));
  }
}

MotionStack MotionStack::startingAt(double start) const {
  const MotionLayer* l = lead();
  const double shift = l ? start - l->start() : 0.0;
  MotionStack out;
  for (const auto& layer : layers_) out.layers_.push_back(layer->startingAt(layer->start() + shift));
  return out;
}

MotionStack MotionStack::turnedTo(double angle) const {
  const MotionLayer* l = lead();
  const double turn = l ? angle - l->turn().angle : 0.0;
  MotionStack out;
  for (const auto& layer : layers_) {
    Turn t = layer->turn();
    t.angle += turn;
    out.layers_.push_back(layer->turned(t));
  }
  return out;
}

MotionStack MotionStack::mirroredAcross(const Vec3& normal, double offset) const {
  MotionStack out;
  for (const auto& layer : layers_) {
    Turn t = layer->turn();
    // The plane in the frame before the layer's own turn (the mirror comes first). The played
    // motion is R·M0·p; reflecting it by S gives R·(R⁻¹SR)·M0·p. Two reflections across the same
    // plane cancel.
    const Vec3 n = Eigen::AngleAxisd(-t.angle, Vec3::UnitY()) * normal.normalized();
    const Eigen::Vector4d plane(n.x(), n.y(), n.z(), offset);
    if (t.mirror && (*t.mirror - plane).norm() < 1e-9)
      t.mirror.reset();
    else if (!t.mirror)
      t.mirror = plane;
    else
      throw Error(
          message(layerName(*layer), " is already mirrored across another plane: mirror it back first"));
    out.layers_.push_back(layer->turned(t));
  }
  return out;
}

MotionStack MotionStack::carriedTo(const Part& from, const Part& to,
                                   std::vector<std::string>* refused) const {
  if (layers_.empty()) throw Error(message("part '", from.name, "' has no motion to copy"));
  MotionStack out;
  std::string first;
  for (const auto& layer : layers_) {
    try {
      out.set(layer->carriedTo(from, to));
    } catch (const Error& e) {
      const std::string why =
          message(layerName(*layer), " of ", from.name, " cannot go onto ", to.name, ": ", e.what());
      if (first.empty()) first = why;
      if (refused) refused->push_back(why);
    }
  }
  if (out.empty()) throw Error(first);
  return out;
}

MotionStack MotionStack::remapped(const ChainMap& map, std::vector<std::string>* dropped) const {
  MotionStack out;
  for (const auto& layer : layers_) {
    try {
      out.set(layer->remapped(map));
    } catch (const Error& e) {
      if (dropped)
        dropped->push_back(message(map.from.name, ": ", layerName(*layer), " is gone (", e.what(), ")"));
    }
  }
  return out;
}

}  // namespace polyp::anim
