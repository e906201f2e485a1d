// The glTF importer's readers: node transforms, the node tree, and the clip as keyframes.

#include <algorithm>
#include <cmath>
#include <memory>

#include "io/gltf_read.h"
#include "polyp/anim/bend.h"
#include "polyp/anim/motion/clip.h"

namespace polyp::model::gltf_read {

Trs restTrs(const tinygltf::Node& n) {
  Trs x;
  if (n.matrix.size() == 16) {
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m(i % 4, i / 4) = n.matrix[static_cast<std::size_t>(i)];
    const Eigen::Affine3d a(m);
    Eigen::Matrix3d rotation, scaling;
    a.computeRotationScaling(&rotation, &scaling);
    x.t = a.translation();
    x.r = Quat(rotation);
    x.s = scaling.diagonal();
    return x;
  }
  if (n.translation.size() == 3) x.t = {n.translation[0], n.translation[1], n.translation[2]};
  if (n.rotation.size() == 4)
    x.r = Quat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized();
  if (n.scale.size() == 3) x.s = {n.scale[0], n.scale[1], n.scale[2]};
  return x;
}

/// The rigid part of an affine map (rotation from its polar decomposition, translation).
RigidTransform rigid(const Eigen::Affine3d& a) {
  Eigen::Matrix3d rotation, scaling;
  a.computeRotationScaling(&rotation, &scaling);
  return {Quat(rotation).normalized(), a.translation()};
}

/// World transforms of every node from their locals (parents from the children lists).
std::vector<Eigen::Affine3d> worldOf(const std::vector<Trs>& local, const std::vector<int>& parent,
                                     const std::vector<int>& order) {
  std::vector<Eigen::Affine3d> world(local.size());
  for (const int n : order) {
    const auto k = static_cast<std::size_t>(n);
    world[k] =
        parent[k] < 0 ? local[k].matrix() : world[static_cast<std::size_t>(parent[k])] * local[k].matrix();
  }
  return world;
}

NodeTree nodeTree(const tinygltf::Model& m) {
  const std::size_t N = m.nodes.size();
  NodeTree tree{std::vector<int>(N, -1), {}};
  for (std::size_t n = 0; n < N; ++n) {
    for (const int c : m.nodes[n].children) {
      if (c < 0 || static_cast<std::size_t>(c) >= N || tree.parent[static_cast<std::size_t>(c)] >= 0)
        throw Error(message("node ", n, " has a child that does not exist or has two parents"));
      tree.parent[static_cast<std::size_t>(c)] = static_cast<int>(n);
    }
  }
  for (std::size_t n = 0; n < N; ++n) {
    if (tree.parent[n] < 0) tree.order.push_back(static_cast<int>(n));
  }
  for (std::size_t head = 0; head < tree.order.size(); ++head) {
    for (const int c : m.nodes[static_cast<std::size_t>(tree.order[head])].children) tree.order.push_back(c);
  }
  if (tree.order.size() != N) throw Error("the node hierarchy has a cycle");
  return tree;
}

namespace {

constexpr std::size_t kCubicSamples = 8;  // a cubic track's spans are sampled in this many pieces…
constexpr std::size_t kMaxKeys = 20000;   // … within the most key times a clip may have

/// A clip's channels on the nodes, sampled at any time as glTF defines them: LINEAR (slerp for
/// rotations), STEP (each key held until the next), CUBICSPLINE (Hermite through the keys with
/// their tangents; rotations normalized).
class Clip {
 public:
  Clip(const tinygltf::Model& m, const tinygltf::Animation& a) {
    for (const auto& ch : a.channels) {
      if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= a.samplers.size() || ch.target_node < 0 ||
          static_cast<std::size_t>(ch.target_node) >= m.nodes.size())
        throw Error(message("animation '", a.name, "': a channel points at nothing"));
      const auto& s = a.samplers[static_cast<std::size_t>(ch.sampler)];
      const int width = ch.target_path == "rotation"                                   ? 4
                        : ch.target_path == "translation" || ch.target_path == "scale" ? 3
                                                                                       : 0;
      if (width == 0) continue;  // morph weights: not a joint's motion
      Track track;
      track.node = ch.target_node;
      track.path = ch.target_path;
      track.step = s.interpolation == "STEP";
      const AccessorReader in(m, s.input, "animation input");
      const AccessorReader out(m, s.output, "animation output");
      const bool cubic = track.cubic = s.interpolation == "CUBICSPLINE";
      if (out.components() != width || out.count() != in.count() * (cubic ? 3 : 1) || in.count() == 0)
        throw Error(message("animation '", a.name, "': a sampler's input and output do not match"));
      const auto row = [&](std::size_t r) {
        Eigen::Vector4d v = Eigen::Vector4d::Zero();
        for (int c = 0; c < width; ++c) v[c] = out.at(r, c);
        return v;
      };
      for (std::size_t i = 0; i < in.count(); ++i) {
        track.times.push_back(in.at(i, 0));
        track.values.push_back(row(cubic ? 3 * i + 1 : i));
        if (cubic) {
          track.in.push_back(row(3 * i));
          track.out.push_back(row(3 * i + 2));
        }
        if (i > 0 && track.times[i] < track.times[i - 1])
          throw Error(message("animation '", a.name, "': key times go backwards"));
      }
      tracks_.push_back(std::move(track));
    }
  }
  bool empty() const { return tracks_.empty(); }
  /// Every key time of every track, sorted, without repeats (within 1 µs), and what the keys'
  /// motion needs between them to follow it linearly: samples through each span of a cubic
  /// track, and the held value just before each key of a step track.
  std::vector<double> keyTimes() const {
    std::vector<double> t;
    // Fewer pieces per span on a long cubic clip, so it stays under the key limit.
    std::size_t longest = 1;
    for (const auto& k : tracks_)
      if (k.cubic) longest = std::max(longest, k.times.size());
    const int pieces = static_cast<int>(std::clamp<std::size_t>(kMaxKeys / 2 / longest, 1, kCubicSamples));
    for (const auto& k : tracks_) {
      t.insert(t.end(), k.times.begin(), k.times.end());
      for (std::size_t i = 1; i < k.times.size(); ++i) {
        const double a = k.times[i - 1], gap = k.times[i] - a;
        if (k.cubic)
          for (int f = 1; f < pieces; ++f) t.push_back(a + f * gap / pieces);
        if (k.step && gap * 1e-3 > 2e-6) t.push_back(k.times[i] - gap * 1e-3);
      }
    }
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end(), [](double a, double b) { return b - a < 1e-6; }), t.end());
    return t;
  }
  /// Overrides the animated properties of `local` at time t.
  void apply(double t, std::vector<Trs>& local) const {
    for (const auto& k : tracks_) {
      const auto it = std::upper_bound(k.times.begin(), k.times.end(), t);
      const std::size_t b =
          std::min<std::size_t>(static_cast<std::size_t>(it - k.times.begin()), k.times.size() - 1);
      const std::size_t a = b == 0 ? 0 : b - 1;
      double f =
          k.times[b] > k.times[a] ? std::clamp((t - k.times[a]) / (k.times[b] - k.times[a]), 0.0, 1.0) : 1.0;
      if (t <= k.times.front()) f = 0.0;
      if (k.step) f = t >= k.times[b] ? 1.0 : 0.0;
      Trs& x = local[static_cast<std::size_t>(k.node)];
      const Eigen::Vector4d& va = k.values[a];
      const Eigen::Vector4d& vb = k.values[b];
      if (k.cubic && b > a && f > 0.0 && f < 1.0) {
        // Hermite: p = h00 va + h10 Δt outa + h01 vb + h11 Δt inb.
        const double dt = k.times[b] - k.times[a], f2 = f * f, f3 = f2 * f;
        const Eigen::Vector4d v = (2 * f3 - 3 * f2 + 1) * va + (f3 - 2 * f2 + f) * dt * k.out[a] +
                                  (-2 * f3 + 3 * f2) * vb + (f3 - f2) * dt * k.in[b];
        if (k.path == "rotation")
          x.r = Quat(v[3], v[0], v[1], v[2]).normalized();
        else
          (k.path == "translation" ? x.t : x.s) = v.head<3>();
      } else if (k.path == "rotation") {
        const Quat qa(va[3], va[0], va[1], va[2]), qb(vb[3], vb[0], vb[1], vb[2]);
        x.r = qa.normalized().slerp(f, qb.normalized());
      } else {
        const Vec3 v = ((1.0 - f) * va + f * vb).head<3>();
        (k.path == "translation" ? x.t : x.s) = v;
      }
    }
  }

 private:
  struct Track {
    int node = 0;
    std::string path;
    bool step = false, cubic = false;
    std::vector<double> times;
    std::vector<Eigen::Vector4d> values, in, out;  ///< in, out: a cubic track's tangents
  };
  std::vector<Track> tracks_;
};

