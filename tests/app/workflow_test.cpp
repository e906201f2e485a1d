// The desktop workflow through the real widgets (issue 8): paint, rig, animate, paste, loop,
// export, save, reopen — end to end; the outliner; recent files and drag-and-drop.

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QMimeData>
#include <QProcess>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>

#include "file_actions.h"
#include "gui_helpers.h"
#include "main_window.h"
#include "outliner.h"
#include "polyp/anim/group.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/model/io/project_file.h"
#include "rig_job.h"
#include "viewport.h"

using namespace polyp;
using namespace gui_test;

class WorkflowTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  /// The Khronos validator's report on a file (numErrors, numWarnings, messages).
  static nlohmann::json validate(const QString& file) {
    QProcess node;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("NODE_PATH", POLYP_NODE_MODULES);
    node.setProcessEnvironment(env);
    node.start("node", {POLYP_VALIDATE_GLTF, file});
    node.waitForFinished(60000);
    const QByteArray out = node.readAllStandardOutput();
    if (node.exitCode() != 0) return {{"failed", node.readAllStandardError().toStdString()}};
    return nlohmann::json::parse(out.toStdString());
  }

  /// The demo anemone in Animate mode, still, its window on top (the pointer's events go to the
  /// window under it): the screen position of a tentacle's tip joint, or a null point.
  static QPoint showDemoToDrawOn(app::MainWindow& window, int tentacle) {
    window.move(0, 0);
    if (!shown(window)) return {};
    window.newDemo();
    window.findChild<QAction*>("modeAnimate")->trigger();
    window.raise();
    window.activateWindow();
    QTest::qWait(200);
    window.document()->setPlaying(false);
    const anim::Creature& c = window.document()->scene().creatures.at(0);
    const int tip = c.jointOffsets()[tentacle] + c.parts[tentacle].jointCount() - 1;
    return window.viewport()->mapToGlobal(window.viewport()->jointScreenPosition(0, tip).toPoint());
  }

 private slots:
  void initTestCase() {
    useVtkSurfaceFormat();
    QVERIFY(dir_.isValid());
  }

  /// Runs xdotool (real X input through the XTEST extension, with real timing) while the event
  /// loop runs, so the window receives the events as from a person's mouse.
  static bool xdotool(const QStringList& arguments) {
    QProcess x;
    x.start("xdotool", arguments);
    if (!x.waitForStarted(5000)) return false;
    QElapsedTimer clock;
    clock.start();
    while (x.state() != QProcess::NotRunning && clock.elapsed() < 20000) QTest::qWait(20);
    QTest::qWait(200);  // the last events delivered
    return x.exitStatus() == QProcess::NormalExit && x.exitCode() == 0;
  }

  /// The window at the screen's corner, in front, on a new empty scene (to paint with real input).
  static bool emptySceneInFront(app::MainWindow& window) {
    window.move(0, 0);
    if (!shown(window)) return false;
    window.raise();
    window.activateWindow();
    window.findChild<QAction*>("newEmptyScene")->trigger();
    return true;
  }
  /// The screen point at fractions (x, y) of the viewport's size.
  static QPoint screenAt(QWidget* viewport, double x, double y) {
    return viewport->mapToGlobal(
        QPoint(static_cast<int>(viewport->width() * x), static_cast<int>(viewport->height() * y)));
  }
  /// `moves` points along the straight line after `from` to `to`.
  static std::vector<QPoint> line(QPoint from, QPoint to, int moves) {
    std::vector<QPoint> path;
    for (int k = 1; k <= moves; ++k) path.push_back(from + (to - from) * k / moves);
    return path;
  }

  /// xdotool's arguments for a stroke: press at `from`, move through `path` a `pause` (seconds)
  /// apart, release 50 ms after the last move.
  static QStringList strokeThrough(QPoint from, const std::vector<QPoint>& path, const QString& pause) {
    QStringList arguments = {"mousemove", QString::number(from.x()), QString::number(from.y()), "mousedown",
                             "1"};
    for (const QPoint& at : path)
      arguments << "sleep" << pause << "mousemove" << QString::number(at.x()) << QString::number(at.y());
    arguments << "sleep"
              << "0.05"
              << "mouseup"
              << "1";
    return arguments;
  }

  // issue 14: a stroke that comes back to where it began (a circle drawn carefully) is a stroke,
  // not a click — under real X input, where the release lands within 4 pixels of the press.
  void aStrokeThatComesHomeIsAStrokeUnderRealInput() {
    app::MainWindow window;
    const int tentacle = 1;
    const QPoint grab = showDemoToDrawOn(window, tentacle);
    QVERIFY(!grab.isNull());
    const auto& c = [&]() -> const anim::Creature& { return window.document()->scene().creatures.at(0); };
    // A real click (press and release on the spot) selects and draws nothing.
    QVERIFY(xdotool({"mousemove", QString::number(grab.x()), QString::number(grab.y()), "sleep", "0.1",
                     "mousedown", "1", "sleep", "0.1", "mouseup", "1"}));
    QVERIFY(!ownMotion(c().parts[tentacle]));
    // A circle of 40 pixels from the tip joint and back to it, drawn over about a second.
    std::vector<QPoint> circle;
    for (int k = 1; k <= 40; ++k) {
      const double a = 2.0 * M_PI * k / 40.0;
      circle.push_back(grab + QPoint(static_cast<int>(std::lround(20.0 * (1.0 - std::cos(a)))),
                                     static_cast<int>(std::lround(-20.0 * std::sin(a)))));
    }
    QVERIFY(xdotool(strokeThrough(grab, circle, "0.025")));
    QVERIFY2((ownMotion(c().parts[tentacle]) != nullptr), "the circle that came home was dropped as a click");
    const anim::Motion& m = *ownMotion(c().parts[tentacle]);
    const auto& first = m.stroke.samples.front().p;
    const auto& last = m.stroke.samples.back().p;
    QVERIFY2(m.trajectory.closed, qPrintable(QString("%1 samples, %2 s, end %3 from start")
                                                 .arg(m.stroke.samples.size())
                                                 .arg(m.stroke.samples.back().t)
                                                 .arg((last - first).norm())));  // a loop, played as drawn
    QVERIFY2(m.stroke.samples.back().t > 0.7, qPrintable(QString::number(m.stroke.samples.back().t)));
  }

  // issue 15: a quick stroke under real X input keeps every move, however slow the scene is to
  // draw (Qt merges the moves a busy window has not read, before any widget sees them: those that
  // came with the press as well; Polyp reads them all and poses the scene once per frame).
  void aQuickStrokeKeepsEveryMoveUnderRealInput() {
    app::MainWindow window;
    const int tentacle = 3;
    const QPoint grab = showDemoToDrawOn(window, tentacle);
    QVERIFY(!grab.isNull());
    const auto& c = [&]() -> const anim::Creature& { return window.document()->scene().creatures.at(0); };
    // 60 moves 3 ms apart: several to each frame of the scene.
    constexpr int kMoves = 60;
    std::vector<QPoint> line;
    for (int k = 1; k <= kMoves; ++k) line.push_back(grab + QPoint(k, -k / 2));
    QVERIFY(xdotool(strokeThrough(grab, line, "0.003")));
    QVERIFY((ownMotion(c().parts[tentacle]) != nullptr));
    const auto& samples = ownMotion(c().parts[tentacle])->stroke.samples;
    QVERIFY2(samples.size() >= kMoves - 2,
             qPrintable(QString("%1 of %2 moves").arg(samples.size()).arg(kMoves)));
  }

  // issue 19 under real X input: a stroke from a joint past a tentacle's effector is that joint's
  // own trajectory; the Draw Wave button (clicked) turns a wavy stroke along a tentacle into a
  // wave; a stroke from the body's root joint makes the anemone travel.
  void motionsBeyondBendingUnderRealInput() {
    app::MainWindow window;
    const int tentacle = 2;
    QVERIFY(!showDemoToDrawOn(window, tentacle).isNull());
    const auto& c = [&]() -> const anim::Creature& { return window.document()->scene().creatures.at(0); };
    const auto joint = [&](int part, int k) {
      return window.viewport()->mapToGlobal(
          window.viewport()->jointScreenPosition(0, c().jointOffsets()[part] + k).toPoint());
    };
    const auto line = [](QPoint from, QPoint by, int moves) {
      std::vector<QPoint> path;
      for (int k = 1; k <= moves; ++k) path.push_back(from + by * k / moves);
      return path;
    };
    // The tentacle's own motion from joint 10, then the tip's own trajectory on top.
    QVERIFY(xdotool(strokeThrough(joint(tentacle, 10), line(joint(tentacle, 10), {24, -8}, 16), "0.02")));
    window.document()->setPlaying(false);
    QVERIFY((ownMotion(c().parts[tentacle]) != nullptr));
    QCOMPARE(ownMotion(c().parts[tentacle])->effector, 10);
    QTest::qWait(100);
    const QPoint tip = joint(tentacle, 20);
    std::vector<QPoint> loop;
    for (int k = 1; k <= 30; ++k) {
      const double a = 2.0 * M_PI * k / 30.0;
      loop.push_back(tip + QPoint(static_cast<int>(std::lround(15.0 * std::sin(a))),
                                  static_cast<int>(std::lround(15.0 * (1.0 - std::cos(a))))));
    }
    QVERIFY(xdotool(strokeThrough(tip, loop, "0.02")));
    window.document()->setPlaying(false);
    QVERIFY2(jointMotions(c().parts[tentacle]).size() == 1, qPrintable(window.statusBar()->currentMessage()));
    QCOMPARE(jointMotions(c().parts[tentacle])[0]->from, 10);
    QCOMPARE(jointMotions(c().parts[tentacle])[0]->effector, 20);

    // The Draw Wave button, clicked, then three side-to-side wiggles along another tentacle.
    const int waving = 4;
    QAction* waveTool = window.findChild<QAction*>("waveTool");
    QWidget* button = nullptr;
    for (QToolBar* bar : window.findChildren<QToolBar*>())
      if (QWidget* w = bar->widgetForAction(waveTool); w && w->isVisible()) button = w;
    QVERIFY(button);
    const QPoint centre = button->mapToGlobal(button->rect().center());
    QVERIFY(xdotool({"mousemove", QString::number(centre.x()), QString::number(centre.y()), "sleep", "0.1",
                     "click", "1"}));
    QVERIFY(waveTool->isChecked());
    const QPoint from = joint(waving, 1), to = joint(waving, 20);
    const QPoint along = to - from;
    const double length = std::hypot(along.x(), along.y());
    QVERIFY2(length > 60.0, qPrintable(QString::number(length)));
    std::vector<QPoint> wiggle;
    for (int k = 1; k <= 45; ++k) {
      const double f = k / 45.0, side = 8.0 * std::sin(2 * M_PI * 3 * f);
      wiggle.push_back(from +
                       QPoint(static_cast<int>(std::lround(f * along.x() - side * along.y() / length)),
                              static_cast<int>(std::lround(f * along.y() + side * along.x() / length))));
    }
    QVERIFY(xdotool(strokeThrough(from, wiggle, "0.02")));
    window.document()->setPlaying(false);
    QVERIFY2((waveOf(c().parts[waving]) != nullptr), qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(!(ownMotion(c().parts[waving]) != nullptr));
    waveTool->setChecked(false);

    // Issue 27 under real input: the waving tentacle clicked, its wave pasted to its siblings with
    // the keyboard (Ctrl+Shift+V: they wave too), then turned at random through the Animate menu
    // (Alt+A, Orientation, Random: the wave's plane turns); Ctrl+Z twice gives the scene back.
    const QPoint onIt = joint(waving, 12);
    QVERIFY(xdotool(
        {"mousemove", QString::number(onIt.x()), QString::number(onIt.y()), "sleep", "0.1", "click", "1"}));
    QCOMPARE(window.document()->selection().active, waving);
    const std::string unpasted = model::serializeProject(window.document()->scene());
    QVERIFY(xdotool({"key", "ctrl+shift+v"}));
    QTest::qWait(100);
    for (const int sibling : anim::siblingsOf(c(), waving))
      QVERIFY2((waveOf(c().parts[static_cast<std::size_t>(sibling)]) != nullptr),
               qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(xdotool({"key", "alt+a", "sleep", "0.3", "key", "o", "sleep", "0.3", "key", "r"}));
    QTest::qWait(100);
    QVERIFY2(waveLayerOf(c().parts[waving])->turn().angle != 0.0,
             qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(xdotool({"key", "ctrl+z", "sleep", "0.1", "key", "ctrl+z"}));
    QTest::qWait(100);
    QCOMPARE(model::serializeProject(window.document()->scene()), unpasted);

    // From the body's root joint: the whole anemone travels along the stroke.
    const int body = c().findPart("body");
    const QPoint base = joint(body, 0);
    QVERIFY(xdotool(strokeThrough(base, line(base, {40, 0}, 20), "0.02")));
    window.document()->setPlaying(false);
    QVERIFY2((travelOf(c().parts[body]) != nullptr), qPrintable(window.statusBar()->currentMessage()));
  }

  // issue 28 under real X input: a new empty scene, a body and an arm painted, Ctrl+R rigs them;
  // Ctrl+N (New Demo) then asks to save the rigged creature, and Escape keeps it; Ctrl+Z takes the
  // rig back to the painting.
  void riggedWorkIsNotLostUnderRealInput() {
    app::MainWindow window;
    QVERIFY(emptySceneInFront(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    const auto at = [&](double x, double y) { return screenAt(viewport, x, y); };
    window.findChild<QDoubleSpinBox*>("brushWidth")->setValue(24.0);
    QVERIFY(xdotool(strokeThrough(at(0.5, 0.78), line(at(0.5, 0.78), at(0.5, 0.43), 14), "0.02")));
    window.findChild<QDoubleSpinBox*>("brushWidth")->setValue(7.0);
    QVERIFY(xdotool(strokeThrough(at(0.5, 0.45), line(at(0.5, 0.45), at(0.7, 0.25), 12), "0.02")));
    QCOMPARE(document->scene().painting.size(), std::size_t(2));
    QSignalSpy rigged(window.rigJob(), &app::RigJob::succeeded);
    QVERIFY(xdotool({"key", "ctrl+r"}));
    QVERIFY(rigged.count() > 0 || rigged.wait(60000));
    QTest::qWait(200);
    QCOMPARE(document->scene().creatures.at(0).parts.size(), std::size_t(2));
    QVERIFY(window.isWindowModified());
    const std::string work = model::serializeProject(document->scene());
    // Ctrl+N (after a click on empty space: the rig's progress dialog took the focus): the
    // question comes, a modal box; Escape answers Cancel.
    const QPoint corner = at(0.05, 0.05);
    QVERIFY(xdotool({"mousemove", QString::number(corner.x()), QString::number(corner.y()), "sleep", "0.1",
                     "click", "1"}));
    bool asked = false;
    QTimer poll;
    poll.setInterval(50);
    connect(&poll, &QTimer::timeout, [&] {
      if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
          box && box->windowTitle() == "Unsaved changes" && !asked) {
        asked = true;
        QProcess::startDetached("xdotool", {"sleep", "0.2", "key", "Escape"});
      }
    });
    poll.start();
    QVERIFY(xdotool({"key", "ctrl+n"}));
    QTRY_VERIFY_WITH_TIMEOUT(asked && !QApplication::activeModalWidget(), 10000);
    poll.stop();
    QCOMPARE(model::serializeProject(document->scene()), work);
    QVERIFY(xdotool({"mousemove", QString::number(corner.x()), QString::number(corner.y()), "sleep", "0.1",
                     "click", "1", "sleep", "0.1", "key", "ctrl+z"}));
    QVERIFY(document->scene().creatures.empty());
    QCOMPARE(document->scene().painting.size(), std::size_t(2));
  }

  // issue 28 under real X input: a crown painted as people paint it (a trunk, then four arms all
  // from its top) rigs as painted: every arm hangs on the trunk, none on another.
  void armsFromOneSpotAreSiblingsUnderRealInput() {
    app::MainWindow window;
    QVERIFY(emptySceneInFront(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    const auto at = [&](double x, double y) { return screenAt(viewport, x, y); };
    auto* width = window.findChild<QDoubleSpinBox*>("brushWidth");
    width->setValue(16.0);
    QVERIFY(xdotool(strokeThrough(at(0.5, 0.8), line(at(0.5, 0.8), at(0.5, 0.5), 12), "0.02")));
    width->setValue(10.0);
    for (const double x : {0.7, 0.58, 0.42, 0.3}) {
      QVERIFY(xdotool(strokeThrough(at(0.5, 0.5), line(at(0.5, 0.5), at(x, 0.22), 12), "0.02")));
    }
    QCOMPARE(document->scene().painting.size(), std::size_t(5));
    QSignalSpy rigged(window.rigJob(), &app::RigJob::succeeded);
    QVERIFY(xdotool({"key", "ctrl+r"}));
    QVERIFY(rigged.count() > 0 || rigged.wait(60000));
    QTest::qWait(200);
    const anim::Creature& c = document->scene().creatures.at(0);
    QCOMPARE(c.parts.size(), std::size_t(5));
    for (std::size_t k = 1; k < 5; ++k) QVERIFY2(c.parts[k].parent == 0, c.parts[k].name.c_str());
  }

  // A first-time user's whole path: paint a body and two tentacles, rig, draw a motion on one
  // tentacle, paste it to its sibling, set a loop, export a .glb (validated), save, reopen: the
  // same scene.
  void paintRigAnimatePasteLoopExportSaveReopen() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    paintBody(window);
    auto* width = window.findChild<QDoubleSpinBox*>("brushWidth");
    const QSize size = viewport->size();
    width->setValue(7.0);
    const QPointF top(size.width() * 0.5, size.height() * 0.45);
    drag(viewport, top, QPointF(size.width() * 0.22 / 10, -size.height() * 0.22 / 10), 10);
    drag(viewport, top, QPointF(-size.width() * 0.22 / 10, -size.height() * 0.22 / 10), 10);
    QCOMPARE(document->scene().painting.size(), std::size_t(3));
    QSignalSpy rigged(window.rigJob(), &app::RigJob::succeeded);
    window.findChild<QAction*>("rigPainted")->trigger();
    QVERIFY(rigged.wait(60000));
    const auto c = [&]() -> const anim::Creature& { return document->scene().creatures.at(0); };
    QCOMPARE(c().parts.size(), std::size_t(3));  // one part per stroke (issue 17)
    QTest::qWait(100);
    saveArtifact(viewport->grabFramebuffer(), "workflow_rigged.png");
    // Draw on the first detail of the body, from its tip joint.
    int detail = -1;
    for (std::size_t i = 1; i < c().parts.size(); ++i) {
      if (c().parts[i].parent == 0) {
        detail = static_cast<int>(i);
        break;
      }
    }
    QVERIFY(detail > 0);
    const int tip = c().parts[detail].jointCount() - 1;
    const QPointF grab = viewport->jointScreenPosition(0, c().jointOffsets()[detail] + tip);
    drag(viewport, grab, QPointF(6.0, 3.0), 12);
    QVERIFY2((ownMotion(c().parts[detail]) != nullptr), "the drag drew no motion");
    document->setPlaying(false);
    document->setSelection({0, {detail}, detail, -1});
    window.findChild<QAction*>("pasteToSiblings")->trigger();
    int animated = 0;
    for (const auto& p : c().parts) animated += ownMotion(p) ? 1 : 0;
    QVERIFY2(animated >= 2, "the motion was not pasted to a sibling");
    auto* loop = window.findChild<QDoubleSpinBox*>("loopLength");
    loop->setValue(4.0);
    emit loop->editingFinished();
    QCOMPARE(document->scene().loopLength, 4.0);
    // Export, validated by the Khronos validator.
    const QString glb = dir_.filePath("creature.glb");
    QVERIFY(window.fileActions()->exportTo(glb, false));
    const auto report = validate(glb);
    QVERIFY2(!report.contains("failed"), report.dump().c_str());
    QCOMPARE(report["numErrors"].get<int>(), 0);
    QCOMPARE(report["numWarnings"].get<int>(), 0);
    // Save, reopen in a new window: the same scene (and view).
    const QString path = dir_.filePath("creature.polyp");
    QVERIFY(window.save(path));
    QVERIFY(document->undoStack()->isClean());
    const std::string saved = window.projectBytes();
    app::MainWindow again;
    QVERIFY(shown(again));
    QVERIFY(again.openProject(path, false));
    QCOMPARE(model::serializeProject(again.document()->scene()), saved);
    QVERIFY(again.recentFiles().contains(QFileInfo(path).absoluteFilePath()));
  }

  // The outliner mirrors the hierarchy; picking selects, double-click renames (undoable, unique
  // names), unticking hides the part's surface.
  void outlinerSelectsRenamesAndHides() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Outliner* outliner = window.outliner();
    const anim::Creature& c = document->scene().creatures.at(0);
    const int t3 = c.findPart("tentacle_3");
    QTreeWidgetItem* item = outliner->itemOf(0, t3);
    QVERIFY(item);
    QCOMPARE(item->parent(), outliner->itemOf(0, 0));  // a child of the body
    outliner->tree()->setCurrentItem(item);
    QCOMPARE(document->selection().parts, std::vector<int>{t3});
    QCOMPARE(document->selection().active, t3);
    // Selecting in the view shows in the tree.
    document->setSelection({0, {1, 2}, 1, -1});
    QVERIFY(outliner->itemOf(0, 1)->isSelected() && outliner->itemOf(0, 2)->isSelected() &&
            !outliner->itemOf(0, t3)->isSelected());
    // Rename, undo.
    const std::string before = model::serializeProject(document->scene());
    outliner->itemOf(0, t3)->setText(0, "left_arm");
    QCOMPARE(document->scene().creatures[0].parts[t3].name, std::string("left_arm"));
    document->undoStack()->undo();
    QCOMPARE(model::serializeProject(document->scene()), before);
    // A name in use is refused, nothing changes.
    outliner->itemOf(0, t3)->setText(0, "body");
    QCOMPARE(document->scene().creatures[0].parts[t3].name, std::string("tentacle_3"));
    QVERIFY(window.statusBar()->currentMessage().contains("already called body"));
    // Hide the body: fewer pixels of the warm body on screen.
    QTest::qWait(50);
    const QImage shown = window.viewport()->grabFramebuffer();
    outliner->itemOf(0, 0)->setCheckState(1, Qt::Unchecked);
    QVERIFY(window.viewport()->partHidden(0, 0));
    QTest::qWait(50);
    const QImage hidden = window.viewport()->grabFramebuffer();
    saveArtifact(hidden, "outliner_body_hidden.png");
    QVERIFY(differingFraction(shown, hidden) > 0.02);
    QCOMPARE(model::serializeProject(document->scene()), before);  // a view setting, not an edit
  }

  void recentFilesAndDroppedFilesOpen() {
    const QString path = dir_.filePath("dropped.polyp");
    {
      app::MainWindow window;
      QVERIFY(shown(window));
      QVERIFY(window.save(path));
    }
    app::MainWindow window;
    QVERIFY(shown(window));
    QCOMPARE(window.recentFiles().first(), QFileInfo(path).absoluteFilePath());
    QVERIFY(window.openDropped(path));
    QCOMPARE(window.document()->path(), path);
    QVERIFY(!window.openDropped(dir_.filePath("notes.txt")));
    QVERIFY(window.statusBar()->currentMessage().contains("drop a .polyp project"));
  }
};

QTEST_MAIN(WorkflowTest)
#include "workflow_test.moc"
