#include "polyp/anim/collision.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace polyp::anim {

namespace {

/// Closest point parameter on [a, b] to p.
double closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  return dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
}

/// The radius of each bone of part p: the median distance of the vertices nearest it.
std::vector<double> boneRadii(const Creature& creature, int p) {
  const Part& part = creature.parts[static_cast<std::size_t>(p)];
  const std::size_t bones = part.restJoints.size() - 1;
  std::vector<Vec3> joints(part.restJoints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) joints[j] = part.restFrame * part.restJoints[j];
  std::vector<std::vector<double>> distances(bones);
  const SkinBinding& skin = creature.skin;
  for (std::size_t v = 0; v < skin.vertexCount() && v < skin.vertexPart.size(); ++v) {
    if (skin.vertexPart[v] != p) continue;
    const Vec3 x = skin.restVertices[v].cast<double>();
    double best = INFINITY;
    std::size_t nearest = 0;
    for (std::size_t b = 0; b < bones; ++b) {
      const double s = closestOnSegment(x, joints[b], joints[b + 1]);
      const double d = (x - (joints[b] + s * (joints[b + 1] - joints[b]))).squaredNorm();
      if (d < best) best = d, nearest = b;
    }
    distances[nearest].push_back(std::sqrt(best));
  }
  std::vector<double> radii(bones, -1.0);
  for (std::size_t b = 0; b < bones; ++b) {
    auto& d = distances[b];
    if (d.empty()) continue;
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    radii[b] = d[d.size() / 2];
  }
  // Bones no vertex is nearest (a chain's ends inside a rounded cap, a part without skin) take
  // the nearest bone's radius that has one; none at all: a twentieth of the part's length.
  for (std::size_t b = 0; b < bones; ++b) {
    if (radii[b] >= 0.0) continue;
    for (std::size_t step = 1; step < bones && radii[b] < 0.0; ++step) {
      if (b >= step && distances[b - step].size() > 0)
        radii[b] = radii[b - step];
      else if (b + step < bones && distances[b + step].size() > 0)
        radii[b] = radii[b + step];
    }
    if (radii[b] < 0.0) radii[b] = part.chainLength() / 20.0;
  }
  return radii;
}

using Box = Eigen::AlignedBox3d;

/// A capsule's radius as posed: a stretch s thins it by 1/√s.
double posedRadius(const BoneCapsule& cap, const CreaturePose& pose) {
  return cap.radius / std::sqrt(std::max(pose.stretches[static_cast<std::size_t>(cap.joint)], 1e-9));
}

/// The box round one part's posed capsules.
Box partBox(const CollisionShape& shape, std::size_t creature, std::size_t part, const CreaturePose& pose) {
  Box box;
  const auto [first, last] = shape.partCapsules[creature][part];
  for (int k = first; k < last; ++k) {
    const BoneCapsule& cap = shape.capsules[static_cast<std::size_t>(k)];
    const Vec3 r = Vec3::Constant(posedRadius(cap, pose));
    for (const int j : {cap.joint, cap.joint + 1}) {
      box.extend(pose.positions[static_cast<std::size_t>(j)] - r);
      box.extend(pose.positions[static_cast<std::size_t>(j)] + r);
    }
  }
  return box;
}

/// Per creature, per part: the box round its posed capsules.
std::vector<std::vector<Box>> partBoxes(const CollisionShape& shape, std::span<const CreaturePose> poses) {
  std::vector<std::vector<Box>> boxes(shape.partCapsules.size());
  for (std::size_t c = 0; c < shape.partCapsules.size(); ++c)
    for (std::size_t p = 0; p < shape.partCapsules[c].size(); ++p)
      boxes[c].push_back(partBox(shape, c, p, poses[c]));
  return boxes;
}

