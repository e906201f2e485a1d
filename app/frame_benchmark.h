#pragma once
// `polyp --benchmark-frames N`: plays N frames as fast as the window can show them, in the normal
// window with its docks and aids, and measures each at the buffer swap (issue 15).

#include <QObject>
#include <QString>
#include <functional>
#include <vector>

namespace polyp::app {

class MainWindow;

/// Medians over the measured frames, in milliseconds, and the frame rate over all of them.
struct FrameReport {
  int frames = 0;
  double fps = 0.0;
  double frame = 0.0;  ///< swap to swap, as the user gets it (the fps pass)
  /// The stages come from a second pass of as many frames with the GL finished in each paint, so
  /// each stage's time is its own: that pass's frame, and the stages.
  double frameFinished = 0.0;
  double evaluate = 0.0;  ///< anim::evaluate
  double skin = 0.0;      ///< skinning and normals into the VTK arrays
  double aids = 0.0;      ///< the aids' geometry
  double render = 0.0;    ///< VTK's render and the copy into Qt's framebuffer, the GL finished
  double widgets = 0.0;   ///< the rest of the frame: Qt's widgets (docks, time label), composing, swapping
  int width = 0, height = 0, parts = 0;
  /// The report as one line of JSON.
  QString json() const;
};

/// Plays the scene as the window plays it (its 16 ms clock, so at most about 60 frames a second)
/// and measures `frames` swaps of the viewport after `warmup` unmeasured ones (the rate), then as
/// many with the GL finished in each paint (the stages), then calls `done` with the report.
class FrameBenchmark : public QObject {
  Q_OBJECT
 public:
  FrameBenchmark(MainWindow* window, int frames, std::function<void(const FrameReport&)> done,
                 int warmup = 10);
  void start();

 private:
  void onSwap();

  MainWindow* window_;
  int frames_, warmup_, seen_ = 0;
  std::function<void(const FrameReport&)> done_;
  bool finishing_ = false;
  FrameReport report_;
  qint64 lastSwap_ = 0, firstMeasured_ = 0;
  std::vector<double> frame_, evaluate_, skin_, aids_, render_, widgets_;
};

}  // namespace polyp::app
