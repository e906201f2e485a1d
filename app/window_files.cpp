// The main window's project files: open, save (atomically), Save As, the save prompt, Open
// Recent, drag-and-drop, recovery of an autosave, the title with its modified marker, and the
// layout saved on close.

#include <QCloseEvent>
#include <QCoreApplication>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>

#include "autosave.h"
#include "main_window.h"
#include "polyp/model/io/project_file.h"
#include "polyp/model/scenes/anemone.h"
#include "polyp/model/scenes/coral.h"
#include "polyp/model/scenes/prototype_scene.h"
#include "polyp/model/scenes/stroke_log.h"
#include "polyp/model/scenes/swimmers.h"
#include "polyp/plugin/registry.h"
#include "viewport.h"

namespace polyp::app {

QStringList MainWindow::recentFiles() const {
  return QSettings().value("files/recent").toStringList();
}

void MainWindow::rememberRecent(const QString& path) {
  QStringList recent = recentFiles();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > 10) recent.removeLast();
  QSettings().setValue("files/recent", recent);
}

void MainWindow::fillRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = recentFiles();
  for (const QString& path : recent) {
    QAction* a = recentMenu_->addAction(QFileInfo(path).fileName(), this, [this, path] {
      if (maybeSave()) openProject(path);
    });
    a->setToolTip(path);
    a->setEnabled(QFileInfo::exists(path));
  }
  if (recent.isEmpty()) recentMenu_->addAction(tr("(none yet)"))->setEnabled(false);
  recentMenu_->addSeparator();
  recentMenu_->addAction(tr("&Clear the List"), this, [] { QSettings().remove("files/recent"); });
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls() && event->mimeData()->urls().size() == 1 &&
      event->mimeData()->urls().first().isLocalFile())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = event->mimeData()->urls().first().toLocalFile();
  event->acceptProposedAction();
  openDropped(path);
}

bool MainWindow::openDropped(const QString& path) {
  if (!maybeSave()) return false;
  if (path.endsWith(".polyp", Qt::CaseInsensitive)) return openProject(path);
  if (path.endsWith(".json", Qt::CaseInsensitive)) return openStrokeLog(path);
  if (!plugin::Registry::instance().importerFor(path.toStdString())) {
    statusBar()->showMessage(
        tr("Cannot open %1: drop a .polyp project, a prototype stroke log, a mesh or a skinned glTF")
            .arg(path));
    return false;
  }
  return importMesh(path);
}

bool MainWindow::openProject(const QString& path, bool interactive) {
  try {
    anim::Scene scene = model::loadProject(path.toStdString());
    document_.reset(std::move(scene), path);
    rememberRecent(path);
    return true;
  } catch (const anim::Error& e) {
    openFailed(tr("Cannot open project"), e, interactive);
    return false;
  }
}

void MainWindow::openFailed(const QString& title, const anim::Error& error, bool interactive) {
  if (interactive)
    QMessageBox::warning(this, title, QString::fromStdString(error.what()));
  else
    statusBar()->showMessage(QString::fromStdString(error.what()));
}

namespace {

/// Asks how to play a replayed log; nullopt when cancelled.
std::optional<model::ReplayRules> askReplayRules(QWidget* parent, const QString& path) {
  QMessageBox box(QMessageBox::Question, MainWindow::tr("Replay a Log"),
                  MainWindow::tr("How should %1 play?").arg(QFileInfo(path).fileName()), QMessageBox::Cancel,
                  parent);
  box.setObjectName("replayRules");
  box.setInformativeText(MainWindow::tr(
      "As the prototype played it: what the log's author saw — its stroke filter, every stroke "
      "back and forth, each cycle on its own timeline, its secondary motion.\n"
      "By Polyp's rules: closed strokes stay loops, the cycles fit one seamless loop, Polyp's "
      "secondary motion."));
  QPushButton* prototype =
      box.addButton(MainWindow::tr("As the &Prototype Played It"), QMessageBox::AcceptRole);
  prototype->setObjectName("replayAsPrototype");
  QPushButton* polyp = box.addButton(MainWindow::tr("By P&olyp's Rules"), QMessageBox::AcceptRole);
  polyp->setObjectName("replayByPolyp");
  box.setDefaultButton(prototype);
  box.button(QMessageBox::Cancel)->setObjectName("replayCancel");
  box.exec();
  if (box.clickedButton() == prototype) return model::ReplayRules::Prototype;
  if (box.clickedButton() == polyp) return model::ReplayRules::Polyp;
  return std::nullopt;
}

}  // namespace

