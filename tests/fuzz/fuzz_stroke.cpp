// libFuzzer target: the stroke, painted-regions and prototype-log loaders (and a short log's replay).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "polyp/model/io/regions_file.h"
#include "polyp/model/io/stroke_file.h"
#include "polyp/model/scenes/stroke_log.h"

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
  try {
    (void)polyp::model::looksLikeStrokeLog(bytes);
    const polyp::model::StrokeLog log = polyp::model::parseStrokeLog(bytes);
    if (log.actions.size() <= 8) (void)polyp::model::replayStrokeLog(log);
  } catch (const polyp::anim::Error&) {
  }
  return 0;
}
