#pragma once
// File → Export, Render Loop (issue 7): the scene out through the exporter plugins (glTF, the
// current frame as a mesh, any format a plugin adds) and rendered offscreen to PNG frames or a
// video, with progress and cancel.

#include <QObject>
#include <QString>

class QMenu;
class QWidget;

namespace polyp::app {

class Document;
class Viewport;

class FileActions : public QObject {
  Q_OBJECT
 public:
  FileActions(Document* document, Viewport* viewport, QWidget* window);

  /// Adds Export… and Render Loop… to `file`.
  void buildMenu(QMenu* file);
  /// Exports to `path` through the plugin for its extension (mesh formats: the current frame).
  /// On error: a message box when interactive, else the status bar; returns success.
  bool exportTo(const QString& path, bool interactive = true);
  /// Renders the loop as PNG frames into a folder, or as a video (.mp4, .gif), from the current
  /// view, with a progress dialog whose Cancel stops it. Returns success.
  bool renderTo(const QString& target, int width, int height, bool interactive = true);

 signals:
  void message(const QString& text);

 private:
  void fail(const QString& title, const QString& text, bool interactive);
  Document* document_;
  Viewport* viewport_;
  QWidget* window_;
};

}  // namespace polyp::app
