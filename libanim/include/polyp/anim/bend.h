#pragma once
/// Bending a linear chain toward a target (report §3.2.3).

#include <span>

#include "polyp/anim/types.h"

namespace polyp::anim {

/// The constant turn of a bend: every joint turns by `alpha` about `axis` (report §3.2.3, eq. 4).
struct BendAngle {
  Vec3 axis = Vec3::UnitZ();
  double alpha = 0.0;
};

/// θ between root→effector and root→target, the axis normal to both, and α = 2θ/(N+1).
BendAngle bendAngle(std::span<const Vec3> restJoints, int effector, const Vec3& target);

/// Bends a chain so that the effector lands on the root→target axis, every joint turning by the
/// same angle α = 2θ/(N+1) about the axis normal to root→effector and root→target (report
/// §3.2.3, eq. 4), applied from the root to the leaf. Bone lengths never change. Exact for a
/// straight rest chain; a curved rest chain bends the same way about the same axis.
/// @param[in]  restJoints  #J rest positions of a linear chain, root first (J ≥ 2)
/// @param[in]  effector    joint index in [1, J-1]; N = effector bones lie between it and the root
/// @param[in]  target      point in the chain's frame; only its direction from the root matters
/// @param[out] joints      #J bent positions (root unchanged)
/// @param[out] rotations   #J rotations of each joint's frame from rest (joint i turns bone i)
void bendChain(std::span<const Vec3> restJoints, int effector, const Vec3& target, std::span<Vec3> joints,
               std::span<Quat> rotations);

}  // namespace polyp::anim

namespace polyp::anim {

/// Re-poses a chain so that each bone, from the root out, points at the target given for its far
/// joint (report §3.3.1 step 4, §3.3.2: "rescale, then bend"). Bone lengths never change; each
/// joint turns its rest bone the shortest way, so no twist builds up along the chain.
/// @param[in]  restJoints  #J rest positions, root first
/// @param[in]  targets     #J wanted positions (targets[0] is ignored: the root stays)
/// @param[out] joints      #J re-posed positions
/// @param[out] rotations   #J rotations of each joint's frame from rest
void rebendChain(std::span<const Vec3> restJoints, std::span<const Vec3> targets, std::span<Vec3> joints,
                 std::span<Quat> rotations);

/// Positions of a chain from its joint rotations (forward kinematics from the rest chain).
void chainFromRotations(std::span<const Vec3> restJoints, std::span<const Quat> rotations,
                        std::span<Vec3> joints);

}  // namespace polyp::anim
