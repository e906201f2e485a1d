#include "viewport.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLightKit.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QWheelEvent>
#include <cmath>
#include <optional>

#include "polyp/anim/bend.h"
#include "scene_actors.h"
#include "selection.h"

namespace polyp::app {

using anim::Vec3;

namespace {
constexpr double kJointPickPixels = 12.0;  // a click this close to a joint grabs it
}

struct Viewport::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCellPicker> picker;
  std::unique_ptr<SceneActors> actors;
  anim::ScenePose pose;
  Pick pick;

  /// The stroke being drawn: in the plane through the effector facing the camera (report §3.2.1).
  struct Drawing {
    Pick on;
    int edit = -1;  ///< -1: a new motion; else the StrokeEdit::Kind being drawn
    Vec3 planePoint, planeNormal;
    anim::RigidTransform partFrame;  ///< the part's root frame at the press (the stroke's frame)
    QElapsedTimer clock;
    double startTime = 0.0;
    anim::Stroke stroke;
    std::vector<Vec3> world;
  };
  std::optional<Drawing> drawing;

  enum class Drag { None, Orbit, Pan, Zoom, Lasso, Gradient, Handle, Paint };
  Drag drag = Drag::None;
  QPointF last, pressed;
  Tool tool = Tool::Draw;
  /// A press on a part that becomes a selection click when the pointer hardly moves.
  Pick pending;
  Qt::KeyboardModifiers pendingModifiers;
  std::vector<QPointF> lasso;    ///< widget points of the loop being drawn
  std::vector<Vec3> lassoWorld;  ///< the same on the focal plane, to show it
  Vec3 planePoint, planeNormal;  ///< the view plane a gradient stroke or handle moves in
  QElapsedTimer gradientClock;
  anim::PaintStroke paint;  ///< the brush stroke being painted
  anim::Stroke gradient;    ///< world
  std::vector<Vec3> gradientWorld;

  bool moved(const QPointF& p) const { return std::hypot(p.x() - pressed.x(), p.y() - pressed.y()) > 4.0; }
  Vec3 viewDirection() {
    double d[3];
    renderer->GetActiveCamera()->GetDirectionOfProjection(d);
    return Vec3(d[0], d[1], d[2]).normalized();
  }
  Vec3 focalPoint() {
    double f[3];
    renderer->GetActiveCamera()->GetFocalPoint(f);
    return Vec3(f[0], f[1], f[2]);
  }
  /// The point under a widget position on the plane through `point` facing the camera.
  std::optional<Vec3> onViewPlane(const QPointF& at, const QWidget* w, const Vec3& point,
                                  const Vec3& normal) {
    const auto [origin, direction] = ray(toDisplay(at, w));
    const double denominator = direction.dot(normal);
    if (std::abs(denominator) < 1e-9) return std::nullopt;
    return origin + direction * ((point - origin).dot(normal) / denominator);
  }

  /// Display coordinates (VTK: device pixels, origin bottom-left) of a widget position.
  Eigen::Vector2d toDisplay(const QPointF& p, const QWidget* w) const {
    const double dpr = w->devicePixelRatioF();
    return {p.x() * dpr, (w->height() - p.y()) * dpr};
  }
  /// The world ray under a display point, as (origin, unit direction).
  std::pair<Vec3, Vec3> ray(const Eigen::Vector2d& display) {
    double world[2][4];
    for (int k = 0; k < 2; ++k) {
      renderer->SetDisplayPoint(display.x(), display.y(), k);
      renderer->DisplayToWorld();
      renderer->GetWorldPoint(world[k]);
      for (int i = 0; i < 3; ++i) world[k][i] /= world[k][3];
    }
    const Vec3 a(world[0][0], world[0][1], world[0][2]), b(world[1][0], world[1][1], world[1][2]);
    return {a, (b - a).normalized()};
  }
};

