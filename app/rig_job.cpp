#include "rig_job.h"

#include <QFileInfo>
#include <QProgressDialog>
#include <QThread>
#include <QTimer>

#include "polyp/model/mesh_io.h"
#include "polyp/model/mesh_repair.h"
#include "polyp/model/rig.h"

namespace polyp::app {

RigJob::RigJob(QWidget* window) : QObject(window), window_(window) {}

RigJob::~RigJob() {
  if (thread_) {
    cancel_ = true;
    thread_->wait();
  }
}

bool RigJob::start(const QString& path) {
  const std::string file = path.toStdString();
  path_ = path;
  return run(QFileInfo(path).fileName(),
             [this, file] {
               model::RepairReport repairs;
               stage_ = "repairing";
               model::TriangleMesh mesh = model::repairMesh(model::readMesh(file), &repairs);
               for (const auto& line : repairs.fixes) notes_ << QString::fromStdString("repair: " + line);
               return mesh;
             },
             QFileInfo(path).completeBaseName().toStdString(), {});
}

bool RigJob::startPainted(const model::TriangleMesh& mesh, const std::vector<anim::PaintStroke>& painting) {
  path_ = tr("the painted shape");
  return run(
      path_, [mesh] { return mesh; }, "creature", painting);
}

bool RigJob::run(const QString& label, std::function<model::TriangleMesh()> makeMesh, std::string name,
                 std::vector<anim::PaintStroke> painting) {
  if (thread_) return false;
  cancel_ = false;
  permille_ = 0;
  stage_ = "reading";
  result_.reset();
  notes_.clear();
  error_.clear();
  cancelled_ = false;
  thread_ = QThread::create([this, makeMesh, name, painting] {
    try {
      const model::TriangleMesh mesh = makeMesh();
      model::RigReport report;
      auto scene = std::make_unique<anim::Scene>();
      scene->painting = painting;
      scene->creatures.push_back(model::rigMesh(mesh, name, {}, &report, [this](double f, const char* stage) {
        permille_ = static_cast<int>(f * 1000);
        stage_ = stage;
        return !cancel_.load();
      }));
      for (const auto& line : report.notes) notes_ << QString::fromStdString("rig: " + line);
      result_ = std::move(scene);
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
    dialog_->setValue(permille_.load());
    if (!cancel_) dialog_->setLabelText(tr("Rigging %1: %2").arg(label_, stage_.load()));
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
