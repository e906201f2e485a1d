#pragma once

#include <algorithm>
// The open project: the scene, its file, its undo stack and the scene clock.

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <optional>

#include "polyp/anim/scene.h"
#include "polyp/anim/tools.h"
#include "polyp/model/core/mesh.h"

namespace polyp::app {

/// What the group tools apply to: some parts of one creature, the active one (the reference of
/// copy, global orientation and anchor), and the group they were selected as (-1: none), so a
/// group of groups is treated per sub-group.
struct Selection {
  int creature = 0;
  std::vector<int> parts;  ///< sorted, each once
  int active = -1;         ///< a member of parts, or -1
  int group = -1;
  bool contains(int part) const;
  bool operator==(const Selection&) const = default;
};

/// A movable target for "orient toward a target" (report §3.4.2): the parts it steers.
struct TargetHandle {
  int creature = 0;
  std::vector<int> parts;
  anim::Vec3 position = anim::Vec3::Zero();  ///< world
};

class Document : public QObject {
  Q_OBJECT
 public:
  explicit Document(QObject* parent = nullptr);

  const anim::Scene& scene() const { return scene_; }
  QUndoStack* undoStack() { return &undo_; }
  const QString& path() const { return path_; }

  /// Replaces the whole scene (new or opened file); clears the undo history.
  void reset(anim::Scene scene, const QString& path);
  /// The bakes of stateful secondary-motion models are derived: rebuild them after an edit.
  void refreshBakes();
  void setPath(const QString& path) { path_ = path; }

  /// Only for commands: a part's secondary-motion settings.
  void setSecondary(int creature, int part, const anim::SecondarySettings& settings);
  /// Only for commands: the scene-wide secondary-motion settings.
  void setSceneSecondary(const anim::SceneSecondary& settings);
  /// Only for commands: the scene loop length (0: none).
  void setLoopLength(double seconds);
  /// Only for commands: what moves each of these parts, their motion layers (one refresh); the
  /// rig, the selection and the view stay.
  void setLayers(int creature, const anim::MotionChanges& changes);
  /// Only for commands: a creature's groups.
  void setGroups(int creature, std::vector<anim::Group> groups);
  /// Only for commands: replaces a creature (a rig correction); the selection is cleared.
  void setCreature(int creature, anim::Creature value);
  /// Only for commands: replaces every creature (rigging the painting); the selection is cleared.
  void setCreatures(std::vector<anim::Creature> creatures);
  /// Only for commands: the painted strokes and the shape they make (model::paintedShape).
  void setPainting(std::vector<anim::PaintStroke> strokes, model::TriangleMesh shape);
  /// The shape the painted strokes make (empty when there is none).
  /// Whether the creature was rigged from the painted strokes (one part per stroke): then a
  /// painting edit rigs it again, and the creature is the painted shape.
  bool rigFollowsPainting() const {
    return scene_.creatures.size() == 1 && !scene_.painting.empty() &&
           std::any_of(scene_.creatures[0].parts.begin(), scene_.creatures[0].parts.end(),
                       [](const anim::Part& p) { return p.paintStroke >= 0; });
  }
  const model::TriangleMesh& paintedMesh() const { return paintedMesh_; }

  const Selection& selection() const { return selection_; }
  /// Selects parts (indices checked; sorted; the active part kept only when selected).
  void setSelection(Selection selection);
  const std::optional<TargetHandle>& targetHandle() const { return handle_; }
  void setTargetHandle(std::optional<TargetHandle> handle);

  // The scene clock, in seconds.
  double time() const { return time_; }
  void setTime(double t);
  bool playing() const { return playing_; }
  void setPlaying(bool playing);
  /// Length the time slider covers: the scene loop, else the longest cycle (at least 2 s).
  double timelineLength() const;
  /// A new number for a run of commands that merge into one undo step (a drag, a spin box).
  int nextDragSession() { return ++dragSessions_; }

 signals:
  void sceneReset();
  void motionChanged(int creature, int part);
  void secondaryChanged();
  void loopChanged();
  void groupsChanged();
  /// A creature's structure changed (parts, joints, skin): views rebuild, the camera stays.
  void creatureChanged();
  void paintingChanged();
  void selectionChanged();
  void handleChanged();
  void timeChanged(double t);
  void playingChanged(bool playing);

 private:
  anim::Scene scene_;
  QString path_;
  QUndoStack undo_;
  Selection selection_;
  std::optional<TargetHandle> handle_;
  model::TriangleMesh paintedMesh_;
  double time_ = 0.0;
  bool playing_ = false;
  int dragSessions_ = 0;
};

}  // namespace polyp::app
