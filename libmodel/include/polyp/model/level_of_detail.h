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

}  // namespace polyp::model
