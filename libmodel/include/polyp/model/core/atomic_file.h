#pragma once
/// Files that never get corrupted: write beside, flush to disk, then rename over.

#include <filesystem>
#include <string>
#include <string_view>

namespace polyp::model {

/// Writes `bytes` to `path` atomically: a temporary file in the same folder is written, synced
/// and renamed over `path`. On any failure `path` is untouched and Error names the cause.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// Reads a whole file, or throws Error ("cannot open …: reason").
std::string readFile(const std::filesystem::path& path);

}  // namespace polyp::model
