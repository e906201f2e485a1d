#pragma once
/// A creature: a tree of parts and one skinned mesh over the joints of all of them, so that
/// junctions between parts stay seamless.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "polyp/anim/part.h"

namespace polyp::anim {

/// How the skin looks (issue 28): a base colour per vertex and one base-colour image mapped by
/// per-vertex texture coordinates, as an imported glTF file gives them. Empty: clay.
struct SkinLook {
  std::vector<Eigen::Vector4f> colours;  ///< #V linear RGBA (the material's factor × COLOR_0), or empty
  std::vector<Eigen::Vector2f> uvs;      ///< #V texture coordinates as glTF's (v down), or empty
  /// #V 1 where the image covers the vertex, 0 where only its colour does; empty: the image covers
  /// every vertex (when there is one).
  std::vector<std::uint8_t> textured;
  std::string imageType;            ///< "image/png" or "image/jpeg"
  std::vector<std::uint8_t> image;  ///< the base-colour image, encoded as in the file it came from
  bool nearest = false;             ///< magnified pixel by pixel (glTF's NEAREST), not smoothly

  bool empty() const { return colours.empty() && image.empty(); }
  bool covers(std::size_t vertex) const {
    return !image.empty() && (textured.empty() || textured[vertex] != 0);
  }
  bool operator==(const SkinLook&) const = default;
};

/// Linear-blend-skinning binding of one mesh to the creature's joints.
/// Joints are numbered across the creature: part 0's joints first, then part 1's, …
struct SkinBinding {
  static constexpr int kMaxInfluences = 4;
  std::vector<Eigen::Vector3f> restVertices;                      ///< #V, creature frame
  std::vector<std::array<std::uint32_t, 3>> triangles;            ///< #F, counter-clockwise outside
  std::vector<std::array<std::uint32_t, kMaxInfluences>> joints;  ///< #V creature joint indices
  std::vector<std::array<float, kMaxInfluences>> weights;         ///< #V, non-negative, sum 1
  std::vector<std::int32_t> vertexPart;                           ///< #V part index of each vertex
  SkinLook look;                                                  ///< colours and texture, or clay

  std::size_t vertexCount() const { return restVertices.size(); }
};

/// A named group of parts and of other groups (groups of groups, e.g. the petals of each flower,
/// then the flowers). Tools apply to a group's members or, when it has sub-groups, per sub-group.
struct Group {
  std::string name;
  std::vector<int> parts;   ///< indices in Creature::parts
  std::vector<int> groups;  ///< indices in Creature::groups (sub-groups), never itself, no cycles
  bool operator==(const Group&) const = default;
};

struct Creature {
  std::string name;
  RigidTransform placement;  ///< creature frame → world
  std::vector<Part> parts;   ///< a tree: parts[i].parent < i
  SkinBinding skin;
  std::vector<Group> groups;
  /// Derived: its collision shape (collision.h), made once per rig when contact is on; null: none.
  std::shared_ptr<const struct CollisionShape> contact;

  int jointCount() const;
  /// Index of the part's first joint in the creature-wide numbering.
  std::vector<int> jointOffsets() const;
  /// Index of the part with this name, or -1.
  int findPart(const std::string& name) const;
  /// Index of the group with this name, or -1.
  int findGroup(const std::string& name) const;
  /// Rest frame of a part's joint j in creature coordinates (part orientation, joint position).
  RigidTransform restJointFrame(int part, int joint) const;
  /// Throws Error when the structure is inconsistent (parents, joints, skin indices, weights).
  void validate() const;
};

/// Binds every detail carried by its parent's skin (Attachment::CarriedBy::Skin or Vertex) to the
/// skin around its root: the joint weights of the parent's 8 vertices nearest the root at rest
/// (Vertex: the nearest one), averaged, on the parent's joints only (Attachment::skin). A detail whose parent
/// has no skin there keeps the attachment joint. Part of refreshDerived.
void bindAttachments(Creature& creature);

}  // namespace polyp::anim
