#include "viewport.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>

#include <QCoreApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QPen>
#include <chrono>
#include <cmath>
#include <optional>

#include "aids.h"
#include "polyp/anim/motion/from_stroke.h"
#include "scene_actors.h"
#include "scene_style.h"
#include "steady_index_mapper.h"
#include "viewport_impl.h"

namespace polyp::app {

using anim::Vec3;

namespace {
constexpr int kStillMultiSamples = 8;
using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}
}  // namespace

Viewport::Viewport(Document* document, QWidget* parent)
    : QWidget(parent), d_(std::make_unique<Impl>()), document_(document) {
  setObjectName("viewport");
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  // X11 merges the pointer moves a busy window has not read yet (Qt's high-frequency event
  // compression), before any widget sees them: a stroke pressed while a slow frame was drawn
  // would lose its first moves, its shape and its timing. Every move is read instead, and each
  // handler is cheap (it records the move; the picture waits for the next frame).
  QCoreApplication::setAttribute(Qt::AA_CompressHighFrequencyEvents, false);
  setMinimumSize(320, 240);
  setAttribute(Qt::WA_OpaquePaintEvent);  // every paint covers the whole view
  setAttribute(Qt::WA_NoSystemBackground);

  d_->window->SetOwnContext(false);
  d_->window->SetForceMaximumHardwareLineWidth(1);
  d_->window->SetFrameBlitModeToNoBlit();  // the picture is read from VTK's framebuffer
  if (qEnvironmentVariableIsSet("POLYP_MSAA"))
    d_->window->SetMultiSamples(qEnvironmentVariableIntValue("POLYP_MSAA"));
  if (qEnvironmentVariableIsSet("POLYP_FXAA")) d_->renderer->UseFXAAOn();
  d_->window->SetReadyForRendering(false);
  d_->window->AddRenderer(d_->renderer);
  styleRenderer(d_->renderer);
  d_->picker->SetTolerance(0.0005);
  d_->actors = std::make_unique<SceneActors>(d_->renderer);
  d_->actors->setLevelOfDetail(true);

  // VTK asks to make the context current or whether it is; the view owns the context.
  auto onMakeCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  onMakeCurrent->SetClientData(this);
  onMakeCurrent->SetCallback(
      [](vtkObject*, unsigned long, void* self, void*) { static_cast<Viewport*>(self)->makeCurrent(); });
  d_->window->AddObserver(vtkCommand::WindowMakeCurrentEvent, onMakeCurrent);
  auto onIsCurrent = vtkSmartPointer<vtkCallbackCommand>::New();
  onIsCurrent->SetClientData(this);
  onIsCurrent->SetCallback([](vtkObject* caller, unsigned long, void* self, void* result) {
    auto* w = static_cast<Viewport*>(self);
    const bool current = w->context_ != nullptr && QOpenGLContext::currentContext() == w->context_;
    static_cast<vtkGenericOpenGLRenderWindow*>(caller)->SetIsCurrent(current);
    if (result) *static_cast<bool*>(result) = current;
  });
  d_->window->AddObserver(vtkCommand::WindowIsCurrentEvent, onIsCurrent);

  connect(document_, &Document::sceneReset, this, [this] {
    rebuildScene();
    if (document_->scene().camera)
      setCamera(*document_->scene().camera);  // the view it was saved with
    else
      frameAll();
  });
  connect(document_, &Document::timeChanged, this, [this] {
    if (d_->drawing) {  // posed when the next scene frame is due: the stroke comes first
      posePending_ = true;
      update();
    } else if (!aids_.restPose) {  // the rest pose does not move with time
      updatePose();
    }
  });
  sceneDue_.setSingleShot(true);
  connect(&sceneDue_, &QTimer::timeout, this, [this] { update(); });
  connect(document_, &Document::playingChanged, this, [this] { update(); });  // the still picture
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
  if (makeCurrent()) {
    d_->actors.reset();
    d_->window->Finalize();
    context_->doneCurrent();
  }
}

bool Viewport::makeCurrent() {
  if (glFailed_) return false;
  if (!context_) {
    surface_ = new QOffscreenSurface(nullptr, this);
    surface_->setFormat(QSurfaceFormat::defaultFormat());
    surface_->create();
    context_ = new QOpenGLContext(this);
    context_->setFormat(QSurfaceFormat::defaultFormat());
    if (!surface_->isValid() || !context_->create() || !context_->makeCurrent(surface_)) {
      glFailed_ = true;
      emit statusMessage(tr("OpenGL 3.2 is not available: the 3D view cannot draw."));
      return false;
    }
    d_->window->SetReadyForRendering(true);
    d_->window->OpenGLInitContext();
    resizeEvent(nullptr);
  }
  return QOpenGLContext::currentContext() == context_ || context_->makeCurrent(surface_);
}

void Viewport::resizeEvent(QResizeEvent*) {
  const double dpr = devicePixelRatioF();
  d_->window->SetSize(std::max(1, static_cast<int>(width() * dpr)),
                      std::max(1, static_cast<int>(height() * dpr)));
}