bool MainWindow::openStrokeLog(const QString& path, bool interactive,
                               std::optional<model::ReplayRules> rules) {
  try {
    const model::StrokeLog log = model::loadStrokeLog(path.toStdString());
    if (!rules) rules = interactive ? askReplayRules(this, path) : model::ReplayRules::Prototype;
    if (!rules) return false;
    model::ReplayReport report;
    anim::Scene scene = model::replayStrokeLog(log, &report, *rules);
    scene.tools = newScene().tools;
    document_.reset(std::move(scene), {});  // a new scene: saving asks where
    const QString summary =
        tr("Replayed %1 on %2: %3 strokes, %4 pastes, %5 deletes; %6 parts animated, %7")
            .arg(QString::fromStdString(log.source), QString::fromStdString(log.scene))
            .arg(report.strokes)
            .arg(report.pastes)
            .arg(report.deletes)
            .arg(report.animated.size())
            .arg(*rules == model::ReplayRules::Polyp
                     ? tr("by Polyp's rules")
                     : tr("as the prototype played it (no loop: set one on the toolbar to fit its cycles)"));
    statusBar()->showMessage(summary);
    if (!report.refused.empty() && interactive) {
      QStringList lines;
      for (const auto& line : report.refused) lines << QString::fromStdString(line);
      QMessageBox::information(this, tr("Some actions were not replayed"),
                               summary + "\n\n" + lines.join('\n'));
    }
    return true;
  } catch (const anim::Error& e) {
    openFailed(tr("Cannot replay the log"), e, interactive);
    return false;
  }
}

void MainWindow::addDemoMenu(QMenu* file) {
  QMenu* examples = file->addMenu(tr("Open E&xample"));
  examples->setObjectName("examplesMenu");
  connect(examples, &QMenu::aboutToShow, this, [this, examples] { fillExamplesMenu(examples); });
  fillExamplesMenu(examples);
  QMenu* demos = file->addMenu(tr("New &Demo"));
  demos->setObjectName("demoMenu");
  demos
      ->addAction(tr("&Coral (three levels)"), this,
                  [this] {
                    if (maybeSave()) newDemo("coral");
                  })
      ->setObjectName("demo_coral");
  demos
      ->addAction(tr("&Flowers (three on a bed)"), this,
                  [this] {
                    if (maybeSave()) newDemo("flowers");
                  })
      ->setObjectName("demo_flowers");
  const std::pair<const char*, QString> swimmers[] = {{"euglena", tr("&Euglena (swims, beats, inner parts)")},
                                                      {"jellyfish", tr("&Jellyfish (pulses as it swims)")}};
  for (const auto& [name, title] : swimmers) {
    QAction* a = demos->addAction(title, this, [this, demo = QString(name)] {
      if (maybeSave()) newDemo(demo);
    });
    a->setObjectName(QString("demo_") + name);
  }
  demos->addSection(tr("The report's scenes"));
  for (const auto& scene : model::prototypeSceneNames()) {
    const QString name = QString::fromStdString(model::prototypeDemoName(scene));
    QAction* a = demos->addAction(QString::fromStdString(scene), this, [this, name] {
      if (maybeSave()) newDemo(name);
    });
    a->setObjectName("demo_" + name);
  }
}

QString MainWindow::examplesFolder() {
  const QByteArray env = qgetenv("POLYP_EXAMPLES");
  if (!env.isEmpty()) return QString::fromLocal8Bit(env);
  // Built beside the programs: <build>/app/polyp and <build>/app/cli/polyp-cli, <build>/examples.
  for (const char* up : {"/../examples", "/../../examples"}) {
    const QString folder = QDir::cleanPath(QCoreApplication::applicationDirPath() + up);
    if (QFileInfo::exists(folder + "/examples.json")) return folder;
  }
  return {};
}

