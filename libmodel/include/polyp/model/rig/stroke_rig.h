#pragma once
/// Rigging a painted shape from its strokes (issue 17): the user already said what the parts are.
/// Each brush stroke is a part along its own path (an outline, along the longest path of its
/// region's skeleton), its parent the earlier stroke it starts on (in whose paint its first point
/// lies deepest; a stroke drawn toward the shape is turned round), so the hierarchy has the depth
/// painted. A detail's joints start where it leaves its parent's surface. Each vertex belongs to
/// the stroke whose paint is strongest there (its convolution field); a stroke with no vertex of
/// its own (painted inside another) makes no part, its details going to its parent. Weights by
/// bone heat, as for any mesh: seamless across the blends.

#include <string>
#include <vector>

#include "polyp/anim/creature.h"
#include "polyp/model/rig/rig.h"
#include "polyp/model/shape/paint.h"

namespace polyp::model {

/// `mesh` is paintedShape(strokes). Parts are named "body" (the first stroke) and
/// "limb_<stroke id>", and carry their stroke's id (Part::paintStroke; strokes without an id are
/// numbered by their place). Throws Error when no stroke makes a part, Cancelled on cancel.
anim::Creature rigPainted(const std::vector<PaintStroke>& strokes, const TriangleMesh& mesh,
                          const std::string& name = "creature", const RigOptions& options = {},
                          RigReport* report = nullptr, const Progress& progress = {});

}  // namespace polyp::model
