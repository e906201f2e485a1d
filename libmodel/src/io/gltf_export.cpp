#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <sstream>

#include "io/gltf_tiny.h"
#include "polyp/anim/evaluate.h"
#include "polyp/anim/message.h"
#include "polyp/anim/sync.h"
#include "polyp/model/core/atomic_file.h"
#include "polyp/model/io/gltf.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using anim::RigidTransform;
using anim::Vec3;

namespace {

/// Appends typed arrays to the one buffer, each view 4-byte aligned, and describes them.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  template <class T>
  int accessor(const std::vector<T>& values, int componentType, int type, int count, int target = 0,
               std::vector<double> min = {}, std::vector<double> max = {}) {
    auto& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data.insert(data.end(), bytes, bytes + view.byteLength);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    a.componentType = componentType;
    a.type = type;
    a.count = static_cast<std::size_t>(count);
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  /// A view of raw bytes (an image), no accessor.
  int view(const std::vector<std::uint8_t>& bytes) {
    auto& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = bytes.size();
    data.insert(data.end(), bytes.begin(), bytes.end());
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

/// Bounds of packed 3-vectors (glTF requires them on POSITION and on animation inputs).
std::pair<std::vector<double>, std::vector<double>> bounds3(const std::vector<float>& xyz) {
  std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], static_cast<double>(xyz[i]));
    hi[i % 3] = std::max(hi[i % 3], static_cast<double>(xyz[i]));
  }
  return {lo, hi};
}

/// A material of the skin's look: white (the colours and the image say it all), matte like clay.
int lookMaterial(tinygltf::Model& model, const std::string& name, int texture) {
  tinygltf::Material material;
  material.name = name;
  material.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  material.pbrMetallicRoughness.baseColorTexture.index = texture;
  model.materials.push_back(material);
  return static_cast<int>(model.materials.size()) - 1;
}