/// Calls f(a, b, depth) for every capsule pair of different parts whose boxes meet, a < b.
template <typename F>
void forEachNearPair(const CollisionShape& shape, std::span<const CreaturePose> poses, F&& f) {
  const auto boxes = partBoxes(shape, poses);
  std::vector<std::pair<int, int>> parts;  // (creature, part), in capsule order
  for (std::size_t c = 0; c < boxes.size(); ++c)
    for (std::size_t p = 0; p < boxes[c].size(); ++p)
      parts.emplace_back(static_cast<int>(c), static_cast<int>(p));
  const auto radius = [&](const BoneCapsule& cap) {
    return posedRadius(cap, poses[static_cast<std::size_t>(cap.creature)]);
  };
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto [ci, pi] = parts[i];
    const Box& bi = boxes[ci][pi];
    if (bi.isEmpty()) continue;
    for (std::size_t j = i + 1; j < parts.size(); ++j) {
      const auto [cj, pj] = parts[j];
      const Box& bj = boxes[cj][pj];
      if (bj.isEmpty() || !bi.intersects(bj)) continue;
      const auto [fi, li] = shape.partCapsules[ci][pi];
      const auto [fj, lj] = shape.partCapsules[cj][pj];
      for (int a = fi; a < li; ++a) {
        const BoneCapsule& ca = shape.capsules[static_cast<std::size_t>(a)];
        const auto& pa = poses[ca.creature].positions;
        for (int b = fj; b < lj; ++b) {
          const BoneCapsule& cb = shape.capsules[static_cast<std::size_t>(b)];
          const auto& pb = poses[cb.creature].positions;
          const double ra = radius(ca), rb = radius(cb);
          const double d2 = segmentDistanceSquared(
              pa[static_cast<std::size_t>(ca.joint)], pa[static_cast<std::size_t>(ca.joint + 1)],
              pb[static_cast<std::size_t>(cb.joint)], pb[static_cast<std::size_t>(cb.joint + 1)]);
          if (d2 >= (ra + rb) * (ra + rb)) continue;
          f(a, b, (ra + rb - std::sqrt(d2)) / std::min(ra, rb));
        }
      }
    }
  }
}

}  // namespace

std::pair<Vec3, Vec3> closestPoints(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  // The closest points of two segments (Ericson, Real-Time Collision Detection §5.1.9): minimize
  // ‖p0 + s d1 − q0 − t d2‖² over s, t ∈ [0, 1].
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-18;
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) return {p0, q0};
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kTiny * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p0 + s * d1, q0 + t * d2};
}

double segmentDistanceSquared(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const auto [p, q] = closestPoints(p0, p1, q0, q1);
  return (p - q).squaredNorm();
}

CollisionShape collisionShape(const Creature& creature) {
  Scene alone;
  alone.creatures = {creature};
  alone.creatures[0].placement = RigidTransform();
  CollisionShape shape = collisionShape(alone);
  return shape;
}

CollisionShape collisionShape(const Scene& scene) {
  CollisionShape shape;
  shape.partCapsules.resize(scene.creatures.size());
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    const Creature& creature = scene.creatures[c];
    const std::vector<int> offsets = creature.jointOffsets();
    for (std::size_t p = 0; p < creature.parts.size(); ++p) {
      const int first = static_cast<int>(shape.capsules.size());
      if (creature.parts[p].restJoints.size() >= 2) {
        const std::vector<double> radii = boneRadii(creature, static_cast<int>(p));
        for (std::size_t b = 0; b < radii.size(); ++b)
          shape.capsules.push_back(BoneCapsule{static_cast<int>(c), static_cast<int>(p),
                                               offsets[p] + static_cast<int>(b), radii[b]});
      }
      shape.partCapsules[c].emplace_back(first, static_cast<int>(shape.capsules.size()));
    }
  }
  // A bone that touches another part at rest touches it by construction (a detail's root bones
  // sunk in its parent, siblings grown from one spot): it is left out against every capsule of
  // that part, not only those it touched — the parent bending near the attachment brings the next
  // of its bones to that root.
  const ScenePose rest = evaluateRest(scene);
  std::vector<std::pair<int, int>> touching;  // (capsule, capsule of the part it touches)
  forEachNearPair(shape, rest.creatures, [&](int a, int b, double) {
    touching.emplace_back(a, b);
    touching.emplace_back(b, a);
  });
  std::sort(touching.begin(), touching.end());
  const auto capsulesOf = [&](int c) {
    const BoneCapsule& cap = shape.capsules[static_cast<std::size_t>(c)];
    return shape.partCapsules[static_cast<std::size_t>(cap.creature)][static_cast<std::size_t>(cap.part)];
  };
  // Not the other way round: the parent's bones at the attachment still meet the detail's tip.
  const auto ancestor = [&](int a, int b) {  // whether capsule a's part is an ancestor of b's
    const BoneCapsule &ca = shape.capsules[static_cast<std::size_t>(a)],
                      &cb = shape.capsules[static_cast<std::size_t>(b)];
    if (ca.creature != cb.creature) return false;
    const Creature& creature = scene.creatures[static_cast<std::size_t>(cb.creature)];
    for (int p = creature.parts[static_cast<std::size_t>(cb.part)].parent; p >= 0;
         p = creature.parts[static_cast<std::size_t>(p)].parent)
      if (p == ca.part) return true;
    return false;
  };
  for (std::size_t k = 0; k < touching.size(); ++k) {
    const auto [a, b] = touching[k];
    if (ancestor(a, b)) {
      shape.restContacts.emplace_back(std::min(a, b), std::max(a, b));
      continue;
    }
    const auto [first, last] = capsulesOf(b);
    if (k > 0 && touching[k - 1].first == a && !ancestor(a, touching[k - 1].second) &&
        capsulesOf(touching[k - 1].second).first == first)
      continue;
    for (int c = first; c < last; ++c) shape.restContacts.emplace_back(std::min(a, c), std::max(a, c));
  }
  std::sort(shape.restContacts.begin(), shape.restContacts.end());
  shape.restContacts.erase(std::unique(shape.restContacts.begin(), shape.restContacts.end()),
                           shape.restContacts.end());
  return shape;
}

