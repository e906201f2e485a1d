#pragma once
/// Automatic rigging (issue 6; the report's §5 future work): a closed mesh → curve skeleton →
/// loops cut into a tree → linear chains → parts in a hierarchy (root = the chain of largest
/// volume, details breadth-first over junctions) → joints → bone-heat skin weights → a Creature.

#include <string>
#include <vector>

#include "polyp/anim/creature.h"
#include "polyp/model/core/mesh.h"
#include "polyp/model/core/progress.h"

namespace polyp::model {

struct RigOptions {
  int maxSkeletonFaces = 20000;  ///< larger meshes are skeletonized on a simplified copy
  double pruneRatio = 1.5;       ///< a tip branch shorter than this × its junction's radius is noise
  double radiusJump = 3.0;     ///< a junction-free skeleton whose radius changes by this factor is two parts
  double contractRatio = 2.0;  ///< junctions closer than this × their radius are one junction
  double continuationRadius = 0.7;  ///< through a junction a part goes on into the straightest chain at least
                                    ///< this thick (near the junction, × the part's mean radius)
  double continuationDegrees = 35;  ///< … and at most this far off its direction
  double jointSpacing = 0.75;       ///< joints every this × the part's mean radius…
  int minBones = 3, maxBones = 20;  ///< … within these bounds per part
};

/// What the rig did, one line per decision ("cut a skeleton loop at …", "pruned 3 spurious
/// branches", …).
struct RigReport {
  std::vector<std::string> notes;
  int loopsCut = 0;
  int branchesPruned = 0;
};

/// `mesh` must be closed and manifold (repairMesh). Throws Error (nothing built) when no skeleton
/// can be made, Cancelled when `progress` returns false. Parts are named "body", then
/// "limb_<i>", "limb_<i>_<j>"… by depth.
anim::Creature rigMesh(const TriangleMesh& mesh, const std::string& name = "creature",
                       const RigOptions& options = {}, RigReport* report = nullptr,
                       const Progress& progress = {});

/// The skin of `creature` (its parts and joints made): `mesh`'s vertices and triangles, and each
/// vertex's weights by bone heat over every bone (bone_heat.h). vertexPart is left for the caller.
void skinByBoneHeat(const TriangleMesh& mesh, anim::Creature& creature, const Progress& progress = {});

/// bones + 1 points at equal arc length along a polyline, from arc length `from` to its end (the
/// joints of a part along its axis).
std::vector<anim::Vec3> pointsAlong(const std::vector<anim::Vec3>& polyline, double from, int bones);

/// The joint of `part` nearest to a point (creature frame): where a detail there attaches.
int nearestJoint(const anim::Part& part, const anim::Vec3& at);

/// Depth of each part in the hierarchy (root 0).
std::vector<int> partDepths(const anim::Creature& creature);

}  // namespace polyp::model
