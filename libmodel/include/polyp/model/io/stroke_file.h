#pragma once
/// Recorded stroke files: {"polyp_stroke": 1, "frame": "part"|"world", "samples": [[t_ms, x, y, z], …]}.

#include <filesystem>
#include <string_view>

#include "polyp/anim/creature.h"
#include "polyp/anim/stroke.h"

namespace polyp::model {

enum class StrokeFrame {
  Part,   ///< the part's rest frame, origin at its root joint
  World,  ///< scene coordinates with the scene at rest
};

struct StrokeFile {
  StrokeFrame frame = StrokeFrame::Part;
  anim::Stroke stroke;  ///< times in seconds, positions as stored
};

/// Parses a stroke file; throws Error naming the problem (times that go backwards, NaN, …).
StrokeFile parseStrokeFile(std::string_view bytes);
StrokeFile loadStrokeFile(const std::filesystem::path& path);
std::string serializeStrokeFile(const StrokeFile& file);

/// The stroke in the part's rest frame (converts world samples with the creature at rest).
anim::Stroke strokeInPartFrame(const StrokeFile& file, const anim::Creature& creature, int part);

}  // namespace polyp::model
