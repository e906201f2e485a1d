// Painting in the window (issue 17), through the real widgets: mirror painting gives a stroke its
// twin, the taper narrows it toward its end; Rig makes one part per stroke; painting more after animating, or
// removing a stroke, rigs again as one undo step and every remaining part keeps its motion.
#include <QAction>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSpinBox>
#include <QUndoStack>
#include <QtTest>

#include "gui_helpers.h"
#include "main_window.h"
#include "polyp/anim/motion/drawn.h"
#include "rig_job.h"
#include "viewport.h"

using namespace polyp;
using namespace gui_test;

namespace {

/// The same drawn stroke: every sample at the same time and place.
bool sameStroke(const anim::Stroke& a, const anim::Stroke& b) {
  if (a.samples.size() != b.samples.size()) return false;
  for (std::size_t k = 0; k < a.samples.size(); ++k)
    if (a.samples[k].t != b.samples[k].t || a.samples[k].p != b.samples[k].p) return false;
  return true;
}

}  // namespace

class PaintEditTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { useVtkSurfaceFormat(); }

  void mirrorRigAnimateThenAddAndRemoveStrokes() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    paintBody(window);
    auto* width = window.findChild<QDoubleSpinBox*>("brushWidth");
    const QSize size = viewport->size();
    // One arm painted with Mirror on: it and its twin across x = 0.
    window.findChild<QAction*>("paintMirror")->setChecked(true);
    width->setValue(7.0);
    auto* taper = window.findChild<QSpinBox*>("brushTaper");
    taper->setValue(40);  // the arm tapers to 40% of its width
    const QPointF top(size.width() * 0.5, size.height() * 0.45);
    drag(viewport, top, QPointF(size.width() * 0.22 / 10, -size.height() * 0.22 / 10), 10);
    window.findChild<QAction*>("paintMirror")->setChecked(false);
    taper->setValue(100);
    QCOMPARE(document->scene().painting.size(), std::size_t(3));
    const auto& painting = document->scene().painting;
    QVERIFY(painting[0].widths.empty());  // painted before the taper: the same width all along
    QCOMPARE(painting[1].widths.size(), painting[1].points.size());
    QVERIFY(std::abs(painting[1].widths.front() - 7.0) < 1e-9);
    QVERIFY(std::abs(painting[1].widths.back() - 0.4 * 7.0) < 1e-9);
    QCOMPARE(painting[2].widths, painting[1].widths);               // the twin tapers the same
    QVERIFY((painting[1].origin + painting[2].origin).x() < 1e-9);  // the twin's plane mirrored
    QVERIFY(std::abs(painting[1].right.x() + painting[2].right.x()) < 1e-9);

    QSignalSpy rigged(window.rigJob(), &app::RigJob::succeeded);
    window.findChild<QAction*>("rigPainted")->trigger();
    QVERIFY(rigged.wait(60000));
    const auto c = [&]() -> const anim::Creature& { return document->scene().creatures.at(0); };
    QCOMPARE(c().parts.size(), std::size_t(3));  // one part per stroke
    QCOMPARE(c().parts[1].parent, 0);
    QCOMPARE(c().parts[2].parent, 0);

    // Animate the arm from its tip, as a user does.
    const int tip = c().parts[1].jointCount() - 1;
    drag(viewport, viewport->jointScreenPosition(0, c().jointOffsets()[1] + tip), QPointF(6.0, 3.0), 12);
    QVERIFY2((ownMotion(c().parts[1]) != nullptr), "the drag drew no motion");
    document->setPlaying(false);
    const anim::Motion armMotion = *ownMotion(c().parts[1]);
    const std::vector<anim::Vec3> armJoints = c().parts[1].restJoints;
    const int steps = document->undoStack()->count();

    // Back to painting: a bud on the stem, after animating. It is rigged again, one undo step.
    window.findChild<QAction*>("paintTool")->trigger();
    width->setValue(5.0);
    QSignalSpy again(window.rigJob(), &app::RigJob::succeeded);
    drag(viewport, QPointF(size.width() * 0.5, size.height() * 0.62),
         QPointF(-size.width() * 0.015, -size.height() * 0.01), 10);
    QVERIFY(again.wait(60000));
    QTest::qWait(50);
    QCOMPARE(document->scene().painting.size(), std::size_t(4));
    QCOMPARE(c().parts.size(), std::size_t(4));
    QCOMPARE(document->undoStack()->count(), steps + 1);
    QVERIFY((ownMotion(c().parts[1]) != nullptr));
    QCOMPARE(c().parts[1].restJoints, armJoints);  // the arm's chain is as it was…
    QVERIFY(sameStroke(ownMotion(c().parts[1])->stroke, armMotion.stroke));  // … and so is its motion
    QCOMPARE(ownMotion(c().parts[1])->effector, armMotion.effector);

    // Undo: the bud and its part go, in one step; the arm keeps its motion.
    document->undoStack()->undo();
    QCOMPARE(document->scene().painting.size(), std::size_t(3));
    QCOMPARE(c().parts.size(), std::size_t(3));
    QVERIFY((ownMotion(c().parts[1]) != nullptr));

    // Remove the twin's stroke (select its part, Remove Stroke): rigged again, the arm animated still.
    document->setSelection({0, {2}, 2, -1});
    QSignalSpy removed(window.rigJob(), &app::RigJob::succeeded);
    window.findChild<QAction*>("removeStroke")->trigger();
    QVERIFY(removed.wait(60000));
    QTest::qWait(50);
    QCOMPARE(document->scene().painting.size(), std::size_t(2));
    QCOMPARE(c().parts.size(), std::size_t(2));
    QVERIFY((ownMotion(c().parts[1]) != nullptr));
    QVERIFY(sameStroke(ownMotion(c().parts[1])->stroke, armMotion.stroke));
  }
};

QTEST_MAIN(PaintEditTest)
#include "paint_edit_test.moc"