Viewport::Viewport(Document* document, QWidget* parent)
    : QOpenGLWidget(parent), d_(std::make_unique<Impl>()), document_(document) {
  setObjectName("viewport");
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(320, 240);

  d_->window->SetOwnContext(false);
  d_->window->SetForceMaximumHardwareLineWidth(1);
  d_->window->SetFrameBlitModeToNoBlit();  // paintGL blits into Qt's framebuffer itself
  d_->window->SetReadyForRendering(false);
  d_->window->AddRenderer(d_->renderer);
  d_->renderer->GradientBackgroundOn();
  d_->renderer->SetBackground(0.02, 0.10, 0.20);
  d_->renderer->SetBackground2(0.10, 0.32, 0.45);
  d_->picker->SetTolerance(0.0005);
  vtkNew<vtkLightKit> lights;  // key, fill and back lights: tentacles facing the camera stay readable
  lights->AddLightsToRenderer(d_->renderer);
  d_->actors = std::make_unique<SceneActors>(d_->renderer);

  // VTK asks to make the context current or whether it is; Qt owns the context.
  auto onMakeCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  onMakeCurrent->SetClientData(this);
  onMakeCurrent->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    // Not QOpenGLWidget::makeCurrent: that would also rebind Qt's framebuffer under VTK's feet.
    QOpenGLContext* context = static_cast<Viewport*>(self)->context();
    if (context && QOpenGLContext::currentContext() != context) context->makeCurrent(context->surface());
  });
  d_->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, onMakeCurrent);
  auto onIsCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  onIsCurrent->SetClientData(this);
  onIsCurrent->SetCallback([](vtkObject* caller, unsigned long, void* self, void* result) {
    auto* w = static_cast<Viewport*>(self);
    const bool current = w->context() != nullptr && QOpenGLContext::currentContext() == w->context();
    static_cast<vtkGenericOpenGLRenderWindow*>(caller)->SetIsCurrent(current);
    if (result) *static_cast<bool*>(result) = current;
  });
  d_->window->AddObserver(vtkCommand::WindowIsCurrentEvent, onIsCurrent);

  connect(document_, &Document::sceneReset, this, [this] {
    rebuildScene();
    frameAll();
  });
  connect(document_, &Document::timeChanged, this, [this] { updatePose(); });
  connect(document_, &Document::creatureChanged, this, [this] { rebuildScene(); });
  connect(document_, &Document::motionChanged, this, [this] { updatePose(); });
  connect(document_, &Document::selectionChanged, this, [this] {
    const Selection& selection = document_->selection();
    d_->actors->setSelection(document_->scene(), selection.creature, selection.parts);
    update();
  });
  connect(document_, &Document::paintingChanged, this, [this] {
    d_->actors->setPaintedMesh(document_->paintedMesh());
    showPaintedShape();
  });
  connect(this, &Viewport::toolChanged, this, [this] { showPaintedShape(); });
  connect(document_, &Document::handleChanged, this, [this] {
    const auto& handle = document_->targetHandle();
    d_->actors->setHandle(handle ? &handle->position : nullptr);
    update();
  });
  rebuildScene();
}

Viewport::~Viewport() {
  makeCurrent();
  d_->actors.reset();
  d_->window->Finalize();
  doneCurrent();
}

void Viewport::initializeGL() {
  d_->window->SetReadyForRendering(true);
  d_->window->OpenGLInitContext();
}

void Viewport::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  d_->window->SetSize(static_cast<int>(w * dpr), static_cast<int>(h * dpr));
}

