#include "motion_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QUndoStack>

#include "commands.h"
#include "polyp/anim/sync.h"

namespace polyp::app {

MotionPanel::MotionPanel(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("motionPanel");
  auto* form = new QFormLayout(this);
  title_ = new QLabel(this);
  cleanPath_ = new QCheckBox(tr("Clean path"), this);
  cleanPath_->setObjectName("cleanPath");
  cleanPath_->setToolTip(
      tr("Drop the approach before the real motion: up to a pause (120 ms), else the first turn"));
  extract_ = new QCheckBox(tr("Extract one cycle"), this);
  extract_->setObjectName("extractCycles");
  extract_->setToolTip(tr("Average several drawn repetitions into one clean cycle"));
  loop_ = new QComboBox(this);
  loop_->setObjectName("loopMode");
  loop_->addItem(tr("Automatic"), static_cast<int>(anim::LoopMode::Auto));
  loop_->addItem(tr("Closed loop (as drawn)"), static_cast<int>(anim::LoopMode::Closed));
  loop_->addItem(tr("Back and forth (mirrored)"), static_cast<int>(anim::LoopMode::PingPong));
  deform_ = new QComboBox(this);
  deform_->setObjectName("deform");
  deform_->addItem(tr("Bend"), static_cast<int>(anim::Deform::Bend));
  deform_->addItem(tr("Stretch (contract and dilate)"), static_cast<int>(anim::Deform::Stretch));
  deform_->addItem(tr("Bend and stretch"), static_cast<int>(anim::Deform::Both));
  deform_->setToolTip(
      tr("What the stroke does to the part: a stroke drawn along it stretches it, one drawn "
         "across bends it, a diagonal one does both (the volume is kept)"));
  speed_ = new QDoubleSpinBox(this);
  speed_->setObjectName("strokeSpeed");
  speed_->setRange(0.1, 10.0);
  speed_->setSingleStep(0.25);
  speed_->setSuffix(tr("×"));
  speed_->setToolTip(tr("Retime the motion: draw slowly, play fast"));
  sync_ = new QCheckBox(tr("Sync to parent"), this);
  sync_->setObjectName("syncToParent");
  sync_->setToolTip(tr("Time-warp this motion so its turns land on the parent's turns"));
  form->addRow(title_);
  form->addRow(cleanPath_);
  form->addRow(extract_);
  form->addRow(tr("Loop"), loop_);
  form->addRow(tr("Deform"), deform_);
  form->addRow(tr("Speed"), speed_);
  form->addRow(sync_);
  for (QCheckBox* box : {cleanPath_, extract_, sync_})
    connect(box, &QCheckBox::toggled, this, &MotionPanel::commit);
  connect(loop_, &QComboBox::currentIndexChanged, this, &MotionPanel::commit);
  connect(deform_, &QComboBox::currentIndexChanged, this, &MotionPanel::commit);
  connect(speed_, &QDoubleSpinBox::valueChanged, this, &MotionPanel::commit);
  connect(document_, &Document::motionChanged, this, &MotionPanel::refresh);
  connect(document_, &Document::sceneReset, this, [this] { setPart(-1, -1); });
  refresh();
}

void MotionPanel::setPart(int creature, int part) {
  creature_ = creature;
  part_ = part;
  refresh();
}

void MotionPanel::refresh() {
  refreshing_ = true;
  const anim::Scene& scene = document_->scene();
  const anim::Part* part = creature_ >= 0 && part_ >= 0 &&
                                   creature_ < static_cast<int>(scene.creatures.size()) &&
                                   part_ < static_cast<int>(scene.creatures[creature_].parts.size())
                               ? &scene.creatures[creature_].parts[part_]
                               : nullptr;
  // The stroke the part's lead layer was drawn with (its own motion, a joint's, a travel), processed.
  const anim::MotionLayer* lead = part ? part->layers.lead() : nullptr;
  const anim::Motion* own = lead ? lead->stroke() : nullptr;
  const bool has = own != nullptr;
  for (QWidget* w : std::initializer_list<QWidget*>{cleanPath_, extract_, loop_, deform_, speed_, sync_})
    w->setEnabled(has);
  title_->setText(
      !part ? tr("<b>Motion</b>: click a joint")
      : has ? tr("<b>Motion of %1</b>").arg(QString::fromStdString(part->name))
            : tr("<b>%1</b> has no motion: drag from a joint").arg(QString::fromStdString(part->name)));
  if (has) {
    const anim::Motion& m = *own;
    cleanPath_->setChecked(m.processing.cleanPath);
    extract_->setChecked(m.processing.cycles == anim::CycleMode::Extract);
    loop_->setCurrentIndex(loop_->findData(static_cast<int>(m.processing.loop)));
    deform_->setCurrentIndex(deform_->findData(static_cast<int>(m.deform)));
    speed_->setValue(m.processing.speed);
    sync_->setChecked(m.syncToParent);
    sync_->setEnabled(part->parent >= 0 && scene.creatures[creature_].parts[part->parent].layers.ownStroke(
                                               scene.creatures[creature_].parts[part->parent]));
  }
  refreshing_ = false;
}

void MotionPanel::commit() {
  if (refreshing_ || part_ < 0) return;
  const anim::Creature& creature = document_->scene().creatures.at(creature_);
  const anim::Part& part = creature.parts.at(part_);
  const anim::MotionLayer* lead = part.layers.lead();
  if (!lead || !lead->stroke()) return;
  const anim::Motion& old = *lead->stroke();
  anim::StrokeProcessing p = old.processing;
  p.cleanPath = cleanPath_->isChecked();
  p.cycles = extract_->isChecked() ? anim::CycleMode::Extract : anim::CycleMode::None;
  p.loop = static_cast<anim::LoopMode>(loop_->currentData().toInt());
  p.speed = speed_->value();
  try {
    anim::Motion motion = old;
    motion.processing = p;
    motion.deform = static_cast<anim::Deform>(deform_->currentData().toInt());
    motion = anim::restroked(motion, old.stroke, old.edits);  // the cycle derived again
    anim::Creature changed = creature;
    anim::MotionStack& layers = changed.parts.at(part_).layers;
    layers.set(lead->withStroke(part, std::move(motion))->synced(sync_->isChecked()));
    anim::checkSync(changed, part_);  // refuse here, with its reason
    document_->undoStack()->push(
        layersCommand(document_, creature_, part_, layers,
                      tr("Process motion of %1").arg(QString::fromStdString(part.name))));
  } catch (const anim::Error& e) {
    emit statusMessage(tr("Motion of %1 unchanged: %2")
                           .arg(QString::fromStdString(part.name), QString::fromStdString(e.what())));
    refresh();
  }
}

}  // namespace polyp::app
