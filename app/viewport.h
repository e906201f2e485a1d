#pragma once
// The 3D view: a VTK render window hosted in a Qt6 QOpenGLWidget (ARCHITECTURE.md, build facts),
// showing the skinned creatures at the document's time; mouse camera and stroke drawing.

#include <QOpenGLWidget>
#include <memory>

#include "document.h"
#include "polyp/anim/evaluate.h"

namespace polyp::app {

class Viewport : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit Viewport(Document* document, QWidget* parent = nullptr);
  ~Viewport() override;

  /// Widget coordinates (logical pixels) of a joint (creature-wide numbering) at the shown pose.
  QPointF jointScreenPosition(int creature, int joint) const;
  /// The pose currently shown.
  const anim::ScenePose& pose() const;
  /// Fits the camera to the whole scene (key F).
  void frameAll();
  /// Re-evaluates and redraws the pose at the document's time (after an edit).
  void refresh() { updatePose(); }
  /// The joint picked for drawing, as (creature, part, joint), or part = -1.
  struct Pick {
    int creature = -1, part = -1, joint = -1;
  };
  Pick picked() const;
  /// Points of the parent's ghost shown while drawing (0 when none).
  long ghostPoints() const;

 signals:
  /// A stroke was drawn (part rest frame, seconds from the press); startTime = scene time at the press.
  /// `edit`: -1 for a new motion, else the StrokeEdit::Kind of a fix drawn over the existing one
  /// (Ctrl-drag continues it, Ctrl+Shift-drag redraws it from the current time).
  void strokeDrawn(int creature, int part, int effector, const anim::Stroke& stroke, double startTime,
                   int edit);
  void statusMessage(const QString& text);
  /// A joint was picked (a press on it or on its part).
  void pickChanged(const Viewport::Pick& pick);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void rebuildScene();
  void updatePose();
  struct Impl;
  std::unique_ptr<Impl> d_;
  Document* document_;
};

}  // namespace polyp::app
