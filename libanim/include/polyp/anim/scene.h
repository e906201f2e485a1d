#pragma once
/// The scene: creatures and the scene clock.

#include <optional>
#include <vector>

#include "polyp/anim/creature.h"
#include "polyp/anim/painting.h"

namespace polyp::anim {

/// Where the view looked from when the project was saved (the app restores it on open).
struct ViewCamera {
  Vec3 position = Vec3(0, 0, 1);
  Vec3 focalPoint = Vec3::Zero();
  Vec3 viewUp = Vec3::UnitY();
  double viewAngle = 30.0;  ///< degrees, vertical
  bool operator==(const ViewCamera&) const = default;
};

/// The app's tool settings saved with a project (version 6): the brush, the export frame rate.
struct ToolSettings {
  double brushWidth = 12.0;   ///< Model mode brush diameter
  bool paintOutline = false;  ///< paint closed outlines instead of brush strokes
  double exportFps = 30.0;    ///< clip and frame rate of exports and renders
  bool operator==(const ToolSettings&) const = default;
};

struct Scene {
  std::vector<Creature> creatures;
  double loopLength = 0.0;  ///< seconds; 0 = no scene-wide loop yet
  SceneSecondary secondary;
  /// The strokes painted in Model mode, in order (the shape is derived from them).
  std::vector<PaintStroke> painting;
  /// The saved view, when there is one (version 6 files).
  std::optional<ViewCamera> camera;
  ToolSettings tools;

  int partCount() const;
  int jointCount() const;
  std::size_t vertexCount() const;
};

}  // namespace polyp::anim
