#pragma once
/// A part (the report's *object*, §3.1): a linear skeleton with its own cyclic motion, attached
/// to its parent so that it follows the parent's deformed shape rigidly.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "polyp/anim/motion/motion.h"
#include "polyp/anim/motion/stack.h"
#include "polyp/anim/secondary.h"

namespace polyp::anim {

enum class PartKind { Outer, Inner };

/// The report's *correspondence* (§3.1): where a detail's root sits on its parent.
struct Attachment {
  int parentJoint = 0;    ///< joint of the parent chain whose deformed frame carries the detail
  RigidTransform offset;  ///< detail's rest frame expressed in that joint's rest frame
  /// What carries the detail on its parent.
  enum class CarriedBy {
    Skin,    ///< the parent's skin where it attaches (its bones blended as the skin blends them there)
    Joint,   ///< the attachment joint alone, as a file's skeleton carries a child bone (imported rigs)
    Vertex,  ///< the skin of the one parent vertex nearest the root, as the report's prototype did
  };
  CarriedBy carriedBy = CarriedBy::Skin;
  /// Derived (bindAttachments, by refreshDerived): per joint of the parent, how much it carries
  /// the detail's root — the skin weights of the parent's vertices around the root at rest (8, or
  /// the nearest one); empty: carried by the attachment joint.
  std::vector<double> skin = {};
  bool operator==(const Attachment& o) const {
    return parentJoint == o.parentJoint && offset == o.offset && carriedBy == o.carriedBy;
  }
};

struct BakedMotion;

struct Part {
  std::string name;
  int parent = -1;               ///< index in Creature::parts, -1 for the root; parents come first
  RigidTransform restFrame;      ///< part frame in creature coordinates at rest (origin: root joint)
  std::vector<Vec3> restJoints;  ///< part frame, root first, restJoints[0] = 0
  Attachment attachment;         ///< ignored for the root
  PartKind kind = PartKind::Outer;
  /// A rigid part (a shell, a horn) never bends: its motion turns the whole chain about its root,
  /// and no secondary motion deforms it (issue 6, rig corrections).
  bool rigid = false;
  /// The painted stroke this part was rigged from (PaintStroke::id), −1 for a part of a mesh's
  /// skeleton: a repainted shape is rigged again with each part's motion kept through its stroke.
  int paintStroke = -1;
  /// Everything that moves the part itself, in stage order (motion/stack.h): its drawn motion or
  /// imported clip, per-joint motions, a wave, a travel.
  MotionStack layers;
  SecondarySettings secondary;
  /// Derived: the loop a stateful model baked (refreshBakes); never saved, rebuilt on load.
  std::shared_ptr<const BakedMotion> baked;

  int jointCount() const { return static_cast<int>(restJoints.size()); }
  /// Whether anything moves the part itself (a layer that plays on it).
  bool animated() const { return layers.moves(*this); }
  /// Sum of rest bone lengths.
  double chainLength() const;
};

/// A part frame with its origin at `root` and +y toward `tip` (x, z: any right-handed pair): the
/// rest frame a rig gives a part along its chain.
RigidTransform frameAlong(const Vec3& root, const Vec3& tip);

}  // namespace polyp::anim