void Viewport::paintGL() {
  // Qt may have changed any GL state since the last frame: make VTK re-read it, then restore it.
  vtkOpenGLState* state = d_->window->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS; VTK expects GL_LEQUAL
  d_->window->Render();
  state->Pop();

  // VTK rendered into its own framebuffer: copy it into the widget's, then make it opaque
  // (Mesa would otherwise blend the frame with what lies behind the window).
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum colour = GL_COLOR_ATTACHMENT0;
  f->glDrawBuffers(1, &colour);
  f->glDisable(GL_SCISSOR_TEST);
  const int* size = d_->window->GetRenderFramebuffer()->GetLastSize();
  const double dpr = devicePixelRatioF();
  const int w = static_cast<int>(width() * dpr), h = static_cast<int>(height() * dpr);
  d_->window->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  f->glViewport(0, 0, w, h);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void Viewport::rebuildScene() {
  d_->drawing.reset();
  d_->pick = {};
  d_->actors->rebuild(document_->scene());
  d_->actors->setHighlight(nullptr);
  d_->actors->setStroke({});
  updatePose();
}

void Viewport::updatePose() {
  const anim::Scene& scene = document_->scene();
  d_->pose = anim::evaluate(scene, document_->time());
  if (d_->drawing && !d_->drawing->world.empty()) {
    // While drawing, the part follows the pointer: bend it toward the latest stroke point.
    const Impl::Drawing& dr = *d_->drawing;
    anim::Creature preview;
    preview.placement = scene.creatures[dr.on.creature].placement;
    preview.parts = scene.creatures[dr.on.creature].parts;
    anim::Motion follow;
    follow.effector = dr.on.joint;
    follow.trajectory.points = {dr.stroke.samples.back().p};
    preview.parts[dr.on.part].motion = follow;
    anim::evaluateCreature(preview, document_->time(), d_->pose.creatures[dr.on.creature]);
  }
  d_->actors->update(scene, d_->pose);
  if (d_->pick.part >= 0) {
    const int j = scene.creatures[d_->pick.creature].jointOffsets()[d_->pick.part] + d_->pick.joint;
    d_->actors->setHighlight(&d_->pose.creatures[d_->pick.creature].positions[j]);
  }
  update();
}

const anim::ScenePose& Viewport::pose() const {
  return d_->pose;
}

Viewport::Pick Viewport::picked() const {
  return d_->pick;
}

long Viewport::ghostPoints() const {
  return static_cast<long>(d_->actors->ghostPoints());
}

QPointF Viewport::jointScreenPosition(int creature, int joint) const {
  return screenPosition(d_->pose.creatures.at(creature).positions.at(joint));
}

void Viewport::showPaintedShape() {
  // The clay shape while painting, or when nothing is rigged yet; the rigged creature otherwise.
  const bool visible = !document_->paintedMesh().triangles.empty() &&
                       (d_->tool == Tool::Paint || document_->scene().creatures.empty());
  d_->actors->paintedActor()->SetVisibility(visible);
  update();
}

Vec3 Viewport::viewRight() const {
  double up[3];
  d_->renderer->GetActiveCamera()->GetViewUp(up);
  return d_->viewDirection().cross(Vec3(up[0], up[1], up[2])).normalized();
}

Vec3 Viewport::focalPoint() const {
  return d_->focalPoint();
}

Viewport::Tool Viewport::tool() const {
  return d_->tool;
}

void Viewport::setTool(Tool tool) {
  if (d_->tool == tool) return;
  d_->tool = tool;
  setCursor(tool == Tool::Draw ? Qt::ArrowCursor : Qt::CrossCursor);
  emit toolChanged(tool);
}

QPointF Viewport::screenPosition(const Vec3& p) const {
  d_->renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  d_->renderer->WorldToDisplay();
  double display[3];
  d_->renderer->GetDisplayPoint(display);
  const double dpr = devicePixelRatioF();
  return {display[0] / dpr, height() - display[1] / dpr};
}

void Viewport::frameAll() {
  frameAll(Vec3(0.0, 0.6, 1.0));
}

void Viewport::frameAll(const Vec3& from) {
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(from.x(), from.y(), from.z());
  if (std::abs(from.normalized().y()) > 0.99)
    camera->SetViewUp(0.0, 0.0, 1.0);
  else
    camera->SetViewUp(0.0, 1.0, 0.0);
  double bounds[6];
  d_->renderer->ComputeVisiblePropBounds(bounds);
  if (bounds[0] > bounds[1]) {
    d_->renderer->ResetCamera(-50, 50, -50, 50, -50, 50);  // an empty scene: room to paint in
  } else {
    d_->renderer->ResetCamera();
  }
  camera->Dolly(1.15);
  d_->renderer->ResetCameraClippingRange();
  update();
}

Viewport::Pick Viewport::pickAt(const QPointF& position) {
  // A joint under the pointer, else the nearest joint of the part under it.
  const anim::Scene& scene = document_->scene();
  Pick best;
  double bestDistance = kJointPickPixels;
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    const auto offsets = scene.creatures[c].jointOffsets();
    for (std::size_t i = 0; i < scene.creatures[c].parts.size(); ++i) {
      for (int j = 1; j < scene.creatures[c].parts[i].jointCount(); ++j) {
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
  for (int j = 1; j < scene.creatures[creature].parts[part].jointCount(); ++j) {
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

void Viewport::mousePressEvent(QMouseEvent* event) {
  d_->last = d_->pressed = event->position();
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
  const anim::Scene& scene = document_->scene();
  if (d_->tool == Tool::Gradient) {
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
    d_->gradientWorld.clear();
    d_->gradientClock.start();
    d_->drag = Impl::Drag::Gradient;
    return;
  }
  if (d_->tool == Tool::Paint) {
    // The view plane through the surface under the press, else through the focal point.
    const Eigen::Vector2d at = d_->toDisplay(event->position(), this);
    Vec3 origin = d_->focalPoint();
    if (d_->picker->Pick(at.x(), at.y(), 0.0, d_->renderer))
      origin = Eigen::Map<const Vec3>(d_->picker->GetPickPosition());
    double up[3];
    d_->renderer->GetActiveCamera()->GetViewUp(up);
    const Vec3 forward = d_->viewDirection();
    const Vec3 right = forward.cross(Vec3(up[0], up[1], up[2])).normalized();
    d_->paint = {};
    d_->paint.width = brushWidth_;
    d_->paint.origin = origin;
    d_->paint.right = right;
    d_->paint.up = right.cross(forward).normalized();
    d_->planePoint = origin;
    d_->planeNormal = forward;
    d_->gradientWorld.clear();
    d_->drag = Impl::Drag::Paint;
    if (const auto w = d_->onViewPlane(event->position(), this, origin, forward)) {
      d_->paint.points.emplace_back((*w - origin).dot(d_->paint.right), (*w - origin).dot(d_->paint.up));
      d_->gradientWorld.push_back(*w);
    }
    return;
  }
  if (d_->tool == Tool::Lasso) {
    d_->drag = Impl::Drag::Lasso;
    d_->lasso = {event->position()};
    d_->lassoWorld.clear();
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
      d_->drag = Impl::Drag::Lasso;
      d_->lasso = {event->position()};
      d_->lassoWorld.clear();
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
  Impl::Drawing dr;
  dr.on = best;
  const int j = scene.creatures[best.creature].jointOffsets()[best.part] + best.joint;
  dr.planePoint = d_->pose.creatures[best.creature].positions[j];
  dr.planeNormal = d_->viewDirection();
  dr.partFrame = d_->pose.creatures[best.creature].partFrames[best.part];
  dr.startTime = document_->time();
  dr.clock.start();
  // The parent's ghost: its effector's path over its cycle, so the new motion can be drawn in
  // step with it (the scene runs on while drawing).
  const anim::Part& drawnPart = scene.creatures[best.creature].parts[best.part];
  if (drawnPart.parent >= 0 && scene.creatures[best.creature].parts[drawnPart.parent].motion) {
    const anim::Part& parent = scene.creatures[best.creature].parts[drawnPart.parent];
    const int effector =
        scene.creatures[best.creature].jointOffsets()[drawnPart.parent] + parent.motion->effector;
    std::vector<Vec3> ghost;
    anim::CreaturePose pose;
    const double period = parent.motion->played().period();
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

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  const QPointF delta = event->position() - d_->last;
  d_->last = event->position();
  vtkCamera* camera = d_->renderer->GetActiveCamera();
  if (d_->drawing) {
    Impl::Drawing& dr = *d_->drawing;
    const auto world = d_->onViewPlane(event->position(), this, dr.planePoint, dr.planeNormal);
    if (!world) return;
    const double t = static_cast<double>(dr.clock.nsecsElapsed()) * 1e-9;
    if (!dr.stroke.samples.empty() && t <= dr.stroke.samples.back().t) return;
    dr.stroke.samples.push_back({t, dr.partFrame.inverse() * *world});
    dr.world.push_back(*world);
    d_->actors->setStroke(dr.world);
    document_->setTime(dr.startTime + t);  // everything else plays on as the stroke is drawn
    return;
  }
  switch (d_->drag) {
    case Impl::Drag::Orbit:
      camera->Azimuth(-0.4 * delta.x());
      camera->Elevation(0.4 * delta.y());
      camera->OrthogonalizeViewUp();
      break;
    case Impl::Drag::Pan: {
      if (d_->pending.part >= 0 && !d_->moved(event->position())) return;  // may still be a click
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
      const double t = static_cast<double>(d_->gradientClock.nsecsElapsed()) * 1e-9;
      if (!w || (!d_->gradient.samples.empty() && t <= d_->gradient.samples.back().t)) return;
      d_->gradient.samples.push_back({t, *w});
      d_->gradientWorld.push_back(*w);
      d_->actors->setStroke(d_->gradientWorld);
      update();
      return;
    }
    case Impl::Drag::Paint: {
      if (const auto w = d_->onViewPlane(event->position(), this, d_->planePoint, d_->planeNormal)) {
        d_->paint.points.emplace_back((*w - d_->paint.origin).dot(d_->paint.right),
                                      (*w - d_->paint.origin).dot(d_->paint.up));
        d_->gradientWorld.push_back(*w);
        d_->actors->setStroke(d_->gradientWorld);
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
  const bool click = !d_->moved(event->position());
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
    if (!d_->paint.points.empty()) emit painted(d_->paint);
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
  QOpenGLWidget::keyPressEvent(event);
}

}  // namespace polyp::app
