// glTF import: each skin, with the meshes skinned to it and the first clip, becomes a creature of
// linear parts (the document's pieces are read by gltf_read.h).

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <regex>

#include "io/gltf_compressed.h"
#include "io/gltf_look.h"
#include "io/gltf_read.h"
#include "polyp/anim/message.h"
#include "polyp/model/core/atomic_file.h"
#include "polyp/model/io/gltf.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using anim::Quat;
using anim::RigidTransform;
using anim::Vec3;
using gltf_read::AccessorReader;
using gltf_read::Chain;
using gltf_read::ClipContext;
using gltf_read::nodeTree;
using gltf_read::NodeTree;
using gltf_read::readClip;
using gltf_read::realJoint;
using gltf_read::restTrs;
using gltf_read::rigid;
using gltf_read::Skeleton;
using gltf_read::Trs;
using gltf_read::worldOf;

namespace {

const std::regex kPolypJoint(R"((.+)_j(\d+))");

/// `<part>_j<k>` names (Polyp's own export): the part and the joint number, else {"", -1}.
std::pair<std::string, int> polypName(const std::string& name) {
  std::smatch m;
  if (std::regex_match(name, m, kPolypJoint)) return {m[1].str(), std::stoi(m[2].str())};
  return {"", -1};
}

}  // namespace

namespace {

/// Without a folder (bytes from memory), no file is ever looked up: relative URIs are not found.
bool noFile(const std::string&, void*) {
  return false;
}

tinygltf::Model parseGltf(std::string_view bytes, const std::filesystem::path& folder) {
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  loader.SetStoreOriginalJSONForExtrasAndExtensions(false);
  loader.SetImageLoader(&gltf_look::keepImage, nullptr);  // kept encoded, never decoded
  if (folder.empty())
    loader.SetFsCallbacks(
        {&noFile, &tinygltf::ExpandFilePath, &tinygltf::ReadWholeFile, &tinygltf::WriteWholeFile, nullptr});
  std::string err, warn;
  // Compressed files: a required extension Polyp does not read is named; meshopt's buffers are
  // made loadable here and decoded below.
  gltf_compressed::Pending pending;
  const std::optional<std::string> loadable = gltf_compressed::prepared(bytes, pending);
  if (loadable) bytes = *loadable;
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
  gltf_compressed::decode(m, pending);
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
    const bool morphs = std::any_of(m.meshes.begin(), m.meshes.end(), [](const tinygltf::Mesh& mesh) {
      return std::any_of(mesh.primitives.begin(), mesh.primitives.end(),
                         [](const tinygltf::Primitive& p) { return !p.targets.empty(); });
    });
    throw Error(m.meshes.empty() ? "the glTF file holds no mesh"
                : morphs
                    ? "the glTF mesh has no skin: it moves by morph targets (blend shapes) only, which "
                      "Polyp does not play; save it as OBJ, PLY or STL and use Import Mesh and Rig to rig it"
                    : "the glTF mesh has no skin (no skeleton): save it as OBJ, PLY or STL and "
                      "use Import Mesh and Rig to rig it");
  }
  return bySkin;
}

