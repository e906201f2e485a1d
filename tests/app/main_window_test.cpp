// The app through its real widgets: it starts on the demo, a mouse drag on a tentacle joint
// draws a motion, time runs, the tentacle moves on screen, undo takes it back.

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QUndoStack>
#include <QtTest>

#include <nlohmann/json.hpp>
#include <optional>

#include "commands.h"
#include "frame_benchmark.h"
#include "gui_helpers.h"
#include "main_window.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/travel.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/model/scenes/demo_motion.h"
#include "viewport.h"

using namespace polyp;

using namespace gui_test;

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { useVtkSurfaceFormat(); }

  void startsOnTheDemoAndADragDrawsAMotion() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    app::Document* document = window.document();

    const anim::Creature& anemone = document->scene().creatures.at(0);
    QCOMPARE(anemone.parts.size(), std::size_t(9));
    QCOMPARE(QString::fromStdString(anemone.parts[0].name), QString("body"));
    const QImage restFrame = viewport->grabFramebuffer();
    saveArtifact(restFrame, "demo_rest.png");
    // The anemone is on screen: a good share of the frame is not background.
    QVERIFY(differingFraction(restFrame, QImage(restFrame.size(), restFrame.format())) > 0.05);

    const int part = anemone.findPart("tentacle_6");
    const int joint = anemone.jointOffsets()[part] + 15;
    const std::vector<anim::Vec3> restJoints = viewport->pose().creatures[0].positions;
    const QPointF grab = viewport->jointScreenPosition(0, joint);
    QVERIFY(viewport->rect().contains(grab.toPoint()));

    // Press on the joint, drag sideways beside it, release.
    drag(viewport, grab, QPointF(9.0, -2.0), 12);
    QCOMPARE(viewport->picked().part, part);
    QCOMPARE(viewport->picked().joint, 15);

    const auto& motion = ownMotion(document->scene().creatures[0].parts[part]);
    QVERIFY((motion != nullptr));
    QCOMPARE(motion->effector, 15);
    QVERIFY(motion->stroke.samples.size() >= 10);
    QVERIFY(document->playing());
    QVERIFY(!document->undoStack()->isClean());
    QVERIFY(window.isWindowModified());

    // Time advances; the tentacle's joints have moved, the body has not.
    const double t0 = document->time();
    QTest::qWait(400);
    QVERIFY(document->time() > t0 + 0.1);
    document->setPlaying(false);
    document->setTime(motion->startTime + motion->trajectory.period() / 2);  // the far end of the cycle
    QTest::qWait(100);
    const auto& posed = viewport->pose().creatures[0].positions;
    const double tipMoved = (posed[joint + 5] - restJoints[joint + 5]).norm();
    QVERIFY2(tipMoved > 3.0, qPrintable(QString("tip moved %1").arg(tipMoved)));
    for (int j = 0; j < anemone.parts[0].jointCount(); ++j) QCOMPARE(posed[j], restJoints[j]);
    const QImage bentFrame = viewport->grabFramebuffer();
    saveArtifact(bentFrame, "demo_bent.png");
    const double changed = differingFraction(restFrame, bentFrame);
    QVERIFY2(changed > 0.002, qPrintable(QString("only %1 of the pixels changed").arg(changed)));

    // Undo takes the motion back; redo restores it.
    document->undoStack()->undo();
    QVERIFY(!(ownMotion(document->scene().creatures[0].parts[part]) != nullptr));
    document->undoStack()->redo();
    QVERIFY((ownMotion(document->scene().creatures[0].parts[part]) != nullptr));
  }

  void aClickWithoutDragLeavesTheSceneAsItWas() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    const anim::Creature& anemone = window.document()->scene().creatures.at(0);
    const int joint = anemone.jointOffsets()[3] + 10;
    QTest::mouseClick(viewport, Qt::LeftButton, {}, viewport->jointScreenPosition(0, joint).toPoint());
    for (const auto& p : window.document()->scene().creatures[0].parts) QVERIFY(!(ownMotion(p) != nullptr));
    QCOMPARE(window.document()->undoStack()->count(), 0);
  }

  // The secondary-motion panel: the picked part's floppiness and the scene switch, live and undoable.
  void secondaryPanelChangesTheSwayLive() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    const anim::Creature& anemone = document->scene().creatures.at(0);
    // Animate the body: a side-to-side stroke.
    anim::Stroke stroke;
    for (int k = 0; k <= 40; ++k) stroke.samples.push_back({k * 0.02, anim::Vec3(-20.0 + k, 52.0, 0.0)});
    document->undoStack()->push(
        app::ownMotionCommand(document, 0, 0, anim::makeMotion(anemone.parts[0], 15, stroke, {}, 0.0)));
    document->setTime(0.4);

    const int part = anemone.findPart("tentacle_2");
    const int tip = anemone.jointOffsets()[part] + 20;
    auto sway = [&] {
      const auto& pose = viewport->pose().creatures[0];
      return (pose.positions[tip] - pose.partFrames[part] * anemone.parts[part].restJoints[20]).norm();
    };
    QVERIFY2(sway() > 0.5, "secondary motion is on by default: the tentacle sways");

    // Pick the tentacle (a click on a joint), then make it stiff with the floppiness slider.
    QTest::mouseClick(viewport, Qt::LeftButton, {}, viewport->jointScreenPosition(0, tip - 5).toPoint());
    auto* floppiness = window.findChild<QSlider*>("inducedGain");
    QVERIFY(floppiness);
    QVERIFY(floppiness->isEnabled());
    QCOMPARE(floppiness->value(), 100);
    floppiness->setValue(0);
    QVERIFY(sway() < 1e-9);
    const QImage panel = window.grab().toImage();
    saveArtifact(panel, "secondary_panel.png");
    document->undoStack()->undo();
    QVERIFY(sway() > 0.5);

    // The scene switch turns it all off.
    auto* sceneSwitch = window.findChild<QCheckBox*>("sceneSecondaryEnabled");
    QVERIFY(sceneSwitch && sceneSwitch->isChecked());
    sceneSwitch->setChecked(false);
    QVERIFY(sway() < 1e-9);
    document->undoStack()->undo();
    QVERIFY(sway() > 0.5);
  }

  // The motion panel: stroke processing and sync to parent, re-derived from the raw stroke.
  void motionPanelReprocessesTheStroke() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    const anim::Creature& anemone = document->scene().creatures.at(0);
    auto swings = [](int turns, double seconds, double radius) {
      anim::Stroke s;
      for (int k = 0; k * 0.016 <= seconds; ++k) {
        const double a = 0.4 * std::sin(M_PI * turns * k * 0.016 / seconds + 0.3);
        s.samples.push_back({k * 0.016, radius * anim::Vec3(std::sin(a), std::cos(a), 0.0)});
      }
      return s;
    };
    document->undoStack()->push(app::ownMotionCommand(
        document, 0, 0, anim::makeMotion(anemone.parts[0], 15, swings(4, 1.5, 56.0), {}, 0.0)));
    const int part = anemone.findPart("tentacle_4");
    document->undoStack()->push(app::ownMotionCommand(
        document, 0, part, anim::makeMotion(anemone.parts[part], 15, swings(6, 1.8, 22.0), {}, 0.2)));
    const int joint = anemone.jointOffsets()[part] + 10;
    // Pressing on the joint shows the parent's ghost (the body is animated); releasing hides it.
    QTest::mousePress(viewport, Qt::LeftButton, {}, viewport->jointScreenPosition(0, joint).toPoint());
    QVERIFY(viewport->ghostPoints() > 10);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, viewport->jointScreenPosition(0, joint).toPoint());
    QCOMPARE(viewport->ghostPoints(), 0L);
    QCOMPARE(viewport->picked().part, part);

    const auto& motion = [&]() -> const anim::Motion& {
      return *ownMotion(document->scene().creatures[0].parts[part]);
    };
    const double drawnPeriod = motion().trajectory.period();
    auto* extract = window.findChild<QCheckBox*>("extractCycles");
    QVERIFY(extract && extract->isEnabled());
    extract->setChecked(true);  // six turns averaged into one back-and-forth of ~0.6 s
    QCOMPARE(motion().processing.cycles, anim::CycleMode::Extract);
    QVERIFY(motion().trajectory.period() < 0.5 * drawnPeriod);

    auto* sync = window.findChild<QCheckBox*>("syncToParent");
    QVERIFY(sync && sync->isEnabled());
    sync->setChecked(true);
    QVERIFY(motion().syncToParent);
    QVERIFY(motion().synced != nullptr);
    document->undoStack()->undo();
    QVERIFY(!motion().syncToParent);
    QVERIFY(motion().synced == nullptr);
    document->undoStack()->undo();
    QCOMPARE(motion().processing.cycles, anim::CycleMode::None);
    QCOMPARE(motion().trajectory.period(), drawnPeriod);
  }

  // A stroke drawn along a part stretches it, one across bends it (issue 19); the Motion panel
  // shows the choice and changes it, undoably.
  void aStrokeAlongThePartStretchesItAndThePanelChangesIt() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    const auto& motion = [&]() -> const anim::Motion& {
      return *ownMotion(document->scene().creatures[0].parts[0]);
    };
    drag(viewport, viewport->jointScreenPosition(0, 15), QPointF(0.3, -4.0), 12);  // up the body
    QVERIFY((ownMotion(document->scene().creatures[0].parts[0]) != nullptr));
    QCOMPARE(motion().deform, anim::Deform::Stretch);
    auto* deform = window.findChild<QComboBox*>("deform");
    QVERIFY(deform && deform->isEnabled());
    QCOMPARE(deform->currentData().toInt(), static_cast<int>(anim::Deform::Stretch));
    deform->setCurrentIndex(deform->findData(static_cast<int>(anim::Deform::Bend)));
    QCOMPARE(motion().deform, anim::Deform::Bend);
    document->undoStack()->undo();
    QCOMPARE(motion().deform, anim::Deform::Stretch);
    QCOMPARE(deform->currentData().toInt(), static_cast<int>(anim::Deform::Stretch));
    // Across the body: a bend.
    drag(viewport, viewport->jointScreenPosition(0, 15), QPointF(5.0, 0.2), 12);
    QCOMPARE(motion().deform, anim::Deform::Bend);
  }

  // The Wave tool (W): a wavy stroke drawn along a tentacle makes a wave that runs along it, as
  // long and as fast as drawn; one undo step takes it away.
  void theWaveToolTurnsAWavyStrokeIntoAWave() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    auto* tool = window.findChild<QAction*>("waveTool");
    QVERIFY(tool && tool->isCheckable());
    tool->setChecked(true);
    const anim::Creature& c = document->scene().creatures.at(0);
    int part = 1;  // the tentacle seen longest on screen
    const auto seen = [&](int i) {
      const QPointF d = viewport->jointScreenPosition(0, c.jointOffsets()[i] + 20) -
                        viewport->jointScreenPosition(0, c.jointOffsets()[i] + 1);
      return std::hypot(d.x(), d.y());
    };
    for (int i = 2; i < static_cast<int>(c.parts.size()); ++i)
      if (seen(i) > seen(part)) part = i;
    QVERIFY2(seen(part) > 60.0, qPrintable(QString::number(seen(part))));
    const int first = c.jointOffsets()[part];
    const QPointF root = viewport->jointScreenPosition(0, first + 1),
                  tip = viewport->jointScreenPosition(0, first + 20);
    const QPointF along = tip - root, side(-along.y() / std::hypot(along.x(), along.y()),
                                           along.x() / std::hypot(along.x(), along.y()));
    QTest::mousePress(viewport, Qt::LeftButton, {}, root.toPoint());
    for (int k = 1; k <= 40; ++k) {  // three side-to-side waves along the tentacle in 0.8 s
      QTest::qWait(20);
      const double f = k / 40.0;
      QTest::mouseMove(viewport, (root + f * along + 8.0 * std::sin(2 * M_PI * 3 * f) * side).toPoint(), 20);
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, tip.toPoint());
    const auto& wave = waveOf(document->scene().creatures[0].parts[part]);
    QVERIFY2((wave != nullptr), qPrintable(window.statusBar()->currentMessage()));
    QVERIFY2(wave->wavelength > 0.15 && wave->wavelength < 0.6,
             qPrintable(QString::number(wave->wavelength)));
    QVERIFY(!(ownMotion(document->scene().creatures[0].parts[part]) != nullptr));  // a wave, not a motion
    document->undoStack()->undo();
    QVERIFY(!(waveOf(document->scene().creatures[0].parts[part]) != nullptr));
  }

  // Issue 19: a second stroke from a joint past the effector is that joint's own trajectory,
  // pivoting on the effector (one undo step; the Properties panel says so); one from a root part's
  // root joint makes the whole creature travel.
  void aStrokeFromAFurtherJointIsItsOwnTrajectory() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    app::Document* document = window.document();
    const anim::Creature& anemone = document->scene().creatures.at(0);
    const int part = anemone.findPart("tentacle_5");
    const int first = anemone.jointOffsets()[part];
    drag(viewport, viewport->jointScreenPosition(0, first + 10), QPointF(8, -2), 8);
    document->setPlaying(false);
    QVERIFY((ownMotion(document->scene().creatures[0].parts[part]) != nullptr));
    QCOMPARE(ownMotion(document->scene().creatures[0].parts[part])->effector, 10);
    drag(viewport, viewport->jointScreenPosition(0, first + 20), QPointF(-3, 7), 10);
    document->setPlaying(false);
    const anim::Part& p = document->scene().creatures[0].parts[part];
    QVERIFY2(jointMotions(p).size() == 1, qPrintable(window.statusBar()->currentMessage()));
    QCOMPARE(jointMotions(p)[0]->from, 10);
    QCOMPARE(jointMotions(p)[0]->effector, 20);
    QCOMPARE(ownMotion(p)->effector, 10);  // the part's own motion stays
    document->setSelection({0, {part}, part, -1});
    auto* moves = window.findChild<QLabel*>("partMoves");
    QVERIFY(moves);
    QVERIFY2(moves->text().contains("Joint 20") && moves->text().contains("pivoting on joint 10"),
             qPrintable(moves->text()));
    // While a further joint's stroke is drawn, the part previews it so: up to the pivot as its
    // own motion poses it, the tip following the pointer.
    document->undoStack()->undo();
    {
      const QPointF from = viewport->jointScreenPosition(0, first + 20);
      QTest::mousePress(viewport, Qt::LeftButton, {}, from.toPoint());
      for (int k = 1; k <= 6; ++k) {
        QTest::qWait(20);
        QTest::mouseMove(viewport, (from + k * QPointF(-3, 7)).toPoint(), 20);
      }
      anim::CreaturePose own;
      anim::evaluateCreature(document->scene().creatures[0], viewport->pose().time, own, {});
      const auto& preview = viewport->pose().creatures[0].positions;
      double inner = 0.0;
      for (int j = 0; j <= 10; ++j)
        inner = std::max(inner, (preview[first + j] - own.positions[first + j]).norm());
      QVERIFY2(inner < 1e-9, qPrintable(QString::number(inner)));
      QVERIFY((preview[first + 20] - own.positions[first + 20]).norm() > 0.5);
      QTest::mouseRelease(viewport, Qt::LeftButton, {}, (from + 6 * QPointF(-3, 7)).toPoint());
      document->setPlaying(false);
      QCOMPARE(jointMotions(document->scene().creatures[0].parts[part]).size(), std::size_t(1));
    }
    // Ctrl-drag from the tip fixes the tip's own trajectory (continues it), one undo step.
    document->setTime(0.0);
    QTest::qWait(50);
    drag(viewport, viewport->jointScreenPosition(0, first + 20), QPointF(4, 4), 8, Qt::ControlModifier);
    document->setPlaying(false);
    QCOMPARE(jointMotions(document->scene().creatures[0].parts[part]).at(0)->edits.size(), std::size_t(1));
    QVERIFY(ownMotion(document->scene().creatures[0].parts[part])->edits.empty());  // the sway untouched
    document->undoStack()->undo();
    QVERIFY(jointMotions(document->scene().creatures[0].parts[part]).at(0)->edits.empty());
    // Clear Motion on the tip (the joint last drawn from) takes its own trajectory only.
    window.findChild<QAction*>("clearMotion")->trigger();
    QVERIFY(jointMotions(document->scene().creatures[0].parts[part]).empty());
    QVERIFY((ownMotion(document->scene().creatures[0].parts[part]) != nullptr));
    document->undoStack()->undo();
    QCOMPARE(jointMotions(document->scene().creatures[0].parts[part]).size(), std::size_t(1));
    // Pasted to its siblings, its joint's own trajectory comes along, in the same undo step.
    auto* paste = window.findChild<QAction*>("pasteToSiblings");
    QVERIFY(paste);
    paste->trigger();
    const int sibling = anemone.findPart("tentacle_4");
    QCOMPARE(jointMotions(document->scene().creatures[0].parts[sibling]).size(), std::size_t(1));
    QCOMPARE(jointMotions(document->scene().creatures[0].parts[sibling])[0]->from, 10);
    document->undoStack()->undo();
    QVERIFY(jointMotions(document->scene().creatures[0].parts[sibling]).empty());
    QVERIFY(!(ownMotion(document->scene().creatures[0].parts[sibling]) != nullptr));
    document->undoStack()->undo();
    QVERIFY(jointMotions(document->scene().creatures[0].parts[part]).empty());
    QVERIFY((ownMotion(document->scene().creatures[0].parts[part]) != nullptr));

    const int body = anemone.findPart("body");
    drag(viewport, viewport->jointScreenPosition(0, anemone.jointOffsets()[body]), QPointF(6, 1), 12);
    document->setPlaying(false);
    QVERIFY2((travelOf(document->scene().creatures[0].parts[body]) != nullptr),
             qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(!(ownMotion(document->scene().creatures[0].parts[body]) != nullptr));
  }

  // Fixing a stroke is a gesture: Ctrl-drag from the joint continues the motion, undoably.
  void ctrlDragContinuesAMotion() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    app::Document* document = window.document();
    const anim::Creature& anemone = document->scene().creatures.at(0);
    const int part = anemone.findPart("tentacle_5");
    const int joint = anemone.jointOffsets()[part] + 15;
    auto strokeFromJoint = [&](Qt::KeyboardModifiers modifiers, QPointF step) {
      drag(viewport, viewport->jointScreenPosition(0, joint), step, 8, modifiers);
      document->setPlaying(false);
    };
    strokeFromJoint({}, QPointF(8, 0));
    QVERIFY((ownMotion(document->scene().creatures[0].parts[part]) != nullptr));
    const std::size_t drawn = ownMotion(document->scene().creatures[0].parts[part])->trajectory.points.size();
    document->setTime(0.0);
    QTest::qWait(50);
    strokeFromJoint(Qt::ControlModifier, QPointF(0, -8));
    const auto& motion = *ownMotion(document->scene().creatures[0].parts[part]);
    QCOMPARE(motion.edits.size(), std::size_t(1));
    QCOMPARE(motion.edits[0].kind, anim::StrokeEdit::Kind::Continue);
    QVERIFY(motion.trajectory.points.size() > drawn);
    document->undoStack()->undo();
    QVERIFY(ownMotion(document->scene().creatures[0].parts[part])->edits.empty());
  }

  void pasteToSiblingsIsOneUndoStep() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    app::Document* document = window.document();
    const anim::Creature& anemone = document->scene().creatures.at(0);
    const int joint = anemone.jointOffsets()[3] + 15;
    drag(viewport, viewport->jointScreenPosition(0, joint), QPointF(8, -3), 10);
    QVERIFY((ownMotion(document->scene().creatures[0].parts[3]) != nullptr));
    auto* paste = window.findChild<QAction*>("pasteToSiblings");
    QVERIFY(paste);
    paste->trigger();
    for (std::size_t i = 1; i < anemone.parts.size(); ++i)
      QVERIFY((ownMotion(document->scene().creatures[0].parts[i]) != nullptr));
    QVERIFY(!(ownMotion(document->scene().creatures[0].parts[0]) != nullptr));
    document->undoStack()->undo();  // the whole paste at once
    QCOMPARE(int(std::count_if(anemone.parts.begin(), anemone.parts.end(),
                               [](const anim::Part& p) { return (ownMotion(p) != nullptr); })),
             1);
  }

  void loopBoxSetsTheSceneLoopUndoably() {
    app::MainWindow window;
    QVERIFY(shown(window));
    auto* loop = window.findChild<QDoubleSpinBox*>("loopLength");
    QVERIFY(loop);
    loop->setValue(4.0);
    emit loop->editingFinished();
    QCOMPARE(window.document()->scene().loopLength, 4.0);
    QCOMPARE(window.document()->timelineLength(), 4.0);
    window.document()->undoStack()->undo();
    QCOMPARE(window.document()->scene().loopLength, 0.0);
    QCOMPARE(loop->value(), 0.0);
  }

  // issue 15: a stroke is timed by its events' times, not by when the window handled them: ten
  // moves stamped 100 ms apart but delivered at once make a stroke of one second.
  void strokeTimingComesFromTheEventsTimes() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    const anim::Creature& anemone = window.document()->scene().creatures.at(0);
    const int part = anemone.findPart("tentacle_2");
    const QPointF grab = viewport->jointScreenPosition(0, anemone.jointOffsets()[part] + 15);
    QTest::mousePress(viewport, Qt::LeftButton, {}, grab.toPoint());
    for (int k = 1; k <= 10; ++k)
      QTest::mouseMove(viewport, (grab + QPointF(6.0 * k, -2.0 * k)).toPoint(), 100);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, (grab + QPointF(60.0, -20.0)).toPoint());
    const auto& motion = ownMotion(window.document()->scene().creatures[0].parts[part]);
    QVERIFY((motion != nullptr));
    QCOMPARE(motion->stroke.samples.front().t, 0.0);  // the press
    QVERIFY2(std::abs(motion->stroke.samples.back().t - 1.0) < 1e-9,
             qPrintable(QString::number(motion->stroke.samples.back().t)));
  }

  // issue 15: `polyp --benchmark-frames N` plays the scene in the normal window and reports the
  // frame rate at the swap and where each frame's time goes.
  void frameBenchmarkReportsTheRateAndEveryStage() {
    app::MainWindow window;
    QVERIFY(shown(window));
    anim::Scene scene = window.document()->scene();
    model::addDemoMotions(scene);
    window.document()->reset(std::move(scene), {});
    std::optional<app::FrameReport> report;
    auto* run = new app::FrameBenchmark(
        &window, 12, [&](const app::FrameReport& r) { report = r; }, 3);
    run->start();
    QTRY_VERIFY_WITH_TIMEOUT(report.has_value(), 60000);
    QCOMPARE(report->frames, 12);
    QVERIFY(report->fps > 0.0);
    QVERIFY(report->evaluate > 0.0 && report->skin > 0.0 && report->render > 0.0);
    // The stages fit in the frame, which lasts at least one tick of the window's 16 ms clock.
    QVERIFY(report->evaluate + report->skin + report->aids + report->render <= report->frame + 1e-6);
    QVERIFY(report->frame >= 10.0);
    QCOMPARE(report->parts, 9);
    const auto json = nlohmann::json::parse(report->json().toStdString());
    QCOMPARE(json["frames"].get<int>(), 12);
    for (const char* stage : {"frame", "evaluate", "skin", "aids", "render", "widgets"})
      QVERIFY2(json["median_ms"].contains(stage), stage);
    QVERIFY(!window.document()->playing());  // it stops where it was
  }

  // issue 15: frames in motion skip the multisampling that software GL spends most of its time
  // on; the still picture keeps it.
  void framesInMotionSkipMultisamplingTheStillPictureKeepsIt() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    window.document()->setPlaying(true);
    viewport->grabFramebuffer();
    QCOMPARE(viewport->multiSamples(), 0);
    window.document()->setPlaying(false);
    const QImage still = viewport->grabFramebuffer();
    QVERIFY(viewport->multiSamples() >= 4);  // 8 asked; Mesa's llvmpipe grants 4
    QVERIFY(differingFraction(still, QImage(still.size(), still.format())) > 0.05);
  }

  // issue 15: frames in motion draw the level of detail (made beside the window after a rebuild),
  // a fraction of the triangles that looks the same; the still picture draws every one.
  void framesInMotionDrawTheLevelOfDetailTheStillPictureEveryTriangle() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    const long all = static_cast<long>(window.document()->scene().creatures[0].skin.triangles.size());
    QTRY_VERIFY_WITH_TIMEOUT(viewport->levelOfDetailReady(), 30000);
    const QImage still = viewport->grabFramebuffer();
    QCOMPARE(viewport->trianglesDrawn(), all);
    window.document()->setPlaying(true);
    const QImage moving = viewport->grabFramebuffer();
    QVERIFY2(viewport->trianglesDrawn() < all / 2, qPrintable(QString::number(viewport->trianglesDrawn())));
    QVERIFY(viewport->trianglesDrawn() > all / 10);
    // The same picture but for the outlines' facets (and the multisampling).
    QVERIFY2(differingFraction(still, moving) < 0.05,
             qPrintable(QString::number(differingFraction(still, moving))));
    window.document()->setPlaying(false);
    viewport->grabFramebuffer();
    QCOMPARE(viewport->trianglesDrawn(), all);
  }

  void aCorruptProjectIsRefusedAndTheSceneKept() {
    app::MainWindow window;
    const QString path = QDir::temp().filePath("polyp_corrupt_test.polyp");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\"format\": \"polyp\", \"version\": 1, \"scene\": {\"loop");
    file.close();
    const std::size_t parts = window.document()->scene().creatures[0].parts.size();
    QVERIFY(!window.openProject(path, false));
    QCOMPARE(window.document()->scene().creatures[0].parts.size(), parts);
    QFile::remove(path);
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
