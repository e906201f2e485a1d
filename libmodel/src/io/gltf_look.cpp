#include "io/gltf_look.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "io/gltf_read.h"
#include "polyp/anim/message.h"

namespace polyp::model::gltf_look {

using anim::message;
using gltf_read::AccessorReader;

namespace {

/// No texture larger than this is kept (a 8192² RGBA PNG is about a quarter of it).
constexpr std::size_t kMaxImageBytes = std::size_t{256} << 20;

/// "image/png" or "image/jpeg" from the first bytes, else "".
std::string imageType(const std::vector<std::uint8_t>& bytes) {
  static constexpr unsigned char kPng[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= sizeof kPng && std::equal(std::begin(kPng), std::end(kPng), bytes.begin()))
    return "image/png";
  if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return "image/jpeg";
  return "";
}

/// A relative URI's file name: percent escapes decoded.
std::string decodedUri(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

/// The encoded bytes of image `index`, or a reason why there are none.
std::vector<std::uint8_t> imageBytes(const tinygltf::Model& m, int index, const std::filesystem::path& folder,
                                     std::string& why) {
  const tinygltf::Image& image = m.images[static_cast<std::size_t>(index)];
  if (!image.image.empty()) return {image.image.begin(), image.image.end()};
  if (image.bufferView >= 0) {
    if (static_cast<std::size_t>(image.bufferView) >= m.bufferViews.size()) {
      why = "its buffer view does not exist";
      return {};
    }
    const auto& view = m.bufferViews[static_cast<std::size_t>(image.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size() ||
        view.byteOffset + view.byteLength > m.buffers[static_cast<std::size_t>(view.buffer)].data.size()) {
      why = "its buffer view reaches past the end of its buffer";
      return {};
    }
    if (view.byteLength > kMaxImageBytes) {
      why = "it is larger than 256 MB";
      return {};
    }
    const auto* at = m.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset;
    return {at, at + view.byteLength};
  }
  if (image.uri.empty() || folder.empty()) {
    why = image.uri.empty() ? "it holds no data" : "files beside the document are not read here";
    return {};
  }
  const std::filesystem::path path = folder / decodedUri(image.uri);
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) {
    why = message("'", path.string(), "' is not there");
    return {};
  }
  if (size > kMaxImageBytes) {
    why = "it is larger than 256 MB";
    return {};
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in) {
    why = message("'", path.string(), "' could not be read");
    return {};
  }
  return bytes;
}

/// The base-colour texture of a primitive's material, or null.
const tinygltf::TextureInfo* baseTexture(const tinygltf::Model& m, const tinygltf::Primitive& p) {
  if (p.material < 0 || static_cast<std::size_t>(p.material) >= m.materials.size()) return nullptr;
  const auto& info = m.materials[static_cast<std::size_t>(p.material)].pbrMetallicRoughness.baseColorTexture;
  return info.index >= 0 && static_cast<std::size_t>(info.index) < m.textures.size() ? &info : nullptr;
}

/// The image a primitive's base colour shows, or -1.
int baseImage(const tinygltf::Model& m, const tinygltf::Primitive& p) {
  const tinygltf::TextureInfo* info = baseTexture(m, p);
  if (!info) return -1;
  const int source = m.textures[static_cast<std::size_t>(info->index)].source;
  return source >= 0 && static_cast<std::size_t>(source) < m.images.size() ? source : -1;
}

/// Whether the primitive's base-colour texture is magnified pixel by pixel (NEAREST).
bool nearestSampler(const tinygltf::Model& m, const tinygltf::Primitive& p) {
  const int sampler = m.textures[static_cast<std::size_t>(baseTexture(m, p)->index)].sampler;
  return sampler >= 0 && static_cast<std::size_t>(sampler) < m.samplers.size() &&
         m.samplers[static_cast<std::size_t>(sampler)].magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
}

/// KHR_texture_transform on a texture reference: uv ↦ T · R · S · uv (offset, rotation, scale).
Eigen::Vector2f transformed(const tinygltf::TextureInfo& info, Eigen::Vector2f uv) {
  const auto it = info.extensions.find("KHR_texture_transform");
  if (it == info.extensions.end()) return uv;
  const tinygltf::Value& t = it->second;
  const auto pair = [&](const char* key, float fallback) {
    const tinygltf::Value& v = t.Get(key);
    if (!v.IsArray() || v.ArrayLen() != 2) return Eigen::Vector2f(fallback, fallback);
    return Eigen::Vector2f(static_cast<float>(v.Get(0).GetNumberAsDouble()),
                           static_cast<float>(v.Get(1).GetNumberAsDouble()));
  };
  const Eigen::Vector2f scale = pair("scale", 1.0f), offset = pair("offset", 0.0f);
  const float r =
      t.Get("rotation").IsNumber() ? static_cast<float>(t.Get("rotation").GetNumberAsDouble()) : 0.0f;
  const Eigen::Vector2f s = uv.cwiseProduct(scale);
  return offset + Eigen::Vector2f(std::cos(r) * s.x() + std::sin(r) * s.y(),
                                  -std::sin(r) * s.x() + std::cos(r) * s.y());
}

/// The skin vertices a span's triangles use, each once, in order.
std::vector<std::uint32_t> usedVertices(const PrimitiveSpan& span, const anim::SkinBinding& skin) {
  std::vector<std::uint32_t> used;
  for (std::size_t f = span.firstTriangle; f < span.firstTriangle + span.triangles; ++f)
    used.insert(used.end(), skin.triangles[f].begin(), skin.triangles[f].end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  return used;
}

/// Base colours of the vertices a span uses: its material's factor (white without one) ×
/// COLOR_0 (RGB or RGBA), clamped.
void setColours(const tinygltf::Model& m, const PrimitiveSpan& span, const std::vector<std::uint32_t>& used,
                std::vector<Eigen::Vector4f>& out) {
  const tinygltf::Primitive& p = *span.primitive;
  Eigen::Vector4f factor = Eigen::Vector4f::Ones();
  if (p.material >= 0 && static_cast<std::size_t>(p.material) < m.materials.size()) {
    const auto& f = m.materials[static_cast<std::size_t>(p.material)].pbrMetallicRoughness.baseColorFactor;
    for (std::size_t k = 0; k < 4 && k < f.size(); ++k)
      factor[static_cast<int>(k)] = static_cast<float>(f[k]);
  }
  const auto it = p.attributes.find("COLOR_0");
  std::optional<AccessorReader> colour;
  if (it != p.attributes.end()) {
    colour.emplace(m, it->second, "COLOR_0");
    if (colour->count() != span.count || (colour->components() != 3 && colour->components() != 4))
      throw anim::Error("COLOR_0 does not match POSITION");
  }
  for (const std::uint32_t v : used) {
    Eigen::Vector4f c = factor;
    if (colour) {
      for (int k = 0; k < colour->components(); ++k) c[k] *= static_cast<float>(colour->at(v - span.base, k));
    }
    out[v] = c.cwiseMax(0.0f).cwiseMin(1.0f);
  }
}

/// Texture coordinates of the vertices a span uses, from its TEXCOORD_n; false without them.
bool setCoordinates(const tinygltf::Model& m, const PrimitiveSpan& span,
                    const std::vector<std::uint32_t>& used, anim::SkinLook& look) {
  const tinygltf::TextureInfo& info = *baseTexture(m, *span.primitive);
  const auto it = span.primitive->attributes.find(message("TEXCOORD_", info.texCoord));
  if (it == span.primitive->attributes.end()) return false;
  const AccessorReader uv(m, it->second, "TEXCOORD");
  if (uv.count() != span.count || uv.components() != 2)
    throw anim::Error("the texture coordinates do not match POSITION");
  for (const std::uint32_t v : used) {
    const std::size_t i = v - span.base;
    look.uvs[v] =
        transformed(info, Eigen::Vector2f(static_cast<float>(uv.at(i, 0)), static_cast<float>(uv.at(i, 1))));
    look.textured[v] = 1;
  }
  return true;
}

}  // namespace

bool keepImage(tinygltf::Image* image, int, std::string*, std::string*, int, int, const unsigned char* bytes,
               int size, void*) {
  // A buffer view's image is read later, within its buffer; a data URI's bytes are tinygltf's own.
  if (image->bufferView < 0 && size > 0 && static_cast<std::size_t>(size) <= kMaxImageBytes)
    image->image.assign(bytes, bytes + size);
  return true;
}

anim::SkinLook readLook(const tinygltf::Model& m, const std::vector<PrimitiveSpan>& spans,
                        const anim::SkinBinding& skin, const std::filesystem::path& folder,
                        std::vector<std::string>* notes) {
  anim::SkinLook look;
  // The image that covers the most triangles; the others are said.
  std::map<int, std::size_t> covered;
  bool coloured = false;
  for (const auto& span : spans) {
    const tinygltf::Primitive& p = *span.primitive;
    coloured = coloured || p.material >= 0 || p.attributes.count("COLOR_0");
    if (const int image = baseImage(m, p); image >= 0) covered[image] += span.triangles;
  }
  int chosen = -1;
  for (const auto& [image, count] : covered) {
    if (chosen < 0 || count > covered[chosen]) chosen = image;
  }
  const std::size_t others = covered.empty() ? 0 : covered.size() - 1;
  if (chosen >= 0) {
    std::string why;
    std::vector<std::uint8_t> bytes = imageBytes(m, chosen, folder, why);
    const std::string type = bytes.empty() ? "" : imageType(bytes);
    const std::string& name = m.images[static_cast<std::size_t>(chosen)].name;
    const std::string label = name.empty() ? message("image ", chosen) : message("image '", name, "'");
    if (bytes.empty() || type.empty()) {
      if (notes)
        notes->push_back(message("the base-colour texture (", label,
                                 ") is not shown: ", bytes.empty() ? why : "it is neither PNG nor JPEG"));
      chosen = -1;
    } else {
      look.image = std::move(bytes);
      look.imageType = type;
      if (notes) notes->push_back(message("base-colour texture: ", label, " (", type, ")"));
    }
  }
  if (notes && others > 0)
    notes->push_back(message(others,
                             " other base-colour texture(s) not shown: Polyp shows one texture a creature; "
                             "the parts they cover show their material's colour"));
  if (notes && m.images.size() > covered.size())
    notes->push_back(message(m.images.size() - covered.size(),
                             " image(s) of other maps (normal, metallic, emission, …) not shown"));
  const std::size_t vertices = skin.vertexCount();
  if (coloured || chosen >= 0) look.colours.assign(vertices, Eigen::Vector4f::Ones());
  if (chosen >= 0) {
    look.uvs.assign(vertices, Eigen::Vector2f::Zero());
    look.textured.assign(vertices, 0);
  }
  bool anyCoordinates = false;
  for (const auto& span : spans) {
    const std::vector<std::uint32_t> used = usedVertices(span, skin);
    if (!look.colours.empty()) setColours(m, span, used, look.colours);
    if (chosen >= 0 && baseImage(m, *span.primitive) == chosen && setCoordinates(m, span, used, look)) {
      if (!anyCoordinates) look.nearest = nearestSampler(m, *span.primitive);  // the first one's sampler
      anyCoordinates = true;
    }
  }
  if (chosen >= 0 && !anyCoordinates) {
    if (notes) notes->push_back("the base-colour texture is not shown: its primitives have no TEXCOORD");
    look.image.clear();
    look.uvs.clear();
    look.textured.clear();
    look.nearest = false;
  }
  if (std::all_of(look.textured.begin(), look.textured.end(), [](std::uint8_t t) { return t != 0; }))
    look.textured.clear();
  // White everywhere under a texture: the colours say nothing.
  if (!look.image.empty() &&
      std::all_of(look.colours.begin(), look.colours.end(),
                  [](const Eigen::Vector4f& c) { return c == Eigen::Vector4f::Ones(); }))
    look.colours.clear();
  return look;
}

}  // namespace polyp::model::gltf_look