void enableContact(Scene& scene, double margin) {
  scene.secondary.contact = true;
  scene.secondary.contactMargin = margin;
  for (Creature& creature : scene.creatures)
    creature.contact = std::make_shared<const CollisionShape>(collisionShape(creature));
}

void penetrations(const CollisionShape& shape, std::span<const CreaturePose> poses, double minDepth,
                  std::vector<Penetration>& out) {
  out.clear();
  forEachNearPair(shape, poses, [&](int a, int b, double depth) {
    if (depth <= minDepth) return;
    if (std::binary_search(shape.restContacts.begin(), shape.restContacts.end(), std::pair(a, b))) return;
    out.push_back(Penetration{a, b, depth});
  });
}

namespace {

bool restContact(const CollisionShape& shape, int a, int b) {
  return std::binary_search(shape.restContacts.begin(), shape.restContacts.end(),
                            std::pair(std::min(a, b), std::max(a, b)));
}

}  // namespace

constexpr int kRounds = 16;

/// One bone pushed out of another part: the joint ending the bone, and by how much.
struct Push {
  int part = 0;
  std::size_t joint = 0;
  Vec3 away = Vec3::Zero();
};

void resolveContacts(const Creature& creature, const CollisionShape& shape, std::span<const int> level,
                     std::span<const int> offsets, double margin, std::vector<char>& resolved,
                     CreaturePose& pose) {
  const auto parts = creature.parts.size();
  std::vector<Box> boxes(parts);
  for (std::size_t j = 0; j < parts; ++j)
    if (resolved[j]) boxes[j] = partBox(shape, 0, j, pose);
  const auto radius = [&](const BoneCapsule& cap) { return posedRadius(cap, pose); };
  thread_local std::vector<Vec3> moved, old;
  thread_local std::vector<Push> pushes;
  thread_local std::vector<std::size_t> near;
  thread_local std::vector<double> along;
  for (const int i : level) {
    const Part& part = creature.parts[static_cast<std::size_t>(i)];
    const auto [first, last] = shape.partCapsules[0][static_cast<std::size_t>(i)];
    const auto count = part.restJoints.size();
    const auto begin = static_cast<std::size_t>(offsets[static_cast<std::size_t>(i)]);
    if (last - first + 1 != static_cast<int>(count)) {
      resolved[static_cast<std::size_t>(i)] = 1;
      continue;
    }
    along.assign(count, 0.0);
    for (std::size_t m = 1; m < count; ++m)
      along[m] = along[m - 1] + (part.restJoints[m] - part.restJoints[m - 1]).norm();
    for (int round = 0; round < kRounds; ++round) {
      pushes.clear();
      // The broad phase: the resolved parts whose boxes meet this part's.
      const Box mine = partBox(shape, 0, static_cast<std::size_t>(i), pose);
      near.clear();
      for (std::size_t j = 0; j < parts; ++j)
        if (resolved[j] && static_cast<int>(j) != i && !boxes[j].isEmpty() && boxes[j].intersects(mine))
          near.push_back(j);
      if (near.empty()) break;
      for (std::size_t k = 1; k < count; ++k) {  // the bone ending at joint k against every capsule
        const Vec3 &p0 = pose.positions[begin + k - 1], &p1 = pose.positions[begin + k];
        const int own = first + static_cast<int>(k) - 1;
        const double r = radius(shape.capsules[static_cast<std::size_t>(own)]);
        Box reach;
        reach.extend(p0), reach.extend(p1);
        reach = Box(reach.min() - Vec3::Constant(r + margin), reach.max() + Vec3::Constant(r + margin));
        for (const std::size_t j : near) {
          if (!boxes[j].intersects(reach)) continue;
          const auto [fj, lj] = shape.partCapsules[0][j];
          double deepest = 0.0;
          Vec3 away = Vec3::Zero();
          for (int c = fj; c < lj; ++c) {
            const BoneCapsule& cap = shape.capsules[static_cast<std::size_t>(c)];
            const Vec3& q0 = pose.positions[static_cast<std::size_t>(cap.joint)];
            const Vec3& q1 = pose.positions[static_cast<std::size_t>(cap.joint + 1)];
            const double reachOf = r + radius(cap) + margin;
            // Balls round the two bones first: most pairs are far apart.
            const double spheres = reachOf + 0.5 * ((p1 - p0).norm() + (q1 - q0).norm());
            if ((p0 + p1 - q0 - q1).squaredNorm() >= 4.0 * spheres * spheres) continue;
            const auto [here, there] = closestPoints(p0, p1, q0, q1);
            if ((here - there).squaredNorm() >= reachOf * reachOf) continue;
            const double d = (here - there).norm();
            const double overlap = reachOf - d;
            if (overlap <= deepest || d < 1e-12 || restContact(shape, own, c)) continue;
            deepest = overlap;
            away = (here - there) / d * overlap;
          }
          if (deepest > 0.0) pushes.push_back({static_cast<int>(j), k, away});
        }
      }
      if (pushes.empty()) break;
      std::stable_sort(pushes.begin(), pushes.end(),
                       [](const Push& a, const Push& b) { return a.part < b.part; });
      // Spread each push back towards the root, then re-make the chain from its root.
      // Joint m moves by the largest of the pushes it takes from each other part (not their sum:
      // the bones along one contact would push the tip as many times over), summed over the parts
      // it meets (one contact must not hide another on the other side).
      moved.assign(count, Vec3::Zero());
      for (std::size_t m = 1; m < count; ++m) {
        std::size_t from = 0;
        while (from < pushes.size()) {
          Vec3 best = Vec3::Zero();
          std::size_t to = from;
          for (; to < pushes.size() && pushes[to].part == pushes[from].part; ++to) {
            const Vec3 share = pushes[to].away * std::min(1.0, along[m] / along[pushes[to].joint]);
            if (share.squaredNorm() > best.squaredNorm()) best = share;
          }
          moved[m] += best;
          from = to;
        }
      }
      old.assign(pose.positions.begin() + static_cast<std::ptrdiff_t>(begin),
                 pose.positions.begin() + static_cast<std::ptrdiff_t>(begin + count));
      Vec3 previous = old[0];
      for (std::size_t m = 1; m < count; ++m) {
        const Vec3 bone = old[m] - old[m - 1];
        const Vec3 target = old[m] + moved[m] - previous;  // from the re-made joint before
        const Vec3 next = target.norm() > 1e-12 ? Vec3(target.normalized() * bone.norm()) : bone;
        const Quat turn = Quat::FromTwoVectors(bone, next);
        pose.rotations[begin + m - 1] = turn * pose.rotations[begin + m - 1];
        if (m + 1 == count) pose.rotations[begin + m] = turn * pose.rotations[begin + m];
        previous += next;
        pose.positions[begin + m] = previous;
      }
    }
    resolved[static_cast<std::size_t>(i)] = 1;
    boxes[static_cast<std::size_t>(i)] = partBox(shape, 0, static_cast<std::size_t>(i), pose);
  }
}

