#include "frame_benchmark.h"

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>

#include "main_window.h"
#include "viewport.h"

namespace polyp::app {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

qint64 nowNs() {
  static QElapsedTimer clock;
  if (!clock.isValid()) clock.start();
  return clock.nsecsElapsed();
}

}  // namespace

QString FrameReport::json() const {
  const auto ms = [](double v) { return QString::number(v, 'f', 3); };
  return QString("{\"frames\": %1, \"fps\": %2, \"window\": [%3, %4], \"parts\": %5, \"triangles\": %6, ")
             .arg(frames)
             .arg(fps, 0, 'f', 2)
             .arg(width)
             .arg(height)
             .arg(parts)
             .arg(triangles) +
         "\"median_ms\": {\"frame\": " + ms(frame) + ", \"evaluate\": " + ms(evaluate) +
         ", \"skin\": " + ms(skin) + ", \"aids\": " + ms(aids) + ", \"render\": " + ms(render) +
         ", \"widgets\": " + ms(widgets) + "}}";
}

FrameBenchmark::FrameBenchmark(MainWindow* window, int frames, std::function<void(const FrameReport&)> done,
                               int warmup)
    : QObject(window), window_(window), frames_(frames), warmup_(warmup), done_(std::move(done)) {}

void FrameBenchmark::start() {
  if (!window_->viewport()->levelOfDetailReady()) {  // frames as they are once the window is ready
    QTimer::singleShot(50, this, &FrameBenchmark::start);
    return;
  }
  connect(window_->viewport(), &Viewport::frameDrawn, this, &FrameBenchmark::onFrame);
  lastFrame_ = nowNs();
  window_->document()->setPlaying(true);  // played as the user plays it: the window's own clock
  window_->viewport()->update();
}

void FrameBenchmark::onFrame() {
  const qint64 now = nowNs();
  const double frame = static_cast<double>(now - lastFrame_) * 1e-6;
  lastFrame_ = now;
  ++seen_;
  if (seen_ == warmup_) firstMeasured_ = now;
  if (seen_ > warmup_) {
    const Viewport::FrameStages& s = window_->viewport()->frameStages();
    frame_.push_back(frame);
    evaluate_.push_back(s.evaluate);
    skin_.push_back(s.skin);
    aids_.push_back(s.aids);
    render_.push_back(s.render);
    widgets_.push_back(std::max(0.0, frame - s.evaluate - s.skin - s.aids - s.render));
  }
  if (static_cast<int>(frame_.size()) < frames_) return;
  disconnect(window_->viewport(), &Viewport::frameDrawn, this, &FrameBenchmark::onFrame);
  window_->document()->setPlaying(false);
  FrameReport& r = report_;
  r.frames = static_cast<int>(frame_.size());
  r.fps = r.frames / (static_cast<double>(now - firstMeasured_) * 1e-9);
  r.frame = median(frame_);
  r.evaluate = median(evaluate_);
  r.skin = median(skin_);
  r.aids = median(aids_);
  r.render = median(render_);
  r.widgets = median(widgets_);
  r.width = window_->viewport()->width();
  r.height = window_->viewport()->height();
  r.parts = window_->document()->scene().partCount();
  r.triangles = window_->viewport()->trianglesDrawn();  // in motion, at the level of detail it drew
  done_(r);
}

}  // namespace polyp::app
