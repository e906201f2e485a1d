#include "group_tools.h"

#include "polyp/plugin/registry.h"

#include <QAction>
#include <QActionGroup>
#include <QMenu>
#include <QMenuBar>

#include "commands.h"
#include "document.h"
#include "polyp/anim/group.h"
#include "polyp/anim/groups.h"
#include "viewport.h"

namespace polyp::app {

GroupTools::GroupTools(Document* document, Viewport* viewport, QObject* parent)
    : QObject(parent), document_(document), viewport_(viewport) {
  connect(viewport_, &Viewport::gradientDrawn, this, &GroupTools::applyGradient);
  connect(viewport_, &Viewport::handleDragged, this, &GroupTools::moveHandle);
  connect(viewport_, &Viewport::handleReleased, this,
          [this] { dragSession_ = document_->nextDragSession(); });
  connect(document_, &Document::sceneReset, this, [this] { copied_.reset(); });
}

void GroupTools::buildMenus(QMenuBar* bar, QMenu* edit) {
  auto add = [this](QMenu* menu, const QString& text, const char* name, auto slot,
                    const QKeySequence& keys = {}) {
    QAction* a = menu->addAction(text, this, slot);
    a->setObjectName(name);
    if (!keys.isEmpty()) a->setShortcut(keys);
    return a;
  };
  edit->addSeparator();
  add(
      edit, tr("&Copy Motion"), "copyMotion", [this] { copyMotion(); }, QKeySequence::Copy)
      ->setToolTip(tr("Copy the active part's motion"));
  add(
      edit, tr("&Paste Motion to Selection"), "pasteMotion", [this] { pasteMotion(); }, QKeySequence::Paste)
      ->setToolTip(tr("Paste the copied motion onto every selected part, scaled to each (report §3.4.1)"));
  add(
      edit, tr("Paste Motion to &Siblings"), "pasteToSiblings", [this] { pasteTo(true); },
      QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V))
      ->setToolTip(tr("Copy the active part's motion to every part sharing its parent, scaled to each"));
  add(edit, tr("Paste Motion to Si&milar Parts"), "pasteToSimilar", [this] { pasteTo(false); });
  QAction* secondary = add(edit, tr("Paste Secondary-Motion Settings Too"), "pasteWithSecondary", [] {});
  secondary->setCheckable(true);
  connect(secondary, &QAction::toggled, this, [this](bool on) { withSecondary_ = on; });

