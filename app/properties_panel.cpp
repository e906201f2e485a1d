#include "properties_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

#include "commands.h"
#include "motion_panel.h"
#include "secondary_panel.h"

namespace polyp::app {

PropertiesPanel::PropertiesPanel(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("propertiesPanel");
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(this);
  title_->setObjectName("propertiesTitle");
  title_->setWordWrap(true);
  layout->addWidget(title_);

  partBox_ = new QGroupBox(tr("Part"), this);
  auto* partForm = new QFormLayout(partBox_);
  partInfo_ = new QLabel(partBox_);
  partInfo_->setWordWrap(true);
  rigid_ = new QCheckBox(tr("Rigid (turns as one piece, never bends)"), partBox_);
  rigid_->setObjectName("propertiesRigid");
  inner_ = new QCheckBox(tr("Inner (inside its parent: carried by the parent's skin)"), partBox_);
  inner_->setObjectName("propertiesInner");
  moves_ = new QLabel(partBox_);
  moves_->setObjectName("partMoves");
  moves_->setWordWrap(true);
  partForm->addRow(partInfo_);
  partForm->addRow(rigid_);
  partForm->addRow(inner_);
  partForm->addRow(moves_);
  layout->addWidget(partBox_);

  timingBox_ = new QGroupBox(tr("Timing"), this);
  auto* timingForm = new QFormLayout(timingBox_);
  start_ = new QDoubleSpinBox(timingBox_);
  start_->setObjectName("cycleStart");
  start_->setRange(-600.0, 600.0);
  start_->setDecimals(2);
  start_->setSingleStep(0.05);
  start_->setSuffix(tr(" s"));
  start_->setToolTip(
      tr("Scene time at which the cycle starts; a group's parts move together, keeping their offsets"));
  cycle_ = new QLabel(timingBox_);
  cycle_->setObjectName("cycleLength");
  timingForm->addRow(tr("Starts at"), start_);
  timingForm->addRow(tr("Cycle"), cycle_);
  layout->addWidget(timingBox_);

  orientationBox_ = new QGroupBox(tr("Orientation"), this);
  auto* orientationForm = new QFormLayout(orientationBox_);
  angle_ = new QDoubleSpinBox(orientationBox_);
  angle_->setObjectName("orientationAngle");
  angle_->setRange(-360.0, 360.0);
  angle_->setDecimals(1);
  angle_->setSingleStep(5.0);
  angle_->setSuffix(tr("°"));
  angle_->setToolTip(
      tr("The motion turned about the part's rest axis (report §3.4.2): it never stretches the part"));
  mirror_ = new QLabel(orientationBox_);
  orientationForm->addRow(tr("Turned by"), angle_);
  orientationForm->addRow(mirror_);
  layout->addWidget(orientationBox_);

  auto* motionBox = new QGroupBox(tr("Motion processing"), this);
  auto* motionLayout = new QVBoxLayout(motionBox);
  motionLayout->setContentsMargins(0, 0, 0, 0);
  motion_ = new MotionPanel(document_, motionBox);
  motionLayout->addWidget(motion_);
  layout->addWidget(motionBox);
  auto* secondaryBox = new QGroupBox(tr("Secondary motion"), this);
  auto* secondaryLayout = new QVBoxLayout(secondaryBox);
  secondaryLayout->setContentsMargins(0, 0, 0, 0);
  secondary_ = new SecondaryPanel(document_, secondaryBox);
  secondaryLayout->addWidget(secondary_);
  layout->addWidget(secondaryBox);
  layout->addStretch(1);

  connect(motion_, &MotionPanel::statusMessage, this, &PropertiesPanel::statusMessage);
  connect(start_, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::commitTiming);
  connect(angle_, &QDoubleSpinBox::valueChanged, this, &PropertiesPanel::commitOrientation);
  // Changes of one spin box merge into one undo step until editing ends or the selection changes.
  const auto newSession = [this] {
    timingSession_ = document_->nextDragSession();
    angleSession_ = document_->nextDragSession();
  };
  newSession();
  connect(start_, &QDoubleSpinBox::editingFinished, this, newSession);
  connect(angle_, &QDoubleSpinBox::editingFinished, this, newSession);
  connect(document_, &Document::selectionChanged, this, newSession);
  connect(rigid_, &QCheckBox::toggled, this, &PropertiesPanel::commitRigid);
  connect(inner_, &QCheckBox::toggled, this, &PropertiesPanel::commitInner);
  for (const auto signal : {&Document::selectionChanged, &Document::sceneReset, &Document::creatureChanged,
                            &Document::loopChanged, &Document::groupsChanged})
    connect(document_, signal, this, &PropertiesPanel::refresh);
  connect(document_, &Document::motionChanged, this, &PropertiesPanel::refresh);
  connect(document_, &Document::selectionChanged, this, [this] {
    const Selection& s = document_->selection();
    motion_->setPart(s.creature, s.active);
    secondary_->setPart(s.creature, s.active);
  });
  refresh();
}

std::vector<int> PropertiesPanel::animatedSelection() const {
  const Selection& s = document_->selection();
  std::vector<int> parts;
  if (s.creature < 0 || s.creature >= static_cast<int>(document_->scene().creatures.size())) return parts;
  const auto& creature = document_->scene().creatures[static_cast<std::size_t>(s.creature)];
  const auto moves = [&](int p) { return !creature.parts[static_cast<std::size_t>(p)].layers.empty(); };
  if (s.active >= 0 && moves(s.active)) parts.push_back(s.active);
  for (const int p : s.parts) {
    if (p != s.active && moves(p)) parts.push_back(p);
  }
  return parts;
}

void PropertiesPanel::refresh() {
  refreshing_ = true;
  const Selection& s = document_->selection();
  const anim::Scene& scene = document_->scene();
  const bool valid =
      s.creature >= 0 && s.creature < static_cast<int>(scene.creatures.size()) && s.active >= 0 &&
      s.active < static_cast<int>(scene.creatures[static_cast<std::size_t>(s.creature)].parts.size());
  const anim::Creature* creature = valid ? &scene.creatures[static_cast<std::size_t>(s.creature)] : nullptr;
  const anim::Part* part = creature ? &creature->parts[static_cast<std::size_t>(s.active)] : nullptr;
  if (!part) {
    title_->setText(tr("<b>Nothing selected</b>: click a part, or pick a group"));
  } else if (s.group >= 0 && s.group < static_cast<int>(creature->groups.size())) {
    title_->setText(tr("<b>Group %1</b>: %2 parts (active: %3)")
                        .arg(QString::fromStdString(creature->groups[static_cast<std::size_t>(s.group)].name))
                        .arg(s.parts.size())
                        .arg(QString::fromStdString(part->name)));
  } else if (s.parts.size() > 1) {
    title_->setText(tr("<b>%1 parts</b> selected (active: %2)")
                        .arg(s.parts.size())
                        .arg(QString::fromStdString(part->name)));
  } else {
    title_->setText(tr("<b>%1</b>").arg(QString::fromStdString(part->name)));
  }
  partBox_->setEnabled(part != nullptr);
  if (part) {
    const QString parent =
        part->parent < 0
            ? tr("the root")
            : tr("a detail of %1")
                  .arg(QString::fromStdString(creature->parts[static_cast<std::size_t>(part->parent)].name));
    partInfo_->setText(tr("%1, %2 joints").arg(parent).arg(part->restJoints.size()));
    rigid_->setChecked(part->rigid);
    inner_->setChecked(part->kind == anim::PartKind::Inner);
    inner_->setEnabled(part->parent >= 0);
    moves_->setText(movesText(*part));
  } else {
    partInfo_->clear();
    rigid_->setChecked(false);
    inner_->setChecked(false);
    moves_->clear();
  }
  const anim::MotionLayer* lead = part ? part->layers.lead() : nullptr;  // whose start and turn they show
  timingBox_->setEnabled(lead != nullptr);
  orientationBox_->setEnabled(lead != nullptr);
  if (lead) {
    const anim::LayerInfo info = lead->info();
    start_->setValue(lead->start());
    cycle_->setText(std::abs(info.cycle - info.made) < 1e-9 ? tr("%1 s").arg(info.cycle, 0, 'f', 2)
                                                            : tr("%1 s (made %2 s, retimed to the loop)")
                                                                  .arg(info.cycle, 0, 'f', 2)
                                                                  .arg(info.made, 0, 'f', 2));
    angle_->setValue(lead->turn().angle * 180.0 / std::numbers::pi);
    mirror_->setText(lead->turn().mirror ? tr("Mirrored (mirror it again across the same plane to undo)")
                                         : tr("Not mirrored"));
  } else {
    cycle_->setText(part ? tr("no motion: draw one from a joint") : QString());
    mirror_->clear();
  }
  refreshing_ = false;
}

QString PropertiesPanel::movesText(const anim::Part& part) {
  QStringList lines;
  for (const anim::MotionLayer& layer : part.layers) {
    const anim::LayerInfo info = layer.info();
    lines << tr("%1, %2 s a cycle%3")
                 .arg(QString::fromStdString(info.summary))
                 .arg(info.cycle, 0, 'f', 2)
                 .arg(layer.plays(part) ? QString() : tr(" (does not play: the part is rigid)"));
  }
  return lines.join("\n");
}

void PropertiesPanel::commitInner(bool inner) {
  if (refreshing_) return;
  const Selection s = document_->selection();
  if (s.active < 0) return;
  anim::Creature changed = document_->scene().creatures.at(static_cast<std::size_t>(s.creature));
  anim::Part& p = changed.parts.at(static_cast<std::size_t>(s.active));
  if ((p.kind == anim::PartKind::Inner) == inner) return;
  p.kind = inner ? anim::PartKind::Inner : anim::PartKind::Outer;
  const QString text =
      (inner ? tr("Make %1 inner") : tr("Make %1 outer")).arg(QString::fromStdString(p.name));
  document_->undoStack()->push(new SetCreatureCommand(document_, s.creature, std::move(changed), text));
  document_->setSelection(s);  // a creature change clears the selection; the part is still there
  emit statusMessage(text);
}

void PropertiesPanel::commitTiming() {
  if (refreshing_) return;
  const std::vector<int> parts = animatedSelection();
  if (parts.empty()) return;
  const auto& creature =
      document_->scene().creatures[static_cast<std::size_t>(document_->selection().creature)];
  const double shift =
      start_->value() - creature.parts[static_cast<std::size_t>(parts.front())].layers.lead()->start();
  anim::MotionChanges changes;
  for (const int p : parts) {  // the group keeps its offsets
    const anim::MotionStack& layers = creature.parts[static_cast<std::size_t>(p)].layers;
    changes.emplace_back(p, layers.startingAt(layers.lead()->start() + shift));
  }
  document_->undoStack()->push(new SetMotionsCommand(document_, document_->selection().creature, changes,
                                                     tr("Cycle start %1 s").arg(start_->value()),
                                                     timingSession_));
}

void PropertiesPanel::commitOrientation() {
  if (refreshing_) return;
  const std::vector<int> parts = animatedSelection();
  if (parts.empty()) return;
  const auto& creature =
      document_->scene().creatures[static_cast<std::size_t>(document_->selection().creature)];
  const double angle = angle_->value() * std::numbers::pi / 180.0;
  anim::MotionChanges changes;
  for (const int p : parts)
    changes.emplace_back(p, creature.parts[static_cast<std::size_t>(p)].layers.turnedTo(angle));
  document_->undoStack()->push(new SetMotionsCommand(document_, document_->selection().creature, changes,
                                                     tr("Turn motion by %1°").arg(angle_->value()),
                                                     angleSession_));
}

void PropertiesPanel::commitRigid(bool rigid) {
  if (refreshing_) return;
  const Selection& s = document_->selection();
  if (s.active < 0) return;
  if (document_->scene()
          .creatures[static_cast<std::size_t>(s.creature)]
          .parts[static_cast<std::size_t>(s.active)]
          .rigid == rigid)
    return;
  const Selection keep = s;
  auto* command = rigidCommand(document_, s.creature, s.active, rigid);
  const QString text = command->text();
  document_->undoStack()->push(command);
  document_->setSelection(keep);  // a creature change clears the selection; the part is still there
  emit statusMessage(text);
}

}  // namespace polyp::app
