// glTF import: a skinned mesh and its first clip become a creature of linear parts.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <numeric>
#include <regex>

#include "gltf_tiny.h"
#include "polyp/anim/bend.h"
#include "polyp/anim/message.h"
#include "polyp/model/atomic_file.h"
#include "polyp/model/gltf.h"
#include "polyp/model/rig.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using anim::Quat;
using anim::RigidTransform;
using anim::Vec3;

namespace {

/// Reads an accessor's elements as doubles (normalized integers scaled to [0, 1]), checking that
/// it lies inside its buffer. Sparse accessors are refused.
class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& m, int index, const char* what) : what_(what) {
    if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
      throw Error(message(what, ": accessor ", index, " does not exist"));
    a_ = &m.accessors[static_cast<std::size_t>(index)];
    if (a_->sparse.isSparse) throw Error(message(what, ": sparse accessors are not supported"));
    components_ = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a_->type));
    size_ = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a_->componentType));
    if (components_ <= 0 || size_ <= 0) throw Error(message(what, ": unknown accessor type"));
    if (a_->bufferView < 0 || static_cast<std::size_t>(a_->bufferView) >= m.bufferViews.size())
      throw Error(message(what, ": the accessor has no buffer view"));
    const auto& view = m.bufferViews[static_cast<std::size_t>(a_->bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
      throw Error(message(what, ": the buffer view has no buffer"));
    const auto& buffer = m.buffers[static_cast<std::size_t>(view.buffer)].data;
    const std::size_t element = static_cast<std::size_t>(components_ * size_);
    stride_ = view.byteStride > 0 ? view.byteStride : element;
    base_ = view.byteOffset + a_->byteOffset;
    const std::size_t end = a_->count == 0 ? base_ : base_ + (a_->count - 1) * stride_ + element;
    if (stride_ < element || a_->byteOffset > view.byteLength || end > view.byteOffset + view.byteLength ||
        view.byteOffset + view.byteLength > buffer.size()) {
      throw Error(message(what, ": the accessor reaches past the end of its buffer"));
    }
    data_ = buffer.data();
  }
  std::size_t count() const { return a_->count; }
  int components() const { return components_; }
  int componentType() const { return a_->componentType; }
  double at(std::size_t i, int c) const {
    const unsigned char* p = data_ + base_ + i * stride_ + static_cast<std::size_t>(c * size_);
    const auto read = [&]<class T>(T) {
      T v;
      std::memcpy(&v, p, sizeof v);
      return v;
    };
    double v = 0.0;
    switch (a_->componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        v = read(float{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        v = read(std::uint8_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        v = read(std::uint16_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        v = read(std::uint32_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        v = read(std::int8_t{});
        break;
      case TINYGLTF_COMPONENT_TYPE_SHORT:
        v = read(std::int16_t{});
        break;
      default:
        throw Error(message(what_, ": unsupported component type"));
    }
    if (a_->normalized) {
      if (a_->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) v /= 255.0;
      if (a_->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) v /= 65535.0;
    }
    if (!std::isfinite(v)) throw Error(message(what_, ": a value is NaN or infinite"));
    return v;
  }

 private:
  const char* what_;
  const tinygltf::Accessor* a_ = nullptr;
  const unsigned char* data_ = nullptr;
  int components_ = 0, size_ = 0;
  std::size_t stride_ = 0, base_ = 0;
};

/// A node's local transform: translation, rotation, scale (or its matrix).
struct Trs {
  Vec3 t = Vec3::Zero();
  Quat r = Quat::Identity();
  Vec3 s = Vec3::Ones();
  Eigen::Affine3d matrix() const { return Eigen::Translation3d(t) * r * Eigen::Scaling(s); }
};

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

/// A clip's channels on the nodes, sampled at any time (LINEAR, STEP; CUBICSPLINE by its values).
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
      const bool cubic = s.interpolation == "CUBICSPLINE";
      if (out.components() != width || out.count() != in.count() * (cubic ? 3 : 1) || in.count() == 0)
        throw Error(message("animation '", a.name, "': a sampler's input and output do not match"));
      for (std::size_t i = 0; i < in.count(); ++i) {
        track.times.push_back(in.at(i, 0));
        Eigen::Vector4d v = Eigen::Vector4d::Zero();
        for (int c = 0; c < width; ++c) v[c] = out.at(cubic ? 3 * i + 1 : i, c);
        track.values.push_back(v);
        if (i > 0 && track.times[i] < track.times[i - 1])
          throw Error(message("animation '", a.name, "': key times go backwards"));
      }
      tracks_.push_back(std::move(track));
    }
  }
  bool empty() const { return tracks_.empty(); }
  /// Every key time of every track, sorted, without repeats (within 1 µs).
  std::vector<double> keyTimes() const {
    std::vector<double> t;
    for (const auto& k : tracks_) t.insert(t.end(), k.times.begin(), k.times.end());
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
      if (k.path == "rotation") {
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
    bool step = false;
    std::vector<double> times;
    std::vector<Eigen::Vector4d> values;
  };
  std::vector<Track> tracks_;
};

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

/// One linear part being built: skin joint indices (−1 for a copy of the parent's joint).
struct Chain {
  std::vector<int> joints;
  int parent = -1;      ///< chain index
  int parentJoint = 0;  ///< joint number in the parent chain
  std::string name;
};

const std::regex kPolypJoint(R"((.+)_j(\d+))");

/// `<part>_j<k>` names (Polyp's own export): the part and the joint number, else {"", -1}.
std::pair<std::string, int> polypName(const std::string& name) {
  std::smatch m;
  if (std::regex_match(name, m, kPolypJoint)) return {m[1].str(), std::stoi(m[2].str())};
  return {"", -1};
}

}  // namespace

namespace {

/// Images are not decoded (textures are not shown yet): each is kept as its URI.
bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
                 void*) {
  return true;
}

/// Without a folder (bytes from memory), no file is ever looked up: relative URIs are not found.
bool noFile(const std::string&, void*) {
  return false;
}

tinygltf::Model parseGltf(std::string_view bytes, const std::filesystem::path& folder,
                          std::vector<std::string>* notes) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  loader.SetStoreOriginalJSONForExtrasAndExtensions(false);
  loader.SetImageLoader(&ignoreImage, nullptr);
  if (folder.empty())
    loader.SetFsCallbacks(
        {&noFile, &tinygltf::ExpandFilePath, &tinygltf::ReadWholeFile, &tinygltf::WriteWholeFile, nullptr});
  std::string err, warn;
  const bool binary = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
  // Buffers referred to by relative URIs are read from beside the file (none when from bytes).
  const std::string base = folder.string();
  const bool ok = binary ? loader.LoadBinaryFromMemory(&m, &err, &warn,
                                                       reinterpret_cast<const unsigned char*>(bytes.data()),
                                                       static_cast<unsigned int>(bytes.size()), base)
                         : loader.LoadASCIIFromString(&m, &err, &warn, bytes.data(),
                                                      static_cast<unsigned int>(bytes.size()), base);
  if (!ok)
    throw Error(message("not a readable glTF file: ", err.empty() ? std::string("unknown error") : err));
  if (notes && !m.images.empty())
    notes->push_back(message(m.images.size(), " image(s) not shown: textures are ignored for now"));
  return m;
}

/// Every node that carries a skinned mesh, checked, grouped by skin (skins in order of first use):
/// one creature per skeleton, all the meshes skinned to it.
std::vector<std::pair<int, std::vector<int>>> skinnedNodes(const tinygltf::Model& m) {
  std::vector<std::pair<int, std::vector<int>>> bySkin;
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    const auto& node = m.nodes[n];
    if (node.mesh < 0 || node.skin < 0) continue;
    if (static_cast<std::size_t>(node.skin) >= m.skins.size() ||
        static_cast<std::size_t>(node.mesh) >= m.meshes.size())
      throw Error(message("node ", n, " points at a skin or mesh that does not exist"));
    if (m.skins[static_cast<std::size_t>(node.skin)].joints.empty()) throw Error("the skin has no joints");
    auto it = std::find_if(bySkin.begin(), bySkin.end(), [&](const auto& s) { return s.first == node.skin; });
    if (it == bySkin.end()) it = bySkin.insert(bySkin.end(), {node.skin, {}});
    it->second.push_back(static_cast<int>(n));
  }
  if (bySkin.empty()) {
    throw Error(m.meshes.empty() ? "the glTF file holds no mesh"
                                 : "the glTF mesh has no skin (no skeleton): save it as OBJ, PLY or STL and "
                                   "use Import Mesh and Rig to rig it");
  }
  return bySkin;
}

