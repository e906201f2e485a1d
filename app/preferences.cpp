#include "preferences.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSettings>
#include <QSpinBox>
#include <cmath>

namespace polyp::app {

Preferences Preferences::load() {
  const QSettings s;
  Preferences p;
  p.autosaveSeconds = std::clamp(s.value("autosave/intervalSeconds", p.autosaveSeconds).toInt(), 0, 3600);
  p.brushWidth = std::clamp(s.value("preferences/brushWidth", p.brushWidth).toDouble(), 0.5, 500.0);
  p.exportFps = std::clamp(s.value("preferences/exportFps", p.exportFps).toDouble(), 1.0, 240.0);
  p.playbackSpeed = std::clamp(s.value("preferences/playbackSpeed", p.playbackSpeed).toDouble(), 0.1, 4.0);
  p.startWithDemo = s.value("preferences/startWithDemo", p.startWithDemo).toBool();
  p.importMemoryGB = std::clamp(s.value("import/memoryGB", p.importMemoryGB).toDouble(), 0.25, 1024.0);
  p.importSeconds = std::clamp(s.value("import/seconds", p.importSeconds).toDouble(), 5.0, 3600.0);
  return p;
}

void Preferences::save() const {
  QSettings s;
  s.setValue("autosave/intervalSeconds", autosaveSeconds);
  s.setValue("preferences/brushWidth", brushWidth);
  s.setValue("preferences/exportFps", exportFps);
  s.setValue("preferences/playbackSpeed", playbackSpeed);
  s.setValue("preferences/startWithDemo", startWithDemo);
  s.setValue("import/memoryGB", importMemoryGB);
  s.setValue("import/seconds", importSeconds);
}

PreferencesDialog::PreferencesDialog(const Preferences& current, QWidget* parent) : QDialog(parent) {
  setObjectName("preferencesDialog");
  setWindowTitle(tr("Preferences"));
  auto* form = new QFormLayout(this);
  autosave_ = new QSpinBox(this);
  autosave_->setObjectName("prefAutosave");
  autosave_->setRange(0, 3600);
  autosave_->setSuffix(tr(" s"));
  autosave_->setSpecialValueText(tr("off"));
  autosave_->setValue(current.autosaveSeconds);
  autosave_->setToolTip(tr("How often unsaved work is written beside the file (never over it)"));
  brush_ = new QDoubleSpinBox(this);
  brush_->setObjectName("prefBrush");
  brush_->setRange(0.5, 500.0);
  brush_->setValue(current.brushWidth);
  fps_ = new QDoubleSpinBox(this);
  fps_->setObjectName("prefFps");
  fps_->setRange(1.0, 240.0);
  fps_->setSuffix(tr(" fps"));
  fps_->setValue(current.exportFps);
  speed_ = new QDoubleSpinBox(this);
  speed_->setObjectName("prefSpeed");
  speed_->setRange(0.1, 4.0);
  speed_->setSingleStep(0.25);
  speed_->setSuffix(tr("×"));
  speed_->setValue(current.playbackSpeed);
  demo_ = new QCheckBox(tr("Open the demo anemone at start (else an empty scene to paint)"), this);
  demo_->setObjectName("prefDemo");
  demo_->setChecked(current.startWithDemo);
  form->addRow(tr("Autosave every"), autosave_);
  form->addRow(tr("Brush width of new scenes"), brush_);
  form->addRow(tr("Export frame rate of new scenes"), fps_);
  form->addRow(tr("Playback speed at start"), speed_);
  form->addRow(demo_);
  importMemory_ = new QDoubleSpinBox(this);
  importMemory_->setObjectName("prefImportMemory");
  importMemory_->setRange(0.25, 1024.0);
  importMemory_->setSuffix(tr(" GB"));
  importMemory_->setValue(current.importMemoryGB);
  importSeconds_ = new QSpinBox(this);
  importSeconds_->setObjectName("prefImportSeconds");
  importSeconds_->setRange(5, 3600);
  importSeconds_->setSuffix(tr(" s"));
  importSeconds_->setValue(static_cast<int>(std::lround(current.importSeconds)));
  const QString why =
      tr("FBX, COLLADA and plugins' formats are read in a separate process: past "
         "this, the file is refused and Polyp goes on untouched");
  importMemory_->setToolTip(why);
  importSeconds_->setToolTip(why);
  form->addRow(tr("Import limits: memory"), importMemory_);
  form->addRow(tr("Import limits: time"), importSeconds_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

Preferences PreferencesDialog::value() const {
  Preferences p;
  p.autosaveSeconds = autosave_->value();
  p.brushWidth = brush_->value();
  p.exportFps = fps_->value();
  p.playbackSpeed = speed_->value();
  p.startWithDemo = demo_->isChecked();
  p.importMemoryGB = importMemory_->value();
  p.importSeconds = importSeconds_->value();
  return p;
}

}  // namespace polyp::app
