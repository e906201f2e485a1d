#pragma once
// The picked part's motion: how its stroke was processed (clean path, cycle extraction, loop
// mode, speed) and whether it is synchronized to its parent. Changing an option re-derives the
// trajectory from the raw stroke, as one undoable command; a choice the stroke cannot take is
// refused with a message and the motion stays as it was.

#include <QWidget>

#include "document.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace polyp::app {

class MotionPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MotionPanel(Document* document, QWidget* parent = nullptr);
  void setPart(int creature, int part);

 signals:
  void statusMessage(const QString& text);

 private:
  void refresh();
  void commit();

  Document* document_;
  int creature_ = -1, part_ = -1;
  bool refreshing_ = false;
  QLabel* title_;
  QCheckBox* cleanPath_;
  QCheckBox* extract_;
  QComboBox* loop_;
  QComboBox* deform_;
  QDoubleSpinBox* speed_;
  QCheckBox* sync_;
};

}  // namespace polyp::app
