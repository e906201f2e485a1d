#include "polyp/model/shape/level_of_detail.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalDeviationT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace polyp::model {

namespace {

using LodMesh = OpenMesh::TriMesh_ArrayKernelT<>;
/// How far apart two vertices' skinning is: the weights moved between joints (0: they move as one).
float weightDistance(const anim::SkinBinding& skin, int a, int b) {
  constexpr int k = anim::SkinBinding::kMaxInfluences;
  const auto weightOf = [&skin](int v, std::uint32_t joint) {
    for (int i = 0; i < k; ++i) {
      if (skin.joints[v][i] == joint && skin.weights[v][i] != 0.0f) return skin.weights[v][i];
    }
    return 0.0f;
  };
  float distance = 0.0f;
  for (int i = 0; i < k; ++i) {
    distance += std::abs(skin.weights[a][i] - weightOf(b, skin.joints[a][i]));
    if (weightOf(a, skin.joints[b][i]) == 0.0f) distance += skin.weights[b][i];
  }
  return distance;
}

/// A collapse is legal only between vertices that the skinning moves (nearly) alike: a triangle
/// simplified at rest then stays as close to the full mesh in every pose (a tube keeps its rings
/// along the bones, so it still bends). Each kept vertex remembers the stretch of joints whose
/// vertices merged into it (by each one's strongest joint, numbered root to tip along a part), so
/// that a level may merge neighbouring joints' rings and still keep one ring every few joints.
template <class MeshT>
class ModSkinWeightsT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModSkinWeightsT, MeshT, SkinWeights);
  explicit ModSkinWeightsT(MeshT& mesh) : Base(mesh, true) {}
  void bind(const anim::SkinBinding& binding) {
    skin = &binding;
    lowest.resize(binding.vertexCount());
    for (std::size_t v = 0; v < lowest.size(); ++v) {
      const auto& w = binding.weights[v];
      lowest[v] =
          binding.joints[v][static_cast<std::size_t>(std::max_element(w.begin(), w.end()) - w.begin())];
    }
    highest = lowest;
  }
  float collapse_priority(const CollapseInfo& ci) override {
    if (cancel && cancel->load(std::memory_order_relaxed)) return Base::ILLEGAL_COLLAPSE;
    const auto a = static_cast<std::size_t>(ci.v0.idx()), b = static_cast<std::size_t>(ci.v1.idx());
    const std::uint32_t span = std::max(highest[a], highest[b]) - std::min(lowest[a], lowest[b]);
    return span <= maxJointSpan && weightDistance(*skin, ci.v0.idx(), ci.v1.idx()) <= maxDistance
               ? Base::LEGAL_COLLAPSE
               : Base::ILLEGAL_COLLAPSE;
  }
  void postprocess_collapse(const CollapseInfo& ci) override {
    const auto a = static_cast<std::size_t>(ci.v0.idx()), b = static_cast<std::size_t>(ci.v1.idx());
    lowest[b] = std::min(lowest[a], lowest[b]);
    highest[b] = std::max(highest[a], highest[b]);
  }
  float maxDistance = 0.1f;
  std::uint32_t maxJointSpan = 0;
  const std::atomic<bool>* cancel = nullptr;  ///< set: every further collapse is refused

 private:
  const anim::SkinBinding* skin = nullptr;
  std::vector<std::uint32_t> lowest, highest;  ///< the joints merged into each vertex
};

