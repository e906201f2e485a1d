// Import and rig in the app (issue 6): off the GUI thread with a progress dialog; Cancel or a
// broken mesh leaves the scene exactly as it was.

#include <QAction>
#include <QDoubleSpinBox>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "gui_helpers.h"
#include "main_window.h"
#include "polyp/model/io/project_file.h"
#include "rig_job.h"
#include "viewport.h"

using namespace polyp;
using namespace gui_test;

namespace {
QString sample(const char* name) {
  return QString(POLYP_TEST_DATA) + "/meshes/" + name;
}
}  // namespace

class RigJobTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { useVtkSurfaceFormat(); }

  void importRigsTheCactusWithoutFreezing() {
    app::MainWindow window;
    QVERIFY(shown(window));
    const QImage before = window.viewport()->grabFramebuffer();
    QSignalSpy done(window.rigJob(), &app::RigJob::succeeded);
    QVERIFY(window.importMesh(sample("cactus.off"), false));
    QVERIFY(window.rigJob()->dialog() != nullptr);
    // The window keeps painting while the worker rigs: events are processed meanwhile.
    QVERIFY(done.wait(60000));
    const auto& c = window.document()->scene().creatures.at(0);
    QVERIFY(c.parts.size() >= 3);
    QCOMPARE(QString::fromStdString(c.parts[0].name), QString("body"));
    QVERIFY(window.statusBar()->currentMessage().startsWith("Rigged cactus.off"));
    QTest::qWait(100);
    const QImage after = window.viewport()->grabFramebuffer();
    saveArtifact(after, "rigged_cactus.png");
    QVERIFY(differingFraction(before, after) > 0.02);
    QVERIFY(window.rigJob()->dialog() == nullptr);
  }

  void cancelLeavesTheSceneUnchanged() {
    app::MainWindow window;
    QVERIFY(shown(window));
    const std::string before = model::serializeProject(window.document()->scene());
    QSignalSpy failed(window.rigJob(), &app::RigJob::failed);
    QVERIFY(window.importMesh(sample("elephant.off"), false));
    QVERIFY(!window.importMesh(sample("cactus.off"), false));  // one at a time
    window.rigJob()->dialog()->cancel();
    QVERIFY(failed.wait(60000));
    QCOMPARE(failed.first().at(1).toBool(), true);
    QCOMPARE(model::serializeProject(window.document()->scene()), before);
    QCOMPARE(window.statusBar()->currentMessage(), QString("Rigging cancelled: nothing changed"));
  }

  void aBrokenMeshIsRefusedWithTheReason() {
    app::MainWindow window;
    QVERIFY(shown(window));
    const std::string before = model::serializeProject(window.document()->scene());
    QSignalSpy failed(window.rigJob(), &app::RigJob::failed);
    QVERIFY(window.importMesh(sample("all_degen.off"), false));
    QVERIFY(failed.wait(60000));
    QCOMPARE(failed.first().at(1).toBool(), false);
    QVERIFY2(failed.first().at(0).toString().contains("every face is degenerate"),
             qPrintable(failed.first().at(0).toString()));
    QCOMPARE(model::serializeProject(window.document()->scene()), before);
  }

  // issue 28: a mesh of five separate bones comes in as five creatures, none dropped, and the
  // status says so.
  void everyPieceOfAMeshIsACreature() {
    app::MainWindow window;
    QVERIFY(shown(window));
    QSignalSpy done(window.rigJob(), &app::RigJob::succeeded);
    QVERIFY(window.importMesh(QString(POLYP_TEST_DATA) + "/../tests/fixtures/pieces/bones.obj", false));
    QVERIFY(done.wait(60000));
    const auto& creatures = window.document()->scene().creatures;
    QCOMPARE(creatures.size(), std::size_t(5));
    for (std::size_t k = 0; k < creatures.size(); ++k)
      QCOMPARE(QString::fromStdString(creatures[k].name), QString("bones_%1").arg(k + 1));
    QVERIFY(window.isWindowModified());
    QVERIFY2(window.statusBar()->currentMessage().startsWith(
                 "Rigged bones.obj: 5 creatures, one per separate piece"),
             qPrintable(window.statusBar()->currentMessage()));
  }

  // issue 28: a hostile COLLADA file (its positions claim two billion floats) is read in a child
  // process under the Preferences' memory limit: refused, naming the limit, the window standing
  // and the scene as it was.
  void aHostileFileIsRefusedAtTheImportLimit() {
    QFile fixture(QString(POLYP_TEST_DATA) + "/../tests/fixtures/rigs/creature.dae");
    QVERIFY(fixture.open(QIODevice::ReadOnly));
    QByteArray dae = fixture.readAll();
    dae.replace(R"(id="body-mesh-positions-array" count="900")",
                R"(id="body-mesh-positions-array" count="2000000900")");
    QTemporaryDir dir;
    QFile hostile(dir.filePath("hostile.dae"));
    QVERIFY(hostile.open(QIODevice::WriteOnly) && hostile.write(dae) == dae.size());
    hostile.close();
    QSettings().setValue("import/memoryGB", 1.0);
    app::MainWindow window;
    QVERIFY(shown(window));
    const std::string before = model::serializeProject(window.document()->scene());
    QSignalSpy failed(window.rigJob(), &app::RigJob::failed);
    QVERIFY(window.importMesh(hostile.fileName(), false));
    QVERIFY(failed.wait(60000));
    QSettings().remove("import/memoryGB");
    QCOMPARE(failed.first().at(1).toBool(), false);
    QVERIFY2(failed.first().at(0).toString().contains("needed more than the memory limit of 1 GB"),
             qPrintable(failed.first().at(0).toString()));
    QCOMPARE(model::serializeProject(window.document()->scene()), before);
  }

  // Model mode: paint a body and a tentacle starting on it, undo and redo the tentacle, rig.
  void paintTwoStrokesUndoAndRig() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    window.findChild<QAction*>("newEmptyScene")->trigger();
    QCOMPARE(viewport->tool(), app::Viewport::Tool::Paint);
    auto* width = window.findChild<QDoubleSpinBox*>("brushWidth");
    QVERIFY(width);
    width->setValue(24.0);
    QTest::qWait(50);
    const QSize size = viewport->size();
    const QPointF bottom(size.width() * 0.5, size.height() * 0.75);
    drag(viewport, bottom, QPointF(0.0, -size.height() * 0.35 / 12), 12);
    QCOMPARE(document->scene().painting.size(), std::size_t(1));
    const model::TriangleMesh body = document->paintedMesh();
    QVERIFY(model::topology(body).closedManifold());
    // The second stroke starts on the body's top: one piece.
    width->setValue(8.0);
    const QPointF top(size.width() * 0.5, size.height() * 0.42);
    drag(viewport, top, QPointF(size.width() * 0.2 / 10, -size.height() * 0.25 / 10), 10);
    QCOMPARE(document->scene().painting.size(), std::size_t(2));
    const auto t = model::topology(document->paintedMesh());
    QVERIFY(t.closedManifold());
    QCOMPARE(t.components, 1);
    QVERIFY(document->paintedMesh().triangles.size() > body.triangles.size());
    QTest::qWait(50);
    saveArtifact(viewport->grabFramebuffer(), "painted.png");
    document->undoStack()->undo();
    QVERIFY(document->paintedMesh() == body);
    document->undoStack()->redo();
    QCOMPARE(document->scene().painting.size(), std::size_t(2));
    // Rig it: the body and the tentacle become parts; the strokes stay with the scene.
    QSignalSpy done(window.rigJob(), &app::RigJob::succeeded);
    window.findChild<QAction*>("rigPainted")->trigger();
    QVERIFY(done.wait(60000));
    const auto& c = document->scene().creatures.at(0);
    QCOMPARE(c.parts.size(), std::size_t(2));
    QCOMPARE(c.parts[1].parent, 0);
    QCOMPARE(document->scene().painting.size(), std::size_t(2));
    QCOMPARE(viewport->tool(), app::Viewport::Tool::Draw);
    QTest::qWait(50);
    saveArtifact(viewport->grabFramebuffer(), "painted_rigged.png");
  }

  // An outline painted with the mouse: the disc inside the loop becomes one round closed part,
  // as wide as the loop; a loop that crosses itself is refused with the reason, nothing changed.
  void paintAnOutline() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    window.findChild<QAction*>("newEmptyScene")->trigger();
    window.findChild<QAction*>("paintOutline")->trigger();
    QVERIFY(viewport->paintOutline());
    QCOMPARE(viewport->tool(), app::Viewport::Tool::Paint);
    const QPointF centre(viewport->width() * 0.5, viewport->height() * 0.5);
    const double radius = viewport->height() * 0.2;
    const auto at = [&](double a) { return centre + radius * QPointF(std::cos(a), std::sin(a)); };
    QTest::mousePress(viewport, Qt::LeftButton, {}, at(0.0).toPoint());
    for (int k = 1; k < 36; ++k) {
      QTest::qWait(10);
      QTest::mouseMove(viewport, at(k * 2.0 * M_PI / 36).toPoint());
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, at(35 * 2.0 * M_PI / 36).toPoint());
    QCOMPARE(document->scene().painting.size(), std::size_t(1));
    const anim::PaintStroke& loop = document->scene().painting[0];
    QVERIFY(loop.outline);
    const model::TriangleMesh& mesh = document->paintedMesh();
    QVERIFY(model::topology(mesh).closedManifold());
    // The disc's width in the view plane matches the loop's (within 10%).
    double lo = 1e300, hi = -1e300, loopLo = 1e300, loopHi = -1e300;
    for (const auto& v : mesh.vertices) {
      const double x = (v.cast<double>() - loop.origin).dot(loop.right);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
    for (const auto& p : loop.points) {
      loopLo = std::min(loopLo, p.x());
      loopHi = std::max(loopHi, p.x());
    }
    QVERIFY2(std::abs((hi - lo) / (loopHi - loopLo) - 1.0) < 0.1,
             qPrintable(QString("%1 vs %2").arg(hi - lo).arg(loopHi - loopLo)));
    QTest::qWait(50);
    saveArtifact(viewport->grabFramebuffer(), "painted_outline.png");
    // A figure-eight crosses itself.
    const std::string before = model::serializeProject(document->scene());
    const auto eight = [&](double a) {
      return centre + radius * QPointF(std::sin(a), std::sin(a) * std::cos(a));
    };
    QTest::mousePress(viewport, Qt::LeftButton, {}, eight(0.1).toPoint());
    for (int k = 1; k < 36; ++k) {
      QTest::qWait(10);
      QTest::mouseMove(viewport, eight(0.1 + k * 2.0 * M_PI / 36).toPoint());
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, eight(0.1 + 35 * 2.0 * M_PI / 36).toPoint());
    QCOMPARE(model::serializeProject(document->scene()), before);
    QVERIFY2(window.statusBar()->currentMessage().contains("crosses itself"),
             qPrintable(window.statusBar()->currentMessage()));
    // … and in a message box that does not block the window.
    auto* box = window.findChild<QMessageBox*>("strokeWarning");
    QVERIFY(box && box->isVisible() && !box->isModal());
    QVERIFY(box->text().contains("crosses itself"));
  }

  // Corrections: split a tentacle at a clicked joint, merge it back; each one undo step that
  // restores the exact scene.
  void splitAndMergeAreUndoable() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    const auto& c = [&]() -> const anim::Creature& { return document->scene().creatures.at(0); };
    const int part = c().findPart("tentacle_2");
    const std::string before = model::serializeProject(document->scene());
    QTest::mouseClick(viewport, Qt::LeftButton, {},
                      viewport->jointScreenPosition(0, c().jointOffsets()[part] + 12).toPoint());
    QCOMPARE(viewport->picked().part, part);
    const int joint = viewport->picked().joint;
    window.findChild<QAction*>("splitPart")->trigger();
    QCOMPARE(c().parts.size(), std::size_t(10));
    QCOMPARE(c().parts[part].jointCount(), joint + 1);
    QCOMPARE(c().parts[part + 1].parent, part);
    const std::string split = model::serializeProject(document->scene());
    document->setSelection({0, {part + 1}, part + 1, -1});
    window.findChild<QAction*>("mergePart")->trigger();
    QCOMPARE(c().parts.size(), std::size_t(9));
    document->undoStack()->undo();
    QCOMPARE(model::serializeProject(document->scene()), split);
    document->undoStack()->undo();
    QCOMPARE(model::serializeProject(document->scene()), before);
    // Rigid and back, undoably.
    document->setSelection({0, {part}, part, -1});
    window.findChild<QAction*>("toggleRigid")->trigger();
    QVERIFY(c().parts[part].rigid);
    document->undoStack()->undo();
    QVERIFY(!c().parts[part].rigid);
    QCOMPARE(model::serializeProject(document->scene()), before);
    // Re-root at the tentacle, undoably; the root itself is refused with a message.
    document->setSelection({0, {part}, part, -1});
    window.findChild<QAction*>("rerootPart")->trigger();
    QCOMPARE(c().parts[0].name, std::string("tentacle_2"));
    QCOMPARE(c().parts[c().findPart("body")].parent, 0);
    document->undoStack()->undo();
    QCOMPARE(model::serializeProject(document->scene()), before);
    document->setSelection({0, {0}, 0, -1});
    window.findChild<QAction*>("rerootPart")->trigger();
    QVERIFY(window.statusBar()->currentMessage().startsWith("Root unchanged"));
    // The root cannot merge: a message, nothing changed.
    document->setSelection({0, {0}, 0, -1});
    window.findChild<QAction*>("mergePart")->trigger();
    QVERIFY(window.statusBar()->currentMessage().startsWith("Not merged"));
    QCOMPARE(model::serializeProject(document->scene()), before);
  }
};

QTEST_MAIN(RigJobTest)
#include "rig_job_test.moc"