/// The length scale of a chain as posed: its joints' path over its rest length (1 for one that
/// keeps its length, within what float keys carry).
double chainStretch(const std::vector<Vec3>& posed, double restLength) {
  double length = 0.0;
  for (std::size_t k = 1; k < posed.size(); ++k) length += (posed[k] - posed[k - 1]).norm();
  const double s = restLength > 0.0 ? length / restLength : 1.0;
  return std::abs(s - 1.0) > 1e-4 && std::isfinite(s) ? std::clamp(s, 0.25, 4.0) : 1.0;
}

/// Each part's joint turns, root shift and stretch at one clip time (the poses Polyp would
/// compute), read from the posed glTF joints, parents first.
void poseAt(const ClipContext& x, const Clip& clip, double t, const anim::Creature& c,
            std::vector<std::vector<Quat>>& rotations, std::vector<std::vector<Vec3>>& shifts,
            std::vector<std::vector<double>>& stretches) {
  const std::vector<int> offsets = c.jointOffsets();
  std::vector<Trs> local = x.skeleton.rest;
  clip.apply(t, local);
  const auto world = worldOf(local, x.tree.parent, x.tree.order);
  std::vector<RigidTransform> posed(static_cast<std::size_t>(c.jointCount()));
  std::vector<Vec3> positions;
  std::vector<Quat> turns;
  for (std::size_t i = 0; i < c.parts.size(); ++i) {
    const anim::Part& p = c.parts[i];
    const RigidTransform root =
        p.parent < 0 ? p.restFrame
                     : posed[static_cast<std::size_t>(offsets[static_cast<std::size_t>(p.parent)] +
                                                      p.attachment.parentJoint)] *
                           p.attachment.offset;
    const auto count = static_cast<std::size_t>(p.jointCount());
    const auto& chain = x.chains[i].joints;
    turns.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
      const int j = realJoint(chain[std::min(k, chain.size() - 1)]);
      // Polyp's joint frame: the glTF joint's turn from its bind frame, applied to the part's.
      const RigidTransform g =
          rigid(world[static_cast<std::size_t>(x.skin.joints[static_cast<std::size_t>(j)])]);
      turns[k] = root.rotation.conjugate() *
                 (g.rotation * x.skeleton.bind[static_cast<std::size_t>(j)].rotation.conjugate() *
                  p.restFrame.rotation);
      turns[k].normalize();
    }
    const int first = realJoint(chain[0]);
    const Vec3 at =
        rigid(world[static_cast<std::size_t>(x.skin.joints[static_cast<std::size_t>(first)])]).translation;
    const Vec3 shift = root.inverse() * at;
    // A chain whose joints moved apart (Polyp's stretch: its bones' translations scaled).
    double stretch = 1.0;
    if (chain.size() == count) {
      std::vector<Vec3> joints;
      for (const int j : chain)
        joints.push_back(
            world[static_cast<std::size_t>(x.skin.joints[static_cast<std::size_t>(realJoint(j))])]
                .translation());
      stretch = chainStretch(joints, p.chainLength());
    }
    positions.resize(count);
    anim::chainFromRotations(p.restJoints, turns, positions);
    for (std::size_t k = 1; k < count; ++k)
      positions[k] = positions[0] + stretch * (positions[k] - positions[0]);
    for (std::size_t k = 0; k < count; ++k)
      posed[static_cast<std::size_t>(offsets[i]) + k] = root * RigidTransform{turns[k], positions[k] + shift};
    rotations[i].insert(rotations[i].end(), turns.begin(), turns.end());
    shifts[i].push_back(shift);
    stretches[i].push_back(stretch);
  }
}

