// The desktop conventions of issue 8 through the real widgets: modes with their toolbars and
// hints, the timeline's cycle bars, the properties panel, viewport aids, preferences, the quick
// tour, undo/redo of every command type, and a screenshot of each mode against its baseline.

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <numbers>

#include "commands.h"
#include "groups_panel.h"
#include "gui_helpers.h"
#include "main_window.h"
#include "modes.h"
#include "outliner.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/tools.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/rig/rig_edit.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/coral.h"
#include "polyp/model/scenes/demo_motion.h"
#include "polyp/model/shape/paint.h"
#include "preferences.h"
#include "properties_panel.h"
#include "quick_tour.h"
#include "timeline.h"
#include "viewport.h"

using namespace polyp;
using namespace gui_test;

namespace {

anim::Scene animatedDemo() {
  anim::Scene scene;
  scene.creatures.push_back(model::buildAnemone({}));
  model::addDemoMotions(scene);
  return scene;
}

/// A body and a tentacle painted in the front view plane.
std::vector<anim::PaintStroke> twoStrokes() {
  anim::PaintStroke body;
  body.width = 24.0;
  for (int k = 0; k <= 10; ++k) body.points.emplace_back(0.0, 4.0 * k);
  anim::PaintStroke tentacle;
  tentacle.width = 8.0;
  for (int k = 0; k <= 10; ++k) tentacle.points.emplace_back(2.5 * k, 40.0 + 2.0 * k);
  return {body, tentacle};
}

std::string bytes(app::Document* document) {
  return model::serializeProject(document->scene());
}

}  // namespace

class DesktopTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    useVtkSurfaceFormat();
    QSettings().clear();
  }
  void cleanup() { QSettings().clear(); }

  // Each mode shows its own toolbar only, sets the viewport's tool and says what to do.
  void modesSwitchToolbarsToolsAndHints() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Modes* modes = window.modes();
    // Each key as the user presses it: the action's shortcut, triggered. (Key events would need
    // the window active, which parallel GUI tests on one X display cannot promise.)
    const auto press = [&](const char* action, const QKeySequence& keys) {
      QAction* a = window.findChild<QAction*>(action);
      QCOMPARE(a->shortcut(), keys);
      a->trigger();
    };
    QCOMPARE(modes->mode(), app::Mode::Animate);  // the demo opens ready to animate
    const auto visible = [&](const char* name) { return window.findChild<QToolBar*>(name)->isVisible(); };
    QVERIFY(visible("animateToolBar") && !visible("modelToolBar") && !visible("rigToolBar"));
    QVERIFY(visible("modesToolBar"));

    window.findChild<QAction*>("modeModel")->trigger();
    QCOMPARE(modes->mode(), app::Mode::Model);
    QVERIFY(visible("modelToolBar") && !visible("animateToolBar") && !visible("rigToolBar"));
    QCOMPARE(window.viewport()->tool(), app::Viewport::Tool::Paint);
    QVERIFY(window.statusBar()->currentMessage().startsWith("Model:"));

    press("modeRig", QKeySequence(Qt::CTRL | Qt::Key_2));
    QCOMPARE(modes->mode(), app::Mode::Rig);
    QVERIFY(visible("rigToolBar") && !visible("modelToolBar"));
    QCOMPARE(window.viewport()->tool(), app::Viewport::Tool::Draw);
    QVERIFY(window.statusBar()->currentMessage().startsWith("Rig:"));
    // The Rig toolbar carries the corrections; the Animate one the group tools.
    const auto has = [&](const char* bar, const char* action) {
      return window.findChild<QToolBar*>(bar)->actions().contains(window.findChild<QAction*>(action));
    };
    QVERIFY(has("rigToolBar", "splitPart") && has("rigToolBar", "rerootPart") &&
            has("rigToolBar", "toggleRigid"));
    QVERIFY(has("animateToolBar", "pasteToSiblings") && has("animateToolBar", "timingStroke"));
    // Every mode's toolbar fits beside the mode switch in a 1280-pixel window (nothing hidden).
    for (const char* bar : {"modelToolBar", "rigToolBar", "animateToolBar"}) {
      const int width = window.findChild<QToolBar*>("modesToolBar")->sizeHint().width() +
                        window.findChild<QToolBar*>(bar)->sizeHint().width();
      QVERIFY2(width <= 1280, qPrintable(QString("%1: %2 px").arg(bar).arg(width)));
    }

    // B paints from any mode, and so enters Model mode.
    press("modeAnimate", QKeySequence(Qt::CTRL | Qt::Key_3));
    QCOMPARE(modes->mode(), app::Mode::Animate);
    press("paintTool", QKeySequence(Qt::Key_B));
    QCOMPARE(modes->mode(), app::Mode::Model);
    // An empty scene opens in Model mode.
    press("modeAnimate", QKeySequence(Qt::CTRL | Qt::Key_3));
    window.findChild<QAction*>("newEmptyScene")->trigger();
    QCOMPARE(modes->mode(), app::Mode::Model);
  }

  // The timeline has a row per animated part, its bars where the cycles play; the ruler seeks, a
  // row selects its part; the step buttons move one frame.
  void timelineShowsEachCycleAndSeeks() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    document->reset(animatedDemo(), {});
    app::Timeline* timeline = window.timeline();
    const anim::Creature& c = document->scene().creatures[0];
    std::size_t animated = 0;
    for (const auto& p : c.parts) animated += ownMotion(p) ? 1 : 0;
    QCOMPARE(timeline->rows().size(), animated);
    QCOMPARE(animated, std::size_t(2));
    for (const auto& row : timeline->rows()) {
      const anim::Motion& m = *ownMotion(c.parts[static_cast<std::size_t>(row.part)]);
      QCOMPARE(row.name, QString::fromStdString(c.parts[static_cast<std::size_t>(row.part)].name));
      QVERIFY(std::abs(row.cycle - m.played().period() / m.loopRate) < 1e-9);
      // The scene loop (6 s) holds a whole number of cycles.
      const double repeats = document->scene().loopLength / row.cycle;
      QVERIFY2(std::abs(repeats - std::round(repeats)) < 1e-6, qPrintable(QString::number(repeats)));
    }
    // Changing the loop retimes the bars.
    const double before = timeline->rows()[0].cycle;
    document->undoStack()->push(new app::SetLoopCommand(document, 7.0));
    QVERIFY(std::abs(timeline->rows()[0].cycle - before) > 1e-3);
    document->undoStack()->undo();
    QVERIFY(std::abs(timeline->rows()[0].cycle - before) < 1e-9);

    // issue 15: a time tick repaints the cursor's strips, not the whole timeline.
    document->setTime(1.0);
    QTest::qWait(50);
    document->setTime(1.02);
    QTest::qWait(50);
    QVERIFY2(timeline->lastPainted().width() <= 20 && timeline->lastPainted().width() > 0,
             qPrintable(QString::number(timeline->lastPainted().width())));

    // Click the ruler at 2 s: the time is 2 s (within a pixel) and playback pauses.
    document->setPlaying(true);
    QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(qRound(timeline->xOf(2.0)), 8));
    QVERIFY(!document->playing());
    QVERIFY2(std::abs(document->time() - 2.0) < 1.5 * document->timelineLength() / (timeline->width() - 130),
             qPrintable(QString::number(document->time())));
    // Click the second row: its part is selected and active.
    const auto& row = timeline->rows()[1];
    QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(30, timeline->rowY(1)));
    QCOMPARE(document->selection().active, row.part);
    // Drag the row's bars 60 px to the right: its cycles start that much later, in one undo step.
    const double start = ownMotion(c.parts[static_cast<std::size_t>(row.part)])->startTime;
    const int undoSteps = document->undoStack()->index();
    const QPoint from(qRound(timeline->xOf(3.0)), timeline->rowY(1));
    QTest::mousePress(timeline, Qt::LeftButton, {}, from);
    for (int k = 1; k <= 6; ++k) QTest::mouseMove(timeline, from + QPoint(10 * k, 0));
    QTest::mouseRelease(timeline, Qt::LeftButton, {}, from + QPoint(60, 0));
    const double moved = timeline->timeAt(from.x() + 60) - timeline->timeAt(from.x());
    const double shifted =
        ownMotion(document->scene().creatures[0].parts[static_cast<std::size_t>(row.part)])->startTime;
    QVERIFY2(std::abs(shifted - (start + moved)) < 1e-6,
             qPrintable(QString("%1 %2").arg(shifted).arg(start + moved)));
    QCOMPARE(document->undoStack()->index(), undoSteps + 1);  // one step for the whole drag
    QVERIFY(std::abs(timeline->rows()[1].start - shifted) < 1e-9);
    document->undoStack()->undo();
    QCOMPARE(ownMotion(document->scene().creatures[0].parts[static_cast<std::size_t>(row.part)])->startTime,
             start);
    // Step forward and back: one frame of the export rate.
    document->setTime(1.0);
    window.findChild<QAction*>("stepForward")->trigger();
    QVERIFY(std::abs(document->time() - (1.0 + 1.0 / 30.0)) < 1e-9);
    window.findChild<QAction*>("stepBack")->trigger();
    window.findChild<QAction*>("stepBack")->trigger();
    QVERIFY(std::abs(document->time() - (1.0 - 1.0 / 30.0)) < 1e-9);
    saveArtifact(window.grab().toImage(), "desktop_timeline.png");
  }

  // The properties of the selection: the cycle start (a group keeps its offsets), the turn about
  // the rest axis, rigid; spin-box changes merge into one undo step.
  void propertiesEditTimingOrientationAndRigid() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    document->reset(animatedDemo(), {});
    const auto part = [&](int i) -> const anim::Part& {
      return document->scene().creatures[0].parts[static_cast<std::size_t>(i)];
    };
    // Give a second tentacle a motion, 0.4 s later than the first.
    const int a = document->scene().creatures[0].findPart("tentacle_0");
    const int b = document->scene().creatures[0].findPart("tentacle_3");
    anim::Motion later = *ownMotion(part(a));
    later.startTime += 0.4;
    document->undoStack()->push(app::ownMotionCommand(document, 0, b, later));
    document->undoStack()->setClean();
    const std::string start = bytes(document);

    app::Selection s;
    s.parts = {a, b};
    s.active = a;
    document->setSelection(s);
    auto* title = window.findChild<QLabel*>("propertiesTitle");
    QVERIFY(title->text().contains("2 parts"));
    auto* startBox = window.findChild<QDoubleSpinBox*>("cycleStart");
    QVERIFY(startBox->isEnabled());
    QCOMPARE(startBox->value(), ownMotion(part(a))->startTime);
    const double a0 = ownMotion(part(a))->startTime, b0 = ownMotion(part(b))->startTime;
    startBox->setValue(a0 + 0.5);
    startBox->setValue(a0 + 1.0);  // a drag of the spin box …
    QVERIFY(std::abs(ownMotion(part(a))->startTime - (a0 + 1.0)) < 1e-9);
    QVERIFY(std::abs(ownMotion(part(b))->startTime - (b0 + 1.0)) < 1e-9);  // the offset kept
    QCOMPARE(document->undoStack()->count(), 2);                           // … is one undo step
    document->undoStack()->undo();
    QCOMPARE(bytes(document), start);
    document->undoStack()->redo();

    auto* angle = window.findChild<QDoubleSpinBox*>("orientationAngle");
    angle->setValue(90.0);
    QVERIFY(std::abs(ownMotion(part(a))->orientation - std::numbers::pi / 2) < 1e-9);
    QVERIFY(std::abs(ownMotion(part(b))->orientation - std::numbers::pi / 2) < 1e-9);
    // The target a quarter turn about the rest axis (y).
    const anim::Vec3 drawn = ownMotion(part(a))->played().sample(0.3);
    const anim::Vec3 turned = ownMotion(part(a))->oriented(drawn);
    QVERIFY((turned - anim::Vec3(drawn.z(), drawn.y(), -drawn.x())).norm() < 1e-9);

    auto* rigid = window.findChild<QCheckBox*>("propertiesRigid");
    rigid->setChecked(true);
    QVERIFY(part(a).rigid);
    QCOMPARE(document->selection().active, a);  // still selected
    document->undoStack()->undo();
    QVERIFY(!part(a).rigid);
    while (document->undoStack()->canUndo()) document->undoStack()->undo();
    QCOMPARE(bytes(document), model::serializeProject([&] {
               anim::Scene scene = animatedDemo();
               return scene;
             }()));
    // Nothing selected: the sections are disabled.
    document->setSelection({});
    QVERIFY(!startBox->isEnabled());
    QVERIFY(title->text().contains("Nothing selected"));
  }

  // Aids: trajectories and effectors follow the animated parts; the rest pose shows every part
  // straight; toggles are remembered.
  void viewportAidsAndRestPose() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    document->reset(animatedDemo(), {});
    document->setTime(1.3);
    app::Viewport* viewport = window.viewport();
    QAction* restPose = window.findChild<QAction*>("showRestPose");
    QCOMPARE(restPose->shortcut(), QKeySequence(Qt::Key_R));
    QCOMPARE(viewport->effectorsShown(), 2L);
    QVERIFY(viewport->trajectoryPoints() > 2 * 10);
    window.findChild<QAction*>("showTrajectories")->toggle();
    QCOMPARE(viewport->trajectoryPoints(), 0L);
    QCOMPARE(QSettings().value("view/showTrajectories").toBool(), false);
    window.findChild<QAction*>("showTrajectories")->toggle();
    QVERIFY(viewport->trajectoryPoints() > 0);

    const std::vector<anim::Vec3> animated = viewport->pose().creatures[0].positions;
    anim::Scene still = document->scene();
    for (auto& p : still.creatures[0].parts) removeOwnMotion(p);
    const std::vector<anim::Vec3> rest = anim::evaluate(still, 0.0).creatures[0].positions;
    restPose->trigger();
    QVERIFY(viewport->aids().restPose);
    double worst = 0.0, moved = 0.0;
    for (std::size_t j = 0; j < rest.size(); ++j) {
      worst = std::max(worst, (viewport->pose().creatures[0].positions[j] - rest[j]).norm());
      moved = std::max(moved, (animated[j] - rest[j]).norm());
    }
    QVERIFY2(worst < 1e-9, qPrintable(QString::number(worst)));
    QVERIFY(moved > 1.0);
    QCOMPARE(viewport->effectorsShown(), 0L);
    // Time does not move the rest pose.
    document->setTime(2.7);
    QVERIFY((viewport->pose().creatures[0].positions.back() - rest.back()).norm() < 1e-9);
    restPose->trigger();
    QVERIFY((viewport->pose().creatures[0].positions.back() - rest.back()).norm() > 1e-3);
    // A second window comes up with the remembered aids.
    window.findChild<QAction*>("showJoints")->toggle();
    app::MainWindow second;
    QVERIFY(!second.viewport()->aids().joints);
    QVERIFY(second.viewport()->aids().trajectories);
  }

  // A stroke that cannot make a motion (drawn in a millisecond: shorter than one trajectory step)
  // gives a message box that does not block, and leaves the scene as it was.
  void aDegenerateStrokeIsRefusedWithAMessage() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    const std::string before = bytes(window.document());
    const int part = window.document()->scene().creatures[0].findPart("tentacle_2");
    anim::Stroke flick;
    flick.samples = {{0.0, anim::Vec3(0.0, 20.0, 0.0)}, {0.001, anim::Vec3(3.0, 20.0, 0.0)}};
    emit viewport->strokeDrawn(0, part, 15, flick, 0.0, -1);  // as the viewport reports a drawn stroke
    auto* box = window.findChild<QMessageBox*>("strokeWarning");
    QVERIFY2(box && box->isVisible() && !box->isModal(), qPrintable(window.statusBar()->currentMessage()));
    QVERIFY2(box->text().contains("not used"), qPrintable(box->text()));
    QCOMPARE(bytes(window.document()), before);
    QVERIFY(window.document()->undoStack()->isClean());
    // The window is not blocked: the next stroke is drawn with the mouse as usual.
    const anim::Creature& c = window.document()->scene().creatures[0];
    drag(viewport, viewport->jointScreenPosition(0, c.jointOffsets()[part] + 15), QPointF(9.0, -2.0), 12);
    QVERIFY((ownMotion(window.document()->scene().creatures[0].parts[static_cast<std::size_t>(part)]) !=
             nullptr));
  }

  // Preferences are kept in QSettings and used by the next window and new scenes.
  void preferencesPersistAndApply() {
    app::Preferences p;
    p.autosaveSeconds = 0;
    p.brushWidth = 31.0;
    p.exportFps = 24.0;
    p.playbackSpeed = 0.5;
    p.startWithDemo = false;
    {
      app::MainWindow window;
      window.applyPreferences(p);
      QCOMPARE(window.findChild<QDoubleSpinBox*>("playbackSpeed")->value(), 0.5);
    }
    QCOMPARE(app::Preferences::load(), p);
    app::MainWindow window;
    QVERIFY(shown(window));
    QVERIFY(window.document()->scene().creatures.empty());  // an empty scene, to paint
    QCOMPARE(window.modes()->mode(), app::Mode::Model);
    QCOMPARE(window.document()->scene().tools.brushWidth, 31.0);
    QCOMPARE(window.findChild<QDoubleSpinBox*>("brushWidth")->value(), 31.0);
    QCOMPARE(window.document()->scene().tools.exportFps, 24.0);
    QCOMPARE(window.findChild<QDoubleSpinBox*>("playbackSpeed")->value(), 0.5);
    // The dialog shows them and gives back what it shows.
    app::PreferencesDialog dialog(app::Preferences::load());
    QCOMPARE(dialog.value(), p);
  }

  // The parent's ghost while drawing covers one of its cycles as it plays, also when the scene
  // loop retimes it: the path comes back to where it started.
  void theGhostIsOneCycleAsItPlays() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    document->reset(animatedDemo(), {});
    document->undoStack()->push(new app::SetLoopCommand(document, 7.0));  // the body's 2 s cycle retimed
    const anim::Motion& body = *ownMotion(document->scene().creatures[0].parts[0]);
    QVERIFY(std::abs(body.loopRate - 1.0) > 0.05);
    const anim::Creature& c = document->scene().creatures[0];
    app::Viewport* viewport = window.viewport();
    const QPointF joint = viewport->jointScreenPosition(0, c.jointOffsets()[c.findPart("tentacle_3")] + 12);
    QTest::mousePress(viewport, Qt::LeftButton, {}, joint.toPoint());
    const std::vector<anim::Vec3> ghost = viewport->ghostPath();
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, joint.toPoint());
    QVERIFY(ghost.size() > 10);
    double extent = 0.0;
    for (const auto& p : ghost) extent = std::max(extent, (p - ghost.front()).norm());
    QVERIFY(extent > 1.0);  // the body does swing
    QVERIFY2((ghost.back() - ghost.front()).norm() < 1e-3 * extent,
             qPrintable(QString("ends %1 apart over a swing of %2")
                            .arg((ghost.back() - ghost.front()).norm())
                            .arg(extent)));
  }

  // A group's box in the Groups dock hides or shows all its members, and the Outliner follows.
  void groupsShowAndHideTheirMembers() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    const auto& c = [&]() -> const anim::Creature& { return document->scene().creatures[0]; };
    const int a = c().findPart("tentacle_1"), b = c().findPart("tentacle_4");
    document->undoStack()->push(new app::SetGroupsCommand(document, 0, {{"pair", {a, b}, {}}}, "Group"));
    QTreeWidgetItem* group = window.groups()->tree()->topLevelItem(0);
    QVERIFY(group && group->flags().testFlag(Qt::ItemIsUserCheckable));
    QCOMPARE(group->checkState(0), Qt::Checked);
    group->setCheckState(0, Qt::Unchecked);
    QVERIFY(window.viewport()->partHidden(0, a) && window.viewport()->partHidden(0, b));
    QVERIFY(!window.viewport()->partHidden(0, c().findPart("tentacle_2")));
    QCOMPARE(window.outliner()->itemOf(0, a)->checkState(1), Qt::Unchecked);
    QCOMPARE(QString::fromStdString(c().groups[0].name), QString("pair"));  // not renamed
    // Showing one member again in the Outliner: the group is no longer all hidden… nor all shown.
    window.outliner()->itemOf(0, a)->setCheckState(1, Qt::Checked);
    QVERIFY(!window.viewport()->partHidden(0, a));
    QCOMPARE(window.groups()->tree()->topLevelItem(0)->checkState(0), Qt::Unchecked);
    window.groups()->tree()->topLevelItem(0)->setCheckState(0, Qt::Checked);
    QVERIFY(!window.viewport()->partHidden(0, a) && !window.viewport()->partHidden(0, b));
    QCOMPARE(window.outliner()->itemOf(0, b)->checkState(1), Qt::Checked);
    QVERIFY(document->undoStack()->index() == 1);  // showing and hiding are view settings, not edits
  }

  // The layout comes back: a dock closed and the window resized in one session stay so in the next.
  void windowLayoutIsRestored() {
    {
      app::MainWindow window;
      QVERIFY(shown(window));
      window.findChild<QDockWidget*>("timelineDock")->hide();
      window.resize(1100, 700);
      QVERIFY(window.close());
    }
    app::MainWindow window;
    QVERIFY(shown(window));
    QVERIFY(!window.findChild<QDockWidget*>("timelineDock")->isVisible());
    QVERIFY(window.findChild<QDockWidget*>("propertiesDock")->isVisible());
    QCOMPARE(window.size(), QSize(1100, 700));
  }

  // Help → Quick Tour walks through the modes.
  void quickTourSwitchesModes() {
    app::MainWindow window;
    QVERIFY(shown(window));
    // A first start points at the tour, once.
    QVERIFY2(window.statusBar()->currentMessage().contains("Quick Tour (F1)"),
             qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(!app::MainWindow().statusBar()->currentMessage().contains("Quick Tour"));
    window.findChild<QAction*>("quickTourAction")->trigger();
    auto* tour = window.findChild<app::QuickTour*>("quickTour");
    QVERIFY(tour && tour->isVisible());
    QVERIFY(tour->pageCount() >= 6);
    QCOMPARE(tour->page(), 0);
    auto* next = tour->findChild<QPushButton*>("tourNext");
    next->click();
    QCOMPARE(window.modes()->mode(), app::Mode::Model);
    next->click();
    QCOMPARE(window.modes()->mode(), app::Mode::Rig);
    next->click();
    QCOMPARE(window.modes()->mode(), app::Mode::Animate);
    while (tour->page() + 1 < tour->pageCount()) next->click();
    next->click();  // Done
    QVERIFY(!tour->isVisible());
  }

  // Every kind of command: undo gives back the exact scene before it, redo the one after.
  void undoRedoOfEveryCommandTypeIsExact() {
    app::MainWindow window;
    app::Document* document = window.document();
    document->reset(animatedDemo(), {});
    QUndoStack* undo = document->undoStack();
    const auto& creature = [&]() -> const anim::Creature& { return document->scene().creatures[0]; };
    const int tentacle = creature().findPart("tentacle_0");
    const int sibling = creature().findPart("tentacle_5");
    int checked = 0;
    const auto check = [&](QUndoCommand* command) {
      const std::string before = bytes(document);
      const QString text = command->text();
      undo->push(command);
      const std::string after = bytes(document);
      QVERIFY2(after != before, qPrintable(text + ": changed nothing"));
      undo->undo();
      QVERIFY2(bytes(document) == before, qPrintable(text + ": undo"));
      undo->redo();
      QVERIFY2(bytes(document) == after, qPrintable(text + ": redo"));
      ++checked;
    };
    anim::Stroke stroke;
    for (int k = 0; k <= 40; ++k)
      stroke.samples.push_back(
          {k * 0.025, anim::Vec3(3.0 * std::cos(k * 0.3), 20.0, 3.0 * std::sin(k * 0.3))});
    check(app::ownMotionCommand(document, 0, sibling,
                                anim::makeMotion(creature().parts[sibling], 3, stroke, {}, 0.2)));
    check(app::ownMotionCommand(document, 0, tentacle, std::nullopt));
    anim::SecondarySettings floppy = creature().parts[sibling].secondary;
    floppy.inducedGain *= 2.0;
    check(new app::SetSecondaryCommand(document, 0, sibling, floppy));
    check(new app::SetSecondaryCommand(document, anim::SceneSecondary{true, 0.5}));
    check(new app::SetLoopCommand(document, 3.0));
    anim::OrientationTool random;
    random.mode = anim::OrientationMode::Random;
    random.seed = 7;
    check(new app::SetMotionsCommand(document, 0, anim::applyOrientation(creature(), {{sibling}}, random),
                                     "Random orientation"));
    check(new app::SetGroupsCommand(document, 0, {{"pair", {tentacle, sibling}, {}}}, "Group"));
    check(new app::SetCreatureCommand(document, 0, model::splitPart(creature(), sibling, 8), "Split"));
    const int piece = creature().findPart("tentacle_5_tip");
    QVERIFY(piece > 0);
    check(new app::SetCreatureCommand(document, 0, model::mergeIntoParent(creature(), piece), "Merge"));
    check(new app::SetCreatureCommand(document, 0, model::rerootAt(creature(), tentacle), "Re-root"));
    check(app::rigidCommand(document, 0, sibling, true));
    anim::Creature renamed = creature();
    renamed.parts[static_cast<std::size_t>(sibling)].name = "arm";
    check(new app::SetCreatureCommand(document, 0, renamed, "Rename"));
    const auto strokes = twoStrokes();
    check(new app::SetPaintingCommand(document, strokes, model::paintedShape(strokes), "Paint"));
    QCOMPARE(checked, 13);
    // And the whole history, back to the start and forward again.
    const std::string last = bytes(document);
    while (undo->canUndo()) undo->undo();
    QCOMPARE(bytes(document), model::serializeProject(animatedDemo()));
    while (undo->canRedo()) undo->redo();
    QCOMPARE(bytes(document), last);
  }

  // A picture of each mode's view against its baseline (tests/baselines/mode_*.png): the clay
  // painted shape in Model mode, the parts and joints in Rig mode, the motion with its
  // trajectories and effectors in Animate mode.
  void eachModeLooksAsItsBaseline() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    viewport->setFixedSize(480, 360);
    app::Document* document = window.document();
    const auto picture = [&](const char* name) {
      QTest::qWait(150);
      const QImage frame = viewport->grabFramebuffer();
      saveArtifact(frame, name);
      return baselineMismatch(frame, name);
    };
    document->reset({}, {});
    const auto strokes = twoStrokes();
    document->undoStack()->push(
        new app::SetPaintingCommand(document, strokes, model::paintedShape(strokes), "Paint"));
    viewport->frameAll(anim::Vec3(0.0, 0.0, 1.0));
    QCOMPARE(window.modes()->mode(), app::Mode::Model);
    QString mismatch = picture("mode_model.png");
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));

    anim::Scene coral;
    coral.creatures.push_back(model::buildCoral({}));
    document->reset(std::move(coral), {});
    window.modes()->setMode(app::Mode::Rig);
    viewport->frameAll(anim::Vec3(0.0, 0.6, 1.0));
    mismatch = picture("mode_rig.png");
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));

    document->reset(animatedDemo(), {});
    QCOMPARE(window.modes()->mode(), app::Mode::Animate);
    document->setTime(1.3);
    viewport->frameAll(anim::Vec3(0.0, 0.6, 1.0));
    mismatch = picture("mode_animate.png");
    QVERIFY2(mismatch.isEmpty(), qPrintable(mismatch));
    // The aids are in the picture: without them it differs.
    window.findChild<QAction*>("showTrajectories")->toggle();
    window.findChild<QAction*>("showEffectors")->toggle();
    QTest::qWait(150);
    QVERIFY(differingFraction(viewport->grabFramebuffer(),
                              QImage(QString(POLYP_SOURCE_DIR) + "/tests/baselines/mode_animate.png")) >
            0.0005);
  }
};

QTEST_MAIN(DesktopTest)
#include "desktop_test.moc"
