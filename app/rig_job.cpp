#include "rig_job.h"

#include <QFileInfo>
#include <QProgressDialog>
#include <QThread>
#include <QTimer>

#include <filesystem>

#include "polyp/model/rig/repaint.h"
#include "polyp/model/rig/rig.h"
#include "polyp/model/rig/stroke_rig.h"
#include "polyp/plugin/contained_read.h"
#include "polyp/plugin/registry.h"
#include "preferences.h"

namespace polyp::app {

RigJob::RigJob(QWidget* window) : QObject(window), window_(window) {}

RigJob::~RigJob() {
  if (thread_) {
    cancel_ = true;
    thread_->wait();
  }
}

bool RigJob::start(const QString& path) {
  const std::filesystem::path file = path.toStdString();
  path_ = path;
  const plugin::Importer* importer = plugin::Registry::instance().importerFor(file);
  if (!importer) {
    if (thread_) return false;
    error_ = tr("no importer reads %1 files").arg(QFileInfo(path).suffix());
    label_ = QFileInfo(path).fileName();
    cancelled_ = false;
    QMetaObject::invokeMethod(
        this, [this] { emit failed(label_ + ": " + error_, false); }, Qt::QueuedConnection);
    return true;
  }
  if (thread_) return false;
  repainting_ = false;
  painted_ = false;
  const plugin::ReadLimits limits = Preferences::load().importLimits();
  return run(QFileInfo(path).fileName(), [this, file, limits](const model::Progress& progress) {
    std::vector<std::string> notes;
    anim::Scene scene = plugin::readScene(file, notes, progress, limits);  // contained where foreign
    for (const auto& line : notes) notes_ << QString::fromStdString(line);
    return scene;
  });
}

bool RigJob::startRepaint(const anim::Creature& creature, const model::TriangleMesh& mesh,
                          const std::vector<anim::PaintStroke>& painting) {
  if (thread_) return false;
  path_ = tr("the repainted shape");
  repainting_ = true;
  painted_ = false;
  return run(path_, [this, creature, mesh, painting](const model::Progress& progress) {
    model::RigReport report;
    anim::Scene scene;
    scene.painting = painting;
    scene.creatures.push_back(model::repaintCreature(creature, painting, mesh, &report, progress));
    for (const auto& line : report.notes) notes_ << QString::fromStdString("rig: " + line);
    return scene;
  });
}

bool RigJob::startPainted(const model::TriangleMesh& mesh, const std::vector<anim::PaintStroke>& painting) {
  if (thread_) return false;
  path_ = tr("the painted shape");
  repainting_ = false;
  painted_ = true;
  return run(path_, [this, mesh, painting](const model::Progress& progress) {
    model::RigReport report;
    anim::Scene scene;
    scene.painting = painting;
    // One part per stroke, the hierarchy as painted (stroke_rig.h).
    scene.creatures.push_back(model::rigPainted(painting, mesh, "creature", {}, &report, progress));
    for (const auto& line : report.notes) notes_ << QString::fromStdString("rig: " + line);
    return scene;
  });
}

bool RigJob::run(const QString& label, std::function<anim::Scene(const model::Progress&)> work) {
  if (thread_) return false;
  cancel_ = false;
  permille_ = 0;
  stage_ = "reading";
  result_.reset();
  notes_.clear();
  error_.clear();
  cancelled_ = false;
  thread_ = QThread::create([this, work] {
    try {
      result_ = std::make_unique<anim::Scene>(work([this](double f, const char* stage) {
        permille_ = static_cast<int>(f * 1000);
        stage_ = stage;
        return !cancel_.load();
      }));
    } catch (const model::Cancelled&) {
      cancelled_ = true;
    } catch (const std::exception& e) {
      error_ = QString::fromStdString(e.what());
    }
  });
  thread_->setObjectName("rigWorker");
  label_ = label;
  dialog_ = new QProgressDialog(tr("Rigging %1…").arg(label), tr("Cancel"), 0, 1000, window_);
  dialog_->setObjectName("rigProgress");
  dialog_->setWindowTitle(tr("Import and Rig"));
  dialog_->setWindowModality(Qt::WindowModal);
  dialog_->setMinimumDuration(0);
  dialog_->setAutoClose(false);
  dialog_->setAutoReset(false);
  connect(dialog_, &QProgressDialog::canceled, this, [this] {
    cancel_ = true;
    dialog_->setLabelText(tr("Cancelling…"));
  });
  poll_ = new QTimer(this);
  connect(poll_, &QTimer::timeout, this, [this] {
    if (!dialog_) return;
    if (dialog_->wasCanceled() && !cancel_) {  // also when cancel() was called, which emits nothing
      cancel_ = true;
      dialog_->setLabelText(tr("Cancelling…"));
    }
    if (!cancel_) dialog_->setLabelText(tr("Rigging %1: %2").arg(label_, stage_.load()));
    // Last: on a modal dialog setValue() processes events, and the job may finish in there
    // (finish() deletes the dialog and clears dialog_), so nothing may touch it afterwards.
    dialog_->setValue(permille_.load());
  });
  poll_->start(50);
  connect(thread_, &QThread::finished, this, &RigJob::finish);
  thread_->start();
  dialog_->show();
  return true;
}

void RigJob::finish() {
  thread_->deleteLater();
  thread_ = nullptr;
  poll_->stop();
  poll_->deleteLater();
  poll_ = nullptr;
  dialog_->deleteLater();
  dialog_ = nullptr;
  if (result_) {
    emit succeeded(*result_, path_, notes_);
  } else {
    emit failed(cancelled_ ? tr("Rigging cancelled: nothing changed") : label_ + ": " + error_, cancelled_);
  }
}

}  // namespace polyp::app
