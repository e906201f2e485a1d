#include "document.h"

#include <algorithm>

#include "polyp/anim/sync.h"
#include "polyp/model/shape/paint.h"

namespace polyp::app {

Document::Document(QObject* parent) : QObject(parent) {}

bool Selection::contains(int part) const {
  return std::binary_search(parts.begin(), parts.end(), part);
}

void Document::reset(anim::Scene scene, const QString& path) {
  scene_ = std::move(scene);
  for (auto& creature : scene_.creatures) anim::bindAttachments(creature);  // details on their parent's skin
  path_ = path;
  undo_.clear();
  time_ = 0.0;
  selection_ = {};
  handle_.reset();
  try {
    paintedMesh_ = model::paintedShape(scene_.painting);
  } catch (const anim::Error&) {
    paintedMesh_ = {};  // validated on load: cannot happen for a file
  }
  emit sceneReset();
  emit selectionChanged();
  emit handleChanged();
  emit paintingChanged();
  emit timeChanged(time_);
}

void Document::setSecondary(int creature, int part, const anim::SecondarySettings& settings) {
  scene_.creatures.at(creature).parts.at(part).secondary = settings;
  refreshBakes();
  emit secondaryChanged();
}

void Document::setSceneSecondary(const anim::SceneSecondary& settings) {
  scene_.secondary = settings;
  refreshBakes();
  emit secondaryChanged();
}

void Document::setLoopLength(double seconds) {
  scene_.loopLength = seconds;
  refreshBakes();
  emit loopChanged();
}

void Document::setLayers(int creature, const anim::MotionChanges& changes) {
  auto& parts = scene_.creatures.at(creature).parts;
  for (const auto& [part, layers] : changes) parts.at(part).layers = layers;
  refreshBakes();
  for (const auto& change : changes) emit motionChanged(creature, change.first);
}

void Document::setGroups(int creature, std::vector<anim::Group> groups) {
  scene_.creatures.at(creature).groups = std::move(groups);
  if (selection_.group >= static_cast<int>(scene_.creatures[creature].groups.size())) selection_.group = -1;
  emit groupsChanged();
}

void Document::setCreature(int creature, anim::Creature value) {
  scene_.creatures.at(creature) = std::move(value);
  selection_ = {};
  handle_.reset();
  refreshBakes();
  emit creatureChanged();
  emit selectionChanged();
  emit handleChanged();
}

void Document::setCreatures(std::vector<anim::Creature> creatures) {
  scene_.creatures = std::move(creatures);
  selection_ = {};
  handle_.reset();
  refreshBakes();
  emit creatureChanged();
  emit selectionChanged();
  emit handleChanged();
}

void Document::setPainting(std::vector<anim::PaintStroke> strokes, model::TriangleMesh shape) {
  scene_.painting = std::move(strokes);
  paintedMesh_ = std::move(shape);
  emit paintingChanged();
}

void Document::setSelection(Selection selection) {
  if (selection.creature < 0 || selection.creature >= static_cast<int>(scene_.creatures.size())) {
    selection = {};
  } else {
    const int count = static_cast<int>(scene_.creatures[selection.creature].parts.size());
    std::erase_if(selection.parts, [count](int p) { return p < 0 || p >= count; });
    std::sort(selection.parts.begin(), selection.parts.end());
    selection.parts.erase(std::unique(selection.parts.begin(), selection.parts.end()), selection.parts.end());
    if (!selection.contains(selection.active))
      selection.active = selection.parts.empty() ? -1 : selection.parts.front();
  }
  if (selection == selection_) return;
  selection_ = std::move(selection);
  emit selectionChanged();
}

void Document::setTargetHandle(std::optional<TargetHandle> handle) {
  handle_ = std::move(handle);
  emit handleChanged();
}

void Document::refreshBakes() {
  try {
    anim::refreshDerived(scene_);
  } catch (const anim::Error&) {
    // A failed bake leaves that part on the analytic model (its bake is dropped); nothing is lost.
    for (auto& c : scene_.creatures) {
      for (auto& p : c.parts) p.baked.reset();
    }
  }
}

void Document::setTime(double t) {
  time_ = t;
  emit timeChanged(t);
}

void Document::setPlaying(bool playing) {
  if (playing_ == playing) return;
  playing_ = playing;
  emit playingChanged(playing);
}

double Document::timelineLength() const {
  if (scene_.loopLength > 0.0) return scene_.loopLength;
  double longest = 2.0;
  for (const auto& c : scene_.creatures) {
    for (const auto& p : c.parts) {
      const anim::MotionLayer* lead = p.layers.lead();
      longest = std::max(longest, (lead ? lead->start() : 0.0) + p.layers.longestCycle());
    }
  }
  return longest;
}

}  // namespace polyp::app
