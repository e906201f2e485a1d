#pragma once
/// Mesh files through OpenMesh: OBJ, OFF (COFF too), PLY, STL.

#include <filesystem>

#include "polyp/model/core/mesh.h"

namespace polyp::model {

/// True for the extensions readMesh/writeMesh accept (case-insensitive): .obj .off .ply .stl
bool isMeshFile(const std::filesystem::path& path);

/// The polygons of a mesh file as written in it (no repair). Throws Error naming the file and
/// what is wrong (missing, unknown format, unreadable, no faces).
PolygonSoup readMesh(const std::filesystem::path& path);

/// Writes a triangle mesh, atomically (a temporary file beside it, renamed over it). Throws Error.
void writeMesh(const TriangleMesh& mesh, const std::filesystem::path& path);

}  // namespace polyp::model
