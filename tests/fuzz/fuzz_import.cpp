// libFuzzer target: the contained read of foreign files (issue 28) — Assimp on FBX and COLLADA
// (the format told by the content: FBX's binary or text header, else COLLADA), in a child
// process under a 1 GB, 10 s budget. Whatever the file does to the reader (crash, runaway
// allocation, endless loop), this process must get a scene or a message, never die or hang.
// Seeds: Blender's FBX and COLLADA of the test creature (tests/fixtures/rigs).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "polyp/plugin/contained_read.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const bool fbx = bytes.rfind("Kaydara FBX Binary", 0) == 0 || bytes.rfind("; FBX", 0) == 0;
  static const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path file =
      dir / ("polyp_fuzz_import_" + std::to_string(getpid()) + (fbx ? ".fbx" : ".dae"));
  std::ofstream(file, std::ios::binary) << bytes;
  std::vector<std::string> notes;
  try {
    (void)polyp::plugin::readScene(file, notes, {}, {.memoryGB = 1.0, .seconds = 10.0});
  } catch (const polyp::anim::Error&) {
  }
  std::filesystem::remove(file);
  return 0;
}
