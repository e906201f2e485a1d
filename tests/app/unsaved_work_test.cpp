// Work is never lost leaving a scene (issue 28): after painting and rigging — the step that used
// to leave the scene marked saved — every way out (New Demo, a demo scene, New Empty Scene, Open,
// Open Recent, Open Example, Import, a dropped file, closing the window) asks to save, and Cancel
// keeps the scene as it was; the autosave covers the rigged scene.

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include "autosave.h"
#include "gui_helpers.h"
#include "main_window.h"
#include "polyp/model/io/project_file.h"
#include "rig_job.h"
#include "viewport.h"

using namespace polyp;
using namespace gui_test;

namespace {

/// Runs `way` and answers the "Unsaved changes" question it should raise with Cancel: whether it
/// was asked.
bool asksAndCancels(const std::function<void()>& way) {
  return answeringBox(
      [&] {
        way();
        QTest::qWait(50);
      },
      [](QMessageBox& box) { return box.windowTitle() == "Unsaved changes"; },
      [](QMessageBox& box) { box.button(QMessageBox::Cancel)->click(); });
}

QAction* action(app::MainWindow& window, const char* name) {
  auto* a = window.findChild<QAction*>(name);
  if (!a) qFatal("no action %s", name);
  return a;
}

}  // namespace

class UnsavedWorkTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() { useVtkSurfaceFormat(); }

  void everyWayOutAsksAfterPaintingAndRigging() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    paintBody(window);  // New Empty Scene, a body
    const QSize size = window.viewport()->size();
    window.findChild<QDoubleSpinBox*>("brushWidth")->setValue(7.0);
    drag(window.viewport(), QPointF(size.width() * 0.5, size.height() * 0.45),
         QPointF(size.width() * 0.02, -size.height() * 0.02), 10);  // an arm from its top
    QCOMPARE(document->scene().painting.size(), std::size_t(2));
    QSignalSpy rigged(window.rigJob(), &app::RigJob::succeeded);
    action(window, "rigPainted")->trigger();
    QVERIFY(rigged.wait(60000));
    QCOMPARE(document->scene().creatures.at(0).parts.size(), std::size_t(2));
    // Rigged work is unsaved work: marked so, undoable back to the painting alone.
    QVERIFY(!document->undoStack()->isClean());
    QVERIFY(window.isWindowModified());
    const std::string work = model::serializeProject(document->scene());

    // A project to open, recent, and dropped; the recent list holding it.
    const QString other = dir_.filePath("other.polyp");
    anim::Scene scene = document->scene();
    scene.creatures.clear();
    model::saveProject(scene, other.toStdString());
    QSettings().setValue("files/recent", QStringList{other});
    auto* recent = window.findChild<QMenu*>("recentMenu");
    emit recent->aboutToShow();
    QAction* reopen = nullptr;
    for (QAction* a : recent->actions())
      if (a->text().contains("other.polyp")) reopen = a;
    QVERIFY(reopen);

    const std::vector<std::pair<const char*, std::function<void()>>> ways = {
        {"New Demo", [&] { action(window, "newDemo")->trigger(); }},
        {"a demo scene", [&] { action(window, "demo_coral")->trigger(); }},
        {"New Empty Scene", [&] { action(window, "newEmptyScene")->trigger(); }},
        {"Open Recent", [&] { reopen->trigger(); }},
        {"Open Example", [&] { action(window, "example_current")->trigger(); }},
        {"Import", [&] { action(window, "importMesh")->trigger(); }},
        {"a dropped file", [&] { window.openDropped(other); }},
        {"closing the window", [&] { window.close(); }},
    };
    for (const auto& [name, way] : ways) {
      QVERIFY2(asksAndCancels(way), name);
      QCOMPARE(model::serializeProject(document->scene()), work);
      QVERIFY2(window.isVisible(), name);
    }
    // The autosave holds the rigged creature, not only its painting.
    QVERIFY(window.autosave()->saveNow());
    const anim::Scene autosaved = model::loadProject(window.autosave()->path().toStdString());
    QCOMPARE(autosaved.creatures.at(0).parts.size(), std::size_t(2));
    // Undo takes the rig back, leaving the painting.
    document->undoStack()->undo();
    QVERIFY(document->scene().creatures.empty());
    QCOMPARE(document->scene().painting.size(), std::size_t(2));
    document->undoStack()->redo();
    QCOMPARE(model::serializeProject(document->scene()), work);
  }
};

QTEST_MAIN(UnsavedWorkTest)
#include "unsaved_work_test.moc"
