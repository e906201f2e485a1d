// The viewport's pointer input: picking joints and parts, selection by click and lasso,
// drawing motions, the gradient stroke, the target handle, painting, and the camera.

#include <QCoreApplication>
#include <QMouseEvent>
#include <QWheelEvent>

#include "polyp/anim/bend.h"
#include "polyp/model/shape/paint.h"
#include "selection.h"
#include "viewport_impl.h"

namespace polyp::app {

namespace {
/// Seconds from the press to an event at `timestamp` (ms, the window system's time): a stroke keeps
/// the hand's timing however late a busy window handles its events. Events without a time (0)
/// fall back to when they are handled.
double strokeTime(quint64 timestamp, quint64 pressedAt, const QElapsedTimer& clock) {
  if (timestamp != 0 && pressedAt != 0 && timestamp >= pressedAt)
    return static_cast<double>(timestamp - pressedAt) * 1e-3;
  return static_cast<double>(clock.nsecsElapsed()) * 1e-9;
}
}  // namespace

Viewport::Pick Viewport::pickAt(const QPointF& position) {
  // A joint under the pointer, else the nearest joint of the part under it. A detail's root is its
  // parent's to move; a root part's root joint is picked (a stroke from it makes the creature travel).
  const anim::Scene& scene = document_->scene();
  const auto firstPickable = [&](std::size_t c, std::size_t i) {
    return scene.creatures[c].parts[i].parent < 0 ? 0 : 1;
  };
  Pick best;
  double bestDistance = kJointPickPixels;
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    const auto offsets = scene.creatures[c].jointOffsets();
    for (std::size_t i = 0; i < scene.creatures[c].parts.size(); ++i) {
      for (int j = firstPickable(c, i); j < scene.creatures[c].parts[i].jointCount(); ++j) {
        const QPointF s = jointScreenPosition(static_cast<int>(c), offsets[i] + j);
        const double distance = std::hypot(s.x() - position.x(), s.y() - position.y());
        if (distance < bestDistance) {
          bestDistance = distance;
          best = {static_cast<int>(c), static_cast<int>(i), j};
        }
      }
    }
  }
  if (best.part >= 0) return best;
  const Eigen::Vector2d at = d_->toDisplay(position, this);
  if (!d_->picker->Pick(at.x(), at.y(), 0.0, d_->renderer)) return best;
  const auto [creature, part] = d_->actors->partOfCell(d_->picker->GetActor(), d_->picker->GetCellId());
  if (part < 0) return best;
  const Vec3 hit = Eigen::Map<const Vec3>(d_->picker->GetPickPosition());
  const auto offset = scene.creatures[creature].jointOffsets()[part];
  double nearest = INFINITY;
  for (int j = firstPickable(static_cast<std::size_t>(creature), static_cast<std::size_t>(part));
       j < scene.creatures[creature].parts[part].jointCount(); ++j) {
    const double distance = (d_->pose.creatures[creature].positions[offset + j] - hit).norm();
    if (distance < nearest) {
      nearest = distance;
      best = {creature, part, j};
    }
  }
  return best;
}

void Viewport::clickPart(const Pick& pick, Qt::KeyboardModifiers modifiers) {
  Selection next = document_->selection();
  if (next.creature != pick.creature || !(modifiers & (Qt::ShiftModifier | Qt::ControlModifier))) {
    next = {pick.creature, {pick.part}, pick.part, -1};
  } else if ((modifiers & Qt::ControlModifier) && next.contains(pick.part)) {
    std::erase(next.parts, pick.part);  // ctrl-click toggles
    next.group = -1;
  } else {
    next.parts.push_back(pick.part);  // shift-click (or ctrl-click on an unselected part) adds
    next.active = pick.part;
    next.group = -1;
  }
  document_->setSelection(std::move(next));
}

void Viewport::beginGradient() {
  // The timing tool's gradient stroke, in the view plane through the selection's centre.
  Vec3 centre = d_->focalPoint();
  const Selection& selection = document_->selection();
  if (!selection.parts.empty() && selection.creature < static_cast<int>(d_->pose.creatures.size())) {
    centre.setZero();
    for (const int p : selection.parts)
      centre += d_->pose.creatures[selection.creature].partFrames[p].translation;
    centre /= static_cast<double>(selection.parts.size());
  }
  d_->planePoint = centre;
  d_->planeNormal = d_->viewDirection();
  d_->gradient = {};
  d_->trail.clear();
  d_->gradientClock.start();
  d_->drag = Impl::Drag::Gradient;
}

