// Import and rig in the app (issue 6): off the GUI thread with a progress dialog; Cancel or a
// broken mesh leaves the scene exactly as it was.

#include <QProgressDialog>
#include <QSignalSpy>
#include <QStatusBar>
#include <QUndoStack>
#include <QtTest>

#include "gui_helpers.h"
#include "main_window.h"
#include "polyp/model/project_file.h"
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
};

QTEST_MAIN(RigJobTest)
#include "rig_job_test.moc"
