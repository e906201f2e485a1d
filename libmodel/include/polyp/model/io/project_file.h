#pragma once
/// The `.polyp` project file: versioned JSON (docs/file-format.md), large arrays in base64.

#include <filesystem>
#include <string>
#include <string_view>

#include "polyp/anim/scene.h"

namespace polyp::model {

/// The version this build writes; every older version stays loadable.
/// 1: scene, parts, strokes, mesh. 2: secondary-motion settings (scene and parts).
/// 3: stroke processing gains clean path, cycle extraction and speed. 4: groups. 5: rigid parts
/// and the painting. 6: clips and the camera. 7: stroke ids and widths. 8: a part's wave and
/// travel, a motion's deformation. 9: per-joint motions, stretching clips. 10: a part's motion
/// layers (`layers`, each with its kind), a clip's start and the turn of a wave or a clip.
/// 11: the skin's look (colours, texture coordinates and its base-colour image); a detail's
/// attachment carried by its parent's skin or by its joint.
constexpr int kProjectVersion = 11;

/// The whole scene, raw strokes included; deterministic (same scene, same bytes).
std::string serializeProject(const anim::Scene& scene);

/// Parses a project, or throws Error naming what is wrong and where. Trajectories are re-derived
/// from the stored strokes. Never returns a half-loaded scene.
anim::Scene parseProject(std::string_view bytes);

/// Atomic save (write beside, sync, rename).
void saveProject(const anim::Scene& scene, const std::filesystem::path& path);

/// Reads and parses; errors are prefixed with the file name.
anim::Scene loadProject(const std::filesystem::path& path);

}  // namespace polyp::model
