#pragma once
/// Painting shapes (issue 6, after Matisse, Bernhardt et al. 2008): a brush stroke or a closed
/// outline drawn in a view plane → the region's 2D skeleton with its radius (distance to the
/// outline) → lifted onto the plane → a convolution surface blending locally with what is there.

#include <Eigen/Core>
#include <vector>

#include "polyp/anim/painting.h"
#include "polyp/model/shape/implicit.h"

namespace polyp::model {

/// A painted stroke (libanim data, stored in the scene).
using PaintStroke = anim::PaintStroke;

/// The region's skeleton with radii, in world space. A brush stroke: its path (resampled every
/// quarter width), radius half the width — the medial axis of the swept disc. An outline: the
/// inner edges of its straight skeleton (CGAL; the branches to the outline's corners pruned),
/// radius = distance to the outline. Throws Error for a stroke with no point, a non-positive or
/// NaN width or coordinate, or an outline that crosses itself or has under 3 points.
std::vector<SkeletonCurve> strokeSkeleton(const PaintStroke& stroke);

/// The shape of all strokes so far: one closed, manifold mesh (empty when there is no stroke).
TriangleMesh paintedShape(const std::vector<PaintStroke>& strokes, const ImplicitOptions& options = {});

/// The stroke moved along its view direction onto the surface of what `existing` paints, under
/// its first point (so a tentacle starts on the body); to the depth of the skeleton nearest the
/// line of sight where that passes just outside the surface (a start at a stroke's tip); unchanged
/// on empty space.
PaintStroke placedOnSurface(const std::vector<PaintStroke>& existing, PaintStroke stroke);

/// Gives every stroke without an id (−1) the next free one, in order.
void numberStrokes(std::vector<PaintStroke>& strokes);

/// The stroke's mirror image about the plane through `point` with normal `normal` (its view plane
/// reflected; the points stay where they are in it): mirror painting's twin.
PaintStroke mirroredStroke(PaintStroke stroke, const anim::Vec3& normal = anim::Vec3::UnitX(),
                           const anim::Vec3& point = anim::Vec3::Zero());

}  // namespace polyp::model