/// The joints' bind matrices (the inverse bind matrices inverted; the rest world transforms
/// without them).
std::vector<Eigen::Affine3d> bindMatrices(const tinygltf::Model& m, const tinygltf::Skin& skin,
                                          const std::vector<Eigen::Affine3d>& restWorld) {
  const std::size_t J = skin.joints.size();
  std::vector<Eigen::Affine3d> bind(J);
  if (skin.inverseBindMatrices < 0) {
    for (std::size_t j = 0; j < J; ++j) bind[j] = restWorld[static_cast<std::size_t>(skin.joints[j])];
    return bind;
  }
  const AccessorReader ibm(m, skin.inverseBindMatrices, "inverse bind matrices");
  if (ibm.count() != J || ibm.components() != 16)
    throw Error("the inverse bind matrices do not match the joints");
  for (std::size_t j = 0; j < J; ++j) {
    Eigen::Matrix4d a;
    for (int i = 0; i < 16; ++i) a(i % 4, i / 4) = ibm.at(j, i);
    if (std::abs(a.determinant()) < 1e-12) throw Error(message("inverse bind matrix ", j, " is singular"));
    bind[j] = Eigen::Affine3d(Eigen::Matrix4d(a.inverse()));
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
  k.restWorld = worldOf(k.rest, tree.parent, tree.order);
  const std::vector<Eigen::Affine3d>& restWorld = k.restWorld;
  const std::vector<Eigen::Affine3d> bind = bindMatrices(m, skin, restWorld);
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
  // Polyp's section nodes are no bones of their own: their weights go to the joint they hang on.
  k.sectionOf.assign(J, -1);
  for (std::size_t j = 0; j < J; ++j) {
    const int p = k.jointParent[j];
    const std::string& name = m.nodes[static_cast<std::size_t>(skin.joints[j])].name;
    if (p < 0 || !k.jointChildren[j].empty() ||
        name != m.nodes[static_cast<std::size_t>(skin.joints[static_cast<std::size_t>(p)])].name +
                    kGltfSectionSuffix)
      continue;
    k.sectionOf[j] = p;
    std::erase(k.jointChildren[static_cast<std::size_t>(p)], static_cast<int>(j));
  }
  // What lies above the skeleton and is not in its bind matrices (an armature node moved, turned
  // or scaled after binding, as Assimp writes FBX's unit scale and axes): the map from the bind
  // space to the world at rest, taken at the root joint and applied to every bind frame and vertex.
  const auto root = static_cast<std::size_t>(k.roots.front());
  k.bindToWorld = restWorld[static_cast<std::size_t>(skin.joints[root])] * bind[root].inverse();
  if (k.bindToWorld.matrix().isIdentity(1e-9)) k.bindToWorld.setIdentity();
  for (const auto& b : bind) k.bind.push_back(rigid(k.bindToWorld * b));
  return k;
}

/// Linear chains (depth first, so parents come first): a chain goes on through a joint with one
/// child (or, for Polyp's own names, into the child of the same part) unless the clip slides that
/// child (slidingJoints), and ends at a branch, where
/// each child starts a detail: the bones between branch joints are a part (a root bone that
/// branches at once is a part of one bone).
std::vector<Chain> linearChains(const Skeleton& k, const std::function<std::string(int)>& nameOf,
                                const std::vector<char>& sliding) {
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
      } else if (kids.size() == 1 && !sliding[static_cast<std::size_t>(kids[0])]) {
        next = kids[0];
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

/// Where a root bone that branches at once (or stands alone) ends: at the mean of its children's
/// heads (Blender's bone tail, where they start); else along its bind frame's +y (the bone's axis
/// in Blender and most tools), as far as its farthest child, or one unit without children.
Vec3 tipOfBone(const Skeleton& k, int joint) {
  const RigidTransform& frame = k.bind[static_cast<std::size_t>(joint)];
  const auto& kids = k.jointChildren[static_cast<std::size_t>(joint)];
  Vec3 mean = Vec3::Zero();
  double reach = 0.0;
  for (const int kid : kids) {
    const Vec3 at = k.bind[static_cast<std::size_t>(kid)].translation;
    mean += at / static_cast<double>(kids.size());
    reach = std::max(reach, (at - frame.translation).norm());
  }
  if (!kids.empty() && (mean - frame.translation).norm() > 0.1 * reach) return mean;
  return frame.translation + frame.rotation * Vec3(0, reach > 0.0 ? reach : 1.0, 0);
}

/// Parts from the chains: rest joints at the bind positions, frames along each chain.
void addParts(const std::vector<Chain>& chains, const Skeleton& k, anim::Creature& c) {
  const std::vector<RigidTransform>& bind = k.bind;
  std::map<std::string, int> used;
  for (const auto& chain : chains) {
    anim::Part p;
    // Unnamed or equally named joints (many engines' files): the name numbered until unused.
    const std::string stem = chain.name.empty() ? "part" : chain.name;
    std::string partName = stem;
    for (int n = ++used[stem]; n > 1 && used.count(partName); ++n) partName = message(stem, "_", n);
    used[partName] = std::max(used[partName], 1);
    p.name = partName;
    p.parent = chain.parent;
    std::vector<Vec3> world;
    for (const int j : chain.joints)
      world.push_back(bind[static_cast<std::size_t>(realJoint(j))].translation);
    if (world.size() == 1) world.push_back(tipOfBone(k, chain.joints[0]));
    p.restFrame = (world.back() - world.front()).norm() > 1e-12
                      ? anim::frameAlong(world.front(), world.back())
                      : RigidTransform{Quat::Identity(), world.front()};
    for (const auto& w : world) p.restJoints.push_back(p.restFrame.inverse() * w);
    p.restJoints.front() = Vec3::Zero();
    c.parts.push_back(std::move(p));
  }
  for (std::size_t i = 1; i < c.parts.size(); ++i) {
    anim::Part& p = c.parts[i];
    p.attachment.parentJoint = chains[i].parentJoint;
    // On a part of one bone, a detail that starts at its tip (where Blender's bone ends) hangs there.
    const anim::Part& parent = c.parts[static_cast<std::size_t>(p.parent)];
    if (chains[static_cast<std::size_t>(p.parent)].joints.size() == 1 &&
        (c.restJointFrame(p.parent, 1).translation - p.restFrame.translation).norm() <
            (c.restJointFrame(p.parent, 0).translation - p.restFrame.translation).norm())
      p.attachment.parentJoint = parent.jointCount() - 1;
    p.attachment.offset = c.restJointFrame(p.parent, p.attachment.parentJoint).inverse() * p.restFrame;
    p.attachment.carriedBy =
        anim::Attachment::CarriedBy::Joint;  // the file's skeleton: a child bone rides on its parent's node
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
                     const Eigen::Affine3d& bindToWorld, anim::SkinBinding& skin,
                     std::vector<gltf_look::PrimitiveSpan>& spans, std::vector<std::string>* notes) {
  std::map<std::array<int, 3>, std::uint32_t> shared;  // vertex accessors → their first skin vertex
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
    // Primitives of one mesh over the same vertices (one per material) share them.
    const std::array<int, 3> key = {need("POSITION"), need("JOINTS_0"), need("WEIGHTS_0")};
    auto [at, fresh] = shared.try_emplace(key, static_cast<std::uint32_t>(skin.restVertices.size()));
    const std::uint32_t base = at->second;
    for (std::size_t v = 0; fresh && v < n; ++v) {
      skin.restVertices.push_back(
          (bindToWorld * Vec3(pos.at(v, 0), pos.at(v, 1), pos.at(v, 2))).cast<float>());
      appendInfluences(joints, weights, v, map, skin);
    }
    const std::size_t first = skin.triangles.size();
    appendTriangles(m, prim, base, n, skin);
    spans.push_back({&prim, base, n, first, skin.triangles.size() - first});
  }
}

/// Meshes that no skin moves but that hang under one of this skin's joints (a helmet on the head
/// bone, a sword in the hand, a rigid shell): rigid, all their weight on that joint, placed on
/// its bind frame as they hang on its node at rest. Returns the nodes taken.
std::vector<int> readRigidMeshes(const tinygltf::Model& m, const NodeTree& tree, const Skeleton& k,
                                 const JointMap& map, anim::SkinBinding& skin,
                                 std::vector<gltf_look::PrimitiveSpan>& spans) {
  std::vector<int> taken;
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    const auto& node = m.nodes[n];
    if (node.mesh < 0 || node.skin >= 0 || static_cast<std::size_t>(node.mesh) >= m.meshes.size()) continue;
    int a = tree.parent[n];
    while (a >= 0 && k.jointOf[static_cast<std::size_t>(a)] < 0) a = tree.parent[static_cast<std::size_t>(a)];
    if (a < 0) continue;
    const auto j = static_cast<std::size_t>(k.jointOf[static_cast<std::size_t>(a)]);
    const int joint = map.creatureJoint[j] >= 0
                          ? map.creatureJoint[j]
                          : map.creatureJoint[static_cast<std::size_t>(std::max(0, k.jointParent[j]))];
    if (joint < 0) continue;
    const Eigen::Affine3d frame = Eigen::Translation3d(k.bind[j].translation) * k.bind[j].rotation;
    const Eigen::Affine3d place = frame * k.restWorld[static_cast<std::size_t>(a)].inverse() * k.restWorld[n];
    for (const auto& prim : m.meshes[static_cast<std::size_t>(node.mesh)].primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
      const auto it = prim.attributes.find("POSITION");
      if (it == prim.attributes.end()) continue;
      const AccessorReader pos(m, it->second, "POSITION");
      if (pos.components() != 3) throw Error("a rigid mesh's POSITION is not 3D");
      const auto base = static_cast<std::uint32_t>(skin.restVertices.size());
      for (std::size_t v = 0; v < pos.count(); ++v) {
        skin.restVertices.push_back((place * Vec3(pos.at(v, 0), pos.at(v, 1), pos.at(v, 2))).cast<float>());
        skin.joints.push_back({static_cast<std::uint32_t>(joint), 0, 0, 0});
        skin.weights.push_back({1.0f, 0.0f, 0.0f, 0.0f});
        skin.vertexPart.push_back(map.jointPart[static_cast<std::size_t>(joint)]);
      }
      const std::size_t first = skin.triangles.size();
      appendTriangles(m, prim, base, pos.count(), skin);
      spans.push_back({&prim, base, pos.count(), first, skin.triangles.size() - first});
    }
    taken.push_back(static_cast<int>(n));
  }
  return taken;
}

}  // namespace

