// Files from the app (issue 7): export through the plugins (glTF that re-imports, the current
// frame as a mesh), render the loop, the camera saved with the project, a glTF imported through
// the same job as meshes, and autosave with crash recovery.

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include "autosave.h"
#include "file_actions.h"
#include "gui_helpers.h"
#include "main_window.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/sync.h"
#include "polyp/model/io/gltf.h"
#include "polyp/model/io/mesh_io.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/scenes/coral.h"
#include "polyp/model/scenes/demo_motion.h"
#include "rig_job.h"
#include "viewport.h"

using namespace polyp;
using namespace gui_test;

class FileActionsTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

  /// The demo with motion, through the document (as if opened).
  static void animate(app::MainWindow& window) {
    anim::Scene scene = window.document()->scene();
    model::addDemoMotions(scene);
    window.document()->reset(std::move(scene), {});
  }

 private slots:
  void initTestCase() {
    useVtkSurfaceFormat();
    QVERIFY(dir_.isValid());
  }

  void exportGltfAndTheCurrentFrame() {
    app::MainWindow window;
    QVERIFY(shown(window));
    animate(window);
    window.document()->setTime(1.0);  // the body at the end of its swing
    const QString glb = dir_.filePath("demo.glb");
    QVERIFY(window.fileActions()->exportTo(glb, false));
    const anim::Scene back = model::importGltf(glb.toStdString());
    QCOMPARE(back.creatures.at(0).parts.size(), window.document()->scene().creatures[0].parts.size());
    QVERIFY(clipOf(back.creatures[0].parts[0]));
    // The current frame as OBJ: the skinned shape at t = 1 s, not the rest shape.
    const QString obj = dir_.filePath("frame.obj");
    QVERIFY(window.fileActions()->exportTo(obj, false));
    const auto soup = model::readMesh(obj.toStdString());
    const auto& rest = window.document()->scene().creatures[0].skin.restVertices;
    QCOMPARE(soup.points.size(), rest.size());
    double moved = 0.0;
    for (std::size_t v = 0; v < rest.size(); ++v)
      moved = std::max(moved, (soup.points[v] - rest[v].cast<double>()).norm());
    QVERIFY2(moved > 5.0, qPrintable(QString::number(moved)));
    // An extension no plugin takes: refused with the list, nothing written.
    QVERIFY(!window.fileActions()->exportTo(dir_.filePath("x.fbx"), false));
    QVERIFY(window.statusBar()->currentMessage().contains("no exporter for '.fbx'"));
    QVERIFY(!QFile::exists(dir_.filePath("x.fbx")));
  }

  void renderTheLoopToFrames() {
    app::MainWindow window;
    QVERIFY(shown(window));
    anim::Scene scene = window.document()->scene();
    model::addDemoMotions(scene);
    scene.loopLength = 0.2;  // six frames at 30 fps
    anim::refreshDerived(scene);
    window.document()->reset(std::move(scene), {});
    QVERIFY(window.fileActions()->renderTo(dir_.filePath("frames"), 160, 120, false));
    QCOMPARE(QDir(dir_.filePath("frames")).entryList({"*.png"}).size(), 6);
    QCOMPARE(QImage(dir_.filePath("frames/frame_0005.png")).size(), QSize(160, 120));
    // The window still draws afterwards.
    QTest::qWait(50);
    QVERIFY(differingFraction(window.viewport()->grabFramebuffer(),
                              QImage(window.viewport()->grabFramebuffer().size(), QImage::Format_RGB32)) >
            0.05);
  }

  void theCameraIsSavedWithTheProject() {
    const QString path = dir_.filePath("view.polyp");
    anim::ViewCamera saved;
    {
      app::MainWindow window;
      QVERIFY(shown(window));
      window.viewport()->frameAll({1.0, 0.2, 0.3});
      saved = window.viewport()->camera();
      window.document()->undoStack()->resetClean();
      QFile::remove(path);
      QSaveFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly));
      const std::string bytes = window.projectBytes();
      f.write(bytes.data(), static_cast<qint64>(bytes.size()));
      QVERIFY(f.commit());
      window.document()->undoStack()->setClean();
    }
    app::MainWindow window;
    QVERIFY(shown(window));
    QVERIFY(window.openProject(path, false));
    const anim::ViewCamera c = window.viewport()->camera();
    QVERIFY((c.position - saved.position).norm() < 1e-6);
    QVERIFY((c.focalPoint - saved.focalPoint).norm() < 1e-6);
  }

  // File → Import takes a skinned glTF through the same background job as meshes.
  void importAGltf() {
    anim::Scene coral;
    coral.creatures.push_back(model::buildCoral({.branches = 2, .polyps = 2}));
    model::addDemoMotions(coral);
    const QString glb = dir_.filePath("coral.glb");
    model::exportGltf(coral, glb.toStdString());
    app::MainWindow window;
    QVERIFY(shown(window));
    QSignalSpy done(window.rigJob(), &app::RigJob::succeeded);
    QVERIFY(window.importMesh(glb, false));
    QVERIFY(done.wait(30000));
    const auto& c = window.document()->scene().creatures.at(0);
    QCOMPARE(c.parts.size(), coral.creatures[0].parts.size());
    QVERIFY(clipOf(c.parts[0]));
  }

  // Unsaved changes are autosaved beside the file, never over it; a session that died leaves a
  // lock whose process is gone, and its autosave is offered back as unsaved work on that file.
  void autosaveAndRecovery() {
    const QString path = dir_.filePath("mine.polyp");
    QString autosavePath;
    std::string edited;
    {
      app::MainWindow window;
      QVERIFY(shown(window));
      QVERIFY(!window.autosave()->saveNow());  // nothing unsaved: nothing written
      model::saveProject(window.document()->scene(), path.toStdString());
      QVERIFY(window.openProject(path, false));
      const QByteArray original = [&] {
        QFile f(path);
        f.open(QIODevice::ReadOnly);
        return f.readAll();
      }();
      animate(window);
      window.document()->setPath(path);
      window.document()->undoStack()->resetClean();
      QVERIFY(window.autosave()->saveNow());
      autosavePath = window.autosave()->path();
      QCOMPARE(autosavePath, dir_.filePath(".mine.autosave.polyp"));
      QVERIFY(QFile::exists(autosavePath));
      QFile f(path);
      QVERIFY(f.open(QIODevice::ReadOnly));
      QCOMPARE(f.readAll(), original);  // the user's file is untouched
      edited = model::serializeProject(window.document()->scene());
      // While this process lives, its own lock is not a crash.
      QVERIFY(app::Autosave::recoverable().autosave.isEmpty());
      window.document()->undoStack()->setClean();  // close without asking
      // Simulate a crash: the lock stays, naming a process that is gone.
      QFile lock(app::Autosave::lockPath());
      QVERIFY(lock.open(QIODevice::ReadOnly));
      QJsonObject o = QJsonDocument::fromJson(lock.readAll()).object();
      lock.close();
      o["pid"] = 999999999;
      QVERIFY(lock.open(QIODevice::WriteOnly | QIODevice::Truncate));
      lock.write(QJsonDocument(o).toJson());
      lock.close();
      const auto r = app::Autosave::recoverable();
      QCOMPARE(r.autosave, autosavePath);
      QCOMPARE(r.file, path);
      // (the window closes here without finish(): as after a crash the autosave stays)
      QVERIFY(QFile::exists(autosavePath));
      QFile::copy(autosavePath, autosavePath + ".kept");
    }
    QFile::remove(autosavePath);
    QFile::rename(autosavePath + ".kept", autosavePath);
    app::MainWindow window;
    QVERIFY(shown(window));
    QVERIFY(window.recover(autosavePath, path));
    QCOMPARE(window.document()->path(), path);
    QVERIFY(!window.document()->undoStack()->isClean());  // to be saved
    anim::Scene got = window.document()->scene();
    QVERIFY(got.camera.has_value());  // the view came back too
    got.camera.reset();
    QCOMPARE(model::serializeProject(got), model::serializeProject(model::parseProject(edited)));
    QVERIFY((ownMotion(got.creatures[0].parts[0]) != nullptr));  // the unsaved motion is there
    QVERIFY(!QFile::exists(autosavePath));
  }
};

QTEST_MAIN(FileActionsTest)
#include "file_actions_test.moc"
