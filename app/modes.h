#pragma once
// The three modes of the window (Model → Rig → Animate): each has its toolbar and a status-bar
// hint saying what a drag does there; the mode also chooses the viewport's tool (Model paints,
// Rig and Animate pick joints and draw motions).

#include <QObject>
#include <QString>
#include <array>

class QAction;
class QActionGroup;
class QMainWindow;
class QToolBar;

namespace polyp::app {

class Viewport;

enum class Mode { Model = 0, Rig = 1, Animate = 2 };

class Modes : public QObject {
  Q_OBJECT
 public:
  /// Builds the Modes toolbar (Ctrl+1/2/3) and the Rig and Animate toolbars from the window's
  /// actions (found by object name); `modelBar` is the existing Model toolbar.
  Modes(QMainWindow* window, Viewport* viewport, QToolBar* modelBar);

  Mode mode() const { return mode_; }
  void setMode(Mode mode);
  QToolBar* toolBar(Mode mode) const { return bars_[static_cast<std::size_t>(mode)]; }
  /// What to do in a mode, shown in the status bar when it is entered.
  static QString hint(Mode mode);

 signals:
  void modeChanged(Mode mode);
  void statusMessage(const QString& text);

 private:
  QToolBar* barOf(const QString& title, const char* name, const std::initializer_list<const char*>& actions);

  QMainWindow* window_;
  Viewport* viewport_;
  Mode mode_ = Mode::Animate;
  std::array<QToolBar*, 3> bars_{};
  std::array<QAction*, 3> switches_{};
};

}  // namespace polyp::app
