#pragma once
// Import (and rig) a file off the GUI thread (issues 6, 7): repair, skeleton, parts, weights, with a
// progress dialog whose Cancel stops it between steps; the scene changes only when it succeeds.

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>

#include <functional>

#include "polyp/anim/scene.h"
#include "polyp/model/core/mesh.h"
#include "polyp/model/core/progress.h"

class QProgressDialog;
class QThread;
class QTimer;

namespace polyp::app {

class RigJob : public QObject {
  Q_OBJECT
 public:
  explicit RigJob(QWidget* window);
  ~RigJob() override;
  /// Starts importing `path` through the importer plugin for its extension (OBJ, OFF, PLY, STL:
  /// repaired and rigged; glTF: its skin and clip); false when a job is already running.
  bool start(const QString& path);
  /// Starts rigging a painted shape; the result keeps `painting` so the shape can be rebuilt.
  bool startPainted(const model::TriangleMesh& mesh, const std::vector<anim::PaintStroke>& painting);
  /// Starts rigging a painted creature again after an edit of its painting (repaint.h: the parts
  /// of remaining strokes keep their motion); the result holds the new painting and creature.
  bool startRepaint(const anim::Creature& creature, const model::TriangleMesh& mesh,
                    const std::vector<anim::PaintStroke>& painting);
  /// Whether the running (or last) job is a repaint.
  bool repainting() const { return repainting_; }
  /// Whether the last job rigged the scene's own painting (startPainted).
  bool painted() const { return painted_; }
  bool running() const { return thread_ != nullptr; }
  /// The progress dialog while running (for tests), else null.
  QProgressDialog* dialog() const { return dialog_; }

 signals:
  /// The rigged scene, with what repair and rig did (one line each).
  void succeeded(const anim::Scene& scene, const QString& path, const QStringList& notes);
  /// Failed (the reason) or cancelled (cancelled = true); nothing changed.
  void failed(const QString& reason, bool cancelled);

 private:
  void finish();
  bool run(const QString& label, std::function<anim::Scene(const model::Progress&)> work);

  QWidget* window_;
  QThread* thread_ = nullptr;
  QProgressDialog* dialog_ = nullptr;
  QTimer* poll_ = nullptr;
  QString path_, label_;
  std::atomic<bool> cancel_{false};
  std::atomic<int> permille_{0};
  std::atomic<const char*> stage_{"reading"};
  // Written by the worker, read after it finished.
  std::unique_ptr<anim::Scene> result_;
  QStringList notes_;
  QString error_;
  bool cancelled_ = false;
  bool repainting_ = false;
  bool painted_ = false;
};

}  // namespace polyp::app