namespace {

/// A pen's pressure (0–1] for a stylus, 1 for a mouse or touch.
double penPressure(const QMouseEvent* event) {
  const auto* device = event->pointingDevice();
  if (!device || (device->type() != QInputDevice::DeviceType::Stylus &&
                  device->type() != QInputDevice::DeviceType::Airbrush))
    return 1.0;
  const double p = event->points().isEmpty() ? 1.0 : event->points().first().pressure();
  return std::isfinite(p) && p > 0.0 ? std::clamp(p, 0.05, 1.0) : 1.0;
}

/// The brush width at each point: the pen's pressure there, times the taper along the stroke
/// (1 at its start, `taper` at its end, by arc length); empty when it is the same all along.
std::vector<double> strokeWidths(const anim::PaintStroke& stroke, const std::vector<double>& pressures,
                                 double taper) {
  const std::size_t n = stroke.points.size();
  std::vector<double> along(n, 0.0);
  for (std::size_t k = 1; k < n; ++k)
    along[k] = along[k - 1] + (stroke.points[k] - stroke.points[k - 1]).norm();
  std::vector<double> widths;
  bool varies = false;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = along.back() > 0.0 ? along[k] / along.back() : 0.0;
    const double pressure = k < pressures.size() ? pressures[k] : 1.0;
    widths.push_back(stroke.width * pressure * (1.0 - (1.0 - taper) * s));
    varies = varies || std::abs(widths.back() - stroke.width) > 1e-9;
  }
  if (!varies || stroke.outline) widths.clear();
  return widths;
}

}  // namespace

void Viewport::beginPaint(const QPointF& position, double pressure) {
  // The view plane through the surface under the press, else through the focal point.
  const Eigen::Vector2d at = d_->toDisplay(position, this);
  const bool onSurface = d_->picker->Pick(at.x(), at.y(), 0.0, d_->renderer);
  Vec3 origin = onSurface ? Vec3(Eigen::Map<const Vec3>(d_->picker->GetPickPosition())) : d_->focalPoint();
  double up[3];
  d_->renderer->GetActiveCamera()->GetViewUp(up);
  const Vec3 forward = d_->viewDirection();
  const Vec3 right = forward.cross(Vec3(up[0], up[1], up[2])).normalized();
  d_->paint = {};
  d_->paint.width = brushWidth_;
  d_->paint.outline = paintOutline_;
  d_->paint.origin = origin;
  d_->paint.right = right;
  d_->paint.up = right.cross(forward).normalized();
  if (!onSurface && !document_->scene().painting.empty()) {
    // Just past the painting's surface (a twig's rounded tip): at the depth of the stroke there,
    // so the new one joins it instead of floating in front of it as a separate piece.
    anim::PaintStroke probe = d_->paint;
    probe.outline = false;
    probe.width = std::max(probe.width, 1e-3);
    probe.points = {Eigen::Vector2d::Zero(), Eigen::Vector2d(probe.width, 0.0)};
    try {
      origin = model::placedOnSurface(document_->scene().painting, probe).origin;
      d_->paint.origin = origin;
    } catch (const anim::Error&) {  // the focal plane, as before
    }
  }
  d_->planePoint = origin;
  d_->planeNormal = forward;
  d_->trail.clear();
  d_->pressures.clear();
  d_->drag = Impl::Drag::Paint;
  if (const auto w = d_->onViewPlane(position, this, origin, forward)) {
    d_->paint.points.emplace_back((*w - origin).dot(d_->paint.right), (*w - origin).dot(d_->paint.up));
    d_->pressures.push_back(pressure);
    d_->trail.push_back(*w);
  }
}

void Viewport::beginLasso(const QPointF& position) {
  d_->drag = Impl::Drag::Lasso;
  d_->lasso = {position};
  d_->lassoWorld.clear();
}

