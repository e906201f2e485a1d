#pragma once
/// Contact between parts (issue 30, the report's §5 "collisions"): each part's collision shape —
/// a capsule per bone with the radius of the rest skin around it, made once per rig — and the
/// measure of how deep posed parts pass through each other. Resolution builds on it.

#include <span>
#include <utility>
#include <vector>

#include "polyp/anim/evaluate.h"
#include "polyp/anim/scene.h"
#include "polyp/anim/sync.h"

namespace polyp::anim {

/// One bone's capsule: the segment from joint `joint` to `joint + 1` of a creature (its
/// creature-wide numbering) swept by a ball of `radius` (at rest: a stretch s thins it by 1/√s).
struct BoneCapsule {
  int creature = 0;
  int part = 0;
  int joint = 0;
  double radius = 0.0;
};

/// The capsules of every part of a scene, and which of them may meet. Capsules of one part never
/// do (a chain bends, it does not meet itself here), nor a capsule and a part it already touches
/// at rest — a detail's first bones sunk in its parent's skin (against every bone of the parent;
/// the parent's bones against the detail's that they touch only), siblings grown from one spot:
/// they are in contact by construction, not by motion.
struct CollisionShape {
  std::vector<BoneCapsule> capsules;
  /// Per creature, per part: its capsules, [first, last) in `capsules`.
  std::vector<std::vector<std::pair<int, int>>> partCapsules;
  /// Capsule index pairs (a < b) left out, sorted.
  std::vector<std::pair<int, int>> restContacts;
};

/// The shape of one creature alone (what its own pose resolves contacts against).
CollisionShape collisionShape(const Creature& creature);

/// Builds the shape of a scene at rest. A bone's radius is the median distance to it of its
/// part's skin vertices that lie nearest that bone (rest, creature frame); a bone no vertex is
/// nearest takes its neighbours' (a part without skin: a twentieth of its length).
CollisionShape collisionShape(const Scene& scene);

/// Turns contact on for a scene (SceneSecondary::contact, with `margin`) and gives each creature
/// its collision shape (Creature::contact).
void enableContact(Scene& scene, double margin);

/// Two capsules passing through each other.
struct Penetration {
  int a = -1, b = -1;  ///< capsule indices, a < b
  /// How deep: r_a + r_b − the distance between the posed segments, over the thinner radius.
  double depth = 0.0;
};

/// Every pair of capsules of the posed scene deeper into each other than `minDepth` (in the
/// thinner radius), rest contacts left out; parts whose bounding boxes do not meet are skipped.
/// @param[in]  poses  #creatures, as evaluate gives them
/// @param[out] out    the pairs, in capsule order
void penetrations(const CollisionShape& shape, std::span<const CreaturePose> poses, double minDepth,
                  std::vector<Penetration>& out);

/// Resolves contacts of the parts in `level` (one depth of the tree, posed) against the parts
/// already resolved (`resolved[j]`: a shallower part, or one of this level resolved before): each joint
/// of the part, its bone's capsule, pushed out of the capsules of every other part it is
/// deeper in than `margin` allows (the deepest capsule of each part), the pushes spread back along
/// the chain towards its root (joint m takes min(1, s_m / s_k) of joint k's push, s the rest arc
/// length) so the part bends away rather than dents, then the chain re-made from its root with its
/// bones' lengths kept; up to 16 rounds, while contacts remain. A pure function of the pose: periodic and
/// deterministic with it. Marks the level's parts resolved.
/// @param[in]     offsets  the creature's jointOffsets()
/// @param[in,out] resolved #parts
/// @param[in,out] pose     the creature's pose: the level's parts' joints move
void resolveContacts(const Creature& creature, const CollisionShape& shape, std::span<const int> level,
                     std::span<const int> offsets, double margin, std::vector<char>& resolved,
                     CreaturePose& pose);

/// How far parts pass through each other over a scene's loop (the measure issue 30 is judged by).
struct PenetrationSurvey {
  double length = 0.0;          ///< seconds covered: the scene's length (sceneLength)
  std::vector<double> times;    ///< the samples, evenly over [0, length)
  std::vector<double> deepest;  ///< per sample, the deepest penetration (thinner radii; 0: none)
  int framesThrough = 0;        ///< samples with a pair deeper than the threshold
  double worst = 0.0;           ///< the deepest of all
  /// The pairs of parts ever deeper than the threshold, as (creature, part) pairs, sorted.
  std::vector<std::pair<std::pair<int, int>, std::pair<int, int>>> partPairs;
};

/// Samples the scene's loop `samples` times (evaluate, secondary motion included) and measures.
PenetrationSurvey surveyPenetration(const Scene& scene, const CollisionShape& shape, int samples,
                                    double threshold = 0.25);

/// The closest points of segments [p0, p1] and [q0, q1] (the first on [p0, p1]).
std::pair<Vec3, Vec3> closestPoints(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);
/// The squared distance between segments [p0, p1] and [q0, q1].
double segmentDistanceSquared(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

}  // namespace polyp::anim
