#pragma once
/// Bending a linear chain toward a target (report §3.2.3).

#include <cmath>
#include <span>

#include "polyp/anim/types.h"

namespace polyp::anim {

/// The constant turn of a bend: joint k turns by base + (k+1)·alpha about `axis` (report §3.2.3).
struct BendAngle {
  Vec3 axis = Vec3::UnitZ();
  double alpha = 0.0;
  /// A rigid turn of the whole chain about its root, closing a miss the law alone leaves (0 for
  /// every chain the solve converges on; kept so the effector lands on the ray whatever the chain).
  double base = 0.0;
  /// The angle joint k's frame turns from rest.
  double turn(int k) const { return base + (k + 1) * alpha; }
};

/// θ between root→effector and root→target, the axis normal to both, and the constant turn α
/// that puts the effector on the root→target ray: α = 2θ/(N+1) for a straight chain of equal
/// bones (report eq. 4, exactly), else eq. 4 as the first guess of a Newton solve in the bend
/// plane (curved, S- or L-shaped, helical chains, unequal bones).
BendAngle bendAngle(std::span<const Vec3> restJoints, int effector, const Vec3& target);

/// Bends a chain so that the effector lands on the root→target axis, every joint turning by the
/// same angle α = 2θ/(N+1) about the axis normal to root→effector and root→target (report
/// §3.2.3, eq. 4), applied from the root to the leaf. Bone lengths never change. The effector
/// lands on the axis for any rest chain (see bendAngle).
/// @param[in]  restJoints  #J rest positions of a linear chain, root first (J ≥ 2)
/// @param[in]  effector    joint index in [1, J-1]; N = effector bones lie between it and the root
/// @param[in]  target      point in the chain's frame; only its direction from the root matters
/// @param[out] joints      #J bent positions (root unchanged)
/// @param[out] rotations   #J rotations of each joint's frame from rest (joint i turns bone i)
void bendChain(std::span<const Vec3> restJoints, int effector, const Vec3& target, std::span<Vec3> joints,
               std::span<Quat> rotations);

/// The most a re-bend turns one bone from the one before it (soft limit, radians): 40°.
constexpr double kMaxRebend = 40.0 * M_PI / 180.0;

/// Re-poses a chain so that each bone, from the root out, points at the target given for its far
/// joint (report §3.3.1 step 4, §3.3.2: "rescale, then bend"). Bone lengths never change; each
/// bone turns the shortest way from where the joint before carries it (no twist builds up), by
/// at most `maxBend` (a soft limit: turns under half of it are kept exactly; 0: none), so a target behind its
/// bone's start saturates the bend instead of folding the chain back on itself.
/// @param[in]  restJoints  #J rest positions, root first
/// @param[in]  targets     #J wanted positions (targets[0] is ignored: the root stays)
/// @param[out] joints      #J re-posed positions
/// @param[out] rotations   #J rotations of each joint's frame from rest
void rebendChain(std::span<const Vec3> restJoints, std::span<const Vec3> targets, std::span<Vec3> joints,
                 std::span<Quat> rotations, double maxBend = kMaxRebend);

/// report §3.3.2 ("a function that rescales the skeleton, followed by the bending"): the displaced
/// chain scaled about its root to the rest chain's length, each joint placed where its share of
/// the rest length falls along it, so a displacement that shortens the chain cannot leave a joint
/// behind the one before it.
/// @param[in]     restJoints  #J rest positions
/// @param[in,out] targets     #J displaced positions (targets[0], the root, stays)
void rescaleChain(std::span<const Vec3> restJoints, std::span<Vec3> targets);

/// Positions of a chain from its joint rotations (forward kinematics from the rest chain).
void chainFromRotations(std::span<const Vec3> restJoints, std::span<const Quat> rotations,
                        std::span<Vec3> joints);

}  // namespace polyp::anim