/// The skin's look on its primitive: COLOR_0, TEXCOORD_0 and a material with the base-colour image;
/// where the image covers only some vertices, the others' triangles go in a second primitive
/// (the same vertices) whose material has no texture. Returns the primitives.
std::vector<tinygltf::Primitive> withLook(tinygltf::Model& model, BufferWriter& buffer,
                                          const anim::SkinBinding& skin, const std::string& name,
                                          tinygltf::Primitive prim) {
  const anim::SkinLook& look = skin.look;
  if (look.empty()) return {prim};
  const int count = static_cast<int>(skin.vertexCount());
  if (!look.colours.empty()) {
    std::vector<float> rgba;
    for (const auto& c : look.colours) rgba.insert(rgba.end(), c.data(), c.data() + 4);
    prim.attributes["COLOR_0"] = buffer.accessor(rgba, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4,
                                                 count, TINYGLTF_TARGET_ARRAY_BUFFER);
  }
  if (look.image.empty()) {
    prim.material = lookMaterial(model, name, -1);
    return {prim};
  }
  std::vector<float> uv;
  for (const auto& t : look.uvs) uv.insert(uv.end(), {t.x(), t.y()});
  prim.attributes["TEXCOORD_0"] = buffer.accessor(uv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2,
                                                  count, TINYGLTF_TARGET_ARRAY_BUFFER);
  tinygltf::Image image;
  image.name = name;
  image.mimeType = look.imageType;
  image.bufferView = buffer.view(look.image);
  model.images.push_back(image);
  tinygltf::Texture texture;
  texture.source = static_cast<int>(model.images.size()) - 1;
  if (look.nearest) {
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_NEAREST;
    model.samplers.push_back(sampler);
    texture.sampler = static_cast<int>(model.samplers.size()) - 1;
  }
  model.textures.push_back(texture);
  prim.material = lookMaterial(model, name, static_cast<int>(model.textures.size()) - 1);
  if (look.textured.empty()) return {prim};
  std::vector<std::uint32_t> covered, rest;
  for (const auto& t : skin.triangles) {
    auto& into = look.covers(t[0]) && look.covers(t[1]) && look.covers(t[2]) ? covered : rest;
    into.insert(into.end(), t.begin(), t.end());
  }
  tinygltf::Primitive other = prim;
  other.attributes.erase("TEXCOORD_0");
  other.material = lookMaterial(model, name + "_colour", -1);
  prim.indices = buffer.accessor(covered, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                 static_cast<int>(covered.size()), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  other.indices = buffer.accessor(rest, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                  static_cast<int>(rest.size()), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  return {prim, other};
}

/// The parent joint (creature-wide index) of each joint, -1 for the root part's first joint.
std::vector<int> jointParents(const anim::Creature& c) {
  const std::vector<int> offsets = c.jointOffsets();
  std::vector<int> parent;
  for (std::size_t p = 0; p < c.parts.size(); ++p) {
    const anim::Part& part = c.parts[p];
    for (int k = 0; k < part.jointCount(); ++k) {
      if (k > 0)
        parent.push_back(offsets[p] + k - 1);
      else if (part.parent < 0)
        parent.push_back(-1);
      else
        parent.push_back(offsets[static_cast<std::size_t>(part.parent)] + part.attachment.parentJoint);
    }
  }
  return parent;
}

void setTransform(tinygltf::Node& node, const RigidTransform& t) {
  const anim::Quat q = t.rotation.normalized();
  node.rotation = {q.x(), q.y(), q.z(), q.w()};
  node.translation = {t.translation.x(), t.translation.y(), t.translation.z()};
}

/// Locals of every joint from world transforms: parent⁻¹ · world.
std::vector<RigidTransform> locals(const std::vector<RigidTransform>& world, const std::vector<int>& parent) {
  std::vector<RigidTransform> out(world.size());
  for (std::size_t j = 0; j < world.size(); ++j)
    out[j] = parent[j] < 0 ? world[j] : world[static_cast<std::size_t>(parent[j])].inverse() * world[j];
  return out;
}

/// Whether a part's motion (or clip) stretches it (its skin scales along and across its bones).
bool stretches(const anim::Part& p) {
  return p.layers.stretches(p);
}

struct CreatureNodes {
  std::vector<int> joints;    ///< node index of each joint
  std::vector<int> sections;  ///< node of each joint's section (a stretching part's), or -1
  std::vector<double> reach;  ///< per joint: its part's chain length (for the section's tolerance)
  std::vector<int> parent;    ///< parent joint of each joint
  std::vector<RigidTransform> restLocal;
  double size = 1.0;  ///< the rest mesh's diagonal, for tolerances
};

CreatureNodes addCreature(tinygltf::Model& model, BufferWriter& buffer, const anim::Creature& c,
                          bool prefix) {
  const auto& skin = c.skin;
  if (c.jointCount() > 65535) {
    throw Error(
        message("creature '", c.name, "' has ", c.jointCount(), " joints: glTF skins hold at most 65,535"));
  }
  CreatureNodes out;
  out.parent = jointParents(c);
  // Rest world frames of the joints: the placement times the rest joint frames.
  std::vector<RigidTransform> rest;
  for (std::size_t p = 0; p < c.parts.size(); ++p) {
    for (int k = 0; k < c.parts[p].jointCount(); ++k)
      rest.push_back(c.placement * c.restJointFrame(static_cast<int>(p), k));
  }
  out.restLocal = locals(rest, out.parent);
  const int firstJoint = static_cast<int>(model.nodes.size());
  for (std::size_t p = 0, j = 0; p < c.parts.size(); ++p) {
    for (int k = 0; k < c.parts[p].jointCount(); ++k, ++j) {
      tinygltf::Node node;
      node.name = gltfJointName(c, static_cast<int>(p), k, prefix);
      setTransform(node, out.restLocal[j]);
      model.nodes.push_back(std::move(node));
      out.joints.push_back(firstJoint + static_cast<int>(j));
    }
  }
  for (std::size_t j = 0; j < out.parent.size(); ++j) {
    if (out.parent[j] >= 0)
      model.nodes[static_cast<std::size_t>(out.joints[static_cast<std::size_t>(out.parent[j])])]
          .children.push_back(out.joints[j]);
  }
  // The skin: inverse bind matrices map the creature frame (where the vertices are) into each
  // joint's rest frame, so joint world · IBM is exactly Polyp's skinning matrix.
  std::vector<float> ibm;
  const auto addBind = [&ibm](const RigidTransform& frame) {
    const RigidTransform inv = frame.inverse();
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = inv.rotation.toRotationMatrix();
    m.topRightCorner<3, 1>() = inv.translation;
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) ibm.push_back(static_cast<float>(m(row, col)));
  };
  for (std::size_t p = 0; p < c.parts.size(); ++p) {
    for (int k = 0; k < c.parts[p].jointCount(); ++k) addBind(c.restJointFrame(static_cast<int>(p), k));
  }
  tinygltf::Skin s;
  s.name = c.name;
  s.joints = out.joints;
  // A stretching part's skin scales along each rest bone and across it (anim::stretchMatrix), which
  // a joint's own scale cannot carry without shearing the joints below it: each of its joints gets
  // a section node, a leaf child turned so its +y runs along the bone, whose scale (1/√s, s, 1/√s)
  // is what the skin follows (skin joint J + h for the h-th section).
  std::vector<int> skinJoint(out.joints.size());
  for (std::size_t j = 0; j < skinJoint.size(); ++j) skinJoint[j] = static_cast<int>(j);
  out.sections.assign(out.joints.size(), -1);
  out.reach.assign(out.joints.size(), 0.0);
  for (std::size_t p = 0, j = 0; p < c.parts.size(); ++p) {
    const anim::Part& part = c.parts[p];
    for (int k = 0; k < part.jointCount(); ++k, ++j) {
      out.reach[j] = part.chainLength();
      if (!stretches(part)) continue;
      const auto b = static_cast<std::size_t>(std::min(k, part.jointCount() - 2));
      const Vec3 bone = part.restJoints[b + 1] - part.restJoints[b];
      const anim::Quat turn =
          bone.norm() > 0.0 ? anim::Quat::FromTwoVectors(Vec3::UnitY(), bone) : anim::Quat::Identity();
      tinygltf::Node section;
      section.name = gltfJointName(c, static_cast<int>(p), k, prefix) + kGltfSectionSuffix;
      setTransform(section, {turn, Vec3::Zero()});
      out.sections[j] = static_cast<int>(model.nodes.size());
      model.nodes[static_cast<std::size_t>(out.joints[j])].children.push_back(out.sections[j]);
      model.nodes.push_back(std::move(section));
      skinJoint[j] = static_cast<int>(s.joints.size());
      s.joints.push_back(out.sections[j]);
      addBind(c.restJointFrame(static_cast<int>(p), k) * RigidTransform{turn, Vec3::Zero()});
    }
  }
  if (s.joints.size() > 65535) {
    throw Error(message("creature '", c.name, "' needs ", s.joints.size(),
                        " skin joints with its stretching parts' sections: glTF skins hold at most 65,535"));
  }
  s.skeleton = out.joints[0];
  s.inverseBindMatrices = buffer.accessor(ibm, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4,
                                          static_cast<int>(s.joints.size()));
  model.skins.push_back(s);
  // The mesh: positions, normals, joints, weights (renormalized over the 4 kept), indices.
  const std::size_t n = skin.vertexCount();
  std::vector<Eigen::Vector3f> normals(n);
  anim::vertexNormals(skin.restVertices, skin.triangles, normals);
  std::vector<float> positions, normal, weights;
  std::vector<std::uint16_t> joints;
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen::Vector3f nv = normals[v].squaredNorm() > 0.5f ? normals[v] : Eigen::Vector3f::UnitY();
    for (int a = 0; a < 3; ++a) {
      positions.push_back(skin.restVertices[v][a]);
      normal.push_back(nv[a]);
    }
    float sum = 0.0f;
    for (float w : skin.weights[v]) sum += w;
    for (std::size_t k = 0; k < 4; ++k) {
      const float w = sum > 0.0f ? skin.weights[v][k] / sum : (k == 0 ? 1.0f : 0.0f);
      weights.push_back(w);
      joints.push_back(w > 0.0f ? static_cast<std::uint16_t>(skinJoint[skin.joints[v][k]]) : 0);
    }
  }
  std::vector<std::uint32_t> indices;
  if (skin.look.textured.empty())  // else the look splits them
    for (const auto& t : skin.triangles) indices.insert(indices.end(), t.begin(), t.end());
  const auto [lo, hi] = bounds3(positions);
  out.size = std::max(
      1e-9,
      (Eigen::Map<const Eigen::Vector3d>(hi.data()) - Eigen::Map<const Eigen::Vector3d>(lo.data())).norm());
  tinygltf::Primitive prim;
  const int count = static_cast<int>(n);
  prim.attributes["POSITION"] = buffer.accessor(positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                                count, TINYGLTF_TARGET_ARRAY_BUFFER, lo, hi);
  prim.attributes["NORMAL"] = buffer.accessor(normal, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                              count, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["JOINTS_0"] = buffer.accessor(joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                TINYGLTF_TYPE_VEC4, count, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["WEIGHTS_0"] = buffer.accessor(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4,
                                                 count, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (skin.look.textured.empty())
    prim.indices = buffer.accessor(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                   static_cast<int>(indices.size()), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.material = 0;  // clay
  tinygltf::Mesh mesh;
  mesh.name = c.name;
  mesh.primitives = withLook(model, buffer, skin, c.name, prim);
  model.meshes.push_back(mesh);
  tinygltf::Node meshNode;
  meshNode.name = c.name;
  meshNode.mesh = static_cast<int>(model.meshes.size()) - 1;
  meshNode.skin = static_cast<int>(model.skins.size()) - 1;
  model.nodes.push_back(meshNode);
  model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
  model.scenes[0].nodes.push_back(out.joints[0]);
  return out;
}

/// The samples a channel keeps: the first and the last, and between them as few as let linear
/// interpolation between kept ones (what a glTF player does) come within `tolerance` of every
/// sample; `error(a, b, i)` is sample i's distance from the interpolation between a and b. Every
/// sample when the tolerance is 0.
std::vector<int> keptSamples(int n, double tolerance, const std::function<double(int, int, int)>& error) {
  std::vector<int> kept{0};
  for (int a = 0; a < n - 1;) {
    int b = a + 1;
    while (tolerance > 0.0 && b + 1 < n) {
      bool within = true;
      for (int i = a + 1; i <= b && within; ++i) within = error(a, b + 1, i) <= tolerance;
      if (!within) break;
      ++b;
    }
    kept.push_back(b);
    a = b;
  }
  return kept;
}

/// How far each joint's channels may stray so that no joint of the creature strays further than
/// `error` (world): a joint's error is at most the sum, over it and its ancestors (at most
/// `depth` of them), of each one's turn error times its reach (its farthest descendant) plus its
/// move error; each gets an equal share.
struct ChannelTolerances {
  std::vector<double> turn;  ///< radians, per joint
  double move = 0.0;
};
ChannelTolerances channelTolerances(const std::vector<RigidTransform>& world, const std::vector<int>& parent,
                                    double error) {
  const std::size_t J = world.size();
  std::vector<double> reach(J, 0.0);
  std::vector<int> depth(J, 1);
  int deepest = 1;
  for (std::size_t j = 0; j < J; ++j) {
    for (int a = parent[j], steps = 0; a >= 0 && steps < static_cast<int>(J);
         a = parent[static_cast<std::size_t>(a)], ++steps) {
      reach[static_cast<std::size_t>(a)] =
          std::max(reach[static_cast<std::size_t>(a)],
                   (world[j].translation - world[static_cast<std::size_t>(a)].translation).norm());
      ++depth[j];
    }
    deepest = std::max(deepest, depth[j]);
  }
  ChannelTolerances t;
  t.move = error / deepest;
  // A joint that reaches nothing (a leaf) moves no joint by turning: any turn error will do.
  for (std::size_t j = 0; j < J; ++j)
    t.turn.push_back(error <= 0.0 ? 0.0 : reach[j] > 0.0 ? error / (deepest * reach[j]) : M_PI);
  return t;
}

/// The clip's sample times: `fps` a second over [0, length], and every key of every keyframed
/// (imported) part where it plays, so a clip read from a file is written back with its own keys
/// (between keys, a glTF player's interpolation then follows the same arcs as Polyp's).
std::vector<double> sampleTimes(const anim::Scene& scene, double length, double fps) {
  const int n = std::max(2, static_cast<int>(std::ceil(length * fps - 1e-9)) + 1);
  std::vector<double> times;
  for (int i = 0; i < n; ++i) times.push_back(length * i / (n - 1));
  constexpr std::size_t kMostSamples = 200000;
  for (const auto& c : scene.creatures) {
    for (const auto& p : c.parts) {
      if (const anim::MotionLayer* base = p.layers.base(); base && times.size() < kMostSamples)
        base->keyTimes(length, times);
    }
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return b - a < 1e-6; }),
              times.end());
  return times;
}

/// Samples every creature over the clip and adds the channels of the joints that turn or move,
/// each with the samples it needs within options.tolerance.
void addClip(tinygltf::Model& model, BufferWriter& buffer, const anim::Scene& scene,
             const std::vector<CreatureNodes>& nodes, double length, const GltfOptions& options) {
  const std::vector<double> times = sampleTimes(scene, length, options.fps);
  const int samples = static_cast<int>(times.size());
  tinygltf::Animation clip;
  clip.name = "loop";
  std::map<std::vector<int>, int> inputs;  // one time accessor per set of kept samples
  const auto input = [&](const std::vector<int>& kept) {
    auto [at, added] = inputs.try_emplace(kept, -1);
    if (added) {
      std::vector<float> t;
      for (const int i : kept) t.push_back(static_cast<float>(times[static_cast<std::size_t>(i)]));
      at->second = buffer.accessor(t, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR,
                                   static_cast<int>(t.size()), 0, {t.front()}, {t.back()});
    }
    return at->second;
  };
  const auto u = [&times](int a, int b, int i) {
    return (times[static_cast<std::size_t>(i)] - times[static_cast<std::size_t>(a)]) /
           (times[static_cast<std::size_t>(b)] - times[static_cast<std::size_t>(a)]);
  };
  for (std::size_t c = 0; c < scene.creatures.size(); ++c) {
    const anim::Creature& creature = scene.creatures[c];
    const CreatureNodes& cn = nodes[c];
    const std::size_t J = cn.joints.size();
    std::vector<std::vector<RigidTransform>> local(static_cast<std::size_t>(samples));
    std::vector<std::vector<double>> stretchOf(static_cast<std::size_t>(samples));
    anim::CreaturePose pose;
    std::vector<RigidTransform> world(J);
    ChannelTolerances tolerances;
    for (int i = 0; i < samples; ++i) {
      anim::evaluateCreature(creature, times[static_cast<std::size_t>(i)], pose, scene.secondary);
      for (std::size_t j = 0; j < J; ++j) world[j] = {pose.rotations[j], pose.positions[j]};
      local[static_cast<std::size_t>(i)] = locals(world, cn.parent);
      stretchOf[static_cast<std::size_t>(i)] = pose.stretches;
      if (i == 0) tolerances = channelTolerances(world, cn.parent, options.tolerance * cn.size);
    }
    for (std::size_t j = 0; j < J; ++j) {
      double turn = 0.0, move = 0.0;
      for (const auto& l : local) {
        turn = std::max(turn, l[j].rotation.angularDistance(cn.restLocal[j].rotation));
        move = std::max(move, (l[j].translation - cn.restLocal[j].translation).norm());
      }
      const auto channel = [&](const std::vector<int>& kept, const std::vector<float>& values, int type,
                               const char* path, int node = -1) {
        tinygltf::AnimationSampler sampler;
        sampler.input = input(kept);
        sampler.output =
            buffer.accessor(values, TINYGLTF_COMPONENT_TYPE_FLOAT, type, static_cast<int>(kept.size()));
        sampler.interpolation = "LINEAR";
        clip.samplers.push_back(sampler);
        tinygltf::AnimationChannel ch;
        ch.sampler = static_cast<int>(clip.samplers.size()) - 1;
        ch.target_node = node >= 0 ? node : cn.joints[j];
        ch.target_path = path;
        clip.channels.push_back(ch);
      };
      if (turn > 1e-7) {
        std::vector<anim::Quat> r;
        anim::Quat previous = cn.restLocal[j].rotation;
        for (const auto& l : local) {
          r.push_back(l[j].rotation.normalized());
          if (r.back().dot(previous) < 0.0) r.back().coeffs() = -r.back().coeffs();  // the short way
          previous = r.back();
        }
        const auto kept = keptSamples(samples, tolerances.turn[j], [&](int a, int b, int i) {
          return r[static_cast<std::size_t>(a)]
              .slerp(u(a, b, i), r[static_cast<std::size_t>(b)])
              .angularDistance(r[static_cast<std::size_t>(i)]);
        });
        std::vector<float> q;
        for (const int i : kept) {
          const anim::Quat& k = r[static_cast<std::size_t>(i)];
          q.insert(q.end(), {static_cast<float>(k.x()), static_cast<float>(k.y()), static_cast<float>(k.z()),
                             static_cast<float>(k.w())});
        }
        channel(kept, q, TINYGLTF_TYPE_VEC4, "rotation");
      }
      if (move > 1e-7 * cn.size) {
        const auto at = [&](int i) { return local[static_cast<std::size_t>(i)][j].translation; };
        const auto kept = keptSamples(samples, tolerances.move, [&](int a, int b, int i) {
          return (at(a) + u(a, b, i) * (at(b) - at(a)) - at(i)).norm();
        });
        std::vector<float> t;
        for (const int i : kept) {
          for (int a = 0; a < 3; ++a) t.push_back(static_cast<float>(at(i)[a]));
        }
        channel(kept, t, TINYGLTF_TYPE_VEC3, "translation");
      }
      if (cn.sections[j] >= 0) {
        const auto stretch = [&](int i) { return stretchOf[static_cast<std::size_t>(i)][j]; };
        const auto kept =
            keptSamples(samples, tolerances.move / std::max(cn.reach[j], 1e-9), [&](int a, int b, int i) {
              return std::abs(stretch(a) + u(a, b, i) * (stretch(b) - stretch(a)) - stretch(i));
            });
        std::vector<float> scale;
        for (const int i : kept) {
          const double across = 1.0 / std::sqrt(stretch(i));
          scale.insert(scale.end(), {static_cast<float>(across), static_cast<float>(stretch(i)),
                                     static_cast<float>(across)});
        }
        channel(kept, scale, TINYGLTF_TYPE_VEC3, "scale", cn.sections[j]);
      }
    }
  }
  if (!clip.channels.empty()) model.animations.push_back(clip);
}

}  // namespace

std::string gltfJointName(const anim::Creature& creature, int part, int joint, bool prefix) {
  std::string name = prefix ? creature.name + "/" : std::string();
  name.append(creature.parts.at(static_cast<std::size_t>(part)).name)
      .append("_j")
      .append(std::to_string(joint));
  return name;
}

std::string gltfBytes(const anim::Scene& scene, bool binary, const GltfOptions& options) {
  if (scene.creatures.empty()) throw Error("nothing to export: the scene has no creature");
  if (!(options.fps > 0.0) || !std::isfinite(options.fps))
    throw Error("the clip's frame rate must be positive");
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Polyp";
  model.scenes.emplace_back();
  model.scenes[0].name = "Polyp scene";
  model.defaultScene = 0;
  tinygltf::Material clay;
  clay.name = "clay";
  clay.pbrMetallicRoughness.baseColorFactor = {0.85, 0.74, 0.62, 1.0};
  clay.pbrMetallicRoughness.metallicFactor = 0.0;
  clay.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(clay);
  BufferWriter buffer(model);
  std::vector<CreatureNodes> nodes;
  for (const auto& c : scene.creatures)
    nodes.push_back(addCreature(model, buffer, c, scene.creatures.size() > 1));
  const double length = options.clipLength > 0.0 ? options.clipLength : anim::sceneLength(scene);
  if (length > 0.0) addClip(model, buffer, scene, nodes, length, options);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary)) throw Error("the glTF writer failed");
  return out.str();
}

void exportGltf(const anim::Scene& scene, const std::filesystem::path& path, const GltfOptions& options) {
  const std::string ext = path.extension().string();
  if (ext != ".glb" && ext != ".gltf") {
    throw Error(message("cannot export '", path.string(), "': the name must end in .glb or .gltf"));
  }
  writeFileAtomically(path, gltfBytes(scene, ext == ".glb", options));
}

}  // namespace polyp::model
