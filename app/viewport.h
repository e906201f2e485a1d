#pragma once

#include <algorithm>
// The 3D view: a VTK render window drawn in an offscreen GL context and shown by a plain widget
// (its picture read back into an image), showing the skinned creatures at the document's time;
// mouse camera and stroke drawing. Not a QOpenGLWidget: one of those makes Qt compose the whole
// window through GL each frame, which on software GL cost more than the 3D view itself.

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>
#include <memory>

#include "document.h"
#include "polyp/anim/evaluate.h"

class QOffscreenSurface;
class QOpenGLContext;

namespace polyp::app {

class Viewport : public QWidget {
  Q_OBJECT
 public:
  explicit Viewport(Document* document, QWidget* parent = nullptr);
  ~Viewport() override;

  /// Widget coordinates (logical pixels) of a joint (creature-wide numbering) at the shown pose.
  QPointF jointScreenPosition(int creature, int joint) const;
  /// The pose currently shown.
  const anim::ScenePose& pose() const;
  /// Fits the camera to the whole scene (key F), looking along -`from` (default: from the front,
  /// a little above).
  void frameAll();
  void frameAll(const anim::Vec3& from);
  /// The view's camera (saved with a project), and setting it back.
  anim::ViewCamera camera() const;
  void setCamera(const anim::ViewCamera& camera);
  /// Shows or hides a part's surface (the outliner's eye; a view setting, not an edit).
  void setPartHidden(int creature, int part, bool hidden) { setPartsHidden(creature, {part}, hidden); }
  /// The same for several parts at once (a group): one redraw, one partsHiddenChanged.
  void setPartsHidden(int creature, const std::vector<int>& parts, bool hidden);
  bool partHidden(int creature, int part) const;
  /// What the view shows besides the surfaces (View menu): joint dots, each animated part's
  /// trajectory in its moving frame, its effector and current target, part colours (else one
  /// clay colour), and the rest pose instead of the animated one.
  struct Aids {
    bool joints = true, trajectories = true, effectors = true, partColours = true, restPose = false;
  };
  const Aids& aids() const { return aids_; }
  void setAids(const Aids& aids);
  /// Points of the trajectories shown, and effectors shown (0 when hidden).
  long trajectoryPoints() const;
  long effectorsShown() const;
  /// Re-evaluates and redraws the pose at the document's time (after an edit).
  void refresh() { updatePose(); }

  /// Milliseconds the last pose update and the last paint spent in each stage of a frame.
  struct FrameStages {
    double evaluate = 0.0;  ///< anim::evaluate at the document's time
    double skin = 0.0;      ///< skinning, normals, copies into the VTK arrays
    double aids = 0.0;      ///< the aids' geometry (trajectories, effectors, targets)
    double render = 0.0;    ///< VTK's render (uploads included) and reading the picture back
  };
  const FrameStages& frameStages() const { return stages_; }
  /// The multisampling of the last frame: none while the scene plays or a drag is under way
  /// (software GL spends most of a frame on it), up to 8 for the still picture (what the GL grants).
  int multiSamples() const;
  /// Whether the level of detail drawn in motion is made for every creature (SceneActors: it is
  /// made beside the window after each rebuild; until then frames in motion draw every triangle).
  bool levelOfDetailReady() const;
  /// Triangles of the creatures drawn in the last frame.
  long trianglesDrawn() const;
  /// How many times the creatures' triangles were uploaded (a new pose uploads only vertices).
  long triangleUploads() const;
  /// Paints that drew the scene, and paints that only moved the stroke being drawn over the last
  /// picture (while drawing, the scene is drawn at most half the time).
  long sceneFrames() const { return sceneFrames_; }
  long overlayFrames() const { return overlayFrames_; }
  /// The joint picked for drawing, as (creature, part, joint), or part = -1.
  struct Pick {
    int creature = -1, part = -1, joint = -1;
  };
  Pick picked() const;
  /// Renders the view now and returns its picture (device pixels), as shown.
  QImage grabFramebuffer();
  /// Points of the parent's ghost shown while drawing (0 when none).
  long ghostPoints() const;
  /// The ghost's points (world): the parent's effector over one cycle as it plays.
  std::vector<anim::Vec3> ghostPath() const;