/// The first clip that moves the skin's joints, as keyframes on every part.
}  // namespace

std::vector<char> slidingJoints(const tinygltf::Model& m, const tinygltf::Skin& skin, const Skeleton& k) {
  std::vector<char> sliding(skin.joints.size(), 0);
  for (const auto& animation : m.animations) {
    const Clip clip(m, animation);
    if (clip.empty()) continue;
    const std::vector<double> times = clip.keyTimes();
    const std::size_t step = std::max<std::size_t>(1, times.size() / 500);  // enough to see a slide
    std::vector<Trs> local;
    for (std::size_t i = 0; i < times.size(); i += step) {
      local = k.rest;
      clip.apply(times[i], local);
      for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        const auto n = static_cast<std::size_t>(skin.joints[j]);
        const Vec3 &rest = k.rest[n].t, &at = local[n].t;
        if (rest.norm() < 1e-12 || at.norm() < 1e-12) continue;
        if (std::atan2(rest.cross(at).norm(), rest.dot(at)) > 1e-4) sliding[j] = 1;
      }
    }
    break;
  }
  return sliding;
}

void readClip(const tinygltf::Model& m, const ClipContext& x, anim::Creature& c,
              std::vector<std::string>* notes) {
  for (const auto& animation : m.animations) {
    const Clip clip(m, animation);
    if (clip.empty()) continue;
    std::vector<double> times = clip.keyTimes();
    if (times.size() > kMaxKeys)
      throw Error(message("the clip has ", times.size(), " key times; at most 20,000"));
    const double t0 = times.front();
    std::vector<std::vector<Quat>> rotations(c.parts.size());
    std::vector<std::vector<Vec3>> shifts(c.parts.size());
    std::vector<std::vector<double>> stretches(c.parts.size());
    for (const double t : times) poseAt(x, clip, t, c, rotations, shifts, stretches);
    for (std::size_t i = 0; i < c.parts.size(); ++i) {
      auto k = std::make_shared<anim::Keyframes>();
      k->joints = c.parts[i].jointCount();
      for (const double t : times) k->times.push_back(t - t0);
      k->rotations = std::move(rotations[i]);
      k->shifts = std::move(shifts[i]);
      if (std::any_of(stretches[i].begin(), stretches[i].end(), [](double s) { return s != 1.0; }))
        k->stretches = std::move(stretches[i]);
      if (k->times.size() == 1) {  // one key: a still pose, held
        k->times.push_back(1.0);
        k->rotations.insert(k->rotations.end(), k->rotations.begin(), k->rotations.end());
        k->shifts.push_back(k->shifts[0]);
        if (!k->stretches.empty()) k->stretches.push_back(k->stretches[0]);
      }
      c.parts[i].layers.set(anim::clipLayer(std::move(k)));
    }
    if (notes)
      notes->push_back(
          message("clip '", animation.name, "': ", times.size(), " keys over ", times.back() - t0, " s"));
    return;
  }
}

}  // namespace polyp::model::gltf_read