/// Node parents and a parents-first order, checked (no cycle, one parent each).
struct NodeTree {
  std::vector<int> parent;
  std::vector<int> order;
};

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

/// The skin's joints: their nodes, bind frames (inverse bind matrices inverted), rest locals of
/// every node, and the joints' own tree (through any nodes between them).
struct Skeleton {
  std::vector<int> jointOf;  ///< per node, its skin joint or −1
  std::vector<RigidTransform> bind;
  std::vector<Trs> rest;  ///< per node
  std::vector<int> jointParent;
  std::vector<std::vector<int>> jointChildren;
  std::vector<int> roots;
  std::vector<int> depth;  ///< the deepest chain below each joint
};

std::vector<RigidTransform> bindFrames(const tinygltf::Model& m, const tinygltf::Skin& skin,
                                       const std::vector<Eigen::Affine3d>& restWorld) {
  const std::size_t J = skin.joints.size();
  std::vector<RigidTransform> bind(J);
  if (skin.inverseBindMatrices < 0) {
    for (std::size_t j = 0; j < J; ++j) bind[j] = rigid(restWorld[static_cast<std::size_t>(skin.joints[j])]);
    return bind;
  }
  const AccessorReader ibm(m, skin.inverseBindMatrices, "inverse bind matrices");
  if (ibm.count() != J || ibm.components() != 16)
    throw Error("the inverse bind matrices do not match the joints");
  for (std::size_t j = 0; j < J; ++j) {
    Eigen::Matrix4d a;
    for (int i = 0; i < 16; ++i) a(i % 4, i / 4) = ibm.at(j, i);
    if (std::abs(a.determinant()) < 1e-12) throw Error(message("inverse bind matrix ", j, " is singular"));
    bind[j] = rigid(Eigen::Affine3d(Eigen::Matrix4d(a.inverse())));
  }
  return bind;
}

