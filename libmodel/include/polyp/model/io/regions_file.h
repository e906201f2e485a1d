#pragma once
/// Painted-region files, the input of `polyp-cli model`:
/// {"polyp_regions": 1, "strokes": [{"points": [[x, y], …], "width": W, "outline": false,
///   "view": {"origin": [x, y, z], "right": [x, y, z], "up": [x, y, z]}, "on_surface": true}, …]}
/// Points are in the view plane (world = origin + x·right + y·up); "on_surface" moves the plane
/// along the view direction onto the shape painted before, under the stroke's first point.
/// "widths": [w, …] (optional, one per point) tapers a brush stroke. "mirror": true (or {"normal":
/// [x, y, z], "point": [x, y, z]}) adds the stroke's mirror image across x = 0 (or that plane)
/// right after it. Strokes are numbered in order
/// (PaintStroke::id).

#include <filesystem>
#include <string_view>
#include <vector>

#include "polyp/model/shape/paint.h"

namespace polyp::model {

/// Parses and places the strokes (on_surface resolved in order, on `existing` and the file's
/// strokes before each). Throws Error naming the place.
std::vector<PaintStroke> parseRegionsFile(std::string_view bytes,
                                          const std::vector<PaintStroke>& existing = {});
std::vector<PaintStroke> loadRegionsFile(const std::filesystem::path& path,
                                         const std::vector<PaintStroke>& existing = {});

}  // namespace polyp::model
