#pragma once
/// Frames of a scene as meshes (mesh output, issue 7): every creature skinned at a time, merged.
#include <filesystem>

#include "polyp/anim/scene.h"
#include "polyp/model/core/mesh.h"

namespace polyp::model {

/// The skinned shape of every creature at scene time t, as one mesh (secondary motion included).
TriangleMesh posedMesh(const anim::Scene& scene, double t);

/// `out` with the frame number before the extension: shape.obj → shape_0012.obj.
std::filesystem::path framePath(const std::filesystem::path& out, int frame);

}  // namespace polyp::model