Skeleton readSkeleton(const tinygltf::Model& m, const tinygltf::Skin& skin, const NodeTree& tree) {
  const std::size_t N = m.nodes.size(), J = skin.joints.size();
  Skeleton k;
  k.jointOf.assign(N, -1);
  for (std::size_t j = 0; j < J; ++j) {
    const int n = skin.joints[j];
    if (n < 0 || static_cast<std::size_t>(n) >= N || k.jointOf[static_cast<std::size_t>(n)] >= 0)
      throw Error(message("skin joint ", j, " is not a node, or is listed twice"));
    k.jointOf[static_cast<std::size_t>(n)] = static_cast<int>(j);
  }
  k.rest.resize(N);
  for (std::size_t n = 0; n < N; ++n) k.rest[n] = restTrs(m.nodes[n]);
  k.bind = bindFrames(m, skin, worldOf(k.rest, tree.parent, tree.order));
  k.jointParent.assign(J, -1);
  k.jointChildren.resize(J);
  for (const int n : tree.order) {
    const int j = k.jointOf[static_cast<std::size_t>(n)];
    if (j < 0) continue;
    int a = tree.parent[static_cast<std::size_t>(n)];
    while (a >= 0 && k.jointOf[static_cast<std::size_t>(a)] < 0) a = tree.parent[static_cast<std::size_t>(a)];
    k.jointParent[static_cast<std::size_t>(j)] = a < 0 ? -1 : k.jointOf[static_cast<std::size_t>(a)];
    if (a < 0)
      k.roots.push_back(j);
    else
      k.jointChildren[static_cast<std::size_t>(k.jointOf[static_cast<std::size_t>(a)])].push_back(j);
  }
  k.depth.assign(J, 0);
  for (auto it = tree.order.rbegin(); it != tree.order.rend(); ++it) {
    const int j = k.jointOf[static_cast<std::size_t>(*it)];
    if (j < 0) continue;
    for (const int c : k.jointChildren[static_cast<std::size_t>(j)])
      k.depth[static_cast<std::size_t>(j)] =
          std::max(k.depth[static_cast<std::size_t>(j)], k.depth[static_cast<std::size_t>(c)] + 1);
  }
  return k;
}

