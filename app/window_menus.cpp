#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <vector>

#include "autosave.h"
#include "groups_panel.h"
#include "main_window.h"
#include "modes.h"
#include "outliner.h"
#include "preferences.h"
#include "properties_panel.h"
#include "quick_tour.h"
#include "timeline.h"
#include "viewport.h"

// The docks, the View menu (viewport aids), Edit → Preferences and the Help menu (the quick tour).

namespace polyp::app {

void MainWindow::buildDocks() {
  // A dock around a panel; panels taller than the dock scroll (without a horizontal bar).
  const auto dock = [this](const QString& title, const char* name, QWidget* panel, Qt::DockWidgetArea area,
                           bool scrolls) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    if (scrolls) {
      auto* scroll = new QScrollArea(this);
      scroll->setWidget(panel);
      scroll->setWidgetResizable(true);
      scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
      d->setWidget(scroll);
    } else {
      d->setWidget(panel);
    }
    addDockWidget(area, d);
    return d;
  };
  properties_ = new PropertiesPanel(&document_, this);
  resizeDocks({dock(tr("Properties"), "propertiesDock", properties_, Qt::RightDockWidgetArea, true)}, {300},
              Qt::Horizontal);
  groups_->setViewport(viewport_);
  outliner_ = new Outliner(&document_, viewport_, this);
  auto* outlinerDock = dock(tr("Outliner"), "outlinerDock", outliner_, Qt::LeftDockWidgetArea, false);
  auto* groupsDock = dock(tr("Groups"), "groupsDock", groups_, Qt::LeftDockWidgetArea, false);
  resizeDocks({outlinerDock, groupsDock}, {230, 230}, Qt::Horizontal);
  timeline_ = new Timeline(&document_, this);
  resizeDocks({dock(tr("Timeline"), "timelineDock", timeline_, Qt::BottomDockWidgetArea, true)}, {130},
              Qt::Vertical);
}

void MainWindow::buildViewMenu() {
  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* frame = view->addAction(tr("&Frame All"), this, [this] { viewport_->frameAll(); });
  frame->setShortcut(Qt::Key_F);
  frame->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  view->addSeparator();
  // Viewport aids: each a checkable action, remembered between sessions.
  struct AidAction {
    const char* name;
    QString text;
    bool Viewport::Aids::*flag;
    QKeySequence keys;
    QString tip;
  };
  const std::vector<AidAction> aids = {
      {"showJoints", tr("&Joints"), &Viewport::Aids::joints, Qt::Key_J, tr("The joint dots (J)")},
      {"showTrajectories",
       tr("&Trajectories"),
       &Viewport::Aids::trajectories,
       {},
       tr("Each animated part's cycle, drawn in its moving frame")},
      {"showEffectors",
       tr("&Effectors and Targets"),
       &Viewport::Aids::effectors,
       {},
       tr("The joint each motion drives (orange) and the point it reaches for now (blue)")},
      {"showPartColours",
       tr("Part &Colours"),
       &Viewport::Aids::partColours,
       {},
       tr("A colour per part, or one clay colour for the whole creature")},
      {"showRestPose", tr("&Rest Pose"), &Viewport::Aids::restPose, Qt::Key_R,
       tr("Show the creature as rigged, every part straight (R)")},
  };
  QSettings saved;
  Viewport::Aids shown = viewport_->aids();
  for (const AidAction& aid : aids) {
    QAction* a = view->addAction(aid.text);
    a->setObjectName(aid.name);
    a->setCheckable(true);
    a->setToolTip(aid.tip);
    if (!aid.keys.isEmpty()) a->setShortcut(aid.keys);
    shown.*aid.flag = saved.value(QString("view/") + aid.name, shown.*aid.flag).toBool();
    a->setChecked(shown.*aid.flag);
    const auto flag = aid.flag;
    const QString key = QString("view/") + aid.name;
    connect(a, &QAction::toggled, this, [this, flag, key](bool on) {
      Viewport::Aids next = viewport_->aids();
      next.*flag = on;
      viewport_->setAids(next);
      QSettings().setValue(key, on);
    });
  }
  viewport_->setAids(shown);
}

