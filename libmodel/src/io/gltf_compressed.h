#pragma once
// Compressed and quantized glTF (issue 28): which required extensions Polyp reads, and the
// EXT_meshopt_compression buffers tinygltf 2.7 cannot load (decoded with meshoptimizer).
// KHR_draco_mesh_compression is decoded by tinygltf itself (built with draco,
// tinygltf_impl.cpp); KHR_mesh_quantization's integer attributes by the accessor reader.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/gltf_tiny.h"

namespace polyp::model::gltf_compressed {

/// What the document needs done after tinygltf loads it.
struct Pending {
  std::vector<std::pair<int, std::size_t>> fallbacks;  ///< meshopt's fallback buffers: index, byteLength
};

/// The document's bytes as tinygltf can load them: throws anim::Error naming a required extension
/// Polyp does not read; gives every EXT_meshopt_compression fallback buffer (no data of its own)
/// a placeholder, noted in `pending`. Nothing when `bytes` load as they are (a document naming
/// no required extension and no meshopt is not parsed here at all).
std::optional<std::string> prepared(std::string_view bytes, Pending& pending);

/// Fills the fallback buffers from their compressed views (meshoptimizer's decoders and filters).
void decode(tinygltf::Model& m, const Pending& pending);

}  // namespace polyp::model::gltf_compressed
