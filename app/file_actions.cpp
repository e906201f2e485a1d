#include "file_actions.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>

#include "document.h"
#include "offscreen.h"
#include "polyp/model/core/progress.h"
#include "polyp/plugin/registry.h"
#include "viewport.h"

namespace polyp::app {

FileActions::FileActions(Document* document, Viewport* viewport, QWidget* window)
    : QObject(window), document_(document), viewport_(viewport), window_(window) {}

void FileActions::fail(const QString& title, const QString& text, bool interactive) {
  if (interactive) QMessageBox::warning(window_, title, text);
  emit message(text);
}

void FileActions::buildMenu(QMenu* file) {
  QAction* exportAction = file->addAction(tr("&Export…"), this, [this] {
    QStringList filters;
    for (const auto* e : plugin::Registry::instance().exporters()) {
      QStringList patterns;
      for (const auto& x : e->extensions()) patterns << "*" + QString::fromStdString(x);
      filters << QString::fromStdString(e->description()) + " (" + patterns.join(' ') + ")";
    }
    const QString path = QFileDialog::getSaveFileName(window_, tr("Export"), {}, filters.join(";;"));
    if (!path.isEmpty()) exportTo(path);
  });
  exportAction->setObjectName("exportScene");
  exportAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  exportAction->setToolTip(
      tr("glTF with skeleton, weights and the loop (Blender, three.js), the current "
         "frame as OBJ/PLY/STL, or a format a plugin adds"));
  QAction* render = file->addAction(tr("&Render Loop…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        window_, tr("Render Loop"), {},
        tr("MP4 video (*.mp4);;GIF animation (*.gif);;PNG frames in a folder (*)"));
    if (!path.isEmpty()) renderTo(path, 960, 720);
  });
  render->setObjectName("renderLoop");
  render->setToolTip(
      tr("Render the loop from this view: PNG frames into a folder, or a video when ffmpeg is "
         "installed"));
}

bool FileActions::exportTo(const QString& path, bool interactive) {
  const std::filesystem::path file = path.toStdString();
  try {
    const plugin::Exporter& exporter = plugin::exporterFor(file);
    QApplication::setOverrideCursor(Qt::WaitCursor);
    plugin::ExportOptions options;
    options.time = document_->time();
    options.fps = document_->scene().tools.exportFps;
    try {
      exporter.write(document_->scene(), file, options);
    } catch (...) {
      QApplication::restoreOverrideCursor();
      throw;
    }
    QApplication::restoreOverrideCursor();
    emit message(tr("Exported %1 (%2)")
                     .arg(QFileInfo(path).fileName(), QString::fromStdString(exporter.description())));
    return true;
  } catch (const anim::Error& e) {
    fail(tr("Cannot export"), QString::fromStdString(e.what()), interactive);
    return false;
  }
}

bool FileActions::renderTo(const QString& target, int width, int height, bool interactive) {
  const std::filesystem::path out = target.toStdString();
  RenderOptions options;
  options.fps = document_->scene().tools.exportFps;
  options.width = width;
  options.height = height;
  anim::Scene scene = document_->scene();
  scene.camera = viewport_->camera();
  const auto [first, last] = renderedFrames(scene, options);
  QProgressDialog progress(tr("Rendering %1 frames…").arg(last - first + 1), tr("Cancel"), 0, 1000, window_);
  progress.setObjectName("renderProgress");
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(300);
  try {
    const std::size_t frames = app::renderTo(scene, out, options, [&](double f) {
      progress.setValue(static_cast<int>(f * 1000));
      if (f >= 1.0 && isVideo(out))
        progress.setLabelText(tr("Encoding %1…").arg(QFileInfo(target).fileName()));
      QApplication::processEvents();
      return !progress.wasCanceled();
    });
    viewport_->update();
    emit message(tr("Rendered %1 frames into %2").arg(frames).arg(target));
    return true;
  } catch (const model::Cancelled&) {
    emit message(tr("Rendering cancelled"));
    return false;
  } catch (const anim::Error& e) {
    fail(tr("Cannot render"), QString::fromStdString(e.what()), interactive);
    return false;
  }
}

}  // namespace polyp::app
