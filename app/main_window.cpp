#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <algorithm>
#include <cmath>

#include "autosave.h"
#include "commands.h"
#include "file_actions.h"
#include "group_tools.h"
#include "groups_panel.h"
#include "modes.h"
#include "outliner.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/model/shape/paint.h"
#include "polyp/plugin/registry.h"
#include "preferences.h"
#include "properties_panel.h"
#include "rig_job.h"
#include "rig_menu.h"
#include "viewport.h"

namespace polyp::app {

namespace {
constexpr int kSliderTicksPerSecond = 1000;
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("mainWindow");
  (void)plugin::Registry::instance();  // built-in and folder plugins, models registered
  viewport_ = new Viewport(&document_, this);
  setCentralWidget(viewport_);
  tools_ = new GroupTools(&document_, viewport_, this);
  rigJob_ = new RigJob(this);
  fileActions_ = new FileActions(&document_, viewport_, this);
  const auto showStatus = [this](const QString& text) { statusBar()->showMessage(text); };
  connect(fileActions_, &FileActions::message, this, showStatus);
  autosave_ = new Autosave(
      &document_, [this] { return projectBytes(); }, this);
  connect(&document_, &Document::sceneReset, autosave_, [this] { autosave_->discard(); });
  connect(&document_, &Document::sceneReset, this, [this] {  // the project's tool settings
    const anim::ToolSettings& tools = document_.scene().tools;
    if (auto* width = findChild<QDoubleSpinBox*>("brushWidth")) width->setValue(tools.brushWidth);
    if (auto* outline = findChild<QAction*>("paintOutline")) {
      const QSignalBlocker block(outline);
      outline->setChecked(tools.paintOutline);
    }
    viewport_->setBrushWidth(tools.brushWidth);
    viewport_->setPaintOutline(tools.paintOutline);
  });
  connect(rigJob_, &RigJob::succeeded, this, &MainWindow::rigFinished);
  connect(rigJob_, &RigJob::failed, this, &MainWindow::rigFailed);
  groups_ = new GroupsPanel(&document_, this);
  buildActions();
  QToolBar* modelBar = buildModelBar();
  buildPlaybackBar();
  modes_ = new Modes(this, viewport_, modelBar);
  connect(modes_, &Modes::statusMessage, this, showStatus);
  connect(&document_, &Document::sceneReset, modes_,
          [this] { modes_->setMode(document_.scene().creatures.empty() ? Mode::Model : Mode::Animate); });

  connect(viewport_, &Viewport::strokeDrawn, this, &MainWindow::applyStroke);
  buildDocks();
  connect(properties_, &PropertiesPanel::statusMessage, this, showStatus);
  connect(outliner_, &Outliner::statusMessage, this, showStatus);
  connect(tools_, &GroupTools::statusMessage, this, showStatus);
  connect(groups_, &GroupsPanel::statusMessage, this, showStatus);
  connect(&document_, &Document::secondaryChanged, viewport_, [this] { viewport_->refresh(); });
  connect(viewport_, &Viewport::statusMessage, this, showStatus);
  connect(document_.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  connect(&document_, &Document::sceneReset, this, [this] {
    updateTitle();
    syncSlider();
    if (loopLength_) {
      const QSignalBlocker block(loopLength_);
      loopLength_->setValue(document_.scene().loopLength);
    }
  });
  connect(&document_, &Document::motionChanged, this, &MainWindow::syncSlider);
  connect(&document_, &Document::timeChanged, this, &MainWindow::syncSlider);
  connect(&document_, &Document::playingChanged, this, [this](bool playing) {
    playAction_->setChecked(playing);
    playAction_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    lastTick_ = wallClock_.elapsed();
  });

  // Frames come from a timer on the GUI thread, at most 60 a second; each tick sets the next
  // (a periodic timer skips a whole period when a frame runs a little late: 17 ms became 33).
  wallClock_.start();
  timer_.setSingleShot(true);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &MainWindow::tick);
  timer_.start(16);
  resize(1280, 800);
  setAcceptDrops(true);  // drop a project, a mesh or a glTF onto the window to open it
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  const Preferences preferences = Preferences::load();
  playbackSpeed_->setValue(preferences.playbackSpeed);
  if (preferences.startWithDemo)
    newDemo();
  else
    document_.reset(newScene(), {});
  if (!settings.value("tour/offered", false).toBool()) {  // a first start: point at the tour once
    settings.setValue("tour/offered", true);
    statusBar()->showMessage(tr("New to Polyp? Help → Quick Tour (F1) shows the way round in a minute"));
  }
}

void MainWindow::buildActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* demo = file->addAction(tr("&New Demo Anemone"), this, [this] {
    if (maybeSave()) newDemo();
  });
  demo->setShortcut(QKeySequence::New);
  demo->setObjectName("newDemo");
  addDemoMenu(file);
  file->addAction(tr("&Open…"), QKeySequence::Open, this, [this] {
    if (!maybeSave()) return;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open"), {}, tr("Polyp projects (*.polyp);;Stroke logs of the report's prototype (*.json)"));
    if (!path.isEmpty()) openDropped(path);
  });
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  recentMenu_->setObjectName("recentMenu");
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
  QAction* empty = file->addAction(tr("New &Empty Scene (to paint)"), this, [this] {
    if (!maybeSave()) return;
    document_.reset(newScene(), {});  // an empty scene opens in Model mode
    statusBar()->showMessage(
        tr("Paint a body with a wide brush, then tentacles starting on it; then Rig (Ctrl+R)"));
  });
  empty->setObjectName("newEmptyScene");
  QAction* import = file->addAction(tr("&Import…"), this, [this] {
    if (!maybeSave()) return;
    QStringList patterns;
    for (const auto* i : plugin::Registry::instance().importers()) {
      for (const auto& x : i->extensions()) patterns << "*" + QString::fromStdString(x);
    }
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import"), {}, tr("Meshes and rigged glTF (%1)").arg(patterns.join(' ')));
    if (!path.isEmpty()) importMesh(path);
  });
  import->setObjectName("importMesh");
  import->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
  import->setToolTip(
      tr("A mesh (OBJ, OFF, PLY, STL) is repaired, split into parts with skeletons and skinned; "
         "a skinned glTF (from Blender…) comes in with its skeleton and clip"));
  file->addAction(tr("&Save"), QKeySequence::Save, this, [this] {
    if (document_.path().isEmpty())
      saveAs();
    else
      save(document_.path());
  });
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, [this] { saveAs(); });
  file->addSeparator();
  fileActions_->buildMenu(file);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->setObjectName("editMenu");
  QAction* undo = document_.undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = document_.undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QAction* clear = edit->addAction(tr("&Clear Motion of Picked Part"), this, [this] { clearPickedMotion(); });
  clear->setObjectName("clearMotion");
  clear->setShortcut(QKeySequence::Delete);
  tools_->buildMenus(menuBar(), edit);
  QAction* group = edit->addAction(tr("&Group Selected Parts"), this, [this] { groups_->groupSelection(); });
  group->setObjectName("groupSelection");
  group->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));

  auto* rig = new RigMenu(&document_, viewport_, this);
  connect(rig, &RigMenu::statusMessage, this,
          [this](const QString& text) { statusBar()->showMessage(text); });
  rig->build(menuBar());

  buildViewMenu();
  buildHelpMenu();
}

