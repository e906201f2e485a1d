#pragma once
// The timeline (report Fig. 29): the scene time and loop on a ruler, and under it one row per
// animated part with its cycles drawn as bars on their own timeline — where each cycle starts and
// how long it plays (retimed by the scene loop, warped when synchronized). Clicking the ruler
// seeks; clicking a row selects its part; dragging a row's bars sideways shifts when its cycles
// start (every selected part with it, keeping their offsets), one undo step per drag.

#include <QWidget>
#include <optional>
#include <vector>

#include "document.h"

namespace polyp::app {

class Timeline : public QWidget {
  Q_OBJECT
 public:
  explicit Timeline(Document* document, QWidget* parent = nullptr);

  /// One animated part: its cycles start at `start` + k × `cycle` (scene seconds).
  struct Row {
    int creature = 0, part = 0;
    QString name;
    double start = 0.0;  ///< scene time a cycle starts (any one of them)
    double cycle = 0.0;  ///< scene seconds per cycle, as it plays
    /// Not led by the part's own drawn stroke (a clip, a wave, a travel, per-joint motions only):
    /// drawn in the clip's colour.
    bool keyframed = false;
  };
  const std::vector<Row>& rows() const { return rows_; }
  /// The widget x of a scene time, and back.
  double xOf(double t) const;
  double timeAt(double x) const;
  /// The widget y of row i's centre.
  int rowY(std::size_t i) const;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override { return {200, kRuler + kRow}; }

  static constexpr int kRuler = 22, kRow = 16, kLabel = 120;
  /// The area the last paint covered (a time tick repaints the cursor's strips only).
  QRect lastPainted() const { return lastPainted_; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  void rebuildRows();
  void seek(double x);
  /// The strip the time cursor covers at x.
  QRect cursorStrip(double x) const;
  /// A time tick: the old and the new cursor strips repainted, nothing else.
  void moveCursor();

  Document* document_;
  std::vector<Row> rows_;
  bool scrubbing_ = false;
  double cursorX_ = -1.0;
  QRect lastPainted_;
  /// A drag of a row's bars: the parts it shifts (every layer of each, as a timing tool does), their
  /// leads' start times at the press, where it began.
  struct Shift {
    int creature = 0;
    std::vector<std::pair<int, double>> starts;
    double pressedAt = 0.0;
    int session = 0;
  };
  std::optional<Shift> shift_;
};

}  // namespace polyp::app
