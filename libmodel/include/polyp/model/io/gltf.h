#pragma once
/// glTF 2.0 export and import (issue 7), through tinygltf.
///
/// Export: each creature's rest mesh (creature frame, the mesh node untransformed at the root),
/// one skin whose joint tree mirrors the part hierarchy (a detail's root joint is a child of its
/// attachment joint; a chain's joint k + 1 a child of joint k), inverse bind matrices = the rest
/// joint frames inverted, JOINTS_0/WEIGHTS_0 (top 4, renormalized), and one clip sampled over the
/// scene loop: a rotation channel per joint that turns, a translation channel per joint that moves
/// in its parent's frame. Joint nodes are named `<part>_j<joint>` (`<creature>/` in front when the
/// scene holds several creatures). Bending and velocity skinning act on joints, so the export
/// reproduces the evaluated poses at the samples (to float precision).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "polyp/anim/scene.h"

namespace polyp::model {

struct GltfOptions {
  double fps = 30.0;        ///< clip samples per second
  double clipLength = 0.0;  ///< seconds; 0: the scene loop, else the longest playing cycle
  /// Keyframe reduction: each joint channel keeps only the samples that linear interpolation
  /// between them needs for every joint of the creature to stay within this fraction of its size
  /// (the rest mesh's diagonal) of where the full clip puts it at every sample; 0 keeps them all.
  double tolerance = 0.0;
};

/// The name ending of a joint's section node in Polyp's glTF: a leaf child of a stretching part's
/// joint whose scale carries the skin's stretch along the bone and across it (gltfJointName + this).
inline constexpr const char* kGltfSectionSuffix = "_section";

/// Name of a joint node: `<part>_j<joint>`, prefixed by `<creature>/` when `prefix`.
std::string gltfJointName(const anim::Creature& creature, int part, int joint, bool prefix = false);

/// The document's bytes: binary glTF (.glb) or JSON with the buffer embedded (.gltf). Throws
/// Error when the scene cannot be exported (no creature, more than 65,535 joints in one skin).
std::string gltfBytes(const anim::Scene& scene, bool binary, const GltfOptions& options = {});

/// Writes `path` (.glb binary, .gltf JSON) atomically; throws Error naming the cause.
void exportGltf(const anim::Scene& scene, const std::filesystem::path& path, const GltfOptions& options = {});

/// glTF import: each skin becomes a creature, with every mesh skinned to it. The joint tree is split
/// into linear parts: a part runs on through joints with one child and ends at a branch, where
/// each child starts a detail attached there (a lone leaf joint becomes a part from its parent
/// joint to it); Polyp's own `<part>_j<joint>` names are followed instead, so its exports come
/// back with their parts. Rest joints sit at the bind pose (the inverse bind matrices), the mesh
/// keeps its weights (top 4, renormalized), and the first clip that moves the joints becomes
/// keyframes on every part, which reproduce its joint poses at the keys. Throws Error naming what
/// is wrong (not glTF, no skin, an accessor past its buffer, a bad index…); `notes` gets what was
/// done. Buffers in files beside it (relative URIs, as Blender's "separate" flavour writes them)
/// are read; images (embedded, in a buffer view or beside it) are not decoded: the textures are
/// ignored, with a note.
anim::Scene importGltf(const std::filesystem::path& path, std::vector<std::string>* notes = nullptr);
/// Same, from the file's bytes (binary when they start with "glTF", else JSON); relative URIs are
/// looked up in `folder` (none when empty: a buffer in another file is then refused).
anim::Scene importGltfBytes(std::string_view bytes, const std::string& name = "imported",
                            std::vector<std::string>* notes = nullptr,
                            const std::filesystem::path& folder = {});

}  // namespace polyp::model