void MainWindow::buildPlaybackBar() {
  QToolBar* bar = new QToolBar(tr("Playback"), this);
  bar->setObjectName("playbackToolBar");
  addToolBar(Qt::BottomToolBarArea, bar);
  playAction_ = bar->addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Play/Pause"));
  playAction_->setCheckable(true);
  playAction_->setShortcut(Qt::Key_Space);
  playAction_->setToolTip(tr("Play or pause (Space)"));
  connect(playAction_, &QAction::triggered, this, [this](bool on) { document_.setPlaying(on); });
  QAction* reset = bar->addAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), tr("Reset Pose"));
  reset->setShortcut(Qt::Key_Home);
  reset->setToolTip(tr("Pause and go back to time 0 (Home)"));
  connect(reset, &QAction::triggered, this, [this] {
    document_.setPlaying(false);
    document_.setTime(0.0);
  });
  const auto step = [this](int frames) {
    document_.setPlaying(false);
    const double length = document_.timelineLength();
    const double frame = 1.0 / std::max(1.0, document_.scene().tools.exportFps);
    double t = std::round(document_.time() / frame + frames) * frame;
    if (t < 0.0) t += length;
    if (t > length + 1e-9) t -= length;
    document_.setTime(t);
  };
  QAction* back = bar->addAction(style()->standardIcon(QStyle::SP_MediaSeekBackward), tr("Step Back"));
  back->setObjectName("stepBack");
  back->setShortcut(Qt::Key_Comma);
  back->setToolTip(tr("One frame back (,)"));
  connect(back, &QAction::triggered, this, [step] { step(-1); });
  QAction* forward = bar->addAction(style()->standardIcon(QStyle::SP_MediaSeekForward), tr("Step Forward"));
  forward->setObjectName("stepForward");
  forward->setShortcut(Qt::Key_Period);
  forward->setToolTip(tr("One frame forward (.)"));
  connect(forward, &QAction::triggered, this, [step] { step(1); });
  slider_ = new QSlider(Qt::Horizontal, bar);
  slider_->setObjectName("timeSlider");
  slider_->setToolTip(tr("Scene time: drag to scrub"));
  bar->addWidget(slider_);
  timeLabel_ = new QLabel(bar);
  timeLabel_->setMinimumWidth(90);
  bar->addWidget(timeLabel_);
  playbackSpeed_ = new QDoubleSpinBox(bar);
  playbackSpeed_->setObjectName("playbackSpeed");
  playbackSpeed_->setRange(0.1, 4.0);
  playbackSpeed_->setSingleStep(0.25);
  playbackSpeed_->setValue(1.0);
  playbackSpeed_->setSuffix(tr("× speed"));
  playbackSpeed_->setToolTip(tr("Playback speed, to study a motion: the trajectories do not change"));
  bar->addWidget(playbackSpeed_);
  loopLength_ = new QDoubleSpinBox(bar);
  loopLength_->setObjectName("loopLength");
  loopLength_->setRange(0.0, 600.0);
  loopLength_->setSingleStep(0.5);
  loopLength_->setSpecialValueText(tr("no loop"));
  loopLength_->setPrefix(tr("loop "));
  loopLength_->setSuffix(tr(" s"));
  loopLength_->setToolTip(
      tr("Scene loop: every cycle is retimed to repeat a whole number of times, so the whole scene loops "
         "seamlessly"));
  bar->addWidget(loopLength_);
  connect(loopLength_, &QDoubleSpinBox::editingFinished, this, [this] {
    if (loopLength_->value() != document_.scene().loopLength) {
      document_.undoStack()->push(new SetLoopCommand(&document_, loopLength_->value()));
    }
  });
  connect(&document_, &Document::loopChanged, this, [this] {
    const QSignalBlocker block(loopLength_);
    loopLength_->setValue(document_.scene().loopLength);
    syncSlider();
    viewport_->refresh();
  });
  connect(slider_, &QSlider::sliderMoved, this, [this](int value) {
    document_.setPlaying(false);
    document_.setTime(static_cast<double>(value) / kSliderTicksPerSecond);
  });
}