void Viewport::renderFrame() {
  const Clock::time_point start = Clock::now();
  if (!makeCurrent()) return;
  // Software GL spends most of a frame on 8× multisampling and on triangles: frames in motion
  // (playing, drawing, dragging the view) go without it and with a level of detail (SceneActors),
  // the still picture has both.
  const bool moving = document_->playing() || d_->drawing || d_->drag != Impl::Drag::None;
  d_->actors->setMoving(moving);
  const int samples = moving ? 0 : kStillMultiSamples;
  if (requestedSamples_ != samples) {  // VTK may grant fewer (4 on Mesa's llvmpipe): ask once
    requestedSamples_ = samples;
    d_->window->SetMultiSamples(samples);
  }
  vtkOpenGLState* state = d_->window->GetState();
  state->vtkglDepthFunc(GL_LEQUAL);
  d_->window->Render();

  // The resolved picture is in VTK's display framebuffer: read it (rows bottom-up), opaque.
  const int* size = d_->window->GetSize();
  if (frame_.width() != size[0] || frame_.height() != size[1])
    frame_ = QImage(size[0], size[1], QImage::Format_RGB32);
  vtkOpenGLFramebufferObject* display = d_->window->GetDisplayFramebuffer();
  state->PushReadFramebufferBinding();
  display->Bind(GL_READ_FRAMEBUFFER);
  display->ActivateReadBuffer(0);
  QOpenGLFunctions* f = context_->functions();
  f->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  f->glReadPixels(0, 0, size[0], size[1], GL_BGRA, GL_UNSIGNED_BYTE, frame_.bits());
  state->PopReadFramebufferBinding();
  frame_ = std::move(frame_).mirrored();
  auto* pixel = reinterpret_cast<quint32*>(frame_.bits());
  for (qsizetype i = 0, n = frame_.sizeInBytes() / 4; i < n; ++i) pixel[i] |= 0xff000000u;
  frame_.setDevicePixelRatio(devicePixelRatioF());
  stages_.render = millisecondsSince(start);
}

void Viewport::paintEvent(QPaintEvent*) {
  // While a stroke is drawn the scene is drawn at most half the time, and the stroke follows the
  // pointer in between: a slow scene never holds the hand back (nor drops its moves).
  const double sinceScene = sinceScene_.isValid() ? static_cast<double>(sinceScene_.elapsed()) : 1e9;
  if (d_->drawing && sinceScene < sceneCostMs_ && !frame_.isNull()) {
    ++overlayFrames_;
    if (posePending_ && !sceneDue_.isActive())
      sceneDue_.start(static_cast<int>(std::ceil(sceneCostMs_ - sinceScene)));
  } else {
    const Clock::time_point start = Clock::now();
    if (posePending_) poseScene();
    renderFrame();
    sceneCostMs_ = millisecondsSince(start);
    sinceScene_.restart();
    ++sceneFrames_;
  }
  QPainter painter(this);
  if (frame_.isNull()) {
    painter.fillRect(rect(), QColor(5, 26, 51));
    painter.setPen(Qt::white);
    painter.drawText(rect(), Qt::AlignCenter, tr("The 3D view needs OpenGL 3.2."));
    return;
  }
  painter.drawImage(QPointF(0.0, 0.0), frame_);
  if (d_->drawing && d_->drawing->screen.size() >= 2) {
    // The stroke lies in the view plane through the joint: on screen it is the pointer's path.
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(89, 242, 255), 3.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    const auto& points = d_->drawing->screen;
    painter.drawPolyline(points.data(), static_cast<int>(points.size()));
  }
  painter.end();
  emit frameDrawn();
}

QImage Viewport::grabFramebuffer() {
  renderFrame();
  QImage copy = frame_;
  copy.setDevicePixelRatio(1.0);
  return copy;
}

bool Viewport::levelOfDetailReady() const {
  return d_->actors->levelOfDetailReady();
}

long Viewport::trianglesDrawn() const {
  long n = 0;
  for (vtkActor* actor : d_->actors->meshActors())
    if (actor->GetVisibility())
      n += static_cast<long>(vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())->GetNumberOfPolys());
  return n;
}

long Viewport::triangleUploads() const {
  long n = 0;
  for (vtkActor* actor : d_->actors->meshActors())
    if (auto* mapper = SteadyIndexMapper::SafeDownCast(actor->GetMapper())) n += mapper->indexBuilds();
  return n;
}

int Viewport::multiSamples() const {
  return d_->window->GetMultiSamples();
}

void Viewport::setPartsHidden(int creature, const std::vector<int>& parts, bool hidden) {
  if (creature < 0) return;
  if (hidden_.size() <= static_cast<std::size_t>(creature))
    hidden_.resize(static_cast<std::size_t>(creature) + 1);
  auto& h = hidden_[static_cast<std::size_t>(creature)];
  bool changed = false;
  for (const int part : parts) {
    if (part < 0) continue;
    if (h.size() <= static_cast<std::size_t>(part)) h.resize(static_cast<std::size_t>(part) + 1, false);
    changed = changed || h[static_cast<std::size_t>(part)] != hidden;
    h[static_cast<std::size_t>(part)] = hidden;
  }
  if (!changed) return;
  d_->actors->setHiddenParts(creature, h);
  update();
  emit partsHiddenChanged(creature);
}

