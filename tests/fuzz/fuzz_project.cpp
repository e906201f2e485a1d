// libFuzzer target: the project loader. Any bytes: a scene or an anim::Error, never a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "polyp/model/io/project_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto scene = polyp::model::parseProject({reinterpret_cast<const char*>(data), size});
    (void)polyp::model::serializeProject(scene);  // what loads also saves
  } catch (const polyp::anim::Error&) {
  }
  return 0;
}
