#include "timeline.h"

#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QUndoStack>
#include <cmath>

#include "commands.h"

namespace polyp::app {

Timeline::Timeline(Document* document, QWidget* parent) : QWidget(parent), document_(document) {
  setObjectName("timeline");
  setToolTip(
      tr("Each animated part's cycles on its own timeline: click the ruler to seek, a row to select, drag a "
         "row's bars to shift its cycles"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Minimum);
  for (const auto signal : {&Document::sceneReset, &Document::loopChanged, &Document::creatureChanged})
    connect(document_, signal, this, &Timeline::rebuildRows);
  connect(document_, &Document::motionChanged, this, &Timeline::rebuildRows);
  connect(document_, &Document::timeChanged, this, &Timeline::moveCursor);
  connect(document_, &Document::selectionChanged, this, [this] { update(); });
  rebuildRows();
}

QRect Timeline::cursorStrip(double x) const {
  return {static_cast<int>(std::floor(x)) - 3, 0, 7, height()};
}

void Timeline::moveCursor() {
  const double x = xOf(std::min(document_->time(), document_->timelineLength()));
  if (x == cursorX_) return;
  if (cursorX_ >= 0.0) update(cursorStrip(cursorX_));
  update(cursorStrip(x));
  cursorX_ = x;
}

void Timeline::rebuildRows() {
  rows_.clear();
  const anim::Scene& scene = document_->scene();
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    const auto& parts = scene.creatures[c].parts;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      Row row{static_cast<int>(c), static_cast<int>(p), QString::fromStdString(parts[p].name)};
      // The lead layer's cycles, as they play (retimed by the scene loop).
      const anim::MotionLayer* lead = parts[p].layers.lead();
      if (!lead || !parts[p].animated()) continue;
      row.start = lead->playedStart();
      row.cycle = lead->playedPeriod();
      row.keyframed = !lead->ownStroke();
      if (row.cycle > 0.0) rows_.push_back(row);
    }
  }
  updateGeometry();
  update();
}

QSize Timeline::sizeHint() const {
  return {600, kRuler + kRow * static_cast<int>(std::max<std::size_t>(rows_.size(), 1)) + 4};
}

double Timeline::xOf(double t) const {
  const double length = document_->timelineLength();
  return kLabel + (width() - kLabel - 8) * (t / length);
}

double Timeline::timeAt(double x) const {
  const double length = document_->timelineLength();
  return std::clamp((x - kLabel) / std::max(1, width() - kLabel - 8) * length, 0.0, length);
}

int Timeline::rowY(std::size_t i) const {
  return kRuler + kRow * static_cast<int>(i) + kRow / 2;
}

