// The window's motions from strokes (motion/from_stroke.h decides which layer a stroke makes), fixes
// drawn over them, and clearing what moves a part; each one undo step.

#include <QAction>
#include <QStatusBar>
#include <cmath>

#include "commands.h"
#include "main_window.h"
#include "modes.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/from_stroke.h"
#include "polyp/anim/motion/joint.h"
#include "viewport.h"

namespace polyp::app {

void MainWindow::applyStroke(int creature, int part, int effector, const anim::Stroke& stroke,
                             double startTime, int edit) {
  if (stroke.samples.size() < 2) {
    statusBar()->showMessage(tr("Joint picked: drag beside it to draw a motion"));
    return;
  }
  try {
    if (edit >= 0 && fixMotion(creature, part, effector, stroke, startTime, edit)) return;
    anim::Part p = document_.scene().creatures.at(creature).parts.at(part);
    anim::StrokeRequest request;
    request.joint = effector;
    request.startTime = startTime;
    const QAction* wave = findChild<QAction*>("waveTool");
    request.wave = wave && wave->isChecked();
    if (edit >= 0) request.pivot = 0;  // a fix with nothing to fix: the part's own motion
    // Along the part as seen stretches it, across bends it: the view's direction in the part frame.
    const anim::ViewCamera camera = viewport_->camera();
    const anim::Creature& c = document_.scene().creatures[static_cast<std::size_t>(creature)];
    request.view =
        (c.placement.rotation * p.restFrame.rotation).conjugate() * (camera.focalPoint - camera.position);
    request.onPosedPart = true;  // a joint's own stroke is kept in its pivot's terms
    std::unique_ptr<anim::MotionLayer> layer = anim::layerFromStroke(p, stroke, request);
    const anim::LayerInfo info = layer->info();
    p.layers.set(std::move(layer));
    const QString name = QString::fromStdString(p.name);
    document_.undoStack()->push(
        layersCommand(&document_, creature, part, std::move(p.layers),
                      tr("Draw %1 on %2").arg(QString::fromStdString(info.name), name)));
    document_.setTime(startTime);
    document_.setPlaying(true);
    statusBar()->showMessage(tr("%1 — %2, %3 s a cycle (Ctrl+Z undoes)")
                                 .arg(name, QString::fromStdString(info.summary))
                                 .arg(info.made, 0, 'f', 2));
  } catch (const anim::Error& e) {
    strokeRefused(QString::fromStdString(e.what()));
  }
}

bool MainWindow::fixMotion(int creature, int part, int effector, const anim::Stroke& stroke, double startTime,
                           int edit) {
  anim::Part p = document_.scene().creatures.at(creature).parts.at(part);
  // Continue it, or redraw it from where it was in its cycle — the joint's own trajectory when it
  // has one (the stroke in its pivot's terms), else the part's own motion.
  const anim::MotionLayer* layer = anim::fixedLayer(p, effector);
  if (!layer) return false;
  const anim::Motion* old = layer->stroke();
  const bool joint = old->from > 0;  // a joint's own trajectory: drawn in its pivot's terms
  const double drawnLength =
      old->trajectory.closed ? old->trajectory.period() : 0.5 * old->trajectory.period();
  const double from = std::min(old->cycleTime(startTime), drawnLength - anim::Trajectory::kStep);
  const anim::Stroke drawn = joint ? anim::pivotStroke(p, old->from, startTime, stroke) : stroke;
  anim::Motion fixed =
      anim::withEdit(*old, {static_cast<anim::StrokeEdit::Kind>(edit), drawn, std::max(0.0, from)});
  p.layers.set(layer->withStroke(p, std::move(fixed)));
  const QString name = QString::fromStdString(p.name);
  document_.undoStack()->push(layersCommand(
      &document_, creature, part, std::move(p.layers),
      joint ? tr("Fix motion of %1, joint %2").arg(name).arg(effector) : tr("Fix motion of %1").arg(name)));
  document_.setTime(startTime);
  document_.setPlaying(true);
  return true;
}

void MainWindow::clearPickedMotion() {
  const Viewport::Pick pick = viewport_->picked();
  if (pick.part < 0) return;
  anim::Part p = document_.scene().creatures.at(pick.creature).parts.at(pick.part);
  if (p.layers.empty()) return;  // nothing to clear
  const QString name = QString::fromStdString(p.name);
  QString what = tr("Clear motion of %1").arg(name);
  const anim::MotionLayer* own = anim::fixedLayer(p, pick.joint);
  if (own && own != p.layers.lead()) {  // the joint's own trajectory alone
    what = tr("Clear motion of %1, joint %2").arg(name).arg(pick.joint);
    p.layers.remove(own->stage(), own->slot());
  } else {
    p.layers.clear();
  }
  document_.undoStack()->push(layersCommand(&document_, pick.creature, pick.part, std::move(p.layers), what));
  statusBar()->showMessage(what);
}

}  // namespace polyp::app