bool Viewport::partHidden(int creature, int part) const {
  return creature >= 0 && part >= 0 && static_cast<std::size_t>(creature) < hidden_.size() &&
         static_cast<std::size_t>(part) < hidden_[static_cast<std::size_t>(creature)].size() &&
         hidden_[static_cast<std::size_t>(creature)][static_cast<std::size_t>(part)];
}

void Viewport::rebuildScene() {
  d_->drawing.reset();
  d_->pick = {};
  hidden_.clear();  // a new scene or new parts: everything shown
  d_->rest.reset();
  d_->actors->rebuild(document_->scene());
  d_->actors->setHighlight(nullptr);
  d_->actors->setStroke({});
  updatePose();
}

void Viewport::setAids(const Aids& aids) {
  aids_ = aids;
  d_->actors->setJointsVisible(aids.joints);
  d_->actors->setPartColours(aids.partColours);
  const Selection& selection = document_->selection();
  d_->actors->setSelection(document_->scene(), selection.creature, selection.parts);
  updatePose();
}

long Viewport::trajectoryPoints() const {
  return static_cast<long>(d_->actors->trajectoryPoints());
}

long Viewport::effectorsShown() const {
  return static_cast<long>(d_->actors->effectorsShown());
}

void Viewport::updateAids() {
  aidGeometry(document_->scene(), d_->pose, document_->time(), aids_.trajectories && !aids_.restPose,
              aids_.effectors && !aids_.restPose, d_->aidGeometry);
  d_->actors->setTrajectories(d_->aidGeometry.trajectories);
  d_->actors->setEffectors(d_->aidGeometry.effectors, d_->aidGeometry.targets);
}

void Viewport::updatePose() {
  poseScene();
  update();
}

void Viewport::poseScene() {
  posePending_ = false;
  const anim::Scene& scene = document_->scene();
  if (aids_.restPose) {
    if (!d_->rest) d_->rest = anim::evaluateRest(scene);  // every part straight, as rigged
    d_->pose = *d_->rest;
  } else {
    const Clock::time_point start = Clock::now();
    d_->pose = anim::evaluate(scene, document_->time());
    stages_.evaluate = millisecondsSince(start);
  }
  if (d_->drawing && !d_->drawing->world.empty()) {
    // While drawing, the part follows the pointer: bend it toward the latest stroke point.
    const Impl::Drawing& dr = *d_->drawing;
    anim::Creature preview;
    preview.placement = scene.creatures[dr.on.creature].placement;
    preview.parts = scene.creatures[dr.on.creature].parts;
    anim::Part& part = preview.parts[dr.on.part];
    // As the stroke will be used (motion/from_stroke.h): the part's own motion, or from a joint past
    // its effector that joint's own trajectory on top; a travel or a wave shows as the stroke.
    anim::StrokeRequest request;
    request.joint = dr.on.joint;
    request.wave = drawsWaves_;
    const anim::StrokeChoice choice =
        dr.edit >= 0 ? anim::fixedStrokeKind(part, dr.on.joint) : anim::chooseStrokeKind(part, request);
    anim::previewStroke(part, choice, dr.on.joint, dr.stroke.samples.back().p, dr.startTime);
    anim::evaluateCreature(preview, document_->time(), d_->pose.creatures[dr.on.creature]);
  }
  Clock::time_point start = Clock::now();
  d_->actors->update(scene, d_->pose);
  stages_.skin = millisecondsSince(start);
  start = Clock::now();
  updateAids();
  stages_.aids = millisecondsSince(start);
  if (d_->pick.part >= 0) {
    const int j = scene.creatures[d_->pick.creature].jointOffsets()[d_->pick.part] + d_->pick.joint;
    d_->actors->setHighlight(&d_->pose.creatures[d_->pick.creature].positions[j]);
  }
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

std::vector<Vec3> Viewport::ghostPath() const {
  return d_->actors->ghostPath();
}

QPointF Viewport::jointScreenPosition(int creature, int joint) const {
  return screenPosition(d_->pose.creatures.at(creature).positions.at(joint));
}

void Viewport::showPaintedShape() {
  // The clay shape while painting, or when nothing is rigged yet; the rigged creature otherwise,
  // and always when it was rigged from the strokes (it is the painted shape, kept up to date).
  const bool visible =
      !document_->paintedMesh().triangles.empty() &&
      (document_->scene().creatures.empty() || (d_->tool == Tool::Paint && !document_->rigFollowsPainting()));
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

anim::ViewCamera Viewport::camera() const {
  return cameraOf(d_->renderer);
}

void Viewport::setCamera(const anim::ViewCamera& camera) {
  applyCamera(d_->renderer, camera);
  update();
}

void Viewport::frameAll(const Vec3& from) {
  frameCamera(d_->renderer, from);
  update();
}

}  // namespace polyp::app
