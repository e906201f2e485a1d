#pragma once
// Reading a glTF document's parts for the importer (gltf_import.cpp, gltf_read.cpp): accessors,
// node transforms and the node tree, the skin's joints as linear chains, and the clip.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "io/gltf_tiny.h"
#include "polyp/anim/creature.h"
#include "polyp/anim/message.h"

namespace polyp::model::gltf_read {

using anim::Error;
using anim::message;
using anim::Quat;
using anim::RigidTransform;
using anim::Vec3;

/// Reads an accessor's elements as doubles (normalized integers scaled to [0, 1], or [−1, 1] when
/// signed), checking that
/// it lies inside its buffer. Sparse accessors are refused.
class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& m, int index, const char* what) : what_(what) {
    if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
      throw Error(message(what, ": accessor ", index, " does not exist"));
    a_ = &m.accessors[static_cast<std::size_t>(index)];
    if (a_->sparse.isSparse) throw Error(message(what, ": sparse accessors are not supported"));
    components_ = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a_->type));
    size_ = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a_->componentType));
    if (components_ <= 0 || size_ <= 0) throw Error(message(what, ": unknown accessor type"));
    if (a_->bufferView < 0 || static_cast<std::size_t>(a_->bufferView) >= m.bufferViews.size())
      throw Error(message(what, ": the accessor has no buffer view"));
    const auto& view = m.bufferViews[static_cast<std::size_t>(a_->bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
      throw Error(message(what, ": the buffer view has no buffer"));
    const auto& buffer = m.buffers[static_cast<std::size_t>(view.buffer)].data;
    const std::size_t element = static_cast<std::size_t>(components_ * size_);
    stride_ = view.byteStride > 0 ? view.byteStride : element;
    base_ = view.byteOffset + a_->byteOffset;
    const std::size_t end = a_->count == 0 ? base_ : base_ + (a_->count - 1) * stride_ + element;
    if (stride_ < element || a_->byteOffset > view.byteLength || end > view.byteOffset + view.byteLength ||
        view.byteOffset + view.byteLength > buffer.size()) {
      throw Error(message(what, ": the accessor reaches past the end of its buffer"));
    }
    data_ = buffer.data();
  }
  std::size_t count() const { return a_->count; }
  int components() const { return components_; }
  int componentType() const { return a_->componentType; }
  double at(std::size_t i, int c) const {
    const unsigned char* p = data_ + base_ + i * stride_ + static_cast<std::size_t>(c * size_);
    const auto read = [&]<class T>(T) {
      T v;
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    double v = 0.0;
    switch (a_->componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        v = read(float{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        v = read(std::uint8_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        v = read(std::uint16_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        v = read(std::uint32_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        v = read(std::int8_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_SHORT:
        v = read(std::int16_t{});
        break;
      default:
        throw Error(message(what_, ": unsupported component type"));
    }
    if (a_->normalized) {  // KHR_mesh_quantization's signed ones too: −1 for the lowest
      if (a_->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) v /= 255.0;
      if (a_->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) v /= 65535.0;
      if (a_->componentType == TINYGLTF_COMPONENT_TYPE_BYTE) v = std::max(v / 127.0, -1.0);
      if (a_->componentType == TINYGLTF_COMPONENT_TYPE_SHORT) v = std::max(v / 32767.0, -1.0);
    }
    if (!std::isfinite(v)) throw Error(message(what_, ": a value is NaN or infinite"));
    return v;
  }

 private:
  const char* what_;
  const tinygltf::Accessor* a_ = nullptr;
  const unsigned char* data_ = nullptr;
  int components_ = 0, size_ = 0;
  std::size_t stride_ = 0, base_ = 0;
};

/// A node's local transform: translation, rotation, scale (or its matrix).
struct Trs {
  Vec3 t = Vec3::Zero();
  Quat r = Quat::Identity();
  Vec3 s = Vec3::Ones();
  Eigen::Affine3d matrix() const { return Eigen::Translation3d(t) * r * Eigen::Scaling(s); }
};

/// A node's rest transform (its matrix, or translation, rotation and scale).

Trs restTrs(const tinygltf::Node& n);

/// The rigid part of an affine map (rotation from its polar decomposition, translation).
RigidTransform rigid(const Eigen::Affine3d& a);

/// World transforms of every node from their locals (parents from the children lists).
std::vector<Eigen::Affine3d> worldOf(const std::vector<Trs>& local, const std::vector<int>& parent,
                                     const std::vector<int>& order);

/// Node parents and a parents-first order, checked (no cycle, one parent each).
struct NodeTree {
  std::vector<int> parent;
  std::vector<int> order;
};

NodeTree nodeTree(const tinygltf::Model& m);

/// One linear part being built: skin joint indices (−1 for a copy of the parent's joint).
struct Chain {
  std::vector<int> joints;
  int parent = -1;      ///< chain index
  int parentJoint = 0;  ///< joint number in the parent chain
  std::string name;
};

/// The skin's joints: their nodes, bind frames (inverse bind matrices inverted, in the world), rest locals of
/// every node, and the joints' own tree (through any nodes between them).
struct Skeleton {
  std::vector<int> jointOf;                                   ///< per node, its skin joint or −1
  std::vector<RigidTransform> bind;                           ///< in the world (bindToWorld applied)
  Eigen::Affine3d bindToWorld = Eigen::Affine3d::Identity();  ///< the mesh's bind space to the world
  std::vector<Trs> rest;                                      ///< per node
  std::vector<Eigen::Affine3d> restWorld;                     ///< per node, from `rest`
  std::vector<int> jointParent;
  std::vector<std::vector<int>> jointChildren;
  std::vector<int> roots;
  /// Per skin joint: the joint whose section it is (Polyp's own leaf `<joint>_section`, which
  /// scales a stretching part's skin: read as that joint), or −1.
  std::vector<int> sectionOf;
};

/// A chain's joint entry as a skin joint (negative entries are copies of the parent's joint).
inline int realJoint(int j) {
  return j >= 0 ? j : -1 - j;
}

/// Everything the clip's poses are read against.
struct ClipContext {
  const tinygltf::Skin& skin;
  const NodeTree& tree;
  const Skeleton& skeleton;
  const std::vector<Chain>& chains;
};

/// Per skin joint: whether the first clip carries it off the line from its parent node (its local
/// translation turns away from the rest one, as a detail does that rides on a skin rather than
/// on one bone): such a joint starts a part of its own, whose root shift the clip keeps. A
/// stretch (the translation scaled along itself) is no slide.
std::vector<char> slidingJoints(const tinygltf::Model& m, const tinygltf::Skin& skin, const Skeleton& k);

/// The first clip that moves the skin's joints, as keyframes on every part.
void readClip(const tinygltf::Model& m, const ClipContext& x, anim::Creature& c,
              std::vector<std::string>* notes);

}  // namespace polyp::model::gltf_read
