#pragma once
// The secondary-motion panel: the scene's switch and magnitude, and the picked part's model,
// gains ("how floppy") and blend speeds. Every change is an undoable command, applied live.

#include <QWidget>

#include "document.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QSlider;

namespace polyp::app {

class SecondaryPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SecondaryPanel(Document* document, QWidget* parent = nullptr);
  /// Shows the settings of this part (part = -1: none picked).
  void setPart(int creature, int part);

 private:
  void refresh();
  void commitScene();
  void commitPart();

  Document* document_;
  int creature_ = -1, part_ = -1;
  bool refreshing_ = false;
  QCheckBox* sceneEnabled_;
  QSlider* magnitude_;
  QGroupBox* partBox_;
  QCheckBox* partEnabled_;
  QComboBox* model_;
  QSlider* inducedGain_;
  QSlider* ownGain_;
  QDoubleSpinBox* blendLow_;
  QDoubleSpinBox* blendHigh_;
};

}  // namespace polyp::app