void MainWindow::fillExamplesMenu(QMenu* menu) {
  menu->clear();
  const QString folder = examplesFolder();
  QFile index(folder + "/examples.json");
  const QJsonArray examples = index.open(QIODevice::ReadOnly)
                                  ? QJsonDocument::fromJson(index.readAll())["examples"].toArray()
                                  : QJsonArray{};
  for (const auto& item : examples) {
    const QJsonObject e = item.toObject();
    const QString name = e["name"].toString(), path = folder + "/" + name + ".polyp";
    const QString title = e["title"].toString();
    QAction* a = menu->addAction(QIcon(folder + "/" + name + ".png"), title, this, [this, path, title] {
      if (!maybeSave()) return;
      try {  // a new scene to change and save anywhere: the example itself stays as it is
        document_.reset(model::loadProject(path.toStdString()), {});
        statusBar()->showMessage(tr("Example: %1. Press Space to play").arg(title));
      } catch (const anim::Error& error) {
        openFailed(tr("Cannot open the example"), error, true);
      }
    });
    a->setObjectName("example_" + name);
    a->setToolTip(tr("%1 stroke(s), %2 tool click(s)").arg(e["strokes"].toInt()).arg(e["clicks"].toInt()));
    a->setEnabled(QFileInfo::exists(path));
  }
  if (examples.isEmpty()) menu->addAction(tr("(the examples are not built: make)"))->setEnabled(false);
}

void MainWindow::newDemo(const QString& name) {
  anim::Scene scene = newScene();
  if (name == "anemone") {
    scene.creatures.push_back(model::buildAnemone({}));
  } else if (name == "coral") {
    scene.creatures.push_back(model::buildCoral({}));
  } else {  // the flower bed, a swimmer or one of the report's scenes, seen from their own camera
    anim::Scene built = name == "flowers"     ? model::buildFlowerBed(3)
                        : name == "euglena"   ? model::buildEuglena()
                        : name == "jellyfish" ? model::buildJellyfish()
                                              : model::buildPrototypeScene(name.toStdString());
    scene.creatures = std::move(built.creatures);
    scene.camera = built.camera;
    scene.loopLength = built.loopLength;
  }
  document_.reset(std::move(scene), {});
}

std::string MainWindow::projectBytes() const {
  anim::Scene scene = document_.scene();
  scene.camera = viewport_->camera();  // the view and the tools are saved with the project
  scene.tools.brushWidth = viewport_->brushWidth();
  scene.tools.paintOutline = viewport_->paintOutline();
  return model::serializeProject(scene);
}

bool MainWindow::recover(const QString& autosave, const QString& original) {
  try {
    anim::Scene scene = model::loadProject(autosave.toStdString());
    document_.reset(std::move(scene), original);
    document_.undoStack()->resetClean();  // recovered work is not saved yet
    QFile::remove(autosave);
    updateTitle();
    statusBar()->showMessage(tr("Recovered the autosaved work: save it to keep it"));
    return true;
  } catch (const anim::Error& e) {
    statusBar()->showMessage(
        tr("The autosave could not be recovered: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

bool MainWindow::save(const QString& path) {
  QSaveFile file(path);
  const std::string bytes = projectBytes();
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes.data(), static_cast<qint64>(bytes.size())) < 0 ||
      !file.commit()) {
    QMessageBox::warning(this, tr("Cannot save project"), tr("%1: %2").arg(path, file.errorString()));
    return false;
  }
  document_.setPath(path);
  document_.undoStack()->setClean();
  autosave_->discard();
  rememberRecent(path);
  updateTitle();
  statusBar()->showMessage(tr("Saved %1").arg(path), 4000);
  return true;
}

bool MainWindow::saveAs() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), document_.path(),
                                              tr("Polyp projects (*.polyp)"));
  if (path.isEmpty()) return false;
  if (!path.endsWith(".polyp")) path += ".polyp";
  return save(path);
}

bool MainWindow::maybeSave() {
  if (document_.undoStack()->isClean()) return true;
  const auto answer =
      QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to this scene?"),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return document_.path().isEmpty() ? saveAs() : save(document_.path());
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (maybeSave()) {
    autosave_->finish();  // a clean exit: nothing to recover next time
    QSettings settings;   // the layout comes back next time
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    event->accept();
  } else {
    event->ignore();
  }
}

void MainWindow::updateTitle() {
  const auto& creatures = document_.scene().creatures;
  const QString demo =
      tr("Demo %1").arg(creatures.empty() ? QString() : QString::fromStdString(creatures[0].name));
  const QString name = document_.path().isEmpty() ? demo : QFileInfo(document_.path()).fileName();
  setWindowTitle(tr("%1[*] — Polyp").arg(name));
  setWindowModified(!document_.undoStack()->isClean());
}

}  // namespace polyp::app
