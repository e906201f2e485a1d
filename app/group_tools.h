#pragma once
// The group tools of the app (issue 5, report §3.4): selection commands, copy-paste of motions,
// orientation (random, toward a movable target, global, mirror) and timing (same, random, along
// a drawn gradient stroke, anchor) applied to the selection — per sub-group when it was selected
// as a group of groups. Every tool is one undoable command.

#include <QObject>
#include <cstdint>
#include <optional>

#include "document.h"
#include "polyp/anim/tools.h"

class QMenu;
class QMenuBar;

namespace polyp::plugin {
class GroupTool;
}

namespace polyp::app {

class Viewport;

class GroupTools : public QObject {
  Q_OBJECT
 public:
  GroupTools(Document* document, Viewport* viewport, QObject* parent = nullptr);

  /// Adds Copy/Paste to `edit`, and the Select and Animate menus to the bar.
  void buildMenus(QMenuBar* bar, QMenu* edit);

  void copyMotion();
  /// Pastes the copied motion onto every selected part (but the one it came from).
  void pasteMotion();
  /// Pastes the active part's motion onto its siblings or similar parts.
  void pasteTo(bool siblings);
  void selectSiblings();
  void selectSimilar();
  void selectAll();
  /// Orientation tools but Target; `mirrorNormal` (world) for Mirror.
  /// Mirror planes pass through the creature's origin unless `mirrorPoint` is given.
  void orient(anim::OrientationMode mode, const anim::Vec3& mirrorNormal = anim::Vec3::UnitX(),
              const std::optional<anim::Vec3>& mirrorPoint = std::nullopt);
  /// Shows the target handle near the selection and turns the selected motions toward it; drag
  /// the handle (green) to update them live.
  void orientTowardTarget();
  /// Timing tools but Stroke; Stroke waits for the gradient stroke to be drawn.
  void timing(anim::TimingMode mode);

 signals:
  void statusMessage(const QString& text);

 private:
  /// The selection's units, keeping only parts that something moves; empty with a message when none.
  std::vector<std::vector<int>> animatedUnits();
  void push(const anim::MotionChanges& changes, const QString& text, int dragSession = -1);
  void applyPlugin(const plugin::GroupTool& tool);
  void moveHandle(const anim::Vec3& position);
  /// The reference's layers onto each target, one undo step (what cannot go there is left out, said).
  void pasteAll(const anim::Part& reference, const std::vector<int>& targets);
  void applyGradient(const anim::Stroke& worldStroke);

  Document* document_;
  Viewport* viewport_;
  std::optional<anim::Part> copied_;  ///< the part whose motion was copied, as it was
  std::uint64_t seed_ = 0;            ///< random tools: a new seed each time (shown in the status bar)
  int dragSession_ = 0;
  bool withSecondary_ = false;  ///< paste copies the secondary-motion settings too
};

}  // namespace polyp::app
