#pragma once
// The user's preferences (Edit → Preferences, kept in QSettings): autosave interval, the brush
// width and frame rate new scenes start with, the playback speed, what the window opens on, and the
// budget of a foreign file's reader (plugin/contained_read.h).

#include <QDialog>

#include "polyp/plugin/contained_read.h"

class QCheckBox;
class QDoubleSpinBox;
class QSpinBox;

namespace polyp::app {

struct Preferences {
  int autosaveSeconds = 60;                               ///< 0: no autosave
  double brushWidth = 12.0;                               ///< new scenes
  double exportFps = 30.0;                                ///< new scenes
  double playbackSpeed = 1.0;                             ///< at start
  bool startWithDemo = true;                              ///< else an empty scene, to paint
  double importMemoryGB = plugin::ReadLimits{}.memoryGB;  ///< foreign files' readers may add this much
  double importSeconds = plugin::ReadLimits{}.seconds;    ///< … and run this long
  plugin::ReadLimits importLimits() const { return {importMemoryGB, importSeconds}; }
  static Preferences load();
  void save() const;
  bool operator==(const Preferences&) const = default;
};

class PreferencesDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PreferencesDialog(const Preferences& current, QWidget* parent = nullptr);
  Preferences value() const;

 private:
  QSpinBox* autosave_;
  QDoubleSpinBox* brush_;
  QDoubleSpinBox* fps_;
  QDoubleSpinBox* speed_;
  QCheckBox* demo_;
  QDoubleSpinBox* importMemory_;
  QSpinBox* importSeconds_;
};

}  // namespace polyp::app
