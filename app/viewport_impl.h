#pragma once
// The viewport's private state, shared by its rendering (viewport.cpp) and its pointer input
// (viewport_input.cpp).

#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <QElapsedTimer>
#include <QWidget>
#include <cmath>
#include <memory>
#include <optional>

#include "aids.h"
#include "scene_actors.h"
#include "viewport.h"

namespace polyp::app {

using anim::Vec3;

inline constexpr double kJointPickPixels = 12.0;  // a click this close to a joint grabs it

struct Viewport::Impl {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCellPicker> picker;
  std::unique_ptr<SceneActors> actors;
  anim::ScenePose pose;
  std::optional<anim::ScenePose> rest;  ///< the rest pose, made when first shown after a change
  AidGeometry aidGeometry;              ///< the viewport aids of the pose shown
  Pick pick;

  /// The stroke being drawn: in the plane through the effector facing the camera (report §3.2.1).
  struct Drawing {
    Pick on;
    int edit = -1;  ///< -1: a new motion; else the StrokeEdit::Kind being drawn
    Vec3 planePoint, planeNormal;
    anim::RigidTransform partFrame;  ///< the part's root frame at the press (the stroke's frame)
    QElapsedTimer clock;
    double startTime = 0.0;
    anim::Stroke stroke;
    std::vector<Vec3> world;
    std::vector<QPointF> screen;  ///< the pointer's path (widget), drawn over the picture
  };
  std::optional<Drawing> drawing;

  enum class Drag { None, Orbit, Pan, Zoom, Lasso, Gradient, Handle, Paint };
  Drag drag = Drag::None;
  QPointF last, pressed;
  /// The press's event time (ms, from the window system): strokes are timed by their events, not
  /// by when a busy window got round to them.
  quint64 pressedAt = 0;
  Tool tool = Tool::Draw;
  /// A press on a part that becomes a selection click when the pointer hardly moves.
  Pick pending;
  Qt::KeyboardModifiers pendingModifiers;
  std::vector<QPointF> lasso;    ///< widget points of the loop being drawn
  std::vector<Vec3> lassoWorld;  ///< the same on the focal plane, to show it
  Vec3 planePoint, planeNormal;  ///< the view plane a gradient stroke or handle moves in
  QElapsedTimer gradientClock;
  anim::PaintStroke paint;        ///< the brush stroke being painted
  std::vector<double> pressures;  ///< a pen's pressure at each of its points (1 for a mouse)
  anim::Stroke gradient;          ///< world
  std::vector<Vec3> trail;        ///< world points of the gradient or brush stroke being drawn

  /// Whether the pointer has left the 4-pixel disc round where it was pressed since the press.
  bool wandered = false;
  bool moved(const QPointF& p) const { return std::hypot(p.x() - pressed.x(), p.y() - pressed.y()) > 4.0; }
  /// A press is a click only if the pointer never left the disc (a loop that comes home is a stroke).
  bool click(const QPointF& p) const { return !wandered && !moved(p); }
  Vec3 viewDirection() {
    double d[3];
    renderer->GetActiveCamera()->GetDirectionOfProjection(d);
    return Vec3(d[0], d[1], d[2]).normalized();
  }
  Vec3 focalPoint() {
    double f[3];
    renderer->GetActiveCamera()->GetFocalPoint(f);
    return Vec3(f[0], f[1], f[2]);
  }
  /// The point under a widget position on the plane through `point` facing the camera.
  std::optional<Vec3> onViewPlane(const QPointF& at, const QWidget* w, const Vec3& point,
                                  const Vec3& normal) {
    const auto [origin, direction] = ray(toDisplay(at, w));
    const double denominator = direction.dot(normal);
    if (std::abs(denominator) < 1e-9) return std::nullopt;
    return origin + direction * ((point - origin).dot(normal) / denominator);
  }

  /// Display coordinates (VTK: device pixels, origin bottom-left) of a widget position.
  Eigen::Vector2d toDisplay(const QPointF& p, const QWidget* w) const {
    const double dpr = w->devicePixelRatioF();
    return {p.x() * dpr, (w->height() - p.y()) * dpr};
  }
  /// The world ray under a display point, as (origin, unit direction).
  std::pair<Vec3, Vec3> ray(const Eigen::Vector2d& display) {
    double world[2][4];
    for (int k = 0; k < 2; ++k) {
      renderer->SetDisplayPoint(display.x(), display.y(), k);
      renderer->DisplayToWorld();
      renderer->GetWorldPoint(world[k]);
      for (int i = 0; i < 3; ++i) world[k][i] /= world[k][3];
    }
    const Vec3 a(world[0][0], world[0][1], world[0][2]), b(world[1][0], world[1][1], world[1][2]);
    return {a, (b - a).normalized()};
  }
};

}  // namespace polyp::app