  QMenu* select = bar->addMenu(tr("&Select"));
  add(
      select, tr("&All Parts"), "selectAll", [this] { selectAll(); }, QKeySequence::SelectAll);
  add(
      select, tr("&None"), "selectNone", [this] { document_->setSelection({}); },
      QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
  add(select, tr("&Siblings of Active Part"), "selectSiblings", [this] { selectSiblings(); });
  add(select, tr("Si&milar to Active Part"), "selectSimilar", [this] {
    selectSimilar();
  })->setToolTip(tr("Parts whose chain length and joint count are within 20% of the active part's"));
  QAction* lasso = add(
      select, tr("&Lasso"), "lassoTool", [] {}, Qt::Key_L);
  lasso->setCheckable(true);
  lasso->setToolTip(
      tr("Drag a loop: parts with at least half of their skeleton inside are selected "
         "(Shift adds; Ctrl-drag on empty space lassoes too; Esc leaves)"));
  connect(lasso, &QAction::toggled, this,
          [this](bool on) { viewport_->setTool(on ? Viewport::Tool::Lasso : Viewport::Tool::Draw); });
  connect(viewport_, &Viewport::toolChanged, lasso, [lasso](Viewport::Tool tool) {
    const QSignalBlocker block(lasso);
    lasso->setChecked(tool == Viewport::Tool::Lasso);
  });

  QMenu* animate = bar->addMenu(tr("&Animate"));
  QAction* wave = add(
      animate, tr("Draw a &Wave"), "waveTool", [] {}, Qt::Key_W);
  wave->setCheckable(true);
  connect(wave, &QAction::toggled, viewport_, &Viewport::setDrawsWaves);
  wave->setToolTip(
      tr("The next stroke drawn from a part's joint, along it and side to side, makes a wave that runs "
         "from its root to its tip: as wide, as long and as fast as drawn"));
  QMenu* orientation = animate->addMenu(tr("&Orientation"));
  add(orientation, tr("&Local (as drawn)"), "orientLocal", [this] { orient(anim::OrientationMode::Local); });
  add(orientation, tr("&Random"), "orientRandom", [this] { orient(anim::OrientationMode::Random); });
  add(
      orientation, tr("Toward a &Target"), "orientTarget", [this] { orientTowardTarget(); }, Qt::Key_T)
      ->setToolTip(tr("Turn each selected motion so it reaches toward the green handle; drag the handle"));
  add(orientation, tr("&Global (align to active part)"), "orientGlobal",
      [this] { orient(anim::OrientationMode::Global); });
  orientation->addSeparator();
  add(orientation, tr("Mirror &Sagittal (left ↔ right)"), "mirrorSagittal",
      [this] { orient(anim::OrientationMode::Mirror, anim::Vec3::UnitX()); });
  add(orientation, tr("Mirror Across the &View (left ↔ right as seen)"), "mirrorView",
      [this] { orient(anim::OrientationMode::Mirror, viewport_->viewRight(), viewport_->focalPoint()); });
  add(orientation, tr("Mirror &Front (front ↔ back)"), "mirrorFront",
      [this] { orient(anim::OrientationMode::Mirror, anim::Vec3::UnitZ()); });
  QMenu* timing = animate->addMenu(tr("&Timing"));
  add(timing, tr("&Same as Active Part"), "timingSame", [this] { this->timing(anim::TimingMode::Same); });
  add(timing, tr("&Random Offsets"), "timingRandom", [this] { this->timing(anim::TimingMode::Random); });
  add(timing, tr("Along a &Stroke…"), "timingStroke", [this] {
    this->timing(anim::TimingMode::Stroke);
  })->setToolTip(tr("Draw a stroke across the selected parts: a wave runs along it"));
  add(timing, tr("&Anchor to Current Time"), "timingAnchor", [this] {
    this->timing(anim::TimingMode::Anchor);
  })->setToolTip(tr("The selected parts start their cycles now (e.g. when the body is fully bent)"));
  // Group tools from plugins (plugins/api): each acts on the selected parts that have a motion.
  const auto pluginTools = plugin::Registry::instance().groupTools();
  if (!pluginTools.empty()) {
    QMenu* more = animate->addMenu(tr("&Plugin Tools"));
    for (const plugin::GroupTool* tool : pluginTools) {
      QAction* a =
          more->addAction(QString::fromStdString(tool->name()), this, [this, tool] { applyPlugin(*tool); });
      a->setObjectName(QString::fromStdString("plugin:" + tool->name()));
      a->setToolTip(QString::fromStdString(tool->description()));
    }
  }
}

void GroupTools::applyPlugin(const plugin::GroupTool& tool) {
  std::vector<int> parts;
  for (const auto& unit : animatedUnits()) parts.insert(parts.end(), unit.begin(), unit.end());
  if (parts.empty()) return;
  const anim::Creature& c = document_->scene().creatures.at(document_->selection().creature);
  try {
    push(tool.apply(c, parts, static_cast<unsigned>(seed_++)), QString::fromStdString(tool.name()));
  } catch (const anim::Error& e) {
    emit statusMessage(
        tr("%1: %2").arg(QString::fromStdString(tool.name()), QString::fromStdString(e.what())));
  }
}

std::vector<std::vector<int>> GroupTools::animatedUnits() {
  const Selection& s = document_->selection();
  if (s.parts.empty()) {
    emit statusMessage(tr("Select parts first: click, shift-click or lasso (L), or pick a group"));
    return {};
  }
  const anim::Creature& c = document_->scene().creatures.at(s.creature);
  auto units = s.group >= 0 ? anim::groupUnits(c, s.group) : anim::singleUnits(s.parts);
  for (auto& unit : units) std::erase_if(unit, [&c](int p) { return c.parts[p].layers.empty(); });
  std::erase_if(units, [](const auto& unit) { return unit.empty(); });
  if (units.empty())
    emit statusMessage(tr("None of the selected parts has a motion: draw or paste one first"));
  return units;
}

void GroupTools::push(const anim::MotionChanges& changes, const QString& text, int dragSession) {
  if (changes.empty()) return;
  document_->undoStack()->push(
      new SetMotionsCommand(document_, document_->selection().creature, changes, text, dragSession));
}

void GroupTools::copyMotion() {
  const Selection& s = document_->selection();
  if (s.active < 0 || document_->scene().creatures[s.creature].parts[s.active].layers.empty()) {
    emit statusMessage(tr("Select a part with a motion to copy"));
    return;
  }
  copied_ = document_->scene().creatures[s.creature].parts[s.active];
  emit statusMessage(tr("Motion of %1 copied").arg(QString::fromStdString(copied_->name)));
}

void GroupTools::pasteMotion() {
  const Selection& s = document_->selection();
  if (!copied_) {
    emit statusMessage(tr("Copy a motion first (Ctrl+C on a part with a motion)"));
    return;
  }
  std::vector<int> targets;
  const auto& parts = document_->scene().creatures[s.creature].parts;
  for (const int i : s.parts)
    if (parts[i].name != copied_->name) targets.push_back(i);
  pasteAll(*copied_, targets);
}

void GroupTools::pasteAll(const anim::Part& reference, const std::vector<int>& targets) {
  const int creature = document_->selection().creature;
  const auto& parts = document_->scene().creatures.at(creature).parts;
  anim::MotionChanges changes;
  QStringList refused;
  for (const int i : targets) {
    std::vector<std::string> left;  // the layers of the reference that cannot go onto this part
    try {
      changes.emplace_back(i, reference.layers.carriedTo(reference, parts[i], &left));
    } catch (const anim::Error&) {
    }
    for (const auto& why : left) refused << QString::fromStdString(why);
  }
  const QString text =
      tr("Paste motion of %1 to %2 parts").arg(QString::fromStdString(reference.name)).arg(changes.size());
  if (changes.empty()) {
    emit statusMessage(refused.isEmpty() ? tr("No part to paste onto")
                                         : tr("Not pasted: %1").arg(refused.join("; ")));
    return;
  }
  document_->undoStack()->beginMacro(text);
  push(changes, text);
  if (withSecondary_) {  // report §3.4.1: optionally the secondary-motion settings too
    for (const auto& change : changes) {
      document_->undoStack()->push(
          new SetSecondaryCommand(document_, creature, change.first, reference.secondary));
    }
  }
  document_->undoStack()->endMacro();
  emit statusMessage(text + (withSecondary_ ? tr(", with its secondary-motion settings") : QString()) +
                     (refused.isEmpty() ? QString() : tr(" — left out: %1").arg(refused.join("; "))));
}

void GroupTools::pasteTo(bool siblings) {
  const Selection& s = document_->selection();
  if (s.active < 0) {
    emit statusMessage(tr("Select the part whose motion to copy: click it"));
    return;
  }
  const anim::Creature& c = document_->scene().creatures[s.creature];
  const anim::Part reference = c.parts[s.active];
  if (reference.layers.empty()) {
    emit statusMessage(tr("%1 has no motion to copy").arg(QString::fromStdString(reference.name)));
    return;
  }
  pasteAll(reference, siblings ? anim::siblingsOf(c, s.active) : anim::similarTo(c, s.active));
}

void GroupTools::selectSiblings() {
  Selection s = document_->selection();
  if (s.active < 0) return;
  s.parts = anim::siblingsOf(document_->scene().creatures[s.creature], s.active);
  s.parts.push_back(s.active);
  s.group = -1;
  document_->setSelection(std::move(s));
}

void GroupTools::selectSimilar() {
  Selection s = document_->selection();
  if (s.active < 0) return;
  s.parts = anim::similarTo(document_->scene().creatures[s.creature], s.active);
  s.parts.push_back(s.active);
  s.group = -1;
  document_->setSelection(std::move(s));
}

void GroupTools::selectAll() {
  Selection s = document_->selection();
  if (document_->scene().creatures.empty()) return;
  s.parts.clear();
  for (int i = 0; i < static_cast<int>(document_->scene().creatures[s.creature].parts.size()); ++i)
    s.parts.push_back(i);
  s.group = -1;
  document_->setSelection(std::move(s));
}

void GroupTools::orient(anim::OrientationMode mode, const anim::Vec3& mirrorNormal,
                        const std::optional<anim::Vec3>& mirrorPoint) {
  const auto units = animatedUnits();
  if (units.empty()) return;
  const Selection& s = document_->selection();
  const anim::Creature& c = document_->scene().creatures[s.creature];
  anim::OrientationTool tool;
  tool.mode = mode;
  tool.reference = s.active;
  tool.seed = ++seed_;
  tool.normal = mirrorNormal;
  tool.point = mirrorPoint.value_or(c.placement.translation);
  try {
    if (mode == anim::OrientationMode::Global && (s.active < 0 || c.parts[s.active].layers.empty()))
      throw anim::Error("global orientation aligns to the active part: make an animated part active");
    const QString names[] = {tr("Local orientation"), tr("Random orientation (seed %1)").arg(tool.seed),
                             tr("Orient toward target"), tr("Global orientation"), tr("Mirror motions")};
    const QString text = names[static_cast<int>(mode)];
    push(anim::applyOrientation(c, units, tool), text);
    emit statusMessage(text);
  } catch (const anim::Error& e) {
    emit statusMessage(tr("Orientation not changed: %1").arg(QString::fromStdString(e.what())));
  }
}

void GroupTools::orientTowardTarget() {
  const auto units = animatedUnits();
  if (units.empty()) return;
  const Selection& s = document_->selection();
  const anim::Creature& c = document_->scene().creatures[s.creature];
  // Start the handle beside the selection: its effectors' centre, pushed out by a chain length.
  TargetHandle handle{s.creature, {}, anim::Vec3::Zero()};
  double length = 0.0;
  for (const auto& unit : units) {
    for (const int p : unit) {
      const anim::Part& part = c.parts[p];
      handle.parts.push_back(p);
      const int led = part.layers.lead()->info().effector;  // where its motion drives it, else its tip
      const int effector = led >= 1 ? led : part.jointCount() - 1;
      handle.position += c.placement * (part.restFrame * part.restJoints[static_cast<std::size_t>(effector)]);
      length += part.chainLength();
    }
  }
  const double n = static_cast<double>(handle.parts.size());
  handle.position = handle.position / n + anim::Vec3(length / n, 0.0, 0.0);
  document_->setTargetHandle(handle);
  dragSession_ = document_->nextDragSession();
  moveHandle(handle.position);
  dragSession_ = document_->nextDragSession();
  emit statusMessage(
      tr("Drag the green handle: the selected motions reach toward it (Esc hides it; Ctrl+Z undoes)"));
}

void GroupTools::moveHandle(const anim::Vec3& position) {
  auto handle = document_->targetHandle();
  if (!handle) return;
  handle->position = position;
  document_->setTargetHandle(handle);
  const anim::Creature& c = document_->scene().creatures.at(handle->creature);
  anim::OrientationTool tool;
  tool.mode = anim::OrientationMode::Target;
  tool.target = position;
  std::vector<std::vector<int>> units;
  for (const int p : handle->parts) {
    if (!c.parts.at(p).layers.empty()) units.push_back({p});
  }
  try {
    const auto changes = anim::applyOrientation(c, units, tool);
    document_->undoStack()->push(new SetMotionsCommand(document_, handle->creature, changes,
                                                       tr("Orient toward target"), dragSession_));
  } catch (const anim::Error& e) {
    emit statusMessage(QString::fromStdString(e.what()));
  }
}

void GroupTools::timing(anim::TimingMode mode) {
  const auto units = animatedUnits();
  if (units.empty()) return;
  if (mode == anim::TimingMode::Stroke) {
    viewport_->setTool(Viewport::Tool::Gradient);
    emit statusMessage(
        tr("Draw the timing stroke across the selected parts: parts near its start move first "
           "(Esc cancels)"));
    return;
  }
  const Selection& s = document_->selection();
  anim::TimingTool tool;
  tool.mode = mode;
  tool.reference = s.active >= 0 && !document_->scene().creatures[s.creature].parts[s.active].layers.empty()
                       ? s.active
                       : -1;
  tool.seed = ++seed_;
  tool.at = document_->time();
  try {
    const QString names[] = {tr("Same timing"), tr("Random timing (seed %1)").arg(tool.seed),
                             tr("Stroke timing"), tr("Anchor timing at %1 s").arg(tool.at, 0, 'f', 2)};
    const QString text = names[static_cast<int>(mode)];
    push(anim::applyTiming(document_->scene().creatures[s.creature], units, tool), text);
    emit statusMessage(text);
  } catch (const anim::Error& e) {
    emit statusMessage(tr("Timing not changed: %1").arg(QString::fromStdString(e.what())));
  }
}

void GroupTools::applyGradient(const anim::Stroke& worldStroke) {
  const auto units = animatedUnits();
  if (units.empty()) return;
  const Selection& s = document_->selection();
  anim::TimingTool tool;
  tool.mode = anim::TimingMode::Stroke;
  tool.stroke = worldStroke;
  tool.reference = s.active >= 0 && !document_->scene().creatures[s.creature].parts[s.active].layers.empty()
                       ? s.active
                       : -1;
  try {
    push(anim::applyTiming(document_->scene().creatures[s.creature], units, tool), tr("Stroke timing"));
    emit statusMessage(tr("Timing along the stroke: a wave runs from its start to its end"));
  } catch (const anim::Error& e) {
    emit statusMessage(tr("Timing not changed: %1").arg(QString::fromStdString(e.what())));
  }
}

}  // namespace polyp::app