int realJoint(int j) {
  return j >= 0 ? j : -1 - j;
}

/// Linear chains (depth first, so parents come first): a chain goes on through a joint with one
/// child (or, for Polyp's own names, into the child of the same part) and ends at a branch; each
/// other child starts a detail there.
std::vector<Chain> linearChains(const Skeleton& k, const std::function<std::string(int)>& nameOf) {
  std::vector<Chain> chains;
  struct Start {
    int joint, parent, parentJoint;
  };
  std::vector<Start> starts;
  for (std::size_t r = 0; r < k.roots.size(); ++r) starts.push_back({k.roots[r], r == 0 ? -1 : 0, 0});
  for (std::size_t head = 0; head < starts.size(); ++head) {
    const Start s = starts[head];
    Chain chain{.joints = {s.joint}, .parent = s.parent, .parentJoint = s.parentJoint, .name = {}};
    const int index = static_cast<int>(chains.size());
    std::vector<Start> details;
    for (int cur = s.joint;;) {
      const auto& kids = k.jointChildren[static_cast<std::size_t>(cur)];
      int next = -1;
      const auto [stem, number] = polypName(nameOf(cur));
      if (!stem.empty()) {
        for (const int kid : kids) {
          if (polypName(nameOf(kid)) == std::pair{stem, number + 1}) next = kid;
        }
      } else if (kids.size() == 1) {
        next = kids[0];
      } else if (chain.joints.size() == 1 && !kids.empty()) {
        next = *std::max_element(kids.begin(), kids.end(), [&](int a, int b) {
          return k.depth[static_cast<std::size_t>(a)] < k.depth[static_cast<std::size_t>(b)];
        });
      }
      for (const int kid : kids) {
        if (kid != next) details.push_back({kid, index, static_cast<int>(chain.joints.size()) - 1});
      }
      if (next < 0) break;
      chain.joints.push_back(next);
      cur = next;
    }
    // Depth first: a part's details come right after it (the order Polyp's own creatures use).
    starts.insert(starts.begin() + static_cast<std::ptrdiff_t>(head) + 1, details.begin(), details.end());
    if (chain.joints.size() == 1 && chain.parent >= 0) {
      // A lone joint: a part from its parent joint to it.
      chain.joints.insert(chain.joints.begin(),
                          -1 - chains[static_cast<std::size_t>(chain.parent)]
                                   .joints[static_cast<std::size_t>(chain.parentJoint)]);
    }
    const auto [stem, number] = polypName(nameOf(s.joint));
    chain.name = !stem.empty() && number == 0 ? stem : nameOf(s.joint);
    chains.push_back(std::move(chain));
  }
  return chains;
}

