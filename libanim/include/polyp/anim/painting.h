#pragma once
/// Painted strokes (issue 6): what the user painted in Model mode, kept in the scene so the shape
/// can be rebuilt and rigged again. Plain data; libmodel turns it into a mesh.

#include <Eigen/Core>
#include <vector>

#include "polyp/anim/types.h"

namespace polyp::anim {

struct PaintStroke {
  std::vector<Eigen::Vector2d> points;  ///< in the view plane: world = origin + x·right + y·up
  double width = 10.0;                  ///< brush diameter (ignored for an outline)
  /// The brush diameter at each point (a tapering tentacle); empty: `width` all along.
  std::vector<double> widths;
  /// The stroke's identity, kept through edits (the part rigged from it keeps its motion); −1
  /// until the scene gives it one.
  int id = -1;
  bool outline = false;  ///< a closed outline: the region inside it
  Vec3 origin = Vec3::Zero();
  Vec3 right = Vec3::UnitX();
  Vec3 up = Vec3::UnitY();
  bool operator==(const PaintStroke&) const = default;
};

}  // namespace polyp::anim
