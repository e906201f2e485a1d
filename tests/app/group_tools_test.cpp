// The group tools through the real widgets (issue 5): click, shift/ctrl-click and lasso
// selection, named groups and groups of groups in the Groups dock, orientation toward a handle
// dragged live, timing along a drawn stroke — each one undo step that restores the exact scene.

#include <QAction>
#include <QPushButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include "commands.h"
#include "group_tools.h"
#include "groups_panel.h"
#include "gui_helpers.h"
#include "polyp/anim/group.h"
#include "polyp/anim/groups.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/scenes/coral.h"
#include "selection.h"

using namespace polyp;
using namespace gui_test;

namespace {

/// A sideways sweep drawn on the demo anemone's tentacle_0, pasted to all its siblings.
void animateTentacles(app::MainWindow& window) {
  app::Document* document = window.document();
  const anim::Creature& c = document->scene().creatures[0];
  const int t0 = c.findPart("tentacle_0");
  anim::Stroke s;
  for (int k = 0; k <= 30; ++k)
    s.samples.push_back({k * 0.02, anim::Vec3(0.4 * k, 22.0 - 0.05 * k, 0.1 * k)});
  document->undoStack()->push(
      app::ownMotionCommand(document, 0, t0, anim::makeMotion(c.parts[t0], 15, s, {}, 0.0)));
  document->setSelection({0, {t0}, t0, -1});
  window.findChild<QAction*>("pasteToSiblings")->trigger();
}

std::string saved(const app::Document* document) {
  return model::serializeProject(document->scene());
}

QAction* action(app::MainWindow& window, const char* name) {
  auto* a = window.findChild<QAction*>(name);
  if (!a) qFatal("no action %s", name);
  return a;
}

}  // namespace

class GroupToolsTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    useVtkSurfaceFormat();
    // Before the first window loads the plugins: the example plugins' folder.
    qputenv("POLYP_PLUGIN_PATH", POLYP_EXAMPLE_PLUGINS);
  }

  // A group tool from a plugin (plugins/examples/stagger_tool) appears in Animate → Plugin Tools
  // and acts on the selection as one undo step.
  void aPluginGroupToolActsOnTheSelection() {
    app::MainWindow window;
    QVERIFY(shown(window));
    animateTentacles(window);
    app::Document* document = window.document();
    const anim::Creature& c = document->scene().creatures[0];
    const std::vector<int> parts{c.findPart("tentacle_0"), c.findPart("tentacle_1"),
                                 c.findPart("tentacle_2")};
    document->setSelection({0, parts, parts[0], -1});
    const std::string before = saved(document);
    action(window, "plugin:Stagger")->trigger();
    for (std::size_t i = 0; i < parts.size(); ++i) {
      QVERIFY(std::abs(ownMotion(document->scene().creatures[0].parts[parts[i]])->startTime - 0.1 * i) <
              1e-12);
    }
    document->undoStack()->undo();
    QCOMPARE(saved(document), before);
  }

  // The lasso rule, against closed forms: a segment half inside a square counts half.
  void lassoFractionIsTheLengthInside() {
    const QPolygonF square(QList<QPointF>{{0, 0}, {10, 0}, {10, 10}, {0, 10}});
    QCOMPARE(app::fractionInside({{5, 5}, {15, 5}}, square), 0.5);
    QCOMPARE(app::fractionInside({{1, 1}, {9, 9}}, square), 1.0);
    QCOMPARE(app::fractionInside({{20, 20}, {30, 20}}, square), 0.0);
    // Two bones, 8 inside and 24 outside: a quarter.
    QCOMPARE(app::fractionInside({{2, 5}, {10, 5}, {34, 5}}, square), 0.25);
    QVERIFY(app::fractionInside({{2, 5}, {10, 5}, {34, 5}}, square) < app::kLassoFraction);
  }

  void clickShiftClickAndCtrlClickSelect() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    app::Document* document = window.document();
    const anim::Creature& c = document->scene().creatures[0];
    const auto offsets = c.jointOffsets();
    auto jointOf = [&](const char* name) {
      return viewport->jointScreenPosition(0, offsets[c.findPart(name)] + 18).toPoint();
    };
    const int t1 = c.findPart("tentacle_1"), t4 = c.findPart("tentacle_4");
    const QImage before = viewport->grabFramebuffer();
    QTest::mouseClick(viewport, Qt::LeftButton, {}, jointOf("tentacle_1"));
    QCOMPARE(document->selection().parts, std::vector<int>{t1});
    QCOMPARE(document->selection().active, t1);
    QTest::mouseClick(viewport, Qt::LeftButton, Qt::ShiftModifier, jointOf("tentacle_4"));
    QCOMPARE(document->selection().parts, (std::vector<int>{t1, t4}));
    QCOMPARE(document->selection().active, t4);
    QTest::qWait(50);
    // The selection shows: the selected parts are tinted.
    const QImage selected = viewport->grabFramebuffer();
    saveArtifact(selected, "selection.png");
    QVERIFY(differingFraction(before, selected) > 0.002);
    QTest::mouseClick(viewport, Qt::LeftButton, Qt::ControlModifier, jointOf("tentacle_1"));
    QCOMPARE(document->selection().parts, std::vector<int>{t4});
    // Clicking never draws: the scene is untouched.
    QCOMPARE(document->undoStack()->count(), 0);
    // A click on empty space clears the selection.
    QTest::mouseClick(viewport, Qt::LeftButton, {}, QPoint(5, 5));
    QVERIFY(document->selection().parts.empty());
    // Select → Siblings of Active Part, Similar.
    QTest::mouseClick(viewport, Qt::LeftButton, {}, jointOf("tentacle_1"));
    action(window, "selectSiblings")->trigger();
    QCOMPARE(document->selection().parts.size(), std::size_t(8));
    action(window, "selectAll")->trigger();
    QCOMPARE(document->selection().parts.size(), std::size_t(9));
  }

  void lassoSelectsPartsMostlyInside() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Viewport* viewport = window.viewport();
    app::Document* document = window.document();
    const anim::Creature& c = document->scene().creatures[0];
    const QSize size = viewport->size();
    // Ctrl-drag on empty space, a loop around the whole view: every part.
    const std::vector<QPointF> corners = {
        {3, 3}, {size.width() - 3.0, 3}, {size.width() - 3.0, size.height() - 3.0}, {3, size.height() - 3.0}};
    QTest::mousePress(viewport, Qt::LeftButton, Qt::ControlModifier, corners[0].toPoint());
    for (int k = 1; k <= 4; ++k) {
      QTest::qWait(10);
      QTest::mouseMove(viewport, corners[k % 4].toPoint());
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::ControlModifier, corners[0].toPoint());
    QCOMPARE(document->selection().parts.size(), c.parts.size());
    QCOMPARE(document->undoStack()->count(), 0);

    // The left half of the view: parts mostly left of the middle are in, those mostly right out.
    const double middle = size.width() / 2.0;
    viewport->lasso({{0, 0}, {middle, 0}, {middle, double(size.height())}, {0, double(size.height())}},
                    false);
    const auto offsets = c.jointOffsets();
    int checked = 0;
    for (int i = 0; i < static_cast<int>(c.parts.size()); ++i) {
      int left = 0;
      for (int j = 0; j < c.parts[i].jointCount(); ++j)
        left += viewport->jointScreenPosition(0, offsets[i] + j).x() < middle;
      const double share = static_cast<double>(left) / c.parts[i].jointCount();
      if (share > 0.8) {
        QVERIFY2(document->selection().contains(i), c.parts[i].name.c_str());
        ++checked;
      }
      if (share < 0.2) {
        QVERIFY2(!document->selection().contains(i), c.parts[i].name.c_str());
        ++checked;
      }
    }
    QVERIFY(checked >= 4);
    QVERIFY(document->selection().parts.size() < c.parts.size());
  }

  // Groups of groups in the app: a flower per branch, then the flowers; random timing on the
  // group of groups gives each flower one offset.
  void petalsOfOneFlowerShareTimingFlowersDiffer() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    anim::Scene scene;
    scene.creatures.push_back(model::buildCoral({.branches = 3, .polyps = 3}));
    document->reset(std::move(scene), {});
    const anim::Creature& c = document->scene().creatures[0];
    const int first = c.findPart("polyp_0_0");
    anim::Stroke s;
    for (int k = 0; k <= 25; ++k)
      s.samples.push_back({k * 0.02, anim::Vec3(4.0 * std::sin(0.06 * k), 6.0, 0.0)});
    document->undoStack()->push(
        app::ownMotionCommand(document, 0, first, anim::makeMotion(c.parts[first], 5, s, {}, 0.0)));
    document->setSelection({0, {first}, first, -1});
    action(window, "pasteToSimilar")->trigger();
    app::GroupsPanel* panel = window.groups();
    for (int b = 0; b < 3; ++b) {
      app::Selection petals{0, {}, -1, -1};
      for (int p = 0; p < 3; ++p)
        petals.parts.push_back(c.findPart("polyp_" + std::to_string(b) + "_" + std::to_string(p)));
      document->setSelection(petals);
      action(window, "groupSelection")->trigger();  // Ctrl+G
    }
    QCOMPARE(c.groups.size(), std::size_t(3));
    // Pick the three flowers in the tree, press Group: a group of groups.
    QTreeWidget* tree = panel->tree();
    QCOMPARE(tree->topLevelItemCount(), 3);
    tree->clearSelection();
    for (int k = 0; k < 3; ++k) tree->topLevelItem(k)->setSelected(true);
    panel->findChild<QPushButton*>("groupButton")->click();
    QCOMPARE(c.groups.size(), std::size_t(4));
    QCOMPARE(tree->topLevelItemCount(), 1);  // the flowers now sit under the new group
    QCOMPARE(tree->topLevelItem(0)->childCount(), 3);
    // Rename it in place.
    tree->topLevelItem(0)->setText(0, "flowers");
    QCOMPARE(c.groups[3].name, std::string("flowers"));
    const std::string beforeTiming = saved(document);

    panel->pickGroup(c.findGroup("flowers"));
    QCOMPARE(document->selection().group, c.findGroup("flowers"));
    QCOMPARE(document->selection().parts.size(), std::size_t(9));
    action(window, "timingRandom")->trigger();
    std::vector<double> flowerStart;
    for (int b = 0; b < 3; ++b) {
      const auto petals = anim::groupMembers(c, b);
      const double start = ownMotion(c.parts[petals[0]])->startTime;
      for (const int p : petals) QCOMPARE(ownMotion(c.parts[p])->startTime, start);
      for (const double other : flowerStart) QVERIFY(std::abs(other - start) > 1e-3);
      flowerStart.push_back(start);
    }
    document->undoStack()->undo();  // one step, the exact scene back
    QCOMPARE(saved(document), beforeTiming);
    document->undoStack()->undo();  // the rename
    QCOMPARE(c.groups[3].name, std::string("group_3"));
  }

  // Orientation toward a target: the handle appears, a mouse drag moves it and the motions follow
  // live; the drag is one undo step.
  void targetHandleDragUpdatesMotionsLive() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    animateTentacles(window);
    action(window, "selectSiblings")->trigger();
    const std::string beforeTool = saved(document);
    action(window, "orientTarget")->trigger();
    QVERIFY(document->targetHandle().has_value());
    const anim::Creature& c = document->scene().creatures[0];
    const int t3 = c.findPart("tentacle_3");
    auto expected = [&](int part) {
      return anim::orientationToward(c, part, document->targetHandle()->position);
    };
    QVERIFY(std::abs(ownMotion(c.parts[t3])->orientation - expected(t3)) < 1e-12);
    const std::string beforeDrag = saved(document);
    const int steps = document->undoStack()->count();

    const QPointF from = viewport->screenPosition(document->targetHandle()->position);
    QTest::mousePress(viewport, Qt::LeftButton, {}, from.toPoint());
    double previous = ownMotion(c.parts[t3])->orientation;
    int changed = 0;
    for (int k = 1; k <= 6; ++k) {
      QTest::qWait(20);
      QTest::mouseMove(viewport, (from + QPointF(-25.0 * k, 6.0 * k)).toPoint());
      // Live: every move re-aims the motions at the handle.
      QVERIFY(std::abs(ownMotion(c.parts[t3])->orientation - expected(t3)) < 1e-12);
      changed += ownMotion(c.parts[t3])->orientation != previous;
      previous = ownMotion(c.parts[t3])->orientation;
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, (from + QPointF(-150, 36)).toPoint());
    QVERIFY(changed >= 4);
    QCOMPARE(document->undoStack()->count(), steps + 1);  // the drag merged into one step
    document->undoStack()->undo();
    QCOMPARE(saved(document), beforeDrag);
    document->undoStack()->undo();
    QCOMPARE(saved(document), beforeTool);
  }

  // Timing along a stroke drawn across the tentacles: the offsets increase along it.
  void gradientStrokeSetsAWaveOfOffsets() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    app::Viewport* viewport = window.viewport();
    animateTentacles(window);
    action(window, "selectSiblings")->trigger();
    const std::string before = saved(document);
    action(window, "timingStroke")->trigger();
    QCOMPARE(viewport->tool(), app::Viewport::Tool::Gradient);
    const QSize size = viewport->size();
    // Drawn in a second (50 ms a move): the wave's offsets spread over the part of it the
    // tentacles span.
    drag(viewport, QPointF(20, size.height() * 0.45), QPointF((size.width() - 40) / 20.0, 0.0), 20, {}, 50);
    QCOMPARE(viewport->tool(), app::Viewport::Tool::Draw);
    const anim::Creature& c = document->scene().creatures[0];
    // The stroke runs left to right on screen, in the view plane: along world +x for the demo's
    // camera (frameAll looks from +z, up +y). Sort the tentacles' effectors along it: start times
    // follow.
    std::vector<std::pair<double, double>> byX;
    for (const int p : document->selection().parts) {
      const anim::Part& part = c.parts[p];
      const anim::Vec3 at = c.placement * (part.restFrame * part.restJoints[ownMotion(part)->effector]);
      byX.emplace_back(at.x(), ownMotion(part)->startTime);
    }
    std::sort(byX.begin(), byX.end());
    int increasing = 0;
    for (std::size_t k = 1; k < byX.size(); ++k) increasing += byX[k].second >= byX[k - 1].second - 1e-9;
    QCOMPARE(increasing, int(byX.size()) - 1);
    QVERIFY(byX.back().second - byX.front().second > 0.2);  // a real wave, not all equal
    document->undoStack()->undo();
    QCOMPARE(saved(document), before);
  }

  // Each remaining tool: one undo step restoring the exact scene (serialized comparison).
  void everyToolIsOneUndoStep() {
    app::MainWindow window;
    QVERIFY(shown(window));
    app::Document* document = window.document();
    animateTentacles(window);
    action(window, "selectSiblings")->trigger();
    for (const char* name : {"orientRandom", "orientGlobal", "mirrorSagittal", "mirrorFront", "mirrorView",
                             "orientLocal", "timingRandom", "timingSame", "timingAnchor"}) {
      document->setTime(0.37);
      const std::string before = saved(document);
      const int index = document->undoStack()->index();
      action(window, name)->trigger();
      QVERIFY2(document->undoStack()->index() == index + 1, name);
      QVERIFY2(saved(document) != before, name);
      document->undoStack()->undo();
      QVERIFY2(saved(document) == before, name);
      if (std::string(name).rfind("mirror", 0) != 0) document->undoStack()->redo();  // one mirror at a time
    }
    // Copy and paste onto a selection of two.
    const anim::Creature& c = document->scene().creatures[0];
    document->setSelection({0, {c.findPart("tentacle_0")}, c.findPart("tentacle_0"), -1});
    action(window, "orientRandom")->trigger();  // now it differs from its siblings
    action(window, "copyMotion")->trigger();
    const std::string before = saved(document);
    document->setSelection({0, {1, 2, 3}, 3, -1});
    action(window, "pasteMotion")->trigger();
    QVERIFY(saved(document) != before);
    document->undoStack()->undo();
    QCOMPARE(saved(document), before);
    // Optionally with the secondary-motion settings, still one step.
    document->undoStack()->push(
        new app::SetSecondaryCommand(document, 0, c.findPart("tentacle_0"),
                                     {true, anim::SecondaryModel::MassSpring, 0.5, 2.0, 0.4, 1.6, {}}));
    action(window, "copyMotion")->trigger();
    const std::string withOwn = saved(document);
    action(window, "pasteWithSecondary")->setChecked(true);
    document->setSelection({0, {1, 2}, 2, -1});
    action(window, "pasteMotion")->trigger();
    QCOMPARE(c.parts[2].secondary, c.parts[static_cast<std::size_t>(c.findPart("tentacle_0"))].secondary);
    document->undoStack()->undo();
    QCOMPARE(saved(document), withOwn);
  }
};

QTEST_MAIN(GroupToolsTest)
#include "group_tools_test.moc"