void Viewport::beginDrawing(const Pick& best, bool shift, bool ctrl) {
  const anim::Scene& scene = document_->scene();
  Impl::Drawing dr;
  dr.on = best;
  const int j = scene.creatures[best.creature].jointOffsets()[best.part] + best.joint;
  dr.planePoint = d_->pose.creatures[best.creature].positions[j];
  dr.planeNormal = d_->viewDirection();
  dr.partFrame = d_->pose.creatures[best.creature].partFrames[best.part];
  dr.startTime = document_->time();
  dr.clock.start();
  // The stroke starts where the pointer went down: a loop drawn back to that point is closed,
  // however few moves a busy window was handed on the way.
  if (const auto w = d_->onViewPlane(d_->pressed, this, dr.planePoint, dr.planeNormal)) {
    dr.stroke.samples.push_back({0.0, dr.partFrame.inverse() * *w});
    dr.world.push_back(*w);
    dr.screen.push_back(d_->pressed);
  }
  // The parent's ghost: its effector's path over its cycle, so the new motion can be drawn in
  // step with it (the scene runs on while drawing).
  const anim::Part& drawnPart = scene.creatures[best.creature].parts[best.part];
  const anim::Part* parent =
      drawnPart.parent >= 0 ? &scene.creatures[best.creature].parts[drawnPart.parent] : nullptr;
  if (const anim::MotionLayer* lead = parent ? parent->layers.ownStroke(*parent) : nullptr) {
    const int effector = scene.creatures[best.creature].jointOffsets()[drawnPart.parent] + lead->effector();
    std::vector<Vec3> ghost;
    anim::CreaturePose pose;
    const double period = lead->playedPeriod();  // as it plays, retimed by the scene loop
    for (int k = 0; k <= 48; ++k) {
      anim::evaluateCreature(scene.creatures[best.creature], dr.startTime + period * k / 48.0, pose,
                             scene.secondary);
      ghost.push_back(pose.positions[effector]);
    }
    d_->actors->setGhost(ghost);
  }
  if (ctrl) {
    dr.edit = static_cast<int>(shift ? anim::StrokeEdit::Kind::Redraw : anim::StrokeEdit::Kind::Continue);
  }
  d_->drawing = std::move(dr);
  document_->setPlaying(false);
  emit statusMessage(tr("Drawing on %1, joint %2: drag beside it, release to play")
                         .arg(QString::fromStdString(drawnPart.name))
                         .arg(best.joint));
  updatePose();
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  d_->last = d_->pressed = event->position();
  d_->pressedAt = event->timestamp();
  d_->wandered = false;
  d_->pending = {};
  const auto modifiers = event->modifiers();
  const bool shift = modifiers & Qt::ShiftModifier, ctrl = modifiers & Qt::ControlModifier;
  if (event->button() == Qt::MiddleButton) {
    d_->drag = Impl::Drag::Pan;
    return;
  }
  if (event->button() == Qt::RightButton) {
    d_->drag = Impl::Drag::Zoom;
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  if (d_->tool == Tool::Gradient) {
    beginGradient();
    return;
  }
  if (modifiers & Qt::AltModifier) {  // Alt-drag turns the view in every tool (paint from another side)
    d_->drag = shift ? Impl::Drag::Pan : Impl::Drag::Orbit;
    return;
  }
  if (d_->tool == Tool::Paint) {
    beginPaint(event->position(), penPressure(event));
    return;
  }
  if (d_->tool == Tool::Lasso) {
    beginLasso(event->position());
    return;
  }
  if (const auto& handle = document_->targetHandle(); handle && d_->actors->handleVisible()) {
    const QPointF s = screenPosition(handle->position);
    if (std::hypot(s.x() - event->position().x(), s.y() - event->position().y()) < kJointPickPixels) {
      d_->planePoint = handle->position;
      d_->planeNormal = d_->viewDirection();
      d_->drag = Impl::Drag::Handle;
      return;
    }
  }
  const Pick best = pickAt(event->position());
  if (best.part < 0) {
    if (ctrl) {
      beginLasso(event->position());
    } else {
      d_->drag = shift ? Impl::Drag::Pan : Impl::Drag::Orbit;
    }
    return;
  }
  d_->pending = best;
  d_->pendingModifiers = modifiers;
  if (shift && !ctrl) {  // shift: a click adds the part, a drag pans
    d_->drag = Impl::Drag::Pan;
    return;
  }
  d_->pick = best;
  emit pickChanged(best);
  if (!ctrl) clickPart(best, {});
  beginDrawing(best, shift, ctrl);
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  const QPointF delta = event->position() - d_->last;
  d_->last = event->position();
  d_->wandered = d_->wandered || d_->moved(event->position());
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  if (d_->drawing) {
    Impl::Drawing& dr = *d_->drawing;
    const auto world = d_->onViewPlane(event->position(), this, dr.planePoint, dr.planeNormal);
    if (!world) return;
    double t = strokeTime(event->timestamp(), d_->pressedAt, dr.clock);
    // Moves stamped in the same millisecond (a burst from a busy machine) are kept, a tenth of a
    // millisecond apart: they are where the hand went.
    if (!dr.stroke.samples.empty() && t <= dr.stroke.samples.back().t) {
      if (event->position() == dr.screen.back()) return;  // a sample has its screen point
      t = dr.stroke.samples.back().t + 1e-4;
    }
    dr.stroke.samples.push_back({t, dr.partFrame.inverse() * *world});
    dr.world.push_back(*world);
    dr.screen.push_back(event->position());
    // Everything else plays on as the stroke is drawn; the new time repaints (the stroke now, over
    // the last picture if the scene's next frame is not due yet).
    document_->setTime(dr.startTime + t);
    return;
  }
  switch (d_->drag) {
    case Impl::Drag::Orbit:
      camera->Azimuth(-0.4 * delta.x());
      camera->Elevation(0.4 * delta.y());
      camera->OrthogonalizeViewUp();
      break;
    case Impl::Drag::Pan: {
      if (d_->pending.part >= 0 && d_->click(event->position())) return;  // may still be a click
      d_->pending = {};
      double focal[3], position[3], up[3];
      camera->GetFocalPoint(focal);
      camera->GetPosition(position);
      camera->GetViewUp(up);
      const Vec3 f = Eigen::Map<const Vec3>(focal), p = Eigen::Map<const Vec3>(position),
                 u = Eigen::Map<const Vec3>(up);
      const Vec3 right = (f - p).cross(u).normalized();
      const double scale = 2.0 * (f - p).norm() * std::tan(camera->GetViewAngle() * M_PI / 360.0) / height();
      const Vec3 shift = scale * (-delta.x() * right + delta.y() * u);
      const Vec3 focalTo = f + shift, positionTo = p + shift;
      camera->SetFocalPoint(focalTo.data());
      camera->SetPosition(positionTo.data());
      break;
    }
    case Impl::Drag::Zoom:
      camera->Dolly(std::pow(1.01, -delta.y()));
      break;
    case Impl::Drag::Lasso: {
      d_->lasso.push_back(event->position());
      if (const auto w = d_->onViewPlane(event->position(), this, d_->focalPoint(), d_->viewDirection())) {
        d_->lassoWorld.push_back(*w);
        std::vector<Vec3> closed = d_->lassoWorld;
        closed.push_back(closed.front());
        d_->actors->setStroke(closed);
      }
      update();
      return;
    }
    case Impl::Drag::Gradient: {
      const auto w = d_->onViewPlane(event->position(), this, d_->planePoint, d_->planeNormal);
      const double t = strokeTime(event->timestamp(), d_->pressedAt, d_->gradientClock);
      if (!w || (!d_->gradient.samples.empty() && t <= d_->gradient.samples.back().t)) return;
      d_->gradient.samples.push_back({t, *w});
      d_->trail.push_back(*w);
      d_->actors->setStroke(d_->trail);
      update();
      return;
    }
    case Impl::Drag::Paint: {
      if (const auto w = d_->onViewPlane(event->position(), this, d_->planePoint, d_->planeNormal)) {
        d_->paint.points.emplace_back((*w - d_->paint.origin).dot(d_->paint.right),
                                      (*w - d_->paint.origin).dot(d_->paint.up));
        d_->pressures.push_back(penPressure(event));
        d_->trail.push_back(*w);
        d_->actors->setStroke(d_->trail);
        update();
      }
      return;
    }
    case Impl::Drag::Handle: {
      if (const auto w = d_->onViewPlane(event->position(), this, d_->planePoint, d_->planeNormal)) {
        emit handleDragged(*w);
      }
      return;
    }
    case Impl::Drag::None:
      return;
  }
  d_->renderer->ResetCameraClippingRange();
  update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
  const Impl::Drag drag = d_->drag;
  d_->drag = Impl::Drag::None;
  update();  // the still picture, once the drag is over
  const bool click = d_->click(event->position());
  if (drag == Impl::Drag::Lasso) {
    finishLasso(event->modifiers() & Qt::ShiftModifier);
    return;
  }
  if (drag == Impl::Drag::Gradient) {
    d_->actors->setStroke({});
    setTool(Tool::Draw);
    update();
    if (d_->gradient.samples.size() >= 2) emit gradientDrawn(d_->gradient);
    return;
  }
  if (drag == Impl::Drag::Handle) {
    emit handleReleased();
    return;
  }
  if (drag == Impl::Drag::Paint) {
    d_->actors->setStroke({});
    update();
    if (d_->paint.points.empty()) return;
    d_->paint.widths = strokeWidths(d_->paint, d_->pressures, brushTaper_);
    emit painted(d_->paint);
    return;
  }
  if (drag == Impl::Drag::Orbit && click && !(event->modifiers() & Qt::ShiftModifier)) {
    document_->setSelection({});  // a click on empty space clears the selection
    return;
  }
  if (drag == Impl::Drag::Pan && click && d_->pending.part >= 0) {
    clickPart(d_->pending, d_->pendingModifiers);
    return;
  }
  if (!d_->drawing) return;
  Impl::Drawing dr = std::move(*d_->drawing);
  d_->drawing.reset();
  // ...and ends where it went up.
  const double end = strokeTime(event->timestamp(), d_->pressedAt, dr.clock);
  const auto w = d_->onViewPlane(event->position(), this, dr.planePoint, dr.planeNormal);
  if (w && !click && (dr.stroke.samples.empty() || end > dr.stroke.samples.back().t) &&
      (dr.world.empty() || (*w - dr.world.back()).norm() > 0.0)) {
    dr.stroke.samples.push_back({end, dr.partFrame.inverse() * *w});
  }
  d_->actors->setStroke({});
  d_->actors->setGhost({});
  updatePose();
  if (click) {  // a click on a part selects it (ctrl toggles); no stroke
    if (dr.edit >= 0) clickPart(dr.on, d_->pendingModifiers);
    emit statusMessage(tr("%1 selected: drag beside a joint to draw its motion")
                           .arg(QString::fromStdString(
                               document_->scene().creatures[dr.on.creature].parts[dr.on.part].name)));
    return;
  }
  emit strokeDrawn(dr.on.creature, dr.on.part, dr.on.joint, dr.stroke, dr.startTime, dr.edit);
}

void Viewport::lasso(const std::vector<QPointF>& loop, bool add) {
  d_->lasso = loop;
  finishLasso(add);
}

void Viewport::finishLasso(bool add) {
  d_->actors->setStroke({});
  update();
  if (d_->lasso.size() < 3) return;
  const QPolygonF loop(QList<QPointF>(d_->lasso.begin(), d_->lasso.end()));
  const anim::Scene& scene = document_->scene();
  Selection next = add ? document_->selection() : Selection{};
  next.group = -1;
  // One creature at a time: the one with the most parts inside.
  std::vector<std::vector<int>> inside(scene.creatures.size());
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    const auto offsets = scene.creatures[c].jointOffsets();
    for (std::size_t i = 0; i < scene.creatures[c].parts.size(); ++i) {
      std::vector<QPointF> skeleton;
      for (int j = 0; j < scene.creatures[c].parts[i].jointCount(); ++j) {
        skeleton.push_back(jointScreenPosition(static_cast<int>(c), offsets[i] + j));
      }
      if (fractionInside(skeleton, loop) >= kLassoFraction) inside[c].push_back(static_cast<int>(i));
    }
  }
  std::size_t best = 0;
  for (std::size_t c = 1; c < inside.size(); ++c) best = inside[c].size() > inside[best].size() ? c : best;
  if (inside.empty() || inside[best].empty()) {
    if (!add) document_->setSelection({});
    emit statusMessage(tr("No part lies mostly inside the lasso"));
    return;
  }
  if (next.creature != static_cast<int>(best)) next = {static_cast<int>(best), {}, -1, -1};
  next.parts.insert(next.parts.end(), inside[best].begin(), inside[best].end());
  document_->setSelection(std::move(next));
  emit statusMessage(tr("%1 parts selected").arg(document_->selection().parts.size()));
}

void Viewport::wheelEvent(QWheelEvent* event) {
  d_->renderer->GetActiveCamera()->Dolly(std::pow(1.1, event->angleDelta().y() / 120.0));
  d_->renderer->ResetCameraClippingRange();
  update();
}

void Viewport::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_F) {
    frameAll();
    return;
  }
  if (event->key() == Qt::Key_Escape && d_->tool == Tool::Draw && document_->targetHandle()) {
    document_->setTargetHandle(std::nullopt);
    return;
  }
  if (event->key() == Qt::Key_Escape && d_->tool != Tool::Draw) {
    d_->drag = Impl::Drag::None;
    d_->actors->setStroke({});
    setTool(Tool::Draw);
    update();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace polyp::app