PenetrationSurvey surveyPenetration(const Scene& scene, const CollisionShape& shape, int samples,
                                    double threshold) {
  PenetrationSurvey survey;
  survey.length = sceneLength(scene);
  std::vector<Penetration> found;
  for (int k = 0; k < samples; ++k) {
    const double t = survey.length * k / samples;
    const ScenePose pose = evaluate(scene, t);
    penetrations(shape, pose.creatures, 0.0, found);
    double deepest = 0.0;
    for (const Penetration& p : found) {
      deepest = std::max(deepest, p.depth);
      if (p.depth <= threshold) continue;
      const BoneCapsule &a = shape.capsules[static_cast<std::size_t>(p.a)],
                        &b = shape.capsules[static_cast<std::size_t>(p.b)];
      survey.partPairs.emplace_back(std::pair(a.creature, a.part), std::pair(b.creature, b.part));
    }
    survey.times.push_back(t);
    survey.deepest.push_back(deepest);
    if (deepest > threshold) ++survey.framesThrough;
    survey.worst = std::max(survey.worst, deepest);
  }
  std::sort(survey.partPairs.begin(), survey.partPairs.end());
  survey.partPairs.erase(std::unique(survey.partPairs.begin(), survey.partPairs.end()),
                         survey.partPairs.end());
  return survey;
}

}  // namespace polyp::anim
