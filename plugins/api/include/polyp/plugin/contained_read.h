#pragma once
/// Reading foreign files where they cannot take the application down (issue 28): a reader written
/// for trusted files (Assimp, or any plugin's) runs in a child process with a memory and a time
/// budget. The child sends its progress, notes and the scene (as project bytes) back through a
/// pipe; a crash, a runaway allocation or an endless loop in it ends the child, never the caller,
/// and the caller is told which limit was hit. Cancel (the progress callback returning false)
/// kills the child at once.

#include <filesystem>
#include <string>
#include <vector>

#include "polyp/plugin/api.h"

namespace polyp::plugin {

/// The budget of one contained read (Preferences → Import limits; polyp-cli import --max-memory,
/// --max-seconds).
struct ReadLimits {
  double memoryGB = 4.0;  ///< address space the reader may add to what the process already holds
  double seconds = 60.0;  ///< wall-clock time
};

/// `importer.read(path, …)` in a child process under `limits`. Throws anim::Error naming the limit
/// that was hit, or the signal the reader died of; model::Cancelled when `progress` says stop.
anim::Scene readContained(const Importer& importer, const std::filesystem::path& path,
                          std::vector<std::string>& notes, const model::Progress& progress,
                          const ReadLimits& limits = {});

/// Reads `path` with the importer its extension names: in this process for the built-in readers
/// of Polyp's own formats (glTF, mesh files), contained (readContained) for every other one.
/// Throws anim::Error listing the extensions there are when none reads it.
anim::Scene readScene(const std::filesystem::path& path, std::vector<std::string>& notes,
                      const model::Progress& progress, const ReadLimits& limits = {});

}  // namespace polyp::plugin