/// Locks every vertex with a neighbour in another part, and every border vertex.
void lockSeamsAndBorders(LodMesh& mesh, const std::vector<std::int32_t>& vertexPart) {
  for (const auto v : mesh.vertices()) {
    bool lock = mesh.is_boundary(v);
    for (const auto u : mesh.vv_range(v)) lock = lock || vertexPart[u.idx()] != vertexPart[v.idx()];
    mesh.status(v).set_locked(lock);
  }
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> coarserTriangles(const anim::SkinBinding& skin, double keep,
                                                           const std::atomic<bool>* cancel) {
  if (!(keep < 1.0)) return skin.triangles;
  DetailLevel level = kMotionDetail;
  level.keep = keep;
  return coarserLevels(skin, {level}, cancel).front();
}

std::vector<std::vector<std::array<std::uint32_t, 3>>> coarserLevels(const anim::SkinBinding& skin,
                                                                     const std::vector<DetailLevel>& levels,
                                                                     const std::atomic<bool>* cancel) {
  using Triangles = std::vector<std::array<std::uint32_t, 3>>;
  const std::size_t n = skin.triangles.size();
  const std::size_t nv = skin.vertexCount();
  const std::vector<Triangles> unchanged(levels.size(), skin.triangles);
  if (levels.empty() || n < 64 || skin.vertexPart.size() != nv || skin.joints.size() != nv ||
      skin.weights.size() != nv)
    return unchanged;
  LodMesh mesh;
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_face_status();
  mesh.request_face_normals();
  for (const auto& p : skin.restVertices) mesh.add_vertex(LodMesh::Point(p.x(), p.y(), p.z()));
  // What OpenMesh cannot take is kept as it is: a face reusing a directed edge (a second face on
  // the same side of an edge: OpenMesh would refuse it with a message), or one it refuses.
  Triangles kept;
  std::unordered_set<std::uint64_t> used;
  const auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  for (const auto& t : skin.triangles) {
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    if (used.count(key(t[0], t[1])) || used.count(key(t[1], t[2])) || used.count(key(t[2], t[0]))) {
      kept.push_back(t);
      continue;
    }
    const auto face = mesh.add_face(LodMesh::VertexHandle(static_cast<int>(t[0])),
                                    LodMesh::VertexHandle(static_cast<int>(t[1])),
                                    LodMesh::VertexHandle(static_cast<int>(t[2])));
    if (!face.is_valid()) {
      kept.push_back(t);
      continue;
    }
    for (int k = 0; k < 3; ++k) used.insert(key(t[k], t[(k + 1) % 3]));
  }
  mesh.update_face_normals();
  lockSeamsAndBorders(mesh, skin.vertexPart);

  OpenMesh::Decimater::DecimaterT<LodMesh> decimater(mesh);
  OpenMesh::Decimater::ModQuadricT<LodMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalDeviationT<LodMesh>::Handle deviation;  // the outline stays round
  ModSkinWeightsT<LodMesh>::Handle weights;
  decimater.add(quadric);
  decimater.add(deviation);
  decimater.module(deviation).set_binary(true);
  decimater.add(weights);
  decimater.module(weights).bind(skin);
  decimater.module(weights).cancel = cancel;
  if (!decimater.initialize()) return unchanged;
  Eigen::AlignedBox3f box;
  for (const auto& p : skin.restVertices) box.extend(p);
  const double size = box.isEmpty() ? 0.0 : static_cast<double>(box.diagonal().norm());
  std::vector<Triangles> result;
  for (const DetailLevel& level : levels) {
    if (!(level.keep < 1.0)) {
      result.push_back(skin.triangles);
      continue;
    }
    // The limits may change between levels: each decimate call rebuilds its queue with them.
    decimater.module(deviation).set_normal_deviation(level.maxNormalTurnDegrees);
    decimater.module(weights).maxDistance = level.maxWeightDistance;
    if (level.maxErrorShare > 0.0) {  // the quadric error is a squared distance
      const double bound = level.maxErrorShare * size;
      decimater.module(quadric).set_max_err(bound * bound, false);
    } else {
      decimater.module(quadric).unset_max_err();
    }
    decimater.module(weights).maxJointSpan = static_cast<std::uint32_t>(std::max(level.maxJointSpan, 0));
    const auto target =
        static_cast<std::size_t>(std::ceil(std::clamp(level.keep, 0.0, 1.0) * static_cast<double>(n)));
    decimater.decimate_to_faces(0, target);
    if (cancel && cancel->load()) return unchanged;
    // No garbage collection: the vertex handles are still the skin's vertex numbers.
    Triangles triangles = kept;
    for (const auto f : mesh.faces()) {
      if (mesh.status(f).deleted()) continue;
      std::array<std::uint32_t, 3> t{};
      int k = 0;
      for (const auto v : mesh.fv_range(f))
        t[static_cast<std::size_t>(k++)] = static_cast<std::uint32_t>(v.idx());
      triangles.push_back(t);
    }
    result.push_back(std::move(triangles));
  }
  return result;
}

}  // namespace polyp::model
