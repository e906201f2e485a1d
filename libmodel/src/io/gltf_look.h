#pragma once
// How an imported glTF creature looks (issue 28): its materials' base colours and one base-colour
// texture, read into the skin's look (anim::SkinLook) for the primitives the importer took.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/gltf_tiny.h"
#include "polyp/anim/creature.h"

namespace polyp::model::gltf_look {

/// tinygltf's image loader: keeps the encoded bytes of an image given by a data URI (images in a
/// buffer view are read by readLook, within their buffer; files beside the document too).
bool keepImage(tinygltf::Image* image, int index, std::string* err, std::string* warn, int width, int height,
               const unsigned char* bytes, int size, void* user);

/// Where a primitive's vertices and triangles went in the skin (primitives over the same
/// vertices share them).
struct PrimitiveSpan {
  const tinygltf::Primitive* primitive;
  std::uint32_t base;         ///< its first vertex in the skin
  std::size_t count;          ///< its vertex count
  std::size_t firstTriangle;  ///< its first triangle in the skin
  std::size_t triangles;      ///< its triangle count
};

/// The look of the skin made of these spans: the base colour of each vertex (the material's
/// factor × COLOR_0 of the primitive whose triangles use it) where any primitive has a material
/// or colours, and the base-colour image that covers the most vertices, with their texture
/// coordinates. What is not
/// shown (other images, images that are no PNG or JPEG, files not found) is said in `notes`.
/// `folder`: where images named by a relative URI lie (empty: none is looked up).
anim::SkinLook readLook(const tinygltf::Model& m, const std::vector<PrimitiveSpan>& spans,
                        const anim::SkinBinding& skin, const std::filesystem::path& folder,
                        std::vector<std::string>* notes);

}  // namespace polyp::model::gltf_look