  /// What a left drag does. Draw (the default): on a joint, draw a motion; a click selects (shift
  /// adds, ctrl toggles); Ctrl-drag on empty space lassoes. Lasso: every left drag lassoes.
  /// Gradient: the next drag draws a world-space stroke for the timing tool (then back to Draw).
  /// Paint: every left drag paints a brush stroke (Model mode) in the view plane through the
  /// surface under its start, or through the focal point on empty space.
  enum class Tool { Draw, Lasso, Gradient, Paint };
  Tool tool() const;
  void setTool(Tool tool);
  void setBrushWidth(double width) { brushWidth_ = width; }
  double brushWidth() const { return brushWidth_; }
  /// The brush's width at the end of a stroke, as a fraction of its width at the start (1: no
  /// taper); a pen's pressure scales the width too, point by point.
  void setBrushTaper(double fraction) { brushTaper_ = std::clamp(fraction, 0.05, 1.0); }
  double brushTaper() const { return brushTaper_; }
  /// Paint closed outlines (the region inside each loop) instead of brush strokes.
  void setPaintOutline(bool outline) { paintOutline_ = outline; }
  bool paintOutline() const { return paintOutline_; }
  /// Strokes drawn from joints make waves (the Wave tool): the drawing preview shows what plays.
  void setDrawsWaves(bool waves) { drawsWaves_ = waves; }
  /// Where a world point appears, in widget coordinates.
  QPointF screenPosition(const anim::Vec3& world) const;
  /// The camera's right direction and focal point (world).
  anim::Vec3 viewRight() const;
  anim::Vec3 focalPoint() const;
  /// Lassoes with a closed loop of widget points (as a mouse lasso does); `add` keeps the selection.
  void lasso(const std::vector<QPointF>& loop, bool add);

 signals:
  /// A stroke was drawn (part rest frame, seconds from the press); startTime = scene time at the press.
  /// `edit`: -1 for a new motion, else the StrokeEdit::Kind of a fix drawn over the existing one
  /// (Ctrl-drag continues it, Ctrl+Shift-drag redraws it from the current time).
  void strokeDrawn(int creature, int part, int effector, const anim::Stroke& stroke, double startTime,
                   int edit);
  void statusMessage(const QString& text);
  /// A joint was picked (a press on it or on its part).
  void pickChanged(const Viewport::Pick& pick);
  void toolChanged(Viewport::Tool tool);
  /// Parts of a creature were shown or hidden (setPartsHidden).
  void partsHiddenChanged(int creature);
  /// A brush stroke was painted (Tool::Paint).
  void painted(const anim::PaintStroke& stroke);
  /// The gradient stroke of the timing tool was drawn (world, seconds from the press).
  void gradientDrawn(const anim::Stroke& worldStroke);
  /// The target handle is being dragged to a new world position (many per drag), then released.
  void handleDragged(const anim::Vec3& position);
  void handleReleased();
  /// A frame of the view was drawn (the end of each paint; the window shows it right after).
  void frameDrawn();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void rebuildScene();
  /// Makes the view's GL context current (created at the first call); false if GL is unavailable.
  bool makeCurrent();
  /// Renders the scene with VTK and reads the picture into frame_.
  void renderFrame();
  void showPaintedShape();
  Pick pickAt(const QPointF& position);
  void finishLasso(bool add);
  void clickPart(const Pick& pick, Qt::KeyboardModifiers modifiers);
  // A left press starts one of these drags (viewport_input.cpp).
  void beginGradient();
  void beginPaint(const QPointF& position, double pressure);
  void beginLasso(const QPointF& position);
  void beginDrawing(const Pick& on, bool shift, bool ctrl);
  /// Poses the scene at the document's time and shows it (poseScene, then a paint).
  void updatePose();
  void poseScene();
  void updateAids();
  struct Impl;
  std::unique_ptr<Impl> d_;
  Document* document_;
  double brushWidth_ = 12.0;
  double brushTaper_ = 1.0;
  bool paintOutline_ = false;
  bool drawsWaves_ = false;
  Aids aids_;
  std::vector<std::vector<bool>> hidden_;  ///< per creature, per part
  FrameStages stages_;
  int requestedSamples_ = -1;
  QOffscreenSurface* surface_ = nullptr;
  QOpenGLContext* context_ = nullptr;
  bool glFailed_ = false;
  QImage frame_;              ///< the last picture rendered (device pixels)
  bool posePending_ = false;  ///< the time moved while drawing: pose at the next scene frame
  double sceneCostMs_ = 0.0;  ///< what the last scene frame took (pose and render)
  QElapsedTimer sinceScene_;
  QTimer sceneDue_;  ///< the next scene frame while drawing, when the overlay went first
  long sceneFrames_ = 0, overlayFrames_ = 0;
};

}  // namespace polyp::app
