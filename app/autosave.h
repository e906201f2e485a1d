#pragma once
// Autosave and recovery (issue 7): while there are unsaved changes, the scene is written every
// interval beside the user's file (".<name>.autosave.polyp", never over it) or, for an untitled
// scene, into the application's data folder. A session lock records the running process and its
// autosave; a lock left by a process that is gone means the last session crashed, and its
// autosave can be recovered.

#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <string>

namespace polyp::app {

class Document;

class Autosave : public QObject {
  Q_OBJECT
 public:
  /// `serialize` gives the bytes to write (the scene with the current camera).
  Autosave(Document* document, std::function<std::string()> serialize, QObject* parent = nullptr);
  ~Autosave() override;

  /// Where the current document autosaves.
  QString path() const;
  void setInterval(int milliseconds) { timer_.setInterval(milliseconds); }
  /// The autosave interval (Preferences); 0 or less turns autosave off.
  void setIntervalSeconds(int seconds);
  /// Writes the autosave now when there are unsaved changes; true when written.
  bool saveNow();
  /// After a save, an open or a new scene: the autosave is out of date, remove it.
  void discard();
  /// A clean exit: removes the autosave and the session lock.
  void finish();

  /// What a crashed session left: its autosave and the file it belonged to (empty if untitled).
  struct Recovery {
    QString autosave, file;
  };
  /// The recovery a stale lock points at (its process is gone and its autosave exists), or
  /// nothing (autosave empty).
  static Recovery recoverable();
  static QString lockPath();

 private:
  void writeLock() const;
  Document* document_;
  std::function<std::string()> serialize_;
  QTimer timer_;
  QString written_;  ///< the autosave file this session wrote last
};

}  // namespace polyp::app