void MainWindow::buildHelpMenu() {
  QAction* preferences = findChild<QMenu*>("editMenu")->addAction(tr("&Preferences…"), this, [this] {
    PreferencesDialog dialog(Preferences::load(), this);
    if (dialog.exec() == QDialog::Accepted) applyPreferences(dialog.value());
  });
  preferences->setObjectName("preferences");
  preferences->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
  preferences->setMenuRole(QAction::PreferencesRole);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* tour = help->addAction(tr("&Quick Tour"), this, [this] { showQuickTour(); });
  tour->setObjectName("quickTourAction");
  tour->setShortcut(QKeySequence::HelpContents);
  help->addSeparator();
  help->addAction(tr("&About Polyp"), this, [this] {
    QMessageBox::about(
        this, tr("About Polyp"),
        tr("<b>Polyp</b> %1<br>Paint an organic shape, sketch a few cyclic strokes, watch it move."
           "<br>GPL-3.0-or-later.")
            .arg(QApplication::applicationVersion()));
  });
}

void MainWindow::applyPreferences(const Preferences& preferences) {
  preferences.save();
  autosave_->setIntervalSeconds(preferences.autosaveSeconds);
  playbackSpeed_->setValue(preferences.playbackSpeed);
  statusBar()->showMessage(tr("Preferences saved"), 3000);
}

anim::Scene MainWindow::newScene() const {
  const Preferences preferences = Preferences::load();
  anim::Scene scene;
  scene.tools.brushWidth = preferences.brushWidth;
  scene.tools.exportFps = preferences.exportFps;
  return scene;
}

QuickTour* MainWindow::showQuickTour() {
  if (!tour_) {
    const auto mode = [this](Mode m) { return [this, m] { modes_->setMode(m); }; };
    std::vector<QuickTour::Page> pages = {
        {tr("Welcome"),
         tr("Polyp turns a painted shape into a creature you animate with a few strokes. The window has "
            "three "
            "modes, on the left of the toolbar: <b>Model</b> (Ctrl+1), <b>Rig</b> (Ctrl+2) and "
            "<b>Animate</b> "
            "(Ctrl+3). Everything can be undone (Ctrl+Z) and redone (Ctrl+Shift+Z)."),
         {}},
        {tr("Model: paint a shape"),
         tr("File → New Empty Scene, then drag in the view to paint: a wide brush for the body, thinner "
            "strokes "
            "starting on it for tentacles. Set the brush width in the toolbar; <b>O</b> paints closed "
            "outlines. "
            "Alt-drag turns the view to paint from another side. Or import a mesh of your own (Ctrl+I)."),
         mode(Mode::Model)},
        {tr("Rig: parts and skeletons"),
         tr("<b>Rig</b> (Ctrl+R) splits the shape into coloured parts, each with a chain of joints, arranged "
            "in "
            "a hierarchy shown in the Outliner. Click a part to select it; the Rig toolbar splits a part at "
            "the "
            "picked joint, merges it into its parent, makes it the root or marks it rigid."),
         mode(Mode::Rig)},
        {tr("Animate: draw a motion"),
         tr("Press on a joint and draw a loop beside it, in the rhythm you want: the part bends to follow "
            "it, "
            "again and again. The thin blue line is each part's cycle, the orange dot the joint it drives. "
            "Details sway with the motion of their parents (Properties → Secondary motion)."),
         mode(Mode::Animate)},
        {tr("Many parts at once"),
         tr("Select the parts (click, Shift-click, or L for the lasso), copy a motion (Ctrl+C) and paste it "
            "(Ctrl+V, or Ctrl+Shift+V to the siblings). The Animate toolbar turns the copies (random, toward "
            "a "
            "target, mirrored) and shifts their timing (random, along a stroke: a wave)."),
         mode(Mode::Animate)},
        {tr("Timeline and loop"),
         tr("The Timeline shows each animated part's cycles as bars. Set a <b>loop</b> length at the bottom "
            "right: every cycle is retimed to repeat a whole number of times, so the scene loops seamlessly. "
            "Space plays, comma and period step a frame, the speed box slows it down to study it."),
         mode(Mode::Animate)},
        {tr("Save and export"),
         tr("Ctrl+S saves the project (work is also autosaved beside it). File → Export (Ctrl+E) writes glTF "
            "for Blender, three.js and game engines, or meshes; File → Render Loop writes frames or a "
            "video."),
         {}},
    };
    tour_ = new QuickTour(std::move(pages), this);
  }
  tour_->showPage(0);
  tour_->show();
  tour_->raise();
  return tour_;
}

}  // namespace polyp::app
