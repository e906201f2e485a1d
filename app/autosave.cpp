#include "autosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QSettings>
#include <QStandardPaths>
#include <QUndoStack>

#include "document.h"

namespace polyp::app {

namespace {
QString dataFolder() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(dir);
  return dir;
}
}  // namespace

Autosave::Autosave(Document* document, std::function<std::string()> serialize, QObject* parent)
    : QObject(parent), document_(document), serialize_(std::move(serialize)) {
  connect(&timer_, &QTimer::timeout, this, [this] { saveNow(); });
  setIntervalSeconds(QSettings().value("autosave/intervalSeconds", 60).toInt());
  writeLock();
}

void Autosave::setIntervalSeconds(int seconds) {
  if (seconds <= 0) {
    timer_.stop();
    return;
  }
  timer_.start(std::max(5, seconds) * 1000);
}

Autosave::~Autosave() = default;

QString Autosave::lockPath() {
  return dataFolder() + "/session.lock";
}

QString Autosave::path() const {
  const QString file = document_->path();
  if (file.isEmpty()) return dataFolder() + "/untitled.autosave.polyp";
  const QFileInfo info(file);
  return info.dir().filePath("." + info.completeBaseName() + ".autosave.polyp");
}

void Autosave::writeLock() const {
  QSaveFile lock(lockPath());
  const QJsonObject o{{"pid", static_cast<qint64>(QCoreApplication::applicationPid())},
                      {"autosave", written_},
                      {"file", document_->path()}};
  if (lock.open(QIODevice::WriteOnly)) {
    lock.write(QJsonDocument(o).toJson());
    lock.commit();
  }
}

bool Autosave::saveNow() {
  if (document_->undoStack()->isClean()) return false;
  const QString target = path();
  const std::string bytes = serialize_();
  QSaveFile file(target);  // atomic: a crash mid-write leaves the previous autosave
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes.data(), static_cast<qint64>(bytes.size())) < 0 ||
      !file.commit())
    return false;
  if (!written_.isEmpty() && written_ != target) QFile::remove(written_);
  written_ = target;
  writeLock();
  return true;
}

void Autosave::discard() {
  if (!written_.isEmpty()) QFile::remove(written_);
  written_.clear();
  writeLock();
}

void Autosave::finish() {
  discard();
  QFile::remove(lockPath());
  timer_.stop();
}

Autosave::Recovery Autosave::recoverable() {
  QFile lock(lockPath());
  if (!lock.open(QIODevice::ReadOnly)) return {};
  const QJsonObject o = QJsonDocument::fromJson(lock.readAll()).object();
  const qint64 pid = o.value("pid").toInteger();
  const bool alive = pid > 0 && (pid == QCoreApplication::applicationPid() ||
                                 QFileInfo::exists(QString("/proc/%1").arg(pid)));
  const QString autosave = o.value("autosave").toString();
  if (alive || autosave.isEmpty() || !QFileInfo::exists(autosave)) return {};
  return {autosave, o.value("file").toString()};
}

}  // namespace polyp::app
