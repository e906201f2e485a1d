#include "polyp/model/shape/implicit.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cmath>

#include "polyp/anim/message.h"
#include "polyp/model/shape/mesh_repair.h"

namespace polyp::model {

using anim::Error;
using anim::Vec3;

namespace {
constexpr double kSupport = 2.0;  // the kernel reaches this many radii
constexpr double kStep = 0.25;    // samples every this × the radius along a curve

double kernel(double x) {
  if (x >= 1.0) return 0.0;
  const double u = 1.0 - x * x;
  return u * u * u;
}

/// The field of an infinite straight line of radius 1 (unit weight per length) at distance ρ.
double lineField(double rho) {
  double sum = 0.0;
  const int n = 4000;
  const double half = kSupport;  // the kernel vanishes past |u| = kSupport
  for (int i = 0; i < n; ++i) {
    const double u = -half + (i + 0.5) * 2.0 * half / n;
    sum += kernel(std::sqrt(rho * rho + u * u) / kSupport) * 2.0 * half / n;
  }
  return sum;
}
}  // namespace

double ConvolutionField::level() {
  static const double c = lineField(1.0);
  return c;
}

ConvolutionField::ConvolutionField(const std::vector<SkeletonCurve>& curves) {
  for (const auto& curve : curves) {
    if (curve.empty()) continue;
    for (const auto& s : curve) {
      if (!s.p.allFinite() || !(s.radius > 0.0) || !std::isfinite(s.radius)) {
        throw Error("a skeleton point has a NaN coordinate or a radius that is not positive");
      }
    }
    if (curve.size() == 1) {
      // A sphere: the weight that puts the iso-level at its radius.
      samples_.push_back({curve[0].p, curve[0].radius, level() / kernel(1.0 / kSupport)});
      continue;
    }
    // Dense samples along the polyline, radius interpolated; weight h / r (a line integral).
    for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
      const SkeletonPoint& a = curve[k];
      const SkeletonPoint& b = curve[k + 1];
      const double length = (b.p - a.p).norm();
      const int steps =
          std::max(1, static_cast<int>(std::ceil(length / (kStep * std::min(a.radius, b.radius)))));
      for (int i = 0; i < steps; ++i) {
        const double f = (i + 0.5) / steps;
        const double r = a.radius + f * (b.radius - a.radius);
        samples_.push_back({a.p + f * (b.p - a.p), r, length / steps / r});
      }
    }
  }
  if (samples_.empty()) throw Error("nothing to build: no skeleton curve");
}

double ConvolutionField::operator()(const Vec3& p) const {
  double f = 0.0;
  for (const auto& s : samples_) f += s.weight * kernel((p - s.p).norm() / (kSupport * s.radius));
  return f;
}

std::array<Vec3, 2> ConvolutionField::support() const {
  std::array<Vec3, 2> b{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
  for (const auto& s : samples_) {
    b[0] = b[0].cwiseMin(s.p - Vec3::Constant(kSupport * s.radius));
    b[1] = b[1].cwiseMax(s.p + Vec3::Constant(kSupport * s.radius));
  }
  return b;
}

std::optional<ConvolutionField> ConvolutionField::onLine(const Vec3& point, const Vec3& direction) const {
  ConvolutionField near;
  for (const auto& s : samples_) {
    const Vec3 d = s.p - point;
    if ((d - d.dot(direction) * direction).norm() < kSupport * s.radius) near.samples_.push_back(s);
  }
  if (near.samples_.empty()) return std::nullopt;
  return near;
}

double ConvolutionField::smallestRadius() const {
  double r = INFINITY;
  for (const auto& s : samples_) r = std::min(r, s.radius);
  return r;
}

TriangleMesh convolutionSurface(const std::vector<SkeletonCurve>& curves, const ImplicitOptions& options) {
  const ConvolutionField field(curves);
  const auto support = field.support();  // (no structured binding: OpenMP regions capture lo)
  Vec3 lo = support[0], hi = support[1];
  const Vec3 extent = hi - lo;
  double step =
      std::min(field.smallestRadius() / options.voxelsPerRadius, extent.maxCoeff() / options.minVoxelsAcross);
  const double volume = extent.prod();
  step = std::max(step, std::cbrt(volume / options.maxVoxels));
  lo -= Vec3::Constant(2.0 * step);
  hi += Vec3::Constant(2.0 * step);
  const Eigen::Vector3i dims = ((hi - lo) / step).array().ceil().cast<int>() + 1;
  const std::size_t count = static_cast<std::size_t>(dims.x()) * dims.y() * dims.z();
  std::vector<float> values(count, 0.0f);
  // Splat each sample into the voxels of its support, one z slice per thread.
#pragma omp parallel for schedule(dynamic, 1)
  for (int z = 0; z < dims.z(); ++z) {
    const double pz = lo.z() + z * step;
    for (const auto& s : field.samples_) {
      const double reach = kSupport * s.radius;
      if (std::abs(pz - s.p.z()) >= reach) continue;
      const int x0 = std::max(0, static_cast<int>((s.p.x() - reach - lo.x()) / step));
      const int x1 = std::min(dims.x() - 1, static_cast<int>((s.p.x() + reach - lo.x()) / step) + 1);
      const int y0 = std::max(0, static_cast<int>((s.p.y() - reach - lo.y()) / step));
      const int y1 = std::min(dims.y() - 1, static_cast<int>((s.p.y() + reach - lo.y()) / step) + 1);
      for (int y = y0; y <= y1; ++y) {
        const double py = lo.y() + y * step;
        float* row = values.data() + (static_cast<std::size_t>(z) * dims.y() + y) * dims.x();
        for (int x = x0; x <= x1; ++x) {
          const Vec3 p(lo.x() + x * step, py, pz);
          row[x] += static_cast<float>(s.weight * kernel((p - s.p).norm() / reach));
        }
      }
    }
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims.x(), dims.y(), dims.z());
  image->SetOrigin(lo.x(), lo.y(), lo.z());
  image->SetSpacing(step, step, step);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(1);
  scalars->SetArray(values.data(), static_cast<vtkIdType>(count), 1);  // borrowed: `values` outlives it
  image->GetPointData()->SetScalars(scalars);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, ConvolutionField::level());
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  // Marching cubes leaves slivers and stair steps: a windowed-sinc smoothing (no shrinking)
  // evens the faces without moving the surface measurably.
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(contour->GetOutputPort());
  smooth->SetNumberOfIterations(15);
  smooth->SetPassBand(0.1);
  smooth->BoundarySmoothingOff();
  smooth->FeatureEdgeSmoothingOff();
  smooth->NonManifoldSmoothingOn();
  smooth->NormalizeCoordinatesOn();
  smooth->Update();
  vtkPolyData* surface = smooth->GetOutput();
  PolygonSoup soup;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i) {
    double p[3];
    surface->GetPoint(i, p);
    soup.points.emplace_back(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = surface->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);) {
    std::vector<std::size_t> polygon;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      polygon.push_back(static_cast<std::size_t>(ids->GetId(k)));
    soup.polygons.push_back(std::move(polygon));
  }
  if (soup.polygons.empty()) throw Error("the shape is too thin to build: widen the brush");
  return repairMesh(std::move(soup));
}

}  // namespace polyp::model
