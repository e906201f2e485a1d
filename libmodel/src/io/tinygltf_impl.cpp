// The one translation unit that compiles tinygltf's implementation (no image codecs: Polyp
// writes no textures), with Draco: KHR_draco_mesh_compression primitives are decoded as they
// load. Built without the project's warnings (third-party code).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_ENABLE_DRACO
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_USE_CPP14
#include <tiny_gltf.h>
