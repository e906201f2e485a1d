#include "creature_actor.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <atomic>
#include <cstring>
#include <thread>

#include "polyp/model/shape/level_of_detail.h"
#include "steady_index_mapper.h"

namespace polyp::app {

namespace {
using Triangle = std::array<std::uint32_t, 3>;
}  // namespace

/// What one level draws: its points (skin vertices), its triangles over them, and their mesh.
struct CreatureActor::Level {
  std::vector<std::uint32_t> points;  ///< the skin vertex of each point; empty: every vertex, in order
  std::vector<Triangle> triangles;    ///< over the points
  std::vector<int> part;              ///< of each triangle
  std::vector<int> cellPart;          ///< of each drawn cell (the parts not hidden)
  std::vector<Eigen::Vector3f> vertices, normals;
  vtkNew<vtkPolyData> mesh;
  vtkNew<SteadyIndexMapper> mapper;
  bool posed = false;  ///< skinned to the latest pose

  /// A level over the vertices `triangles` (skin vertex numbers) use.
  Level(const anim::SkinBinding& skin, const std::vector<Triangle>& skinTriangles, bool allVertices) {
    std::vector<std::int64_t> point;
    if (!allVertices) point.assign(skin.vertexCount(), -1);
    triangles.reserve(skinTriangles.size());
    for (const Triangle& t : skinTriangles) {
      Triangle local = t;
      if (!allVertices) {
        for (std::size_t k = 0; k < 3; ++k) {
          if (point[t[k]] < 0) {
            point[t[k]] = static_cast<std::int64_t>(points.size());
            points.push_back(t[k]);
          }
          local[k] = static_cast<std::uint32_t>(point[t[k]]);
        }
      }
      triangles.push_back(local);
      part.push_back(skin.vertexPart[t[0]]);
    }
    const std::size_t n = allVertices ? skin.vertexCount() : points.size();
    vertices.resize(n);
    normals.resize(n);
    vtkNew<vtkPoints> p;
    p->SetDataTypeToFloat();
    p->SetNumberOfPoints(static_cast<vtkIdType>(n));
    vtkNew<vtkFloatArray> normalArray;
    normalArray->SetNumberOfComponents(3);
    normalArray->SetNumberOfTuples(static_cast<vtkIdType>(n));
    // RGBA: VTK then draws the colours as they are (RGB would be converted with every pose).
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetName("colours");
    colours->SetNumberOfComponents(4);
    colours->SetNumberOfTuples(static_cast<vtkIdType>(n));
    mesh->SetPoints(p);
    mesh->GetPointData()->SetNormals(normalArray);
    mesh->GetPointData()->SetScalars(colours);
    mapper->SetInputData(mesh);
  }
  std::uint32_t skinVertex(std::size_t i) const {
    return points.empty() ? static_cast<std::uint32_t>(i) : points[i];
  }
  /// Draws the triangles of the parts not marked hidden.
  void showParts(const std::vector<bool>& hidden) {
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(static_cast<vtkIdType>(triangles.size()),
                         static_cast<vtkIdType>(3 * triangles.size()));
    cellPart.clear();
    for (std::size_t f = 0; f < triangles.size(); ++f) {
      const auto p = static_cast<std::size_t>(part[f]);
      if (p < hidden.size() && hidden[p]) continue;
      const vtkIdType ids[3] = {triangles[f][0], triangles[f][1], triangles[f][2]};
      cells->InsertNextCell(3, ids);
      cellPart.push_back(part[f]);
    }
    mesh->SetPolys(cells);
    mesh->Modified();
  }
};

/// The coarser levels, made on a worker thread (model::coarserLevels).
struct CreatureActor::Job {
  std::atomic<bool> cancel{false}, done{false};
  std::vector<std::vector<Triangle>> levels;
  std::thread worker;
};

CreatureActor::CreatureActor(const anim::Creature& creature, const std::vector<Rgb>& partColours,
                             bool levelOfDetail)
    : skin_(std::make_shared<const anim::SkinBinding>(creature.skin)),
      colours_(partColours),
      alpha_(creature.parts.size(), 255) {
  for (const auto& part : creature.parts) {
    if (part.kind == anim::PartKind::Inner && part.parent >= 0)
      alpha_[static_cast<std::size_t>(part.parent)] = kAroundInner;
  }
  levels_[0] = std::make_unique<Level>(*skin_, skin_->triangles, true);
  levels_[0]->vertices = skin_->restVertices;
  actor_->GetProperty()->SetSpecular(0.25);
  actor_->GetProperty()->SetSpecularPower(20.0);
  if (levelOfDetail) {
    job_ = std::make_shared<Job>();
    job_->worker = std::thread([job = job_, skin = skin_] {
      job->levels = model::coarserLevels(*skin, {model::kMotionDetail, model::kDistantDetail}, &job->cancel);
      job->done = true;
    });
  }
  fillColours(*levels_[0]);
  levels_[0]->showParts(hidden_);
  upload(*levels_[0]);  // at rest until the first pose
  draw(0);
}

CreatureActor::~CreatureActor() {
  cancelDetail();
  if (job_ && job_->worker.joinable()) job_->worker.join();
}

void CreatureActor::cancelDetail() {
  if (job_) job_->cancel = true;  // the decimation refuses every further collapse: it ends soon
}

void CreatureActor::update(const anim::Creature& creature, const anim::CreaturePose& pose) {
  anim::skinMatrices(creature, pose, matrices_);
  posedOnce_ = true;
  for (auto& level : levels_) {
    if (level) level->posed = false;
  }
  this->pose(*levels_[static_cast<std::size_t>(drawn_)]);
}

void CreatureActor::pose(Level& level) {
  if (!posedOnce_) return;
  if (level.points.empty())
    anim::skin(*skin_, matrices_, std::span<Eigen::Vector3f>(level.vertices));
  else
    anim::skin(*skin_, matrices_, level.points, level.vertices);
  upload(level);
  level.posed = true;
}

void CreatureActor::upload(Level& level) {
  anim::vertexNormals(level.vertices, level.triangles, level.normals);
  auto* points = vtkFloatArray::SafeDownCast(level.mesh->GetPoints()->GetData());
  std::memcpy(points->GetPointer(0), level.vertices.data(), level.vertices.size() * sizeof(Eigen::Vector3f));
  points->Modified();
  auto* normals = vtkFloatArray::SafeDownCast(level.mesh->GetPointData()->GetNormals());
  std::memcpy(normals->GetPointer(0), level.normals.data(), level.normals.size() * sizeof(Eigen::Vector3f));
  normals->Modified();
  level.mesh->Modified();
}

void CreatureActor::adoptLevels() {
  if (!job_ || !job_->done.load()) return;
  job_->worker.join();
  for (std::size_t i = 0; i < job_->levels.size() && i + 1 < levels_.size(); ++i) {
    levels_[i + 1] = std::make_unique<Level>(*skin_, job_->levels[i], false);
    fillColours(*levels_[i + 1]);
    levels_[i + 1]->showParts(hidden_);
  }
  job_.reset();
}

bool CreatureActor::detailReady() const {
  return !job_ || job_->done.load();
}

void CreatureActor::show(bool moving, double pixels) {
  adoptLevels();
  int level = 0;
  if (moving && levels_[1]) {
    level = 1;
    // More triangles than pixels: the distant level looks the same there at a fraction of them.
    if (levels_[2] && static_cast<double>(levels_[1]->triangles.size()) > pixels) level = 2;
  }
  if (level != drawn_) draw(level);
}

void CreatureActor::draw(int level) {
  drawn_ = level;
  Level& l = *levels_[static_cast<std::size_t>(level)];
  if (!l.posed) pose(l);
  actor_->SetMapper(l.mapper);
}

void CreatureActor::fillColours(Level& level) {
  auto* colours = vtkUnsignedCharArray::SafeDownCast(level.mesh->GetPointData()->GetScalars());
  const vtkIdType n = colours->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i) {
    const auto p = static_cast<std::size_t>(skin_->vertexPart[level.skinVertex(static_cast<std::size_t>(i))]);
    const Rgb rgb = p < colours_.size() ? colours_[p] : kClay;
    const unsigned char rgba[4] = {rgb[0], rgb[1], rgb[2],
                                   p < alpha_.size() ? alpha_[p] : static_cast<unsigned char>(255)};
    colours->SetTypedTuple(i, rgba);
  }
  colours->Modified();
}

void CreatureActor::setPartColours(const std::vector<Rgb>& colours) {
  colours_ = colours;
  for (auto& level : levels_) {
    if (level) fillColours(*level);
  }
}

void CreatureActor::setHidden(const std::vector<bool>& hidden) {
  hidden_ = hidden;
  for (auto& level : levels_) {
    if (level) level->showParts(hidden_);
  }
}

int CreatureActor::partOfCell(vtkIdType cell) const {
  const Level& l = *levels_[static_cast<std::size_t>(drawn_)];
  return cell >= 0 && cell < static_cast<vtkIdType>(l.cellPart.size())
             ? l.cellPart[static_cast<std::size_t>(cell)]
             : -1;
}

}  // namespace polyp::app
