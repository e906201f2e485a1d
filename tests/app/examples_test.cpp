// The report's material in the window (issue 18): its prototype scenes from File → New Demo, its
// recorded logs opened (File → Open, or dropped) and replayed, and what cannot be replayed refused
// with the scene kept.

#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include "gui_helpers.h"
#include "main_window.h"
#include "polyp/anim/motion/drawn.h"
#include "timeline.h"
#include "viewport.h"

using namespace polyp;
using namespace gui_test;

class ExamplesTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  const QString logs_ = QString(POLYP_TEST_DATA) + "/prototype/logs/";

  static int animatedParts(const anim::Scene& scene) {
    int n = 0;
    for (const auto& p : scene.creatures.at(0).parts) n += ownMotion(p) ? 1 : 0;
    return n;
  }

 private slots:
  void initTestCase() {
    useVtkSurfaceFormat();
    QVERIFY(dir_.isValid());
  }

  void newDemoBuildsTheReportsScenes() {
    app::MainWindow window;
    QVERIFY(shown(window));
    auto* menu = window.findChild<QMenu*>("demoMenu");
    QVERIFY(menu);
    const std::vector<std::pair<QString, std::size_t>> demos{
        {"test1", 25}, {"test2", 34}, {"anemone-study", 64}, {"flower", 11}, {"pole", 26}, {"levels", 46}};
    for (const auto& [name, parts] : demos) {
      QAction* action = menu->findChild<QAction*>("demo_" + name);
      QVERIFY2(action, qPrintable(name));
      action->trigger();
      QCOMPARE(window.document()->scene().creatures.at(0).parts.size(), parts);
      QVERIFY(window.document()->path().isEmpty());  // a new scene, not a file
    }
    // The prototype's view: from 350 units along +z, the whole Levels scene on screen.
    const auto camera = window.viewport()->camera();
    QVERIFY((camera.position - anim::Vec3(0, 0, 350)).norm() < 1e-6);
  }

  // File → New Demo → Euglena (issue 19): the body drawn translucent shows the inner nucleus and
  // eyespot through it; made outer, they are hidden inside an opaque body.
  void theEuglenasInnerPartsShowThroughItsBody() {
    app::MainWindow window;
    QVERIFY(shown(window));
    auto* action = window.findChild<QMenu*>("demoMenu")->findChild<QAction*>("demo_euglena");
    QVERIFY(action);
    action->trigger();
    anim::Scene scene = window.document()->scene();
    QCOMPARE(scene.creatures.at(0).parts.size(), std::size_t{4});
    QCOMPARE(scene.loopLength, 4.0);
    QCOMPARE(scene.creatures[0].parts[2].kind, anim::PartKind::Inner);
    auto* jellyfish = window.findChild<QMenu*>("demoMenu")->findChild<QAction*>("demo_jellyfish");
    QVERIFY(jellyfish);
    jellyfish->trigger();
    QCOMPARE(window.document()->scene().creatures.at(0).parts.size(), std::size_t{9});
    // Its tentacles move by their waves alone: each has its row in the timeline.
    QCOMPARE(window.timeline()->rows().size(), std::size_t{9});
    action->trigger();
    const QImage translucent = window.viewport()->grabFramebuffer();
    saveArtifact(translucent, "euglena.png");
    for (auto& part : scene.creatures[0].parts) part.kind = anim::PartKind::Outer;
    window.document()->reset(std::move(scene), {});
    const QImage opaque = window.viewport()->grabFramebuffer();
    const double differing = differingFraction(translucent, opaque);
    QVERIFY2(differing > 0.005 && differing < 0.2, qPrintable(QString::number(differing)));
  }

  // File → Open Example: the report's figures, each with its picture, opened as new scenes.
  void openExampleListsTheFiguresWithPictures() {
    app::MainWindow window;
    QVERIFY(shown(window));
    auto* menu = window.findChild<QMenu*>("examplesMenu");
    QVERIFY(menu);
    QVERIFY2(!app::MainWindow::examplesFolder().isEmpty(), "the build made no examples");
    int shown = 0;
    for (const char* name :
         {"current", "parent_skinning", "flowers", "mass_spring", "jiggle", "euglena", "jellyfish", "curl"}) {
      QAction* a = menu->findChild<QAction*>(QString("example_") + name);
      QVERIFY2(a && a->isEnabled(), name);
      QVERIFY2(!a->icon().pixmap(64, 48).isNull(), name);  // the example's picture
      shown += a->text().contains("Figure") ? 1 : 0;
    }
    QCOMPARE(shown, 5);
    menu->findChild<QAction*>("example_flowers")->trigger();
    const anim::Scene& scene = window.document()->scene();
    QCOMPARE(scene.creatures.at(0).parts.size(), std::size_t{34});  // a bed, 3 stems, 30 petals
    QCOMPARE(scene.creatures[0].groups.size(), std::size_t{4});
    QCOMPARE(animatedParts(scene), 30);
    QVERIFY(window.document()->path().isEmpty());  // saving asks where: the example stays as built
  }

  /// Drops the log on the window and answers the question how it should play with `button`:
  /// whether it opened; `asked` says whether the question came.
  static bool dropLogAnswering(app::MainWindow& window, const QString& path, const char* button,
                               bool& asked) {
    bool opened = false;
    asked = gui_test::answeringBox([&] { opened = window.openDropped(path); },
                                   [](QMessageBox& box) { return box.objectName() == "replayRules"; },
                                   [&](QMessageBox& box) { box.findChild<QPushButton*>(button)->click(); });
    return opened;
  }

  // Issue 29: opening a log asks whether to play it as the prototype played it (the default) or
  // by Polyp's rules; either plays.
  void aRecordedLogOpensReplayedAsAsked() {
    for (const char* button : {"replayAsPrototype", "replayByPolyp"}) {
      const bool polyp = std::string(button) == "replayByPolyp";
      app::MainWindow window;
      QVERIFY(shown(window));
      bool asked = false;
      QVERIFY(dropLogAnswering(window, logs_ + "ParentVS_Test2.json", button, asked));
      QVERIFY(asked);
      const anim::Scene& scene = window.document()->scene();
      QCOMPARE(scene.creatures.at(0).parts.size(), std::size_t{34});
      QCOMPARE(animatedParts(scene), 34);  // the tentacle's motion pasted onto all, then the body's
      // By Polyp's rules the cycles fit one loop; as the prototype, each keeps its own timeline.
      QCOMPARE(scene.loopLength > 0.0, polyp);
      QCOMPARE(scene.creatures[0].parts[1].secondary.model == anim::SecondaryModel::Prototype, !polyp);
      QVERIFY(window.document()->path().isEmpty());
      const QString message = window.statusBar()->currentMessage();
      QVERIFY2(
          message.startsWith("Replayed ParentVS_Test2 on Test2: 2 strokes, 1 pastes, 0 deletes; 34 parts "
                             "animated, ") &&
              message.contains(polyp ? "by Polyp's rules" : "as the prototype played it"),
          qPrintable(message));
      // It plays: the body's tip sweeps over its cycle.
      const double length = window.document()->timelineLength();
      double sweep = 0.0;
      window.document()->setTime(0.0);
      const anim::Vec3 start = window.viewport()->pose().creatures[0].positions[20];
      for (int k = 1; k < 8; ++k) {
        window.document()->setTime(length * k / 8);
        sweep = std::max(sweep, (window.viewport()->pose().creatures[0].positions[20] - start).norm());
      }
      QVERIFY2(sweep > 20.0, qPrintable(QString::number(sweep)));
    }
    // Cancelled, the scene stays.
    app::MainWindow window;
    QVERIFY(shown(window));
    const std::size_t before = window.document()->scene().creatures.at(0).parts.size();
    bool asked = false;
    QVERIFY(!dropLogAnswering(window, logs_ + "ParentVS_Test2.json", "replayCancel", asked));
    QVERIFY(asked);
    QCOMPARE(window.document()->scene().creatures.at(0).parts.size(), before);
  }

  void aLogOfAMissingObjectIsRefusedAndTheSceneKept() {
    app::MainWindow window;
    QVERIFY(shown(window));
    QVERIFY(window.openStrokeLog(logs_ + "Bend_Levels.json", false));
    const std::size_t before = window.document()->scene().creatures[0].parts.size();
    QFile in(logs_ + "Cycle_Pole.json");
    QVERIFY(in.open(QIODevice::ReadOnly));
    QByteArray bytes = in.readAll();
    bytes.replace("\"objectIndex\": 3", "\"objectIndex\": 26");
    const QString bad = dir_.filePath("bad_Pole.json");
    QFile out(bad);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(bytes);
    out.close();
    QVERIFY(!window.openStrokeLog(bad, false));
    QCOMPARE(window.document()->scene().creatures[0].parts.size(), before);  // Levels, still
    QVERIFY2(window.statusBar()->currentMessage().contains("no object 26 in scene pole (objects 0..25)"),
             qPrintable(window.statusBar()->currentMessage()));
  }
};

QTEST_MAIN(ExamplesTest)
#include "examples_test.moc"
