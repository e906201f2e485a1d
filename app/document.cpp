#include "document.h"

#include <algorithm>

#include "polyp/anim/sync.h"

namespace polyp::app {

Document::Document(QObject* parent) : QObject(parent) {}

void Document::reset(anim::Scene scene, const QString& path) {
  scene_ = std::move(scene);
  path_ = path;
  undo_.clear();
  time_ = 0.0;
  emit sceneReset();
  emit timeChanged(time_);
}

void Document::setMotion(int creature, int part, std::optional<anim::Motion> motion) {
  scene_.creatures.at(creature).parts.at(part).motion = std::move(motion);
  refreshBakes();
  emit motionChanged(creature, part);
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
      if (p.motion) longest = std::max(longest, p.motion->startTime + p.motion->played().period());
    }
  }
  return longest;
}

}  // namespace polyp::app
