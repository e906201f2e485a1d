// libFuzzer target: the stroke and painted-regions loaders.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "polyp/model/regions_file.h"
#include "polyp/model/stroke_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    (void)polyp::model::parseStrokeFile(bytes);
  } catch (const polyp::anim::Error&) {
  }
  try {
    (void)polyp::model::parseRegionsFile(bytes);
  } catch (const polyp::anim::Error&) {
  }
  return 0;
}
