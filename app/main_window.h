#pragma once
// The main window: viewport, playback bar (play/pause, time slider), File and Edit menus.

#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>
#include <optional>

#include "document.h"
#include "polyp/model/scenes/stroke_log.h"

class QLabel;
class QSlider;
class QDoubleSpinBox;
class QAction;
class QMenu;
class QToolBar;
class QMessageBox;

namespace polyp::app {

class Viewport;
class GroupTools;
class GroupsPanel;
class RigJob;
class FileActions;
class Outliner;
class Autosave;
class Modes;
class Timeline;
class PropertiesPanel;
class QuickTour;
struct Preferences;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

  Document* document() { return &document_; }
  Viewport* viewport() { return viewport_; }
  GroupTools* tools() { return tools_; }
  GroupsPanel* groups() { return groups_; }
  Outliner* outliner() { return outliner_; }
  Modes* modes() { return modes_; }
  Timeline* timeline() { return timeline_; }
  PropertiesPanel* properties() { return properties_; }
  /// Opens a project; on error shows a message and keeps the current scene. Returns success.
  bool openProject(const QString& path, bool interactive = true);
  /// Imports and rigs a mesh off the GUI thread, with a progress dialog (Cancel keeps the scene);
  /// on success the rigged creature replaces the scene. Returns false when a rig is running.
  bool importMesh(const QString& path, bool interactive = true);
  RigJob* rigJob() { return rigJob_; }
  FileActions* fileActions() { return fileActions_; }
  Autosave* autosave() { return autosave_; }
  /// Opens the autosave a crashed session left, as unsaved work on `original` (may be empty).
  bool recover(const QString& autosave, const QString& original);
  /// The project as it would be saved now (the scene and the current view).
  std::string projectBytes() const;
  /// Saves the project (the scene and the view) to `path` atomically; on error a message box.
  bool save(const QString& path);
  /// Opens a dropped file: a project, a prototype stroke log, or a mesh / glTF to import.
  /// Returns success (or started).
  bool openDropped(const QString& path);
  /// Replays a stroke log of the report's prototype (stroke_log.h) in its scene, as a new,
  /// unsaved scene, by `rules`; without them, interactive asks whether to play it as the prototype
  /// played it or by Polyp's rules (a box named "replayRules"), else plays it as the prototype did.
  /// A log that cannot be read, or a choice cancelled, keeps the current scene. Returns success.
  bool openStrokeLog(const QString& path, bool interactive = true,
                     std::optional<model::ReplayRules> rules = std::nullopt);
  /// The most recent projects, newest first (kept in QSettings).
  QStringList recentFiles() const;
  /// Where the example projects are (examples.json and <name>.polyp, .png): $POLYP_EXAMPLES, or
  /// the build's examples folder beside the programs; empty when there is none.
  static QString examplesFolder();
  /// Replaces the scene with the demo anemone.
  void newDemo();
  /// Replaces the scene with a demo: "anemone", "coral", "flowers" or a prototype scene ("flower", …).
  void newDemo(const QString& name);
  /// An empty scene with the preferred tool settings (brush width, frame rate).
  anim::Scene newScene() const;
  /// Saves and applies preferences (Edit → Preferences).
  void applyPreferences(const Preferences& preferences);
  /// Help → Quick Tour: opens (or reopens) the tour at its first page.
  QuickTour* showQuickTour();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildActions();
  /// File → Open Example and File → New Demo (window_files.cpp).
  void addDemoMenu(QMenu* file);
  void fillExamplesMenu(QMenu* menu);
  /// A file that could not be opened: a message box titled `title`, or the status bar when not
  /// interactive; the scene is unchanged.
  void openFailed(const QString& title, const anim::Error& error, bool interactive);
  void rigFinished(const anim::Scene& scene, const QString& path, const QStringList& notes);
  void rigFailed(const QString& reason, bool cancelled);
  /// A stroke drawn from a joint (window_motions.cpp, like the two below): the layer it makes
  /// (motion/from_stroke.h: the part's own motion bending, stretching or both, a joint's own
  /// trajectory, a travel from the root joint, a wave with the Wave tool), one undo step; with
  /// `edit` ≥ 0 a fix (StrokeEdit::Kind) of the motion the joint drives.
  void applyStroke(int creature, int part, int effector, const anim::Stroke& stroke, double startTime,
                   int edit);
  /// A fix drawn over the motion a joint drives (its own trajectory, else the part's own motion):
  /// false when there is none to fix.
  bool fixMotion(int creature, int part, int effector, const anim::Stroke& stroke, double startTime,
                 int edit);
  /// Edit → Clear Motion: the picked joint's own per-joint motion if it has one, else everything
  /// that moves the picked part (all its layers), one undo step.
  void clearPickedMotion();
  /// A stroke that cannot be used: the reason in a message box that does not block, and the
  /// status bar; the scene is unchanged.
  void strokeRefused(const QString& reason);
  QToolBar* buildModelBar();
  /// The painting changed (a stroke painted, removed): the shape rebuilt and, for a creature
  /// rigged from its strokes, rigged again with its motions kept (window_model.cpp).
  void editPainting(std::vector<anim::PaintStroke> next, const QString& what);
  void repainted(const anim::Scene& scene, const QStringList& notes);
  void removeSelectedStroke();
  void buildDocks();
  void buildViewMenu();
  void buildHelpMenu();
  void buildPlaybackBar();
  void tick();
  bool saveAs();
  bool maybeSave();
  void updateTitle();
  void rememberRecent(const QString& path);
  void fillRecentMenu();
  void syncSlider();

  Document document_;
  Viewport* viewport_ = nullptr;
  GroupTools* tools_ = nullptr;
  GroupsPanel* groups_ = nullptr;
  RigJob* rigJob_ = nullptr;
  FileActions* fileActions_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  Outliner* outliner_ = nullptr;
  Autosave* autosave_ = nullptr;
  Modes* modes_ = nullptr;
  Timeline* timeline_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  QuickTour* tour_ = nullptr;
  QMessageBox* strokeWarning_ = nullptr;
  bool importInteractive_ = true;
  QString repaintWhat_;               ///< the painting edit being rigged again
  model::TriangleMesh repaintShape_;  ///< … and its shape
  QSlider* slider_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QDoubleSpinBox* playbackSpeed_ = nullptr;
  QDoubleSpinBox* loopLength_ = nullptr;
  QAction* playAction_ = nullptr;
  QTimer timer_;
  QElapsedTimer wallClock_;
  qint64 lastTick_ = 0;
  double nextTickMs_ = 0.0;  ///< when the next frame is due (wallClock_, ms)
};

}  // namespace polyp::app