/// Parts from the chains: rest joints at the bind positions, frames along each chain.
void addParts(const std::vector<Chain>& chains, const std::vector<RigidTransform>& bind, anim::Creature& c) {
  std::map<std::string, int> used;
  for (const auto& chain : chains) {
    anim::Part p;
    std::string partName = chain.name.empty() ? "part" : chain.name;
    if (used[partName]++ > 0) partName.append("_").append(std::to_string(used[partName]));
    p.name = partName;
    p.parent = chain.parent;
    std::vector<Vec3> world;
    for (const int j : chain.joints)
      world.push_back(bind[static_cast<std::size_t>(realJoint(j))].translation);
    if (world.size() == 1) {  // a skeleton of one joint: a short tip along its bind frame's +y
      const double size = 1.0;
      world.push_back(world[0] + bind[static_cast<std::size_t>(chain.joints[0])].rotation * Vec3(0, size, 0));
    }
    p.restFrame = (world.back() - world.front()).norm() > 1e-12
                      ? frameAlong(world.front(), world.back())
                      : RigidTransform{Quat::Identity(), world.front()};
    for (const auto& w : world) p.restJoints.push_back(p.restFrame.inverse() * w);
    p.restJoints.front() = Vec3::Zero();
    c.parts.push_back(std::move(p));
  }
  for (std::size_t i = 1; i < c.parts.size(); ++i) {
    anim::Part& p = c.parts[i];
    p.attachment.parentJoint = chains[i].parentJoint;
    p.attachment.offset = c.restJointFrame(p.parent, p.attachment.parentJoint).inverse() * p.restFrame;
  }
}

/// How the skin's joints map onto the creature's: each skin joint's creature joint, and each
/// creature joint's part.
struct JointMap {
  std::vector<int> creatureJoint;  ///< per skin joint (the copies of a parent's joint drive nothing)
  std::vector<int> jointPart;      ///< per creature joint
};

JointMap jointMap(const anim::Creature& c, const std::vector<Chain>& chains, std::size_t skinJoints) {
  JointMap map{std::vector<int>(skinJoints, -1), {}};
  const std::vector<int> offsets = c.jointOffsets();
  for (std::size_t i = 0; i < chains.size(); ++i) {
    for (std::size_t k = 0; k < chains[i].joints.size(); ++k) {
      if (chains[i].joints[k] >= 0)
        map.creatureJoint[static_cast<std::size_t>(chains[i].joints[k])] = offsets[i] + static_cast<int>(k);
    }
  }
  for (std::size_t i = 0; i < c.parts.size(); ++i)
    map.jointPart.insert(map.jointPart.end(), static_cast<std::size_t>(c.parts[i].jointCount()),
                         static_cast<int>(i));
  return map;
}

/// One vertex's four influences, mapped onto the creature's joints and normalized.
void appendInfluences(const AccessorReader& joints, const AccessorReader& weights, std::size_t v,
                      const JointMap& map, anim::SkinBinding& skin) {
  const std::size_t J = map.creatureJoint.size();
  std::array<std::uint32_t, 4> js{};
  std::array<float, 4> ws{};
  float sum = 0.0f;
  for (int k = 0; k < 4; ++k) {
    const double w = weights.at(v, k);
    const auto j = static_cast<std::size_t>(joints.at(v, k));
    if (w < 0.0) throw Error(message("vertex ", v, " has a negative weight"));
    if (w > 0.0 && j >= J) throw Error(message("vertex ", v, " names joint ", j, " of a skin of ", J));
    js[static_cast<std::size_t>(k)] = w > 0.0 ? static_cast<std::uint32_t>(map.creatureJoint[j]) : 0;
    ws[static_cast<std::size_t>(k)] = static_cast<float>(w);
    sum += ws[static_cast<std::size_t>(k)];
  }
  if (!(sum > 0.0f)) {
    ws = {1.0f, 0.0f, 0.0f, 0.0f};
    js = {0, 0, 0, 0};
    sum = 1.0f;
  }
  int heaviest = 0;
  for (int k = 0; k < 4; ++k) {
    ws[static_cast<std::size_t>(k)] /= sum;
    if (ws[static_cast<std::size_t>(k)] > ws[static_cast<std::size_t>(heaviest)]) heaviest = k;
  }
  skin.joints.push_back(js);
  skin.weights.push_back(ws);
  skin.vertexPart.push_back(map.jointPart[js[static_cast<std::size_t>(heaviest)]]);
}