void Timeline::paintEvent(QPaintEvent* event) {
  lastPainted_ = event->rect();
  QPainter g(this);  // clipped to what needs painting
  g.fillRect(rect(), palette().base());
  const double length = document_->timelineLength();
  const double loop = document_->scene().loopLength;
  // The ruler: a tick every second (every 5 s on long timelines), the loop shaded.
  g.fillRect(QRectF(0, 0, width(), kRuler), palette().window());
  if (loop > 0.0)
    g.fillRect(QRectF(xOf(0.0), 2, xOf(loop) - xOf(0.0), kRuler - 4), QColor(120, 190, 230, 90));
  const double step = length > 30.0 ? 5.0 : (length > 8.0 ? 1.0 : 0.5);
  g.setPen(palette().text().color());
  for (double t = 0.0; t <= length + 1e-9; t += step) {
    const double x = xOf(t);
    g.drawLine(QPointF(x, kRuler - 6), QPointF(x, kRuler));
    if (std::fmod(t + 1e-9, step * 2.0) < 1e-6 || step >= 1.0)
      g.drawText(QPointF(x + 2, kRuler - 8), QString::number(t, 'g', 3));
  }
  g.drawText(QRectF(4, 0, kLabel - 8, kRuler), Qt::AlignVCenter,
             loop > 0.0 ? tr("loop %1 s").arg(loop) : tr("no loop"));
  // One row per animated part: alternating bars, one per cycle, from its start on.
  // Only the rows in the region to paint (the cursor's strip as the time moves), and their names
  // only where the names are: a thousand animated parts cost no more than a few.
  const Selection& selection = document_->selection();
  const QRect region = event->rect();
  const auto firstRow = static_cast<std::size_t>(std::max(0, (region.top() - kRuler) / kRow));
  const auto endRow =
      std::min(rows_.size(), static_cast<std::size_t>(std::max(0, (region.bottom() - kRuler) / kRow + 1)));
  const bool names = region.left() < kLabel;
  for (std::size_t i = firstRow; i < endRow; ++i) {
    const Row& row = rows_[i];
    const int y = rowY(i) - kRow / 2;
    const bool selected = row.creature == selection.creature && selection.contains(row.part);
    if (selected) g.fillRect(QRectF(0, y, width(), kRow), palette().highlight().color().lighter(170));
    g.setPen(palette().text().color());
    if (names)
      g.drawText(QRectF(4, y, kLabel - 8, kRow), Qt::AlignVCenter | Qt::AlignLeft,
                 g.fontMetrics().elidedText(row.name, Qt::ElideRight, kLabel - 8));
    const double first = row.start - std::ceil(row.start / row.cycle) * row.cycle;  // ≤ 0
    int k = 0;
    for (double t = first; t < length && k < 10000; t += row.cycle, ++k) {
      const double a = std::max(0.0, t), b = std::min(length, t + row.cycle);
      if (b <= a) continue;
      const QColor colour =
          row.keyframed ? QColor(170, 170, 200) : (k % 2 ? QColor(236, 150, 120) : QColor(246, 190, 160));
      g.fillRect(QRectF(xOf(a), y + 3, xOf(b) - xOf(a), kRow - 6), colour);
      if (t >= 0.0) {  // a cycle starts here
        g.setPen(QColor(150, 60, 40));
        g.drawLine(QPointF(xOf(t), y + 2), QPointF(xOf(t), y + kRow - 2));
      }
    }
  }
  // The current time, across everything.
  g.setPen(QPen(QColor(220, 40, 40), 2));
  const double x = xOf(std::min(document_->time(), length));
  g.drawLine(QPointF(x, 0), QPointF(x, height()));
  cursorX_ = x;
}

void Timeline::seek(double x) {
  document_->setPlaying(false);
  document_->setTime(timeAt(x));
}

void Timeline::mousePressEvent(QMouseEvent* event) {
  const QPointF p = event->position();
  scrubbing_ = p.y() < kRuler;
  if (scrubbing_) {
    seek(p.x());
    return;
  }
  const int i = static_cast<int>((p.y() - kRuler) / kRow);
  if (i < 0 || i >= static_cast<int>(rows_.size())) return;
  const Row& row = rows_[static_cast<std::size_t>(i)];
  const Selection& current = document_->selection();
  if (!(current.creature == row.creature && current.contains(row.part))) {
    Selection s;
    s.creature = row.creature;
    s.parts = {row.part};
    s.active = row.part;
    document_->setSelection(s);
  }
  if (p.x() < kLabel) return;
  // Dragging the bars shifts the selected animated parts' cycles.
  Shift shift{row.creature, {}, timeAt(p.x()), document_->nextDragSession()};
  const auto& parts = document_->scene().creatures[static_cast<std::size_t>(row.creature)].parts;
  for (const int part : document_->selection().parts) {
    if (const anim::MotionLayer* lead = parts[static_cast<std::size_t>(part)].layers.lead())
      shift.starts.emplace_back(part, lead->start());
  }
  if (!shift.starts.empty()) shift_ = std::move(shift);
}

void Timeline::mouseReleaseEvent(QMouseEvent*) {
  shift_.reset();
  scrubbing_ = false;
}

void Timeline::mouseMoveEvent(QMouseEvent* event) {
  if (!(event->buttons() & Qt::LeftButton)) return;
  if (scrubbing_) {
    seek(event->position().x());
    return;
  }
  if (!shift_) return;
  const double length = document_->timelineLength();
  const double dt =
      (event->position().x() - xOf(shift_->pressedAt)) / std::max(1, width() - kLabel - 8) * length;
  const auto& parts = document_->scene().creatures[static_cast<std::size_t>(shift_->creature)].parts;
  anim::MotionChanges changes;
  for (const auto& [part, start] : shift_->starts) {
    const anim::MotionStack& layers = parts[static_cast<std::size_t>(part)].layers;
    if (layers.empty()) return;  // changed under the drag
    changes.emplace_back(part, layers.startingAt(start + dt));
  }
  document_->undoStack()->push(new SetMotionsCommand(
      document_, shift_->creature, changes, tr("Shift cycles by %1 s").arg(dt, 0, 'f', 2), shift_->session));
}

}  // namespace polyp::app
