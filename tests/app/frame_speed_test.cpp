// The window as fast as the core (issue 15): what a frame does not redo, the level of detail for a
// creature seen small, and a stroke that never waits for the scene.
#include <QtTest>

#include "gui_helpers.h"
#include "main_window.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/demo_motion.h"
#include "viewport.h"

using namespace polyp;
using namespace gui_test;

namespace {
/// A mouse event stamped `ms` (the window system's time), delivered now.
void send(QWidget* widget, QEvent::Type type, QPointF at, Qt::MouseButtons buttons, quint64 ms) {
  QMouseEvent event(type, at, widget->mapToGlobal(at),
                    type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
  event.setTimestamp(ms);
  QApplication::sendEvent(widget, &event);
}
}  // namespace

class FrameSpeedTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { useVtkSurfaceFormat(); }

  // A new pose moves the vertices: the triangles went to the GL once (VTK 9.1 uploaded them again
  // with every pose, ~13 ms a frame for a thousand tentacles).
  void newPosesUploadTheVerticesNotTheTriangles() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    anim::Scene scene;
    scene.creatures.push_back(model::buildAnemone({}));
    model::addDemoMotions(scene);
    document->reset(std::move(scene), {});
    document->setPlaying(false);
    document->setTime(0.0);
    const QImage first = viewport->grabFramebuffer();
    const long uploads = viewport->triangleUploads();
    QVERIFY(uploads >= 1);
    for (int k = 1; k <= 10; ++k) {
      document->setTime(0.1 * k);
      viewport->grabFramebuffer();
    }
    QCOMPARE(viewport->triangleUploads(), uploads);
    QVERIFY(differingFraction(first, viewport->grabFramebuffer()) > 0.002);  // the tentacles moved
  }

  // In motion, a creature with more triangles than the pixels it covers (zoomed far out) draws the
  // distant level; close again, the level drawn in motion; still, every triangle.
  void aCreatureSeenSmallDrawsTheDistantLevelInMotion() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    QTRY_VERIFY_WITH_TIMEOUT(viewport->levelOfDetailReady(), 60000);
    window.document()->setPlaying(true);
    viewport->grabFramebuffer();
    const long near = viewport->trianglesDrawn();
    const anim::ViewCamera close = viewport->camera();
    anim::ViewCamera away = close;
    away.position = close.focalPoint + 15.0 * (close.position - close.focalPoint);
    viewport->setCamera(away);
    const QImage small = viewport->grabFramebuffer();
    const long far = viewport->trianglesDrawn();
    QVERIFY2(far < near / 2 && far > 0, qPrintable(QString("%1 of %2").arg(far).arg(near)));
    QVERIFY(differingFraction(small, QImage(small.size(), small.format())) > 0.001);  // still seen
    viewport->setCamera(close);
    viewport->grabFramebuffer();
    QCOMPARE(viewport->trianglesDrawn(), near);
    window.document()->setPlaying(false);
    viewport->grabFramebuffer();
    QCOMPARE(viewport->trianglesDrawn(),
             static_cast<long>(window.document()->scene().creatures[0].skin.triangles.size()));
  }

  // While a stroke is drawn, moves that come faster than the scene can be drawn move the stroke
  // over the last picture (the scene is drawn at most half the time), and none is lost.
  void theStrokeFollowsThePointerFasterThanTheScene() {
    app::MainWindow window;
    QVERIFY(shown(window));
    window.newDemo();
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    document->setPlaying(false);
    const anim::Creature& c = document->scene().creatures[0];
    const int part = c.findPart("tentacle_2");
    const QPointF grab = viewport->jointScreenPosition(0, c.jointOffsets()[part] + 15);
    const long scenes = viewport->sceneFrames(), overlays = viewport->overlayFrames();
    // Moves 10 ms apart by their stamps, each painted as soon as it comes (as fast as input comes
    // on a busy machine): faster than the scene can be drawn, so most paints move the stroke only.
    const quint64 pressed = 100000;
    send(viewport, QEvent::MouseButtonPress, grab, Qt::LeftButton, pressed);
    constexpr int kMoves = 40;
    for (int k = 1; k <= kMoves; ++k) {
      send(viewport, QEvent::MouseMove, grab + QPointF(2.0 * k, -1.0 * k), Qt::LeftButton, pressed + 10 * k);
      viewport->repaint();
    }
    // Mid-stroke the pointer's path is on screen, in the stroke's colour.
    const QImage shown = viewport->grab().toImage();
    const QPoint mid = (grab + QPointF(kMoves, -kMoves / 2.0)).toPoint();
    int strokePixels = 0;
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) {
        const QColor pixel = shown.pixelColor(mid + QPoint(dx, dy));
        strokePixels += pixel.green() > 200 && pixel.blue() > 200 && pixel.red() < 150;
      }
    QVERIFY2(strokePixels > 3, qPrintable(QString::number(strokePixels)));
    send(viewport, QEvent::MouseButtonRelease, grab + QPointF(2.0 * kMoves, -kMoves), Qt::NoButton,
         pressed + 10 * kMoves + 5);
    QTest::qWait(100);
    QVERIFY2(viewport->overlayFrames() > overlays,
             qPrintable(QString("%1 scene frames, %2 overlay frames")
                            .arg(viewport->sceneFrames() - scenes)
                            .arg(viewport->overlayFrames() - overlays)));
    QVERIFY(viewport->sceneFrames() > scenes);  // the scene played on meanwhile
    const auto& motion = ownMotion(document->scene().creatures[0].parts[static_cast<std::size_t>(part)]);
    QVERIFY((motion != nullptr));
    QVERIFY2(motion->stroke.samples.size() >= kMoves,
             qPrintable(QString::number(motion->stroke.samples.size())));
  }
};

QTEST_MAIN(FrameSpeedTest)
#include "frame_speed_test.moc"