namespace {

/// One creature: the skin's joint tree as linear parts, every mesh skinned to it, the clip.
anim::Creature creatureOfSkin(const tinygltf::Model& m, const NodeTree& tree, int skinIndex,
                              const std::vector<int>& meshNodes, const std::string& name,
                              const std::filesystem::path& folder, std::vector<int>& rigid,
                              std::vector<std::string>* notes) {
  const tinygltf::Skin& skin = m.skins[static_cast<std::size_t>(skinIndex)];
  const Skeleton skeleton = readSkeleton(m, skin, tree);
  const auto nameOf = [&](int j) {
    return m.nodes[static_cast<std::size_t>(skin.joints[static_cast<std::size_t>(j)])].name;
  };
  const std::vector<Chain> chains =
      linearChains(skeleton, nameOf, gltf_read::slidingJoints(m, skin, skeleton));
  anim::Creature c;
  const std::string& first = m.nodes[static_cast<std::size_t>(meshNodes.front())].name;
  c.name = first.empty() || meshNodes.size() > 1 ? name : first;
  addParts(chains, skeleton, c);
  JointMap map = jointMap(c, chains, skin.joints.size());
  for (std::size_t j = 0; j < skin.joints.size(); ++j) {
    if (skeleton.sectionOf[j] >= 0)
      map.creatureJoint[j] = map.creatureJoint[static_cast<std::size_t>(skeleton.sectionOf[j])];
  }
  std::vector<gltf_look::PrimitiveSpan> spans;
  for (const int n : meshNodes)
    readSkinnedMesh(m, m.meshes[static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(n)].mesh)], map,
                    skeleton.bindToWorld, c.skin, spans, notes);
  if (c.skin.triangles.empty()) throw Error("the skinned mesh has no triangles");
  for (const int n : readRigidMeshes(m, tree, skeleton, map, c.skin, spans)) rigid.push_back(n);
  c.skin.look = gltf_look::readLook(m, spans, c.skin, folder, notes);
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
  const tinygltf::Model m = parseGltf(bytes, folder);
  const auto bySkin = skinnedNodes(m);
  const NodeTree tree = nodeTree(m);
  anim::Scene scene;
  std::vector<int> rigid;  // meshes without a skin, taken as rigid on a joint they hang under
  for (std::size_t k = 0; k < bySkin.size(); ++k) {
    const std::string creatureName = bySkin.size() > 1 ? message(name, "_", k) : name;
    scene.creatures.push_back(
        creatureOfSkin(m, tree, bySkin[k].first, bySkin[k].second, creatureName, folder, rigid, notes));
  }
  // Meshes that no skin moves: kept rigid where they hang under a joint, else left out; said.
  std::vector<std::string> kept, left;
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    if (m.nodes[n].mesh < 0 || m.nodes[n].skin >= 0) continue;
    const std::string label = m.nodes[n].name.empty() ? message("node ", n) : m.nodes[n].name;
    (std::find(rigid.begin(), rigid.end(), static_cast<int>(n)) != rigid.end() ? kept : left)
        .push_back(label);
  }
  const auto list = [](const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size() && i < 5; ++i) out += (i ? ", " : "") + names[i];
    return names.size() > 5 ? out + ", …" : out;
  };
  if (notes && !kept.empty())
    notes->push_back(
        message(kept.size(), " mesh(es) without a skin kept rigid on the joint they hang on: ", list(kept)));
  if (notes && !left.empty())
    notes->push_back(
        message(left.size(), " mesh(es) without a skin, under no joint, left out: ", list(left)));
  return scene;
}

anim::Scene importGltf(const std::filesystem::path& path, std::vector<std::string>* notes) {
  const std::string bytes = readFile(path);
  try {
    // Buffers and images beside the file: its folder, "." for a bare file name.
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
    return importGltfBytes(bytes, path.stem().string(), notes, folder);
  } catch (const Error& e) {
    throw Error(path.string() + ": " + e.what());
  }
}

}  // namespace polyp::model
