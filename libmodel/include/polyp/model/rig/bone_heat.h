#pragma once
/// Skin weights by bone heat (Baran & Popović 2007): each bone's weight is the steady heat over
/// the surface when that bone heats the vertices that see it nearest, −Δw + Hw = Hp, with the
/// cotangent Laplacian; one sparse factorization, one solve per bone (Eigen).

#include <vector>

#include "polyp/anim/creature.h"
#include "polyp/model/core/mesh.h"
#include "polyp/model/core/progress.h"

namespace polyp::model {

class SurfaceQueries;

/// A bone: the segment from a joint to the next one of its chain, moved by that joint.
struct Bone {
  anim::Vec3 a, b;
  std::uint32_t joint;  ///< creature-wide joint index
};

/// Fills skin.joints and skin.weights (at most 4 influences per vertex, non-negative, summing to
/// 1) for the mesh's vertices. `surface` tests visibility (a bone hidden behind the surface
/// does not heat a vertex); may be null to skip the test.
void boneHeatWeights(const TriangleMesh& mesh, const std::vector<Bone>& bones, const SurfaceQueries* surface,
                     anim::SkinBinding& skin, const Progress& progress = {});

/// The closest point of segment [a, b] to p.
anim::Vec3 closestOnSegment(const anim::Vec3& p, const anim::Vec3& a, const anim::Vec3& b);

}  // namespace polyp::model
