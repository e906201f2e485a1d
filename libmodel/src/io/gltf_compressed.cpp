// Compressed and quantized glTF (gltf_compressed.h).

#include "io/gltf_compressed.h"

#include <meshoptimizer.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "polyp/anim/message.h"
#include "polyp/anim/types.h"

namespace polyp::model::gltf_compressed {

using anim::Error;
using anim::message;
using Json = nlohmann::json;

namespace {

constexpr std::uint32_t kJsonChunk = 0x4E4F534A;

/// Extensions a file may require: the geometry ones Polyp decodes, and the material and texture
/// ones that change only how the surface is shaded.
bool readable(const std::string& name) {
  return name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression" ||
         name == "KHR_mesh_quantization" || name.rfind("KHR_materials_", 0) == 0 ||
         name.rfind("KHR_texture_", 0) == 0 || name.rfind("EXT_texture_", 0) == 0;
}

std::uint32_t word(std::string_view bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;
}

void putWord(std::string& out, std::uint32_t v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

std::optional<std::string> prepared(std::string_view bytes, Pending& pending) {
  const bool binary = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  std::string_view json = bytes, rest;
  if (binary) {
    // A GLB: header (12 bytes), the JSON chunk, then the rest (the BIN chunk) kept as it is.
    if (bytes.size() < 20 || word(bytes, 16) != kJsonChunk) return std::nullopt;  // tinygltf says why
    const std::size_t length = word(bytes, 12);
    if (length > bytes.size() - 20) return std::nullopt;
    json = bytes.substr(20, length);
    rest = bytes.substr(20 + length);
  }
  // Most files need nothing here: not parsed twice.
  if (json.find("extensionsRequired") == std::string_view::npos &&
      json.find("EXT_meshopt_compression") == std::string_view::npos)
    return std::nullopt;
  Json doc = Json::parse(json, nullptr, false);
  if (!doc.is_object()) return std::nullopt;  // not JSON: tinygltf's message
  if (const auto r = doc.find("extensionsRequired"); r != doc.end() && r->is_array()) {
    for (const auto& e : *r) {
      if (!e.is_string() || readable(e.get<std::string>())) continue;
      throw Error(message("the file requires the glTF extension ", e.get<std::string>(),
                          ", which Polyp does not read (it reads KHR_draco_mesh_compression, "
                          "EXT_meshopt_compression and KHR_mesh_quantization)"));
    }
  }
  auto buffers = doc.find("buffers");
  if (buffers == doc.end() || !buffers->is_array()) return std::nullopt;
  for (std::size_t b = 0; b < buffers->size(); ++b) {
    Json& buffer = (*buffers)[b];
    if (!buffer.is_object() || buffer.contains("uri")) continue;
    const Json* ext = nullptr;
    if (auto e = buffer.find("extensions"); e != buffer.end() && e->is_object())
      if (auto m = e->find("EXT_meshopt_compression"); m != e->end()) ext = &*m;
    if (!ext || !ext->is_object() || !ext->value("fallback", false)) continue;
    const auto length = buffer.value("byteLength", std::uint64_t{0});
    if (length > (std::uint64_t{1} << 31)) throw Error(message("buffer ", b, " is larger than 2 GB"));
    // One byte of data in a URI, so tinygltf loads it; decode() gives it its length and content.
    buffer["uri"] = "data:application/octet-stream;base64,AA==";
    buffer["byteLength"] = 1;
    pending.fallbacks.emplace_back(static_cast<int>(b), static_cast<std::size_t>(length));
  }
  if (pending.fallbacks.empty()) return std::nullopt;
  std::string text = doc.dump();
  if (!binary) return text;
  while (text.size() % 4 != 0) text.push_back(' ');
  std::string out = "glTF";
  putWord(out, 2);
  putWord(out, static_cast<std::uint32_t>(12 + 8 + text.size() + rest.size()));
  putWord(out, static_cast<std::uint32_t>(text.size()));
  putWord(out, kJsonChunk);
  out += text;
  out.append(rest);
  return out;
}

void decode(tinygltf::Model& m, const Pending& pending) {
  for (const auto& [b, length] : pending.fallbacks)
    m.buffers[static_cast<std::size_t>(b)].data.assign(length, 0);
  for (std::size_t v = 0; v < m.bufferViews.size(); ++v) {
    const auto& view = m.bufferViews[v];
    const auto found = view.extensions.find("EXT_meshopt_compression");
    if (found == view.extensions.end()) continue;
    const tinygltf::Value& e = found->second;
    const auto number = [&](const char* key) -> std::size_t {
      if (!e.Has(key) || !e.Get(key).IsNumber() || e.Get(key).GetNumberAsDouble() < 0.0)
        throw Error(message("buffer view ", v, ": its EXT_meshopt_compression has no valid ", key));
      return static_cast<std::size_t>(e.Get(key).GetNumberAsDouble());
    };
    const auto text = [&](const char* key) {
      return e.Has(key) ? e.Get(key).Get<std::string>() : std::string();
    };
    const std::size_t source = number("buffer"), offset = e.Has("byteOffset") ? number("byteOffset") : 0;
    const std::size_t size = number("byteLength"), stride = number("byteStride"), count = number("count");
    if (source >= m.buffers.size() || offset + size > m.buffers[source].data.size() || view.buffer < 0 ||
        static_cast<std::size_t>(view.buffer) >= m.buffers.size())
      throw Error(message("buffer view ", v, ": its compressed data lies outside its buffer"));
    auto& target = m.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (stride == 0 || count > (std::size_t{1} << 31) / stride ||
        view.byteOffset + count * stride > target.size())
      throw Error(message("buffer view ", v, ": its decoded data does not fit its buffer"));
    unsigned char* out = target.data() + view.byteOffset;
    const unsigned char* in = m.buffers[source].data.data() + offset;
    const std::string mode = text("mode"), filter = text("filter");
    int failed = 0;
    if (mode == "ATTRIBUTES") {
      failed = meshopt_decodeVertexBuffer(out, count, stride, in, size);
    } else if (mode == "TRIANGLES" && (stride == 2 || stride == 4)) {
      failed = meshopt_decodeIndexBuffer(out, count, stride, in, size);
    } else if (mode == "INDICES" && (stride == 2 || stride == 4)) {
      failed = meshopt_decodeIndexSequence(out, count, stride, in, size);
    } else {
      throw Error(message("buffer view ", v, ": unknown EXT_meshopt_compression mode '", mode, "'"));
    }
    if (failed != 0) throw Error(message("buffer view ", v, ": its meshopt data is damaged (", failed, ")"));
    if (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) {
      meshopt_decodeFilterOct(out, count, stride);
    } else if (filter == "QUATERNION" && stride == 8) {
      meshopt_decodeFilterQuat(out, count, stride);
    } else if (filter == "EXPONENTIAL" && stride % 4 == 0) {
      meshopt_decodeFilterExp(out, count, stride);
    } else if (!filter.empty() && filter != "NONE") {
      throw Error(message("buffer view ", v, ": unknown EXT_meshopt_compression filter '", filter, "'"));
    }
  }
}

}  // namespace polyp::model::gltf_compressed
