#pragma once
/// Evaluation is a pure function of time: pose = evaluate(scene, t), then skin(pose).

#include <span>
#include <vector>

#include "polyp/anim/scene.h"

namespace polyp::anim {

/// World pose of every joint of one creature, in the creature-wide joint numbering.
struct CreaturePose {
  std::vector<Vec3> positions;             ///< #J world positions
  std::vector<Quat> rotations;             ///< #J world orientations of the joint frames
  std::vector<RigidTransform> partFrames;  ///< #P world frame of each part's root (its stroke frame)
  /// #J the length scale s of each joint's bone (a stretching motion, issue 19; 1: none): the
  /// skin around it scales by s along the rest bone and by 1/√s across.
  std::vector<double> stretches;
};

struct ScenePose {
  double time = 0.0;
  std::vector<CreaturePose> creatures;
};

/// Poses a creature at scene time t: parts in tree order, each bent toward its trajectory's
/// target in the frame of its attachment on the already posed parent (report §3.1, §3.2.3),
/// then, unless `secondary` is off, its own velocity skinning and the motion its ancestors induce,
/// blended by the speed of its attachment (report §3.2.4, §3.3). Velocities come from the same
/// pure function at t ± kVelocityStep, so the result depends on t only: bit-identical for the
/// same (creature, t), whatever was evaluated before. Reuses `out`'s storage.
void evaluateCreature(const Creature& creature, double t, CreaturePose& out,
                      const SceneSecondary& secondary = {});

/// Bending only (no secondary motion): the pose the report's §3.2.3 alone gives.
void evaluateBending(const Creature& creature, double t, CreaturePose& out);

/// Part i alone as evaluateBending poses it at t (ancestors bent, rigid parts and clips
/// included, by the same code): its root frame (world) and its chain in that frame. What a
/// stateful secondary model follows.
/// @param[out] root       world frame of the part's root
/// @param[out] joints     #J positions in the part frame
/// @param[out] rotations  #J joint frames in the part frame
void bendingPoseOfPart(const Creature& creature, int part, double t, RigidTransform& root,
                       std::span<Vec3> joints, std::span<Quat> rotations);

/// The pose of every creature at scene time t.
ScenePose evaluate(const Scene& scene, double t);

/// Every part straight as rigged (no layer, no bake, no secondary motion): the one rest pose, for
/// the window's Rest Pose aid and for framing renders.
ScenePose evaluateRest(const Scene& scene);

/// The skin's scale round joint `joint` of `part` for a stretch s: s along its rest bone (in the
/// creature frame; the last joint takes the bone before it), 1/√s across, so volume is kept.
Eigen::Matrix3d stretchMatrix(const Part& part, int joint, double s);

/// Per-joint skinning matrices: x ↦ A x + b maps a rest vertex (creature frame) to the world.
struct SkinMatrices {
  std::vector<Eigen::Matrix<float, 3, 4>> transforms;  ///< #J [A | b]
};

/// Skinning matrices of a pose (one per joint).
void skinMatrices(const Creature& creature, const CreaturePose& pose, SkinMatrices& out);

/// Linear blend skinning of the creature's mesh.
/// @param[out] vertices  #V world positions
void skin(const Creature& creature, const CreaturePose& pose, std::span<Eigen::Vector3f> vertices);

/// Same, from precomputed matrices (lets callers reuse them).
void skin(const SkinBinding& binding, const SkinMatrices& matrices, std::span<Eigen::Vector3f> vertices);

/// Some of the vertices only (what a coarser drawing uses): vertices[i] is vertex which[i] skinned.
void skin(const SkinBinding& binding, const SkinMatrices& matrices, std::span<const std::uint32_t> which,
          std::span<Eigen::Vector3f> vertices);

/// Area-weighted vertex normals of a triangle mesh (unit length; zero for isolated vertices).
/// @param[in]  vertices   #V positions
/// @param[in]  triangles  #F vertex indices
/// @param[out] normals    #V
void vertexNormals(std::span<const Eigen::Vector3f> vertices,
                   std::span<const std::array<std::uint32_t, 3>> triangles,
                   std::span<Eigen::Vector3f> normals);

}  // namespace polyp::anim
