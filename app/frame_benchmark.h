#pragma once
// `polyp --benchmark-frames N`: plays N frames as fast as the window can show them, in the normal
// window with its docks and aids, and measures each as the view hands it to the window (issue 15).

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
  double frame = 0.0;     ///< frame to frame, as the user gets it
  double evaluate = 0.0;  ///< anim::evaluate
  double skin = 0.0;      ///< skinning and normals into the VTK arrays
  double aids = 0.0;      ///< the aids' geometry
  double render = 0.0;    ///< VTK's render, the GL finished, and reading the picture back
  double widgets = 0.0;   ///< the rest of the frame: Qt's widgets (docks, time label) and showing them
  int width = 0, height = 0, parts = 0;
  long triangles = 0;  ///< the creatures' triangles drawn in the last frame (in motion)
  /// The report as one line of JSON.
  QString json() const;
};

/// Plays the scene as the window plays it (its 16 ms clock, so at most about 60 frames a second)
/// and measures `frames` frames of the viewport after `warmup` unmeasured ones, then calls `done`
/// with the report. The stages are each frame's own: reading the picture back waits for the GL.
class FrameBenchmark : public QObject {
  Q_OBJECT
 public:
  FrameBenchmark(MainWindow* window, int frames, std::function<void(const FrameReport&)> done,
                 int warmup = 10);
  void start();

 private:
  void onFrame();

  MainWindow* window_;
  int frames_, warmup_, seen_ = 0;
  std::function<void(const FrameReport&)> done_;
  FrameReport report_;
  qint64 lastFrame_ = 0, firstMeasured_ = 0;
  std::vector<double> frame_, evaluate_, skin_, aids_, render_, widgets_;
};

}  // namespace polyp::app
