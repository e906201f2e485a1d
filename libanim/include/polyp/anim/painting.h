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
  bool outline = false;                 ///< a closed outline: the region inside it
  Vec3 origin = Vec3::Zero();
  Vec3 right = Vec3::UnitX();
  Vec3 up = Vec3::UnitY();
  bool operator==(const PaintStroke&) const = default;
};

}  // namespace polyp::anim
