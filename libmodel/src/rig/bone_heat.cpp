#include "polyp/model/rig/bone_heat.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <numeric>

#include "polyp/anim/message.h"
#include "polyp/model/rig/skeleton.h"

namespace polyp::model {

using anim::Error;
using anim::Vec3;

anim::Vec3 closestOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + f * ab;
}

namespace {
constexpr int kVisibilityTries = 4;  // the nearest bones tested for visibility, nearest first

/// L (cotangent stiffness, positive semi-definite) and the lumped vertex areas.
void cotangentLaplacian(const TriangleMesh& mesh, Eigen::SparseMatrix<double>& L, Eigen::VectorXd& area) {
  const auto n = static_cast<Eigen::Index>(mesh.vertices.size());
  std::vector<Eigen::Triplet<double>> entries;
  area = Eigen::VectorXd::Zero(n);
  for (const auto& t : mesh.triangles) {
    const Vec3* p[3] = {&mesh.vertices[static_cast<std::size_t>(t[0])],
                        &mesh.vertices[static_cast<std::size_t>(t[1])],
                        &mesh.vertices[static_cast<std::size_t>(t[2])]};
    const double doubleArea = (*p[1] - *p[0]).cross(*p[2] - *p[0]).norm();
    for (int k = 0; k < 3; ++k) area[t[static_cast<std::size_t>(k)]] += doubleArea / 6.0;
    if (doubleArea <= 0.0) continue;
    for (int k = 0; k < 3; ++k) {
      // The angle at corner k faces the edge (k+1, k+2).
      const int i = t[static_cast<std::size_t>((k + 1) % 3)], j = t[static_cast<std::size_t>((k + 2) % 3)];
      const Vec3 u = *p[(k + 1) % 3] - *p[k], v = *p[(k + 2) % 3] - *p[k];
      const double w = 0.5 * u.dot(v) / doubleArea;  // cot / 2
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  L.resize(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
}
}  // namespace

void boneHeatWeights(const TriangleMesh& mesh, const std::vector<Bone>& bones, const SurfaceQueries* surface,
                     anim::SkinBinding& skin, const Progress& progress) {
  if (bones.empty()) throw Error("no bones to weight");
  const std::size_t n = mesh.vertices.size();
  const std::size_t B = bones.size();
  // Each vertex: its nearest visible bone and the heat H = 1 / d² it receives.
  std::vector<int> nearest(n, 0);
  Eigen::VectorXd heat(static_cast<Eigen::Index>(n));
#pragma omp parallel for schedule(dynamic, 64)
  for (std::ptrdiff_t vi = 0; vi < static_cast<std::ptrdiff_t>(n); ++vi) {
    const Vec3& p = mesh.vertices[static_cast<std::size_t>(vi)];
    std::vector<std::pair<double, int>> byDistance(B);
    for (std::size_t b = 0; b < B; ++b) {
      byDistance[b] = {(closestOnSegment(p, bones[b].a, bones[b].b) - p).norm(), static_cast<int>(b)};
    }
    const int tries = std::min<int>(kVisibilityTries, static_cast<int>(B));
    std::partial_sort(byDistance.begin(), byDistance.begin() + tries, byDistance.end());
    int chosen = 0;
    if (surface) {
      for (int k = 0; k < tries; ++k) {
        const Bone& bone = bones[static_cast<std::size_t>(byDistance[static_cast<std::size_t>(k)].second)];
        const Vec3 q = closestOnSegment(p, bone.a, bone.b);
        if (!surface->crosses(p + 1e-3 * (q - p), q)) {  // start just inside the surface
          chosen = k;
          break;
        }
      }
    }
    const auto [d, b] = byDistance[static_cast<std::size_t>(chosen)];
    nearest[static_cast<std::size_t>(vi)] = b;
    heat[vi] = 1.0 / std::max(d * d, 1e-12);
  }
  reportProgress(progress, 0.0, 1.0, 0.1, "weights");

  Eigen::SparseMatrix<double> L;
  Eigen::VectorXd area;
  cotangentLaplacian(mesh, L, area);
  const Eigen::VectorXd diagonal = area.cwiseProduct(heat);
  Eigen::SparseMatrix<double> A = L;
  for (Eigen::Index i = 0; i < A.rows(); ++i) A.coeffRef(i, i) += diagonal[i];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  if (solver.info() != Eigen::Success)
    throw Error("the skin weights could not be solved (degenerate surface)");

  // One solve per bone; keep each vertex's four largest weights.
  Eigen::MatrixXf all(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(B));
  int done = 0;
  bool cancelled = false;
#pragma omp parallel for schedule(dynamic, 1)
  for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t>(B); ++b) {
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (std::size_t v = 0; v < n; ++v) {
      if (nearest[v] == b) rhs[static_cast<Eigen::Index>(v)] = diagonal[static_cast<Eigen::Index>(v)];
    }
    all.col(b) = solver.solve(rhs).cast<float>();
#pragma omp critical
    {
      ++done;
      if (progress && !cancelled && !progress(0.1 + 0.9 * done / static_cast<double>(B), "weights"))
        cancelled = true;
    }
  }
  if (cancelled) throw Cancelled();

  skin.joints.assign(n, {});
  skin.weights.assign(n, {});
  for (std::size_t v = 0; v < n; ++v) {
    std::array<std::pair<float, int>, anim::SkinBinding::kMaxInfluences> top{};
    for (auto& t : top) t = {-1.0f, 0};
    for (std::size_t b = 0; b < B; ++b) {
      const float w = all(static_cast<Eigen::Index>(v), static_cast<Eigen::Index>(b));
      if (w > top.back().first) {
        top.back() = {w, static_cast<int>(b)};
        std::sort(top.begin(), top.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
      }
    }
    float sum = 0.0f;
    for (auto& t : top) {
      t.first = std::max(0.0f, t.first);
      sum += t.first;
    }
    if (!(sum > 1e-6f)) {  // numerically cold: the nearest bone alone
      top = {};
      top[0] = {1.0f, nearest[v]};
      sum = 1.0f;
    }
    for (int k = 0; k < anim::SkinBinding::kMaxInfluences; ++k) {
      skin.joints[v][static_cast<std::size_t>(k)] =
          bones[static_cast<std::size_t>(top[static_cast<std::size_t>(k)].second)].joint;
      skin.weights[v][static_cast<std::size_t>(k)] = top[static_cast<std::size_t>(k)].first / sum;
    }
  }
}

}  // namespace polyp::model