void appendTriangles(const tinygltf::Model& m, const tinygltf::Primitive& prim, std::uint32_t base,
                     std::size_t n, anim::SkinBinding& skin) {
  if (prim.indices < 0) {
    if (n % 3 != 0) throw Error("the vertex count of an unindexed primitive is not a multiple of 3");
    for (std::uint32_t i = 0; i < n; i += 3) skin.triangles.push_back({base + i, base + i + 1, base + i + 2});
    return;
  }
  const AccessorReader idx(m, prim.indices, "indices");
  if (idx.count() % 3 != 0) throw Error("the index count is not a multiple of 3");
  for (std::size_t i = 0; i < idx.count(); i += 3) {
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      const double at = idx.at(i + static_cast<std::size_t>(k), 0);
      if (at >= static_cast<double>(n)) throw Error(message("index ", i + k, " is past the last vertex"));
      t[static_cast<std::size_t>(k)] = base + static_cast<std::uint32_t>(at);
    }
    skin.triangles.push_back(t);
  }
}

/// The mesh: every triangle primitive, its weights mapped onto the creature's joints.
void readSkinnedMesh(const tinygltf::Model& m, const tinygltf::Mesh& mesh, const JointMap& map,
                     anim::SkinBinding& skin, std::vector<std::string>* notes) {
  for (const auto& prim : mesh.primitives) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
      if (notes) notes->push_back("skipped a primitive that is not made of triangles");
      continue;
    }
    const auto need = [&](const char* key) {
      const auto it = prim.attributes.find(key);
      if (it == prim.attributes.end()) throw Error(message("a skinned primitive has no ", key));
      return it->second;
    };
    const AccessorReader pos(m, need("POSITION"), "POSITION");
    const AccessorReader joints(m, need("JOINTS_0"), "JOINTS_0");
    const AccessorReader weights(m, need("WEIGHTS_0"), "WEIGHTS_0");
    const std::size_t n = pos.count();
    if (pos.components() != 3 || joints.count() != n || weights.count() != n || joints.components() != 4 ||
        weights.components() != 4)
      throw Error("POSITION, JOINTS_0 and WEIGHTS_0 do not match");
    const auto base = static_cast<std::uint32_t>(skin.restVertices.size());
    for (std::size_t v = 0; v < n; ++v) {
      skin.restVertices.emplace_back(pos.at(v, 0), pos.at(v, 1), pos.at(v, 2));
      appendInfluences(joints, weights, v, map, skin);
    }
    appendTriangles(m, prim, base, n, skin);
  }
}

/// Everything the clip's poses are read against.
struct ClipContext {
  const tinygltf::Skin& skin;
  const NodeTree& tree;
  const Skeleton& skeleton;
  const std::vector<Chain>& chains;
};

/// Each part's joint turns and root shift at one clip time (the poses Polyp would compute), read
/// from the posed glTF joints, parents first.
void poseAt(const ClipContext& x, const Clip& clip, double t, const anim::Creature& c,
            std::vector<std::vector<Quat>>& rotations, std::vector<std::vector<Vec3>>& shifts) {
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
    positions.resize(count);
    anim::chainFromRotations(p.restJoints, turns, positions);
    for (std::size_t k = 0; k < count; ++k)
      posed[static_cast<std::size_t>(offsets[i]) + k] = root * RigidTransform{turns[k], positions[k] + shift};
    rotations[i].insert(rotations[i].end(), turns.begin(), turns.end());
    shifts[i].push_back(shift);
  }
}

