#include "secondary_panel.h"

#include "polyp/anim/secondary_model.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSlider>
#include <QUndoStack>
#include <QVBoxLayout>

#include "commands.h"

namespace polyp::app {

namespace {
constexpr double kPercent = 100.0;

QSlider* gainSlider(QWidget* parent, const QString& tip) {
  auto* slider = new QSlider(Qt::Horizontal, parent);
  slider->setRange(0, 400);  // 0 … 4 × the default
  slider->setToolTip(tip);
  return slider;
}
}  // namespace

SecondaryPanel::SecondaryPanel(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("secondaryPanel");
  auto* layout = new QVBoxLayout(this);

  auto* sceneBox = new QGroupBox(tr("Scene"), this);
  auto* sceneForm = new QFormLayout(sceneBox);
  sceneEnabled_ = new QCheckBox(tr("Secondary motion"), sceneBox);
  sceneEnabled_->setObjectName("sceneSecondaryEnabled");
  sceneEnabled_->setToolTip(tr("Inertia for every part: details sway with their ancestors' motion"));
  magnitude_ = gainSlider(sceneBox, tr("Scales every part's secondary motion"));
  magnitude_->setObjectName("sceneMagnitude");
  sceneForm->addRow(sceneEnabled_);
  sceneForm->addRow(tr("Magnitude"), magnitude_);
  layout->addWidget(sceneBox);

  partBox_ = new QGroupBox(tr("Picked part"), this);
  auto* partForm = new QFormLayout(partBox_);
  partEnabled_ = new QCheckBox(tr("Secondary motion"), partBox_);
  model_ = new QComboBox(partBox_);
  model_->setObjectName("secondaryModel");
  // Items carry the model's file name: velocity_skinning, mass_spring, or a plugin model's name.
  model_->addItem(tr("Velocity skinning"), QString("velocity_skinning"));
  model_->addItem(tr("Mass-spring (baked)"), QString("mass_spring"));
  model_->addItem(tr("The prototype's (as a replayed log plays)"), QString("prototype"));
  for (const auto& name : anim::secondaryModelNames()) {
    model_->addItem(tr("%1 (plugin, baked)").arg(QString::fromStdString(name)), QString::fromStdString(name));
  }
  model_->setToolTip(tr("Velocity skinning is analytic; mass-spring simulates the loop and bakes it"));
  inducedGain_ = gainSlider(partBox_, tr("How floppy: how strongly the part sways with its ancestors"));
  inducedGain_->setObjectName("inducedGain");
  ownGain_ = gainSlider(partBox_, tr("How much the joints past the effector lag behind the drawn motion"));
  ownGain_->setObjectName("ownGain");
  blendLow_ = new QDoubleSpinBox(partBox_);
  blendHigh_ = new QDoubleSpinBox(partBox_);
  for (QDoubleSpinBox* box : {blendLow_, blendHigh_}) {
    box->setRange(0.0, 100.0);
    box->setSingleStep(0.1);
    box->setSuffix(tr(" lengths/s"));
    box->setToolTip(tr("Attachment speeds between which the induced sway takes over from the drawn motion"));
  }
  partForm->addRow(partEnabled_);
  partForm->addRow(tr("Model"), model_);
  partForm->addRow(tr("Floppiness"), inducedGain_);
  partForm->addRow(tr("Own lag"), ownGain_);
  partForm->addRow(tr("Blend from"), blendLow_);
  partForm->addRow(tr("Blend to"), blendHigh_);
  layout->addWidget(partBox_);
  layout->addStretch();

  connect(sceneEnabled_, &QCheckBox::toggled, this, &SecondaryPanel::commitScene);
  connect(magnitude_, &QSlider::valueChanged, this, &SecondaryPanel::commitScene);
  connect(partEnabled_, &QCheckBox::toggled, this, &SecondaryPanel::commitPart);
  connect(model_, &QComboBox::currentIndexChanged, this, &SecondaryPanel::commitPart);
  connect(inducedGain_, &QSlider::valueChanged, this, &SecondaryPanel::commitPart);
  connect(ownGain_, &QSlider::valueChanged, this, &SecondaryPanel::commitPart);
  connect(blendLow_, &QDoubleSpinBox::valueChanged, this, &SecondaryPanel::commitPart);
  connect(blendHigh_, &QDoubleSpinBox::valueChanged, this, &SecondaryPanel::commitPart);
  connect(document_, &Document::secondaryChanged, this, &SecondaryPanel::refresh);
  connect(document_, &Document::sceneReset, this, [this] { setPart(-1, -1); });
  refresh();
}

void SecondaryPanel::setPart(int creature, int part) {
  creature_ = creature;
  part_ = part;
  refresh();
}

void SecondaryPanel::refresh() {
  refreshing_ = true;
  const anim::Scene& scene = document_->scene();
  sceneEnabled_->setChecked(scene.secondary.enabled);
  magnitude_->setValue(static_cast<int>(std::lround(scene.secondary.magnitude * kPercent)));
  const bool picked = part_ >= 0 && creature_ >= 0 && creature_ < static_cast<int>(scene.creatures.size()) &&
                      part_ < static_cast<int>(scene.creatures[creature_].parts.size());
  partBox_->setEnabled(picked);
  if (picked) {
    const anim::Part& p = scene.creatures[creature_].parts[part_];
    partBox_->setTitle(tr("Part: %1").arg(QString::fromStdString(p.name)));
    partEnabled_->setChecked(p.secondary.enabled);
    const QString name = QString::fromStdString(anim::secondaryModelName(p.secondary));
    if (model_->findData(name) < 0) model_->addItem(tr("%1 (plugin not installed)").arg(name), name);
    model_->setCurrentIndex(model_->findData(name));
    inducedGain_->setValue(static_cast<int>(std::lround(p.secondary.inducedGain * kPercent)));
    ownGain_->setValue(static_cast<int>(std::lround(p.secondary.ownGain * kPercent)));
    blendLow_->setValue(p.secondary.blendLow);
    blendHigh_->setValue(p.secondary.blendHigh);
  } else {
    partBox_->setTitle(tr("Picked part: click a joint"));
  }
  refreshing_ = false;
}

void SecondaryPanel::commitScene() {
  if (refreshing_) return;
  const anim::SceneSecondary settings{sceneEnabled_->isChecked(), magnitude_->value() / kPercent};
  if (settings == document_->scene().secondary) return;
  document_->undoStack()->push(new SetSecondaryCommand(document_, settings));
}

void SecondaryPanel::commitPart() {
  if (refreshing_ || part_ < 0) return;
  anim::SecondarySettings s = document_->scene().creatures.at(creature_).parts.at(part_).secondary;
  s.enabled = partEnabled_->isChecked();
  const QString name = model_->currentData().toString();
  if (!anim::setBuiltInSecondaryModel(s, name.toStdString())) {
    s.model = anim::SecondaryModel::Plugin;
    s.pluginModel = name.toStdString();
  }
  s.inducedGain = inducedGain_->value() / kPercent;
  s.ownGain = ownGain_->value() / kPercent;
  s.blendLow = blendLow_->value();
  s.blendHigh = std::max(blendHigh_->value(), s.blendLow);
  if (s == document_->scene().creatures[creature_].parts[part_].secondary) return;
  document_->undoStack()->push(new SetSecondaryCommand(document_, creature_, part_, s));
}

}  // namespace polyp::app
