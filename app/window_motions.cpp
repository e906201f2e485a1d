// The window's motions beyond the part's own drawn one (issue 19): waves, travels and per-joint
// motions from strokes, and clearing what moves a part; each one undo step.

#include <QStatusBar>
#include <cmath>

#include "commands.h"
#include "main_window.h"
#include "modes.h"
#include "polyp/anim/joint_motion.h"
#include "polyp/anim/wave.h"
#include "viewport.h"

namespace polyp::app {

void MainWindow::applyWave(int creature, int part, const anim::Stroke& stroke, double startTime) {
  anim::Part p = document_.scene().creatures.at(creature).parts.at(part);
  if (p.rigid) throw anim::Error(p.name + " is rigid: it cannot wave");
  const anim::TravellingWave& w = p.wave.emplace(anim::waveFromStroke(p.restJoints, stroke, startTime));
  const QString name = QString::fromStdString(p.name);
  const QString message = tr("A wave along %1: %2°, %3 part lengths long, %4 s a period")
                              .arg(name)
                              .arg(w.amplitude * 180.0 / M_PI, 0, 'f', 0)
                              .arg(w.wavelength, 0, 'f', 2)
                              .arg(w.period, 0, 'f', 2);
  document_.undoStack()->push(
      partMotionsCommand(&document_, creature, part, p, tr("Wave along %1").arg(name)));
  document_.setTime(startTime);
  document_.setPlaying(true);
  statusBar()->showMessage(message);
}

void MainWindow::applyTravel(int creature, int part, const anim::Stroke& stroke, double startTime) {
  anim::Part p = document_.scene().creatures.at(creature).parts.at(part);
  p.travel = anim::makeTravel(p, stroke, {}, startTime);
  const std::string& creatureName = document_.scene().creatures.at(creature).name;
  const QString name = QString::fromStdString(creatureName.empty() ? p.name : creatureName);
  const QString message = tr("%1 travels along the stroke: %2 s a cycle; its details trail behind")
                              .arg(name)
                              .arg(p.travel->trajectory.period(), 0, 'f', 2);
  document_.undoStack()->push(
      partMotionsCommand(&document_, creature, part, p, tr("Travel of %1").arg(name)));
  document_.setTime(startTime);
  document_.setPlaying(true);
  statusBar()->showMessage(message);
}

void MainWindow::applyJointMotion(int creature, int part, int pivot, int effector, const anim::Stroke& stroke,
                                  double startTime) {
  anim::Part p = document_.scene().creatures.at(creature).parts.at(part);
  // Drawn on the part as posed now: kept in the pivot's terms, so it plays where it was drawn.
  anim::setJointMotion(
      p, anim::makeJointMotion(p, pivot, effector, anim::pivotStroke(p, pivot, startTime, stroke), {},
                               startTime));
  const QString name = QString::fromStdString(p.name);
  document_.undoStack()->push(partMotionsCommand(&document_, creature, part, p,
                                                 tr("Motion of %1, joint %2").arg(name).arg(effector)));
  document_.setTime(startTime);
  document_.setPlaying(true);
  statusBar()->showMessage(tr("Joint %1 of %2 follows its own stroke, pivoting on joint %3 (Ctrl+Z undoes)")
                               .arg(effector)
                               .arg(name)
                               .arg(pivot));
}

void MainWindow::clearPickedMotion() {
  const Viewport::Pick pick = viewport_->picked();
  if (pick.part < 0) return;
  anim::Part p = document_.scene().creatures.at(pick.creature).parts.at(pick.part);
  if (!p.motion && p.jointMotions.empty() && !p.wave && !p.travel) return;  // nothing drawn to clear
  const QString name = QString::fromStdString(p.name);
  QString what = tr("Clear motion of %1").arg(name);
  if (anim::removeJointMotion(p, pick.joint)) {
    what = tr("Clear motion of %1, joint %2").arg(name).arg(pick.joint);
  } else {
    PartMotions{}.applyTo(p);
  }
  document_.undoStack()->push(partMotionsCommand(&document_, pick.creature, pick.part, p, what));
  statusBar()->showMessage(what);
}

}  // namespace polyp::app
