#pragma once
// Shared helpers of the GUI tests: showing the window, mouse strokes, frame comparison, artifacts.

#include <QAction>
#include <QDir>
#include <QDoubleSpinBox>
#include <QImage>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>
#include <QtTest>
#include <functional>

#include "main_window.h"
#include "viewport.h"

namespace gui_test {

/// Fraction of pixels that differ noticeably between two frames of the same size.
inline double differingFraction(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return 1.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
  qint64 differing = 0;
  for (int row = 0; row < x.height(); ++row) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
    for (int col = 0; col < x.width(); ++col) {
      const int d = std::abs(qRed(p[col]) - qRed(q[col])) + std::abs(qGreen(p[col]) - qGreen(q[col])) +
                    std::abs(qBlue(p[col]) - qBlue(q[col]));
      differing += d > 30;
    }
  }
  return static_cast<double>(differing) / (static_cast<double>(x.width()) * x.height());
}

/// Compares a frame with tests/baselines/NAME (written instead when POLYP_UPDATE_BASELINES is
/// set). Software GL (Mesa) renders the same pixels run after run; the tolerance absorbs
/// driver-level noise: a mean difference under 2 of 255 per channel and under 1% of pixels off by
/// more than 24. Returns an empty string on a match, else what differs.
inline QString baselineMismatch(const QImage& frame, const QString& name) {
  const QString path = QString(POLYP_SOURCE_DIR) + "/tests/baselines/" + name;
  if (qEnvironmentVariableIsSet("POLYP_UPDATE_BASELINES")) frame.save(path);
  const QImage baseline(path);
  if (baseline.isNull()) return "no baseline at " + path;
  if (baseline.size() != frame.size())
    return QString("size %1×%2, baseline %3×%4")
        .arg(frame.width())
        .arg(frame.height())
        .arg(baseline.width())
        .arg(baseline.height());
  const QImage a = frame.convertToFormat(QImage::Format_RGB32),
               b = baseline.convertToFormat(QImage::Format_RGB32);
  double sum = 0.0;
  int off = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
      const int dr = std::abs(p.red() - q.red()), dg = std::abs(p.green() - q.green()),
                db = std::abs(p.blue() - q.blue());
      sum += (dr + dg + db) / 3.0;
      off += std::max({dr, dg, db}) > 24 ? 1 : 0;
    }
  }
  const double pixels = static_cast<double>(a.width()) * a.height();
  if (sum / pixels >= 2.0) return QString("%1: mean difference %2").arg(name).arg(sum / pixels);
  if (off / pixels >= 0.01) return QString("%1: %2 pixels differ").arg(name).arg(off);
  return {};
}

/// Shows the window and lets it paint its first frames.
inline bool shown(polyp::app::MainWindow& window) {
  window.show();
  if (!QTest::qWaitForWindowExposed(&window)) return false;
  QTest::qWait(250);
  return true;
}

/// A mouse stroke on the viewport: press at `from`, `steps` moves of `step` `ms` apart, release.
inline void drag(polyp::app::Viewport* viewport, QPointF from, QPointF step, int steps,
                 Qt::KeyboardModifiers modifiers = {}, int ms = 20) {
  QTest::mousePress(viewport, Qt::LeftButton, modifiers, from.toPoint());
  // Stamped `ms` apart (strokes are timed by their events' times), and waited for, so the scene
  // plays on as a hand would see it.
  for (int k = 1; k <= steps; ++k) {
    QTest::qWait(ms);
    QTest::mouseMove(viewport, (from + k * step).toPoint(), ms);
  }
  QTest::mouseRelease(viewport, Qt::LeftButton, modifiers, (from + steps * step).toPoint());
}

/// A new empty scene with a body painted: a stroke of width 24 up the middle of the view.
inline void paintBody(polyp::app::MainWindow& window) {
  polyp::app::Viewport* viewport = window.viewport();
  window.findChild<QAction*>("newEmptyScene")->trigger();
  window.findChild<QDoubleSpinBox*>("brushWidth")->setValue(24.0);
  const QSize size = viewport->size();
  drag(viewport, QPointF(size.width() * 0.5, size.height() * 0.78), QPointF(0.0, -size.height() * 0.35 / 12),
       12);
}

inline void saveArtifact(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("POLYP_ARTIFACTS", QDir::tempPath());
  QDir().mkpath(dir);
  image.save(dir + "/" + name);
}

/// The OpenGL format VTK needs; call in initTestCase before any window exists.
inline void useVtkSurfaceFormat() {
  QStandardPaths::setTestModeEnabled(true);  // never read or write the user's settings
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(format);
}

/// Runs `way`, answering with `answer` the modal message box it raises that `matches` (looked
/// for every 20 ms while it runs): whether such a box came.
inline bool answeringBox(const std::function<void()>& way, const std::function<bool(QMessageBox&)>& matches,
                         const std::function<void(QMessageBox&)>& answer) {
  bool asked = false;
  QTimer poll;
  poll.setInterval(20);
  QObject::connect(&poll, &QTimer::timeout, [&] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || !matches(*box)) return;
    asked = true;
    answer(*box);
  });
  poll.start();
  way();
  poll.stop();
  return asked;
}

}  // namespace gui_test
