#pragma once
/// A coarser drawing of a skinned mesh, for the frames a viewer shows in motion: triangles over a
/// subset of the mesh's own vertices (half-edge collapses move no vertex, so the skinning and the
/// normals of the full mesh serve it as they are).

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "polyp/anim/creature.h"

namespace polyp::model {

/// About `keep` (0–1] of the skin's triangles, numbered as the skin's vertices, chosen by
/// quadric error (OpenMesh's decimater). Vertices where two parts meet and vertices on a border
/// never go, so each triangle lies in one part and the seams and outlines stay where they are.
/// Triangles OpenMesh cannot take (around non-manifold edges) are kept as they are. The same
/// triangles for keep ≥ 1, a skin too small to simplify, or when `cancel` is set meanwhile (it
/// takes about 30 µs a triangle: a viewer runs it beside its window).
std::vector<std::array<std::uint32_t, 3>> coarserTriangles(const anim::SkinBinding& skin, double keep,
                                                           const std::atomic<bool>* cancel = nullptr);

/// One level of detail: the share of the skin's triangles asked for, and how far a collapse may
/// go: how far a triangle may turn; how far apart the skinning of two merged vertices may be (the
/// L1 distance of their weights, 0–2); how many joints along a part the vertices merged into one
/// may span (by each one's strongest joint); how far from the full surface at rest, as a share
/// of the skin's size (the diagonal of its box; 0: no bound).
struct DetailLevel {
  double keep = 0.25;
  float maxNormalTurnDegrees = 30.0f;
  float maxWeightDistance = 0.1f;
  int maxJointSpan = 1 << 20;
  double maxErrorShare = 0.0;
};
/// The detail a view draws in motion (coarserTriangles' limits), and the one for a creature seen
/// so small that it has more triangles than pixels (a thousand tentacles in one view): there the
/// rings of a tube may go down to a triangle's width and neighbouring joints' vertices merge.
inline constexpr DetailLevel kMotionDetail{0.25, 30.0f, 0.1f, 1 << 20, 0.0};
inline constexpr DetailLevel kDistantDetail{0.06, 60.0f, 2.0f, 2, 0.015};

/// Successively coarser levels in one pass (each continues from the one before: asking for both
/// costs little more than the coarsest alone); triangles as coarserTriangles gives them. Every
/// level is the skin's own triangles when `cancel` is set meanwhile.
std::vector<std::vector<std::array<std::uint32_t, 3>>> coarserLevels(
    const anim::SkinBinding& skin, const std::vector<DetailLevel>& levels,
    const std::atomic<bool>* cancel = nullptr);

}  // namespace polyp::model