/// The first clip that moves the skin's joints, as keyframes on every part.
void readClip(const tinygltf::Model& m, const ClipContext& x, anim::Creature& c,
              std::vector<std::string>* notes) {
  for (const auto& animation : m.animations) {
    const Clip clip(m, animation);
    if (clip.empty()) continue;
    std::vector<double> times = clip.keyTimes();
    if (times.size() > 20000)
      throw Error(message("the clip has ", times.size(), " key times; at most 20,000"));
    const double t0 = times.front();
    std::vector<std::vector<Quat>> rotations(c.parts.size());
    std::vector<std::vector<Vec3>> shifts(c.parts.size());
    for (const double t : times) poseAt(x, clip, t, c, rotations, shifts);
    for (std::size_t i = 0; i < c.parts.size(); ++i) {
      auto k = std::make_shared<anim::Keyframes>();
      k->joints = c.parts[i].jointCount();
      for (const double t : times) k->times.push_back(t - t0);
      k->rotations = std::move(rotations[i]);
      k->shifts = std::move(shifts[i]);
      if (k->times.size() == 1) {  // one key: a still pose, held
        k->times.push_back(1.0);
        k->rotations.insert(k->rotations.end(), k->rotations.begin(), k->rotations.end());
        k->shifts.push_back(k->shifts[0]);
      }
      c.parts[i].keyframes = std::move(k);
    }
    if (notes)
      notes->push_back(
          message("clip '", animation.name, "': ", times.size(), " keys over ", times.back() - t0, " s"));
    return;
  }
}

}  // namespace

namespace {

/// One creature: the skin's joint tree as linear parts, every mesh skinned to it, the clip.
anim::Creature creatureOfSkin(const tinygltf::Model& m, const NodeTree& tree, int skinIndex,
                              const std::vector<int>& meshNodes, const std::string& name,
                              std::vector<std::string>* notes) {
  const tinygltf::Skin& skin = m.skins[static_cast<std::size_t>(skinIndex)];
  const Skeleton skeleton = readSkeleton(m, skin, tree);
  const auto nameOf = [&](int j) {
    return m.nodes[static_cast<std::size_t>(skin.joints[static_cast<std::size_t>(j)])].name;
  };
  const std::vector<Chain> chains = linearChains(skeleton, nameOf);
  anim::Creature c;
  const std::string& first = m.nodes[static_cast<std::size_t>(meshNodes.front())].name;
  c.name = first.empty() || meshNodes.size() > 1 ? name : first;
  addParts(chains, skeleton.bind, c);
  const JointMap map = jointMap(c, chains, skin.joints.size());
  for (const int n : meshNodes)
    readSkinnedMesh(m, m.meshes[static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(n)].mesh)], map,
                    c.skin, notes);
  if (c.skin.triangles.empty()) throw Error("the skinned mesh has no triangles");
  readClip(m, ClipContext{skin, tree, skeleton, chains}, c, notes);
  if (notes)
    notes->push_back(message(skin.joints.size(), " joints in ", c.parts.size(), " linear parts, ",
                             meshNodes.size(), " mesh(es), ", c.skin.vertexCount(), " vertices"));
  c.validate();
  return c;
}

}  // namespace

anim::Scene importGltfBytes(std::string_view bytes, const std::string& name, std::vector<std::string>* notes,
                            const std::filesystem::path& folder) {
  const tinygltf::Model m = parseGltf(bytes, folder, notes);
  const auto bySkin = skinnedNodes(m);
  const NodeTree tree = nodeTree(m);
  anim::Scene scene;
  for (std::size_t k = 0; k < bySkin.size(); ++k) {
    const std::string creatureName = bySkin.size() > 1 ? message(name, "_", k) : name;
    scene.creatures.push_back(
        creatureOfSkin(m, tree, bySkin[k].first, bySkin[k].second, creatureName, notes));
  }
  return scene;
}

anim::Scene importGltf(const std::filesystem::path& path, std::vector<std::string>* notes) {
  const std::string bytes = readFile(path);
  try {
    return importGltfBytes(bytes, path.stem().string(), notes, path.parent_path());
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
}

}  // namespace polyp::model
