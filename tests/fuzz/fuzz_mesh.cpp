// libFuzzer target: mesh import (Polyp reading OFF/OBJ, then CGAL repair) and glTF import,
// the format told by the content: glTF (binary magic or JSON), OFF (its header), else OBJ.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "polyp/model/io/gltf.h"
#include "polyp/model/io/mesh_io.h"
#include "polyp/model/shape/mesh_repair.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const bool gltf = bytes.rfind("glTF", 0) == 0 || bytes.rfind("{", 0) == 0;
  const bool off = bytes.rfind("OFF", 0) == 0 || bytes.rfind("COFF", 0) == 0;
  if (gltf) {
    try {
      (void)polyp::model::importGltfBytes(bytes);
    } catch (const polyp::anim::Error&) {
    }
    return 0;
  }
  // The readers read files: one scratch file per process.
  static const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path file =
      dir / ("polyp_fuzz_" + std::to_string(getpid()) + (off ? ".off" : ".obj"));
  std::ofstream(file, std::ios::binary) << bytes;
  try {
    polyp::model::RepairOptions options;
    options.maxHoleEdges = 50;
    (void)polyp::model::repairMesh(polyp::model::readMesh(file), nullptr, options);
  } catch (const polyp::anim::Error&) {
  }
  std::filesystem::remove(file);
  return 0;
}