void MainWindow::tick() {
  constexpr double kFramePeriodMs = 1000.0 / 60.0;
  const double nowMs = static_cast<double>(wallClock_.nsecsElapsed()) * 1e-6;
  nextTickMs_ = std::max(nextTickMs_ + kFramePeriodMs, nowMs);  // late: the next frame at once
  timer_.start(static_cast<int>(std::ceil(nextTickMs_ - nowMs)));
  const qint64 now = wallClock_.elapsed();
  const qint64 elapsed = now - lastTick_;
  lastTick_ = now;
  if (!document_.playing()) return;
  const double length = document_.timelineLength();
  double t = document_.time() + static_cast<double>(elapsed) * 1e-3 * playbackSpeed_->value();
  if (t > length) t = std::fmod(t, length);
  document_.setTime(t);
}

void MainWindow::syncSlider() {
  const QSignalBlocker block(slider_);
  slider_->setRange(0, static_cast<int>(document_.timelineLength() * kSliderTicksPerSecond));
  slider_->setValue(static_cast<int>(document_.time() * kSliderTicksPerSecond));
  timeLabel_->setText(tr("%1 s").arg(document_.time(), 0, 'f', 2));
}

void MainWindow::strokeRefused(const QString& reason) {
  // A message box that does not block: the scene is as it was, and the next stroke can follow.
  statusBar()->showMessage(tr("Stroke not used: %1").arg(reason));
  if (!strokeWarning_) {
    strokeWarning_ = new QMessageBox(QMessageBox::Warning, tr("Stroke not used"), {}, QMessageBox::Ok, this);
    strokeWarning_->setObjectName("strokeWarning");
    strokeWarning_->setModal(false);
  }
  strokeWarning_->setText(tr("This stroke was not used: %1.\nNothing changed; draw it again.").arg(reason));
  strokeWarning_->show();
}

void MainWindow::newDemo() {
  newDemo("anemone");
}

bool MainWindow::importMesh(const QString& path, bool interactive) {
  importInteractive_ = interactive;
  if (!rigJob_->start(path)) {
    statusBar()->showMessage(tr("A mesh is already being rigged"));
    return false;
  }
  document_.setPlaying(false);
  return true;
}

void MainWindow::rigFinished(const anim::Scene& scene, const QString& path, const QStringList& notes) {
  if (rigJob_->repainting()) {
    repainted(scene, notes);
    return;
  }
  if (rigJob_->painted()) {
    // The painting rigged: one undo step over the painting's own, and the scene stays unsaved.
    document_.undoStack()->push(
        new SetCreaturesCommand(&document_, scene.creatures, tr("Rig the painted shape")));
  } else {
    document_.reset(scene, {});
    document_.undoStack()->resetClean();  // an imported, rigged mesh is work not saved yet
    updateTitle();
  }
  modes_->setMode(Mode::Rig);  // check the parts, then animate
  const auto& creatures = document_.scene().creatures;
  const QString what = creatures.size() == 1
                           ? tr("%1 parts").arg(creatures.front().parts.size())
                           : tr("%1 creatures, one per separate piece").arg(creatures.size());
  statusBar()->showMessage(tr("Rigged %1: %2 — %3")
                               .arg(QFileInfo(path).fileName(), what,
                                    notes.isEmpty() ? tr("nothing to repair") : notes.join("; ")));
}

void MainWindow::rigFailed(const QString& reason, bool cancelled) {
  if (!cancelled && importInteractive_) QMessageBox::warning(this, tr("Cannot rig the mesh"), reason);
  statusBar()->showMessage(reason);
}

}  // namespace polyp::app
