#pragma once
// The Properties dock: what is selected (a part or a group), the part's own settings (rigid),
// its timing (where its cycle starts, how long it plays) and orientation (the turn about its
// rest axis), then its motion processing and secondary motion (MotionPanel, SecondaryPanel).
// Timing and orientation apply to every selected part with a motion, so a group is edited at
// once; every change is one undoable command (a spin-box drag merges into one step).

#include <QWidget>

#include "document.h"

class QCheckBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;

namespace polyp::app {

class MotionPanel;
class SecondaryPanel;

class PropertiesPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PropertiesPanel(Document* document, QWidget* parent = nullptr);
  MotionPanel* motion() { return motion_; }
  SecondaryPanel* secondary() { return secondary_; }

 signals:
  void statusMessage(const QString& text);

 private:
  void refresh();
  /// The selected parts that have a motion (the active one first).
  std::vector<int> animatedSelection() const;
  void commitTiming();
  void commitOrientation();
  void commitRigid(bool rigid);
  void commitInner(bool inner);
  /// What moves the part beyond bending: its deformation, wave, travel, per-joint motions.
  static QString movesText(const anim::Part& part);

  Document* document_;
  bool refreshing_ = false;
  QLabel* title_;
  QGroupBox* partBox_;
  QLabel* partInfo_;
  QCheckBox* rigid_;
  QCheckBox* inner_;
  QLabel* moves_;  ///< what moves the part beyond its drawn motion: wave, travel, per-joint motions
  QGroupBox* timingBox_;
  QDoubleSpinBox* start_;
  QLabel* cycle_;
  QGroupBox* orientationBox_;
  QDoubleSpinBox* angle_;
  QLabel* mirror_;
  MotionPanel* motion_;
  SecondaryPanel* secondary_;
  int timingSession_ = 0, angleSession_ = 0;
};

}  // namespace polyp::app
