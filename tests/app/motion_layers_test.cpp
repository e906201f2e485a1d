// Every kind of motion through the window's tools (issue 27): random orientation and timing, paste
// to siblings, Clear Motion, the plugin tool, the timeline and the rig edits change waving,
// stretching, clip-driven and per-joint parts as they change drawn ones — each one undo step that
// gives the exact scene back.

#include <QAction>
#include <QStatusBar>
#include <QUndoStack>
#include <QtTest>

#include "gui_helpers.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/motion/clip.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/motion/from_stroke.h"
#include "polyp/anim/motion/joint.h"
#include "polyp/anim/motion/wave.h"
#include "polyp/anim/sync.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/scenes/anemone.h"
#include "timeline.h"

using namespace polyp;
using namespace gui_test;
using anim::Vec3;

namespace {

anim::Stroke strokeOf(double seconds, const std::function<Vec3(double)>& at) {
  anim::Stroke s;
  for (int k = 0; k <= 40; ++k) s.samples.push_back({seconds * k / 40.0, at(k / 40.0)});
  return s;
}

std::shared_ptr<anim::Keyframes> clip(int joints) {
  auto k = std::make_shared<anim::Keyframes>();
  k->joints = joints;
  for (int i = 0; i <= 16; ++i) {
    k->times.push_back(0.1 * i);
    k->shifts.push_back(Vec3::Zero());
    for (int j = 0; j < joints; ++j)
      k->rotations.emplace_back(
          Eigen::AngleAxisd(0.4 * std::sin(2 * M_PI * i / 16.0) * (j + 1) / joints, Vec3::UnitZ()));
  }
  return k;
}

/// The demo anemone (four tentacles) whose tentacle_0 moves by one kind.
anim::Scene sceneWith(const std::string& kind) {
  anim::Scene scene;
  scene.creatures.push_back(model::buildAnemone({.tentacles = 4}));
  anim::Part& p = scene.creatures[0].parts[1];
  if (kind == "wave") {
    p.layers.set(anim::waveLayer({.amplitude = 0.4, .wavelength = 0.7, .period = 1.1, .decay = 0.6}));
  } else if (kind == "clip") {
    p.layers.set(anim::clipLayer(clip(p.jointCount())));
  } else if (kind == "stretch") {
    anim::Motion m = anim::makeMotion(
        p, 20, strokeOf(0.8, [](double f) { return Vec3(0.5 * f, 30 - 9 * f, 0); }), {}, 0.0);
    m.deform = anim::Deform::Stretch;
    anim::setOwnMotion(p, std::move(m));
  } else if (kind == "per-joint") {
    anim::setJointMotion(p, anim::makeJointMotion(p, 10, 20,
                                                  strokeOf(1.0,
                                                           [](double f) {
                                                             return Vec3(4 * std::sin(2 * M_PI * f), 30,
                                                                         4 * (1 - std::cos(2 * M_PI * f)));
                                                           }),
                                                  {}, 0.0));
  }
  anim::refreshDerived(scene);
  return scene;
}

const char* const kKinds[] = {"wave", "clip", "stretch", "per-joint"};

std::string saved(const app::Document* document) {
  return model::serializeProject(document->scene());
}

QAction* action(app::MainWindow& window, const char* name) {
  auto* a = window.findChild<QAction*>(name);
  if (!a) qFatal("no action %s", name);
  return a;
}

/// tentacle_0's joints (world) at t.
std::vector<Vec3> jointsOf(const app::Document* document, int part, double t) {
  const anim::ScenePose pose = anim::evaluate(document->scene(), t);
  const auto& c = document->scene().creatures[0];
  const int first = c.jointOffsets()[static_cast<std::size_t>(part)];
  return {pose.creatures[0].positions.begin() + first,
          pose.creatures[0].positions.begin() + first + c.parts[static_cast<std::size_t>(part)].jointCount()};
}

double apart(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, (a[k] - b[k]).norm());
  return d;
}

}  // namespace

class MotionLayersTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    useVtkSurfaceFormat();
    qputenv("POLYP_PLUGIN_PATH", POLYP_EXAMPLE_PLUGINS);
  }

  // Animate → Orientation → Random and Timing → Random turn and shift a waving, clip-driven,
  // stretching or per-joint part (before, "None of the selected parts has a motion"); one undo
  // step each gives the exact scene back.
  void orientationAndTimingTakeEveryKind() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    for (const char* kind : kKinds) {
      document->reset(sceneWith(kind), {});
      document->setSelection({0, {1}, 1, -1});
      const std::string before = saved(document);
      const std::vector<Vec3> posed = jointsOf(document, 1, 0.4);
      action(window, "orientRandom")->trigger();
      QVERIFY2(saved(document) != before, kind);
      const double turned = document->scene().creatures[0].parts[1].layers.lead()->turn().angle;
      QVERIFY2(std::abs(turned) > 1e-3, kind);
      if (std::string(kind) != "stretch")  // a stretch along the rest axis looks the same turned
        QVERIFY2(apart(jointsOf(document, 1, 0.4), posed) > 0.5, kind);
      document->undoStack()->undo();
      QCOMPARE(saved(document), before);
      action(window, "timingRandom")->trigger();
      const double shifted = document->scene().creatures[0].parts[1].layers.lead()->start();
      QVERIFY2(std::abs(shifted - sceneWith(kind).creatures[0].parts[1].layers.lead()->start()) > 1e-3, kind);
      QVERIFY2(apart(jointsOf(document, 1, 0.4), posed) > 0.05, kind);
      document->undoStack()->undo();
      QCOMPARE(saved(document), before);
    }
  }

  // Edit → Paste Motion to Siblings carries every kind as itself (a stretch as a stretch, a wave
  // as a wave): each sibling moves as tentacle_0 does; undo takes it back.
  void pasteToSiblingsCarriesEveryKind() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    for (const char* kind : kKinds) {
      document->reset(sceneWith(kind), {});
      document->setSelection({0, {1}, 1, -1});
      const std::string before = saved(document);
      action(window, "pasteToSiblings")->trigger();
      const auto& c = document->scene().creatures[0];
      const std::string lead = c.parts[1].layers.lead()->info().kind;
      for (int i = 2; i <= 4; ++i) {
        QVERIFY2(c.parts[static_cast<std::size_t>(i)].animated(), kind);
        QCOMPARE(c.parts[static_cast<std::size_t>(i)].layers.lead()->info().kind, lead);
      }
      document->undoStack()->undo();
      QCOMPARE(saved(document), before);
    }
  }

  // Edit → Clear Motion of Picked Part stops a waving or clip-driven part too; undo brings it back.
  void clearMotionTakesEveryKind() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    for (const char* kind : kKinds) {
      document->reset(sceneWith(kind), {});
      const std::string before = saved(document);
      const auto& c = document->scene().creatures[0];
      QTest::mouseClick(viewport, Qt::LeftButton, {},
                        viewport->jointScreenPosition(0, c.jointOffsets()[1] + 5).toPoint());
      QCOMPARE(viewport->picked().part, 1);
      action(window, "clearMotion")->trigger();
      QVERIFY2(!document->scene().creatures[0].parts[1].animated(), kind);
      document->undoStack()->undo();
      QCOMPARE(saved(document), before);
    }
  }

  // A plugin's group tool (the stagger example) shifts waving parts too: MotionChanges carries
  // layers.
  void aPluginToolShiftsWaves() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    anim::Scene scene = sceneWith("wave");
    for (int i = 2; i <= 4; ++i)
      scene.creatures[0].parts[static_cast<std::size_t>(i)].layers = scene.creatures[0].parts[1].layers;
    anim::refreshDerived(scene);
    document->reset(scene, {});
    document->setSelection({0, {1, 2, 3}, 1, -1});
    action(window, "plugin:Stagger")->trigger();
    for (int i = 1; i <= 3; ++i)
      QVERIFY(
          std::abs(document->scene().creatures[0].parts[static_cast<std::size_t>(i)].layers.lead()->start() -
                   0.1 * (i - 1)) < 1e-12);
  }

  // The timeline draws an imported clip's cycles as they play, retimed by the scene loop (before,
  // its length as imported).
  void theTimelineDrawsAClipAsItPlays() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    anim::Scene scene = sceneWith("clip");
    scene.loopLength = 5.0;  // the 1.6 s clip plays 3 times: 1.667 s a cycle
    anim::refreshDerived(scene);
    document->reset(scene, {});
    const auto* timeline = window.findChild<app::Timeline*>("timeline");
    QVERIFY(timeline);
    QCOMPARE(timeline->rows().size(), std::size_t(1));
    QVERIFY(std::abs(timeline->rows()[0].cycle - 5.0 / 3.0) < 1e-9);
  }

  // Rig → Split, Merge and Make Root carry every kind onto the new chains: the result plays, and
  // what cannot follow is said in the status bar; undo gives the exact scene back.
  void rigEditsCarryEveryKind() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    for (const char* kind : kKinds) {
      document->reset(sceneWith(kind), {});
      const std::string before = saved(document);
      const auto& c = [&]() -> const anim::Creature& { return document->scene().creatures.at(0); };
      QTest::mouseClick(viewport, Qt::LeftButton, {},
                        viewport->jointScreenPosition(0, c().jointOffsets()[1] + 12).toPoint());
      QCOMPARE(viewport->picked().part, 1);
      action(window, "splitPart")->trigger();
      QCOMPARE(c().parts.size(), std::size_t(6));
      QVERIFY2(c().parts[1].animated(), kind);  // the head keeps what moved it
      QVERIFY2(std::string(c().parts[1].layers.lead()->info().kind) ==
                   sceneWith(kind).creatures[0].parts[1].layers.lead()->info().kind,
               kind);
      try {
        c().validate();
      } catch (const anim::Error& e) {
        QFAIL(e.what());
      }
      document->setSelection({0, {2}, 2, -1});
      action(window, "mergePart")->trigger();
      QCOMPARE(c().parts.size(), std::size_t(5));
      QVERIFY2(c().parts[1].animated(), kind);
      document->setSelection({0, {1}, 1, -1});
      action(window, "rerootPart")->trigger();
      QCOMPARE(c().parts[0].name, std::string("tentacle_0"));
      QVERIFY2(c().parts[0].animated(), kind);  // whole, it keeps its layers
      const anim::ScenePose pose = anim::evaluate(document->scene(), 0.5);
      for (const auto& q : pose.creatures[0].positions) QVERIFY(q.allFinite());
      document->undoStack()->undo();
      document->undoStack()->undo();
      document->undoStack()->undo();
      QCOMPARE(saved(document), before);
    }
  }
};

QTEST_MAIN(MotionLayersTest)
#include "motion_layers_test.moc"
