#pragma once
/// Convolution surfaces (after Matisse, Bernhardt et al. 2008): a smooth closed shape around
/// skeleton curves with radii, blending where curves meet, polygonized by VTK's flying edges.

#include <array>
#include <optional>
#include <vector>

#include "polyp/model/core/mesh.h"

namespace polyp::model {

/// A point of a skeleton curve and the radius of the round section there.
struct SkeletonPoint {
  anim::Vec3 p;
  double radius;
};
using SkeletonCurve = std::vector<SkeletonPoint>;

struct ImplicitOptions {
  int maxVoxels = 1'500'000;      ///< the grid is coarsened to stay under this
  double voxelsPerRadius = 3.0;   ///< grid step = the smallest radius / this (before coarsening)…
  double minVoxelsAcross = 40.0;  ///< … or finer, so a lone ball still gets this many voxels across
};

/// F(p) = Σ k(|p − s| / 2r) · h / r over samples s of the curves (step h, radius r there), with
/// k(x) = (1 − x²)³ on [0, 1): compact, so blending stays local to where curves come within two
/// radii. The iso-level makes a long straight curve's section exactly its radius; a curve of one
/// point is a sphere of its radius.
class ConvolutionField {
 public:
  explicit ConvolutionField(const std::vector<SkeletonCurve>& curves);
  double operator()(const anim::Vec3& p) const;
  /// The iso-level of the surface.
  static double level();
  /// Bounds of the support: {min, max}.
  std::array<anim::Vec3, 2> support() const;
  /// The smallest radius of any sample.
  double smallestRadius() const;
  /// The same field on the line through `point` along `direction` (unit): only the samples whose
  /// support reaches the line; empty when none does.
  std::optional<ConvolutionField> onLine(const anim::Vec3& point, const anim::Vec3& direction) const;

 private:
  ConvolutionField() = default;
  friend TriangleMesh convolutionSurface(const std::vector<SkeletonCurve>&, const ImplicitOptions&);
  struct Sample {
    anim::Vec3 p;
    double radius, weight;
  };
  std::vector<Sample> samples_;
};

/// The closed, outward-oriented triangle surface F = level() (flying edges on a grid, then
/// repairMesh). Throws Error when there is no curve or the result is not a closed solid.
TriangleMesh convolutionSurface(const std::vector<SkeletonCurve>& curves,
                                const ImplicitOptions& options = {});

}  // namespace polyp::model
