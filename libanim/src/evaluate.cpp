#include "polyp/anim/evaluate.h"

#include <algorithm>
#include <span>

#include "polyp/anim/bend.h"
#include "polyp/anim/collision.h"
#include "polyp/anim/secondary_model.h"

namespace polyp::anim {

namespace {

/// Scratch arrays of one evaluation; thread-local so evaluation allocates once per thread.
struct Workspace {
  std::vector<Vec3> positions, targets, displaced, omega;
  std::vector<Quat> rotations, induced;
};

/// A detail's root frame, carried by its parent's posed attachment joint (report §3.1): the
/// joint's skin transform — how a file's skeleton carries a child bone (Attachment::CarriedBy::Joint).
RigidTransform attachedFrame(const Part& part, const Quat& jointRotation, const Vec3& jointPosition) {
  return RigidTransform{jointRotation, jointPosition} * part.attachment.offset;
}

/// How much each bone of a chain carries a rest point x (creature frame), as its skin does near
/// there: w ∝ 1/(d² + ε²)², d the distance to the bone, normalized; into `weights` (#bones).
void boneWeights(const Part& chain, const Vec3& x, std::vector<double>& weights) {
  const std::size_t bones = chain.restJoints.size() - 1;
  const double eps = 0.1 * chain.chainLength() / static_cast<double>(std::max<std::size_t>(bones, 1));
  weights.resize(bones);
  double sum = 0.0;
  for (std::size_t b = 0; b < bones; ++b) {
    const Vec3 a = chain.restFrame * chain.restJoints[b], d = chain.restFrame * chain.restJoints[b + 1] - a;
    const double f = d.squaredNorm() > 0.0 ? std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    const double r2 = (x - (a + f * d)).squaredNorm() + eps * eps;
    weights[b] = 1.0 / (r2 * r2);
    sum += weights[b];
  }
  for (double& w : weights) w /= sum;
}

/// Where a posed chain's skin takes the rest point x (creature frame), and its turn (creature →
/// world): the joints' skin transforms blended by `weights` (one a joint, from the first; the
/// tip's may be left out). The chain's joints are given in the world (`positions`,
/// `rotations`), with its stretch s.
RigidTransform carriedBySkin(const Part& chain, const std::vector<double>& weights, const Vec3& x,
                             const Vec3* positions, const Quat* rotations, double s) {
  const Quat restInverse = chain.restFrame.rotation.conjugate();
  Vec3 position = Vec3::Zero();
  Eigen::Vector4d turn = Eigen::Vector4d::Zero();
  for (std::size_t b = 0; b < weights.size(); ++b) {
    const double w = weights[b];
    if (w < 1e-12) continue;
    const Quat delta = rotations[b] * restInverse;  // joint b's turn, creature → world
    const Vec3 rest = chain.restFrame * chain.restJoints[b];
    const Vec3 arm = stretchMatrix(chain, static_cast<int>(b), s) * (x - rest);
    position += w * (positions[b] + delta * arm);
    turn += (turn.dot(delta.coeffs()) < 0.0 ? -w : w) * delta.coeffs();
  }
  Quat q;
  q.coeffs() = turn;
  return {q.normalized(), position};
}

/// A detail's root frame on its posed parent: carried by the parent's skin where it attaches, its
/// joints blended as the skin around the root blends them (Attachment::skin; issue 29: carried by
/// one joint, the root slid over and into the parent), or by the attachment joint, as a file's
/// skeleton carries a child bone and as an unbound detail is.
RigidTransform detailFrame(const Part& part, const Part& parent, const Vec3* positions, const Quat* rotations,
                           double parentStretch) {
  const std::vector<double>& weights = part.attachment.skin;
  if (part.attachment.carriedBy == Attachment::CarriedBy::Joint ||
      weights.size() != parent.restJoints.size()) {
    const auto j = static_cast<std::size_t>(part.attachment.parentJoint);
    return attachedFrame(part, rotations[j], positions[j]);
  }
  const RigidTransform skin =
      carriedBySkin(parent, weights, part.restFrame.translation, positions, rotations, parentStretch);
  return {skin.rotation * part.restFrame.rotation, skin.translation};
}

/// A root part's frame at t: its rest frame in the world, moved along its travel.
RigidTransform travelledFrame(const Creature& creature, const Part& root, double t) {
  return creature.placement * root.restFrame * RigidTransform{Quat::Identity(), root.layers.rootShift(t)};
}

/// The frame of part i's root at this pose: its rest frame for the root, else carried by its
/// already posed parent (detailFrame).
RigidTransform rootFrame(const Creature& creature, std::size_t i, const std::vector<int>& offsets,
                         const CreaturePose& pose, double t) {
  const Part& part = creature.parts[i];
  if (part.parent < 0) return travelledFrame(creature, part, t);
  const auto first = static_cast<std::size_t>(offsets[part.parent]);
  return detailFrame(part, creature.parts[static_cast<std::size_t>(part.parent)], &pose.positions[first],
                     &pose.rotations[first], pose.stretches[first]);
}

/// An inner part (PartKind::Inner: a nucleus, a seed) carried by its parent's skin deformation
/// rather than by one joint: each of its joints goes where the parent's skin takes its rest
/// position (carriedBySkin) and turns by its turn, so it stays inside however the parent bends.
/// Reads the parent's joints from `pose`; writes part i's joints and root frame.
void poseInner(const Creature& creature, std::size_t i, const std::vector<int>& offsets, CreaturePose& pose) {
  const Part& part = creature.parts[i];
  const Part& parent = creature.parts[static_cast<std::size_t>(part.parent)];
  const auto first = static_cast<std::size_t>(offsets[part.parent]);
  thread_local std::vector<double> weights;
  for (std::size_t k = 0; k < part.restJoints.size(); ++k) {
    const Vec3 x = part.restFrame * part.restJoints[k];  // creature frame, at rest
    boneWeights(parent, x, weights);
    // Per bone, its stretch: the skin of a stretched parent scales along each rest bone.
    const RigidTransform skin = carriedBySkin(parent, weights, x, &pose.positions[first],
                                              &pose.rotations[first], pose.stretches[first]);
    const auto j = static_cast<std::size_t>(offsets[i]) + k;
    pose.positions[j] = skin.translation;
    pose.rotations[j] = skin.rotation * part.restFrame.rotation;
  }
  const auto root = static_cast<std::size_t>(offsets[i]);
  pose.partFrames[i] = RigidTransform{pose.rotations[root], pose.positions[root]};
}

bool isInner(const Part& part) {
  return part.kind == PartKind::Inner && part.parent >= 0 && !part.restJoints.empty();
}

/// A stretched chain: every joint s times as far from the root along the chain as it was.
void stretchChain(double s, std::span<Vec3> positions) {
  for (std::size_t k = 1; k < positions.size(); ++k)
    positions[k] = positions[0] + s * (positions[k] - positions[0]);
}

/// Part-frame pose at t: every layer of its stack (its motion or clip, per-joint motions, its
/// wave), then its stretch (a contracting motion). Returns the stretch s (1: none).
double bendPart(const Part& part, double t, std::span<Vec3> positions, std::span<Quat> rotations) {
  ChainPose pose{positions, rotations};
  part.layers.pose(part, t, pose);
  if (pose.stretch != 1.0) stretchChain(pose.stretch, positions);
  return pose.stretch;
}

/// Part i's stretch written to its joints (they are 1 unless stretched).
void setStretch(CreaturePose& pose, const std::vector<int>& offsets, std::size_t i, std::size_t count,
                double s) {
  if (s == 1.0) return;
  std::fill_n(pose.stretches.begin() + offsets[i], count, s);
}

void toWorld(const RigidTransform& root, std::span<const Vec3> positions, std::span<const Quat> rotations,
             Vec3* worldPositions, Quat* worldRotations) {
  for (std::size_t k = 0; k < positions.size(); ++k) {
    worldPositions[k] = root * positions[k];
    worldRotations[k] = root.rotation * rotations[k];
  }
}

void resize(CreaturePose& pose, std::size_t joints, std::size_t parts) {
  pose.positions.resize(joints);
  pose.rotations.resize(joints);
  pose.stretches.assign(joints, 1.0);
  pose.partFrames.resize(parts);
}

/// Index of the first ancestor of part i with a drawn motion (report Figure 38's fix), or -1.
int firstAnimatedAncestor(const Creature& creature, int i) {
  for (int a = creature.parts[i].parent; a >= 0; a = creature.parts[a].parent) {
    if (creature.parts[a].animated()) return a;
  }
  return -1;
}

}  // namespace

void evaluateBending(const Creature& creature, double t, CreaturePose& out) {
  resize(out, static_cast<std::size_t>(creature.jointCount()), creature.parts.size());
  const std::vector<int> offsets = creature.jointOffsets();
  thread_local std::vector<Vec3> positions;
  thread_local std::vector<Quat> rotations;
  for (std::size_t i = 0; i < creature.parts.size(); ++i) {
    const Part& part = creature.parts[i];
    const auto count = static_cast<std::size_t>(part.jointCount());
    positions.resize(count);
    rotations.resize(count);
    if (isInner(part)) {
      poseInner(creature, i, offsets, out);
      continue;
    }
    const RigidTransform root = rootFrame(creature, i, offsets, out, t);
    out.partFrames[i] = root;
    setStretch(out, offsets, i, count, bendPart(part, t, positions, rotations));
    toWorld(root, positions, rotations, &out.positions[offsets[i]], &out.rotations[offsets[i]]);
  }
}

void bendingPoseOfPart(const Creature& creature, int i, double t, RigidTransform& root,
                       std::span<Vec3> joints, std::span<Quat> rotations) {
  thread_local std::vector<int> line;  // part i and its ancestors, i first
  thread_local std::vector<Vec3> scratch;
  thread_local std::vector<Quat> turns;
  line.clear();
  for (int k = i; k >= 0; k = creature.parts[static_cast<std::size_t>(k)].parent) line.push_back(k);
  root = travelledFrame(creature, creature.parts[static_cast<std::size_t>(line.back())], t);
  for (std::size_t k = line.size() - 1; k > 0; --k) {  // down from the creature's root to i's parent
    const Part& parent = creature.parts[static_cast<std::size_t>(line[k])];
    const Part& child = creature.parts[static_cast<std::size_t>(line[k - 1])];
    scratch.resize(parent.restJoints.size());
    turns.resize(parent.restJoints.size());
    const double s = bendPart(parent, t, scratch, turns);
    for (std::size_t q = 0; q < scratch.size(); ++q) {  // to the world
      scratch[q] = root * scratch[q];
      turns[q] = root.rotation * turns[q];
    }
    root = detailFrame(child, parent, scratch.data(), turns.data(), s);
  }
  bendPart(creature.parts[static_cast<std::size_t>(i)], t, joints, rotations);
}

namespace {

/// What the central difference needs at t ± h (report §3.3.2): every part's root frame, and the
/// world joint frames of the parts that carry others. Cheaper than a full pose.
void velocityPass(const Creature& creature, double t, const std::vector<int>& offsets,
                  const std::vector<char>& carries, CreaturePose& out) {
  resize(out, static_cast<std::size_t>(creature.jointCount()), creature.parts.size());
  thread_local std::vector<Vec3> positions;
  thread_local std::vector<Quat> rotations;
  for (std::size_t i = 0; i < creature.parts.size(); ++i) {
    const Part& part = creature.parts[i];
    const auto count = static_cast<std::size_t>(part.jointCount());
    if (isInner(part)) {
      poseInner(creature, i, offsets, out);
      continue;
    }
    const RigidTransform root = rootFrame(creature, i, offsets, out, t);
    out.partFrames[i] = root;
    if (carries[i]) {
      positions.resize(count);
      rotations.resize(count);
      setStretch(out, offsets, i, count, bendPart(part, t, positions, rotations));
      toWorld(root, positions, rotations, &out.positions[offsets[i]], &out.rotations[offsets[i]]);
    }
  }
}

struct Context {
  const Creature& creature;
  const std::vector<int>& offsets;
  const std::vector<char>& carries;
  const SceneSecondary& secondary;
  const std::vector<double>& lengths;  ///< chain length of every part
  const CreaturePose& before;
  const CreaturePose& after;
};

/// The prototype's own velocity skinning on part i's bent chain (SecondaryModel::Prototype).
void prototypeOwn(const Creature& creature, int i, const MotionLayer& own, double t,
                  const SceneSecondary& secondary, Workspace& w) {
  thread_local std::vector<Quat> turns;
  const Part& part = creature.parts[static_cast<std::size_t>(i)];
  const auto bend = [&](double at, std::span<Vec3> joints) {
    turns.resize(joints.size());
    RigidTransform root;
    bendingPoseOfPart(creature, i, at, root, joints, turns);
    return root.rotation;
  };
  const Vec3 omega = prototypeEffectorTurn(bend, part.jointCount(), own.effector(), t);
  prototypeOwnVelocitySkinning(own.effector(), omega,
                               kPrototypeOwnStiffness * secondary.magnitude * part.secondary.ownGain,
                               w.rotations, w.positions);
}

/// Final pose of part i at t: bending, own velocity skinning, induced motion, blend (eq. 6).
void posePart(const Context& x, double t, std::size_t i, CreaturePose& out) {
  thread_local Workspace w;
  const Creature& creature = x.creature;
  const Part& part = creature.parts[i];
  const SecondarySettings& s = part.secondary;
  const double h = kVelocityStep;
  const auto count = static_cast<std::size_t>(part.jointCount());
  const auto first = static_cast<std::size_t>(x.offsets[i]);
  if (isInner(part)) {  // carried by the parent's skin: no motion of its own
    poseInner(creature, i, x.offsets, out);
    return;
  }
  w.positions.resize(count);
  w.rotations.resize(count);
  const RigidTransform root = rootFrame(creature, i, x.offsets, out, t);
  out.partFrames[i] = root;
  const double stretch = bendPart(part, t, w.positions, w.rotations);
  setStretch(out, x.offsets, i, count, stretch);
  bool rechained = false;  // positions made again from the rest bones: stretch them again

  if (!part.layers.takesSecondary()) {  // an imported clip plays as it was made
    toWorld(root, w.positions, w.rotations, &out.positions[first], &out.rotations[first]);
    return;
  }
  const bool flexible = !part.rigid;
  if (flexible && s.enabled && (s.model == SecondaryModel::MassSpring || s.model == SecondaryModel::Plugin) &&
      part.baked && part.baked->joints == static_cast<int>(count)) {
    // A stateful model's loop, baked (secondary_model.h): read it, like any function of t; a
    // stretching motion still stretches the chain it gives.
    part.baked->sample(t, w.rotations);
    chainFromRotations(part.restJoints, w.rotations, w.positions);
    if (stretch != 1.0) stretchChain(stretch, w.positions);
    toWorld(root, w.positions, w.rotations, &out.positions[first], &out.rotations[first]);
    return;
  }

  const MotionLayer* own = part.layers.ownStroke(part);  // the part's own stroke (eq. 6)
  if (s.model == SecondaryModel::Prototype) {            // as the report's prototype played it: no own
    // velocity skinning on the creature's root part, no induced motion
    if (flexible && s.enabled && own && s.ownGain > 0.0 && part.parent >= 0)
      prototypeOwn(creature, static_cast<int>(i), *own, t, x.secondary, w);
    toWorld(root, w.positions, w.rotations, &out.positions[first], &out.rotations[first]);
    return;
  }
  if (flexible && s.enabled && own && s.ownGain > 0.0 && own->effector() + 1 < part.jointCount()) {
    w.omega.resize(count);
    if (own->angularVelocity(part, t, kOwnLag, w.omega)) {
      ownVelocitySkinning(part.restJoints, own->effector(),
                          w.omega[static_cast<std::size_t>(own->effector())],
                          kOwnStiffness * x.secondary.magnitude * s.ownGain, w.rotations, w.positions);
      rechained = true;
    }
  }

  const int ancestor = flexible && s.enabled && s.inducedGain > 0.0
                           ? firstAnimatedAncestor(creature, static_cast<int>(i))
                           : -1;
  if (ancestor >= 0) {
    // The ancestors' motion, felt through this part's root frame (report §3.3.2).
    const RigidTransform& a = x.before.partFrames[i];
    const RigidTransform& b = x.after.partFrames[i];
    const Vec3 omega = angularVelocity(a.rotation, b.rotation, 2.0 * h);
    const double length = x.lengths[i];
    const double speed = (b.translation - a.translation).norm() / (2.0 * h) / length;
    const double alpha = own ? inducedBlend(speed, s.blendLow, s.blendHigh) : 1.0;
    if (alpha > 0.0) {
      w.targets.resize(count);
      w.displaced.resize(count);
      w.induced.resize(count);
      // The chain as carried: at rest, or waving (a wave without a drawn motion keeps its shape
      // under the induced motion, which then replaces the pose whole).
      for (std::size_t k = 0; k < count; ++k)
        w.targets[k] = root * (own ? part.restJoints[k] : w.positions[k]);
      const Part& parent = creature.parts[part.parent];
      const double closeness = (part.attachment.parentJoint + 1.0) / parent.jointCount();
      inducedDisplacement(w.targets, omega, out.partFrames[ancestor].translation, closeness, length,
                          x.lengths[static_cast<std::size_t>(ancestor)],
                          kInducedStiffness * x.secondary.magnitude * s.inducedGain, w.displaced);
      // The creature's travel, felt as the root part's frame moving (it never turns).
      std::size_t top = i;
      while (creature.parts[top].parent >= 0) top = static_cast<std::size_t>(creature.parts[top].parent);
      const Vec3 travel =
          (x.after.partFrames[top].translation - x.before.partFrames[top].translation) / (2.0 * h);
      trailingDisplacement(w.displaced, travel, length, x.lengths[top],
                           kTrailStiffness * x.secondary.magnitude * s.inducedGain);
      const RigidTransform toPart = root.inverse();
      for (std::size_t k = 0; k < count; ++k) w.targets[k] = toPart * w.displaced[k];
      rescaleChain(part.restJoints, w.targets);  // report §3.3.2: rescale, then bend
      rebendChain(part.restJoints, w.targets, w.displaced, w.induced);
      for (std::size_t k = 0; k < count; ++k)
        w.rotations[k] = blendOwnInduced(w.rotations[k], w.induced[k], alpha);
      chainFromRotations(part.restJoints, w.rotations, w.positions);
      rechained = true;
    }
  }
  if (rechained && stretch != 1.0) stretchChain(stretch, w.positions);
  toWorld(root, w.positions, w.rotations, &out.positions[first], &out.rotations[first]);
}

}  // namespace

void evaluateCreature(const Creature& creature, double t, CreaturePose& out,
                      const SceneSecondary& secondary) {
  bool anyMotion = false;
  for (const auto& p : creature.parts) anyMotion = anyMotion || p.animated();
  if (!secondary.enabled || secondary.magnitude <= 0.0 || !anyMotion) {
    evaluateBending(creature, t, out);
    return;
  }
  const std::vector<int> offsets = creature.jointOffsets();
  std::vector<char> carries(creature.parts.size(), 0);
  std::vector<int> depth(creature.parts.size(), 0);
  int deepest = 0;
  for (std::size_t i = 1; i < creature.parts.size(); ++i) {
    carries[static_cast<std::size_t>(creature.parts[i].parent)] = 1;
    depth[i] = depth[static_cast<std::size_t>(creature.parts[i].parent)] + 1;
    deepest = std::max(deepest, depth[i]);
  }
  thread_local CreaturePose before, after;
  velocityPass(creature, t - kVelocityStep, offsets, carries, before);
  velocityPass(creature, t + kVelocityStep, offsets, carries, after);

  resize(out, static_cast<std::size_t>(creature.jointCount()), creature.parts.size());
  std::vector<double> lengths(creature.parts.size());
  for (std::size_t i = 0; i < lengths.size(); ++i) lengths[i] = creature.parts[i].chainLength();
  const Context context{creature, offsets, carries, secondary, lengths, before, after};
  const bool contact = secondary.contact && creature.contact;
  std::vector<char> resolved(contact ? creature.parts.size() : 0, 0);  // parts whose contacts are resolved
  // Parts of one depth depend only on shallower ones: pose each level in parallel.
  std::vector<std::vector<int>> levels(static_cast<std::size_t>(deepest) + 1);
  for (std::size_t i = 0; i < creature.parts.size(); ++i) levels[depth[i]].push_back(static_cast<int>(i));
  for (const auto& level : levels) {
    const auto n = static_cast<std::ptrdiff_t>(level.size());
    // Only for big levels: OpenMP's threads spin a few ms after each region, taking the cores that
    // the window's software GL rasterizes on, for a level that would have taken a fraction of that.
#pragma omp parallel for schedule(static) if (n >= 256)
    for (std::ptrdiff_t k = 0; k < n; ++k) posePart(context, t, static_cast<std::size_t>(level[k]), out);
    // Contact (issue 30): the level pushed out of what is posed before it, before its details
    // are carried on it.
    if (contact)
      resolveContacts(creature, *creature.contact, level, offsets, secondary.contactMargin, resolved, out);
  }
}

ScenePose evaluateRest(const Scene& scene) {
  ScenePose pose;
  for (const auto& c : scene.creatures) {
    Creature still;
    still.placement = c.placement;
    still.parts = c.parts;
    for (auto& part : still.parts) {
      part.layers.clear();
      part.baked.reset();
    }
    pose.creatures.emplace_back();
    evaluateBending(still, 0.0, pose.creatures.back());
  }
  return pose;
}

ScenePose evaluate(const Scene& scene, double t) {
  ScenePose pose;
  pose.time = t;
  pose.creatures.resize(scene.creatures.size());
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    evaluateCreature(scene.creatures[c], t, pose.creatures[c], scene.secondary);
  }
  return pose;
}

}  // namespace polyp::anim
