#pragma once
/// Editing a painted shape after it is rigged and animated (issue 17): adding, removing or
/// repainting a stroke rebuilds the shape and the rig, and each part keeps what the user gave it
/// through its stroke (Part::paintStroke).

#include <vector>

#include "polyp/anim/creature.h"
#include "polyp/model/rig/stroke_rig.h"

namespace polyp::model {

/// `old` rigged again from `painting` (its shape `mesh`, rigPainted): the part of each stroke that
/// remains keeps its name, kind, rigidity, secondary settings and motion — the motion as it was
/// when the part's chain is unchanged (the same bytes in the file), else re-derived from its
/// recorded stroke on the new chain (the effector kept, or the tip when the chain is shorter);
/// groups keep the parts that remain. What could not be kept goes to `report`. The creature's
/// name and placement are kept.
anim::Creature repaintCreature(const anim::Creature& old, const std::vector<PaintStroke>& painting,
                               const TriangleMesh& mesh, RigReport* report = nullptr,
                               const Progress& progress = {});

/// The painting without the strokes of these ids (unknown ids: Error naming them).
std::vector<PaintStroke> withoutStrokes(const std::vector<PaintStroke>& painting,
                                        const std::vector<int>& ids);

}  // namespace polyp::model
