#include "modes.h"

#include <QAction>
#include <QActionGroup>
#include <QMainWindow>
#include <QToolBar>

#include "viewport.h"

namespace polyp::app {

QString Modes::hint(Mode mode) {
  switch (mode) {
    case Mode::Model:
      return tr(
          "Model: drag to paint a round part (B), start on the shape to grow from it · O: outlines · "
          "Alt-drag: orbit · middle-drag: pan · wheel: zoom · Ctrl+R: rig the shape · Ctrl+I: import a mesh");
    case Mode::Rig:
      return tr(
          "Rig: click a part to select it, a joint to pick it · split at the picked joint, merge into "
          "the parent, re-root, mark rigid · Ctrl+3: animate");
    case Mode::Animate:
      break;
  }
  return tr(
      "Animate: drag from a joint to draw a motion (from one past the effector: that joint's own; from "
      "the base joint: swim) · click: select (Shift adds) · L: lasso · Ctrl+C / Ctrl+V: copy / paste a "
      "motion · drag: orbit · wheel: zoom · Space: play");
}

Modes::Modes(QMainWindow* window, Viewport* viewport, QToolBar* modelBar)
    : QObject(window), window_(window), viewport_(viewport) {
  auto* modeBar = new QToolBar(tr("Modes"), window);
  modeBar->setObjectName("modesToolBar");
  window->addToolBar(Qt::TopToolBarArea, modeBar);
  auto* group = new QActionGroup(this);
  const std::array<QString, 3> names = {tr("Model"), tr("Rig"), tr("Animate")};
  const std::array<const char*, 3> ids = {"modeModel", "modeRig", "modeAnimate"};
  const std::array<QString, 3> tips = {tr("Paint a shape or import a mesh (Ctrl+1)"),
                                       tr("Check and correct the parts and skeletons (Ctrl+2)"),
                                       tr("Draw motions, paste them, set timing and the loop (Ctrl+3)")};
  for (int m = 0; m < 3; ++m) {
    QAction* a = modeBar->addAction(names[m]);
    a->setObjectName(ids[m]);
    a->setCheckable(true);
    a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + m)));
    a->setToolTip(tips[m]);
    group->addAction(a);
    connect(a, &QAction::triggered, this, [this, m] { setMode(static_cast<Mode>(m)); });
    switches_[m] = a;
  }
  modeBar->addSeparator();
  bars_[0] = modelBar;
  window->insertToolBar(modelBar, modeBar);
  bars_[1] =
      barOf(tr("Rig"), "rigToolBar",
            {"importMesh", "rigPainted", nullptr, "splitPart", "mergePart", "rerootPart", "toggleRigid"});
  bars_[2] = barOf(tr("Animate"), "animateToolBar",
                   {"lassoTool", "waveTool", "copyMotion", "pasteMotion", "pasteToSiblings", nullptr,
                    "orientRandom", "orientTarget", "mirrorSagittal", nullptr, "timingSame", "timingRandom",
                    "timingStroke", "timingAnchor", nullptr, "groupSelection"});
  // Short names on the toolbars (the menus keep the long ones), so each bar fits the window.
  const std::initializer_list<std::pair<const char*, QString>> shortNames = {
      {"importMesh", tr("Import")},        {"rigPainted", tr("Rig")},
      {"splitPart", tr("Split")},          {"mergePart", tr("Merge")},
      {"rerootPart", tr("Make Root")},     {"toggleRigid", tr("Rigid")},
      {"waveTool", tr("Draw Wave")},       {"copyMotion", tr("Copy")},
      {"pasteMotion", tr("Paste")},        {"pasteToSiblings", tr("To Siblings")},
      {"orientRandom", tr("Random Turn")}, {"orientTarget", tr("Target")},
      {"mirrorSagittal", tr("Mirror")},    {"timingSame", tr("Same Time")},
      {"timingRandom", tr("Random Time")}, {"timingStroke", tr("Time Stroke")},
      {"timingAnchor", tr("Start Now")},   {"groupSelection", tr("Group")}};
  for (const auto& [id, text] : shortNames) {
    QAction* a = window->findChild<QAction*>(id);
    if (!a) continue;
    if (a->toolTip().isEmpty() || a->toolTip() == a->iconText())
      a->setToolTip(QString(a->text()).remove('&'));
    a->setIconText(text);
  }
  // The Model tools keep their shortcuts in every mode (B paints, and so enters Model mode).
  for (QAction* a : modelBar->actions()) {
    if (!a->shortcut().isEmpty()) window->addAction(a);
  }
  connect(viewport_, &Viewport::toolChanged, this, [this](Viewport::Tool tool) {
    if (tool == Viewport::Tool::Paint && mode_ != Mode::Model) setMode(Mode::Model);
  });
  switches_[static_cast<std::size_t>(mode_)]->setChecked(true);
  bars_[0]->hide();
  bars_[1]->hide();
}

QToolBar* Modes::barOf(const QString& title, const char* name,
                       const std::initializer_list<const char*>& actions) {
  auto* bar = new QToolBar(title, window_);
  bar->setObjectName(name);
  window_->addToolBar(Qt::TopToolBarArea, bar);
  for (const char* id : actions) {
    if (!id) {
      bar->addSeparator();
    } else if (QAction* a = window_->findChild<QAction*>(id)) {
      bar->addAction(a);
    }
  }
  return bar;
}

void Modes::setMode(Mode mode) {
  mode_ = mode;
  for (std::size_t m = 0; m < bars_.size(); ++m) bars_[m]->setVisible(m == static_cast<std::size_t>(mode));
  {
    const QSignalBlocker block(switches_[static_cast<std::size_t>(mode)]);
    switches_[static_cast<std::size_t>(mode)]->setChecked(true);
  }
  viewport_->setTool(mode == Mode::Model ? Viewport::Tool::Paint : Viewport::Tool::Draw);
  emit statusMessage(hint(mode));
  emit modeChanged(mode);
}

}  // namespace polyp::app
