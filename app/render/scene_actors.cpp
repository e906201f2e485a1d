#include "scene_actors.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>
#include <memory>
#include <thread>

#include "polyp/model/level_of_detail.h"

namespace polyp::app {

namespace {
/// The share of a creature's triangles asked for in motion: software GL's time goes on triangles
/// about as much as on pixels (what the seams, outlines and bending allow is kept: about 40%).
constexpr double kCoarseShare = 0.25;
}  // namespace

struct SceneActors::Creature {
  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkActor> actor;
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<int> cellPart;  ///< part of each drawn triangle
  struct Triangles {
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<int> part;
  };
  Triangles full;    ///< every triangle of the skin
  Triangles coarse;  ///< the level of detail drawn in motion (over the same vertices), once made
  bool moving = false;
  /// The level of detail, made beside the window (model::coarserTriangles takes seconds for a
  /// big creature); until it is done, frames in motion draw every triangle.
  struct CoarseJob {
    std::atomic<bool> cancel{false}, done{false};
    std::vector<std::array<std::uint32_t, 3>> triangles;
  };
  std::shared_ptr<CoarseJob> job;
  std::thread worker;
  std::vector<std::int32_t> vertexPart;
  Creature() = default;
  Creature(const Creature&) = delete;
  Creature& operator=(const Creature&) = delete;
  ~Creature() {
    if (job) job->cancel = true;  // the decimation refuses every further collapse: it ends soon
    if (worker.joinable()) worker.join();
  }
  void startCoarse(const anim::SkinBinding& skin) {
    job = std::make_shared<CoarseJob>();
    worker = std::thread([job = job, skin] {
      job->triangles = model::coarserTriangles(skin, kCoarseShare, &job->cancel);
      job->done = true;
    });
  }
  /// Takes the level of detail once it is made; true if drawing it changes what is drawn.
  bool adoptCoarse() {
    if (!job || !job->done.load()) return false;
    worker.join();
    coarse.triangles = std::move(job->triangles);
    coarse.part.clear();
    for (const auto& f : coarse.triangles) coarse.part.push_back(vertexPart[f[0]]);
    job.reset();
    return true;
  }
  bool coarseReady() const { return !job; }
  std::vector<bool> hidden;
  anim::SkinMatrices matrices;
  std::vector<std::array<unsigned char, 3>> colours;  ///< per part
  /// Draws the triangles (all, or the coarse ones in motion) of the parts not marked hidden (only
  /// drawn cells can be picked).
  void showParts() {
    const Triangles& drawn = moving && !coarse.triangles.empty() ? coarse : full;
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(static_cast<vtkIdType>(drawn.triangles.size()),
                         static_cast<vtkIdType>(3 * drawn.triangles.size()));
    cellPart.clear();
    for (std::size_t f = 0; f < drawn.triangles.size(); ++f) {
      const auto p = static_cast<std::size_t>(drawn.part[f]);
      if (p < hidden.size() && hidden[p]) continue;
      const vtkIdType ids[3] = {drawn.triangles[f][0], drawn.triangles[f][1], drawn.triangles[f][2]};
      cells->InsertNextCell(3, ids);
      cellPart.push_back(drawn.part[f]);
    }
    mesh->SetPolys(cells);
    mesh->Modified();
  }
};

namespace {

// Sea-creature colours: the root warm, details cooler.
constexpr std::array<unsigned char, 3> kRootColour = {222, 128, 96};
constexpr std::array<std::array<unsigned char, 3>, 6> kDetailColours = {
    {{236, 170, 200}, {214, 150, 220}, {246, 196, 170}, {190, 160, 230}, {160, 200, 225}, {240, 215, 150}}};

/// A colour for each part that differs from its parent's and from every sibling's it can (the
/// parts that meet at a junction stand apart), spread round the palette by part number.
std::vector<std::array<unsigned char, 3>> partColours(const anim::Creature& creature) {
  const std::size_t n = creature.parts.size(), k = kDetailColours.size();
  std::vector<int> index(n, -1);
  std::vector<std::array<unsigned char, 3>> colours(n, kRootColour);
  for (std::size_t p = 1; p < n; ++p) {
    const int parent = creature.parts[p].parent;
    std::vector<bool> taken(k, false);
    if (parent >= 0 && index[static_cast<std::size_t>(parent)] >= 0)
      taken[static_cast<std::size_t>(index[static_cast<std::size_t>(parent)])] = true;
    for (std::size_t q = 1; q < p; ++q) {
      if (creature.parts[q].parent == parent) taken[static_cast<std::size_t>(index[q])] = true;
    }
    std::size_t c = p % k;
    for (std::size_t tries = 0; tries < k && taken[c]; ++tries) c = (c + 1) % k;
    if (taken[c]) {  // more siblings than colours: at least differ from the parent and the last one
      c = p % k;
      while ((parent >= 0 && static_cast<int>(c) == index[static_cast<std::size_t>(parent)]) ||
             (p > 1 && static_cast<int>(c) == index[p - 1]))
        c = (c + 1) % k;
    }
    index[p] = static_cast<int>(c);
    colours[p] = kDetailColours[c];
  }
  return colours;
}

vtkNew<vtkPolyDataMapper> mapperFor(vtkPolyData* data) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  return mapper;
}

void setPoints(vtkPolyData* data, const std::vector<anim::Vec3>& points, bool asVertices) {
  vtkNew<vtkPoints> p;
  p->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) p->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  vtkNew<vtkCellArray> cells;
  if (asVertices) {
    for (vtkIdType i = 0; i < p->GetNumberOfPoints(); ++i) cells->InsertNextCell(1, &i);
    data->SetVerts(cells);
  } else if (points.size() >= 2) {
    std::vector<vtkIdType> ids(points.size());
    for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<vtkIdType>(i);
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    data->SetLines(cells);
  } else {
    data->SetLines(cells);
  }
  data->SetPoints(p);
}

}  // namespace

SceneActors::SceneActors(vtkRenderer* renderer) : renderer_(renderer) {
  jointsActor_->SetMapper(mapperFor(joints_));
  jointsActor_->GetProperty()->SetColor(0.98, 0.95, 0.75);
  jointsActor_->GetProperty()->SetPointSize(4.0f);
  jointsActor_->GetProperty()->RenderPointsAsSpheresOn();
  highlightActor_->SetMapper(mapperFor(highlight_));
  highlightActor_->GetProperty()->SetColor(1.0, 0.85, 0.1);
  highlightActor_->GetProperty()->SetPointSize(12.0f);
  highlightActor_->GetProperty()->RenderPointsAsSpheresOn();
  strokeActor_->SetMapper(mapperFor(stroke_));
  strokeActor_->GetProperty()->SetColor(0.35, 0.95, 1.0);
  strokeActor_->GetProperty()->SetLineWidth(3.0f);
  strokeActor_->GetProperty()->LightingOff();
  paintedActor_->SetMapper(mapperFor(painted_));
  paintedActor_->GetProperty()->SetColor(0.86, 0.80, 0.74);  // clay
  paintedActor_->GetProperty()->SetSpecular(0.15);
  paintedActor_->SetVisibility(false);
  renderer_->AddActor(paintedActor_);
  handleActor_->SetMapper(mapperFor(handle_));
  handleActor_->GetProperty()->SetColor(0.3, 1.0, 0.45);
  handleActor_->GetProperty()->SetPointSize(18.0f);
  handleActor_->GetProperty()->RenderPointsAsSpheresOn();
  ghostActor_->SetMapper(mapperFor(ghost_));
  // The aids are opaque, in colours mixed with the background's middle as if seen through: VTK
  // draws any translucent geometry in an order-independent pass that costs software GL more than
  // the aids themselves.
  ghostActor_->GetProperty()->SetColor(0.48, 0.52, 0.45);
  ghostActor_->GetProperty()->SetLineWidth(2.0f);
  ghostActor_->GetProperty()->LightingOff();
  trajectoriesActor_->SetMapper(mapperFor(trajectories_));
  trajectoriesActor_->GetProperty()->SetColor(0.40, 0.69, 0.80);
  trajectoriesActor_->GetProperty()->SetLineWidth(1.5f);
  trajectoriesActor_->GetProperty()->LightingOff();
  effectorsActor_->SetMapper(mapperFor(effectors_));
  effectorsActor_->GetProperty()->SetColor(1.0, 0.55, 0.2);
  effectorsActor_->GetProperty()->SetPointSize(8.0f);
  effectorsActor_->GetProperty()->RenderPointsAsSpheresOn();
  targetsActor_->SetMapper(mapperFor(targets_));
  targetsActor_->GetProperty()->SetColor(0.55, 0.9, 1.0);
  targetsActor_->GetProperty()->SetPointSize(6.0f);
  targetsActor_->GetProperty()->RenderPointsAsSpheresOn();
  for (vtkActor* a :
       {jointsActor_.Get(), highlightActor_.Get(), strokeActor_.Get(), ghostActor_.Get(), handleActor_.Get(),
        trajectoriesActor_.Get(), effectorsActor_.Get(), targetsActor_.Get()}) {
    renderer_->AddActor(a);
  }
  setHandle(nullptr);
  setGhost({});
  setHighlight(nullptr);
  setStroke({});
  setTrajectories({});
  setEffectors({}, {});
}

SceneActors::~SceneActors() = default;

void SceneActors::setTrajectories(const std::vector<std::vector<anim::Vec3>>& lines) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  for (const auto& line : lines) {
    if (line.size() < 2) continue;
    cells->InsertNextCell(static_cast<vtkIdType>(line.size()));
    for (const auto& p : line) cells->InsertCellPoint(points->InsertNextPoint(p.data()));
  }
  trajectories_->SetPoints(points);
  trajectories_->SetLines(cells);
  trajectories_->Modified();
  trajectoriesActor_->SetVisibility(points->GetNumberOfPoints() > 0);
}

void SceneActors::setEffectors(const std::vector<anim::Vec3>& effectors,
                               const std::vector<anim::Vec3>& targets) {
  setPoints(effectors_, effectors, true);
  setPoints(targets_, targets, true);
  effectorsActor_->SetVisibility(!effectors.empty());
  targetsActor_->SetVisibility(!targets.empty());
}

void SceneActors::rebuild(const anim::Scene& scene) {
  for (auto& c : creatures_) {
    renderer_->RemoveActor(c.actor);
    if (c.job) c.job->cancel = true;  // all old jobs stop together
  }
  creatures_ = std::vector<Creature>(scene.creatures.size());
  for (std::size_t i = 0; i < scene.creatures.size(); ++i) {
    const anim::SkinBinding& skin = scene.creatures[i].skin;
    Creature& c = creatures_[i];
    c.vertices = skin.restVertices;
    c.normals.resize(skin.vertexCount());

    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(skin.vertexCount()));
    c.vertexPart = skin.vertexPart;
    c.full.triangles = skin.triangles;
    for (const auto& f : c.full.triangles) c.full.part.push_back(skin.vertexPart[f[0]]);
    if (levelOfDetail_) c.startCoarse(skin);
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(skin.vertexCount()));
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetName("colours");
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(static_cast<vtkIdType>(skin.vertexCount()));
    c.colours = partColours(scene.creatures[i]);
    for (std::size_t v = 0; v < skin.vertexCount(); ++v) {
      const auto rgb = c.colours[static_cast<std::size_t>(skin.vertexPart[v])];
      colours->SetTypedTuple(static_cast<vtkIdType>(v), rgb.data());
    }
    c.mesh->SetPoints(points);
    c.showParts();
    c.mesh->GetPointData()->SetNormals(normals);
    c.mesh->GetPointData()->SetScalars(colours);
    c.actor->SetMapper(mapperFor(c.mesh));
    c.actor->GetProperty()->SetSpecular(0.25);
    c.actor->GetProperty()->SetSpecularPower(20.0);
    renderer_->AddActor(c.actor);
  }
}

void SceneActors::update(const anim::Scene& scene, const anim::ScenePose& pose) {
  std::vector<anim::Vec3> joints;
  for (std::size_t i = 0; i < creatures_.size() && i < scene.creatures.size(); ++i) {
    Creature& c = creatures_[i];
    const anim::Creature& creature = scene.creatures[i];
    anim::skinMatrices(creature, pose.creatures[i], c.matrices);
    anim::skin(creature.skin, c.matrices, c.vertices);
    anim::vertexNormals(c.vertices, creature.skin.triangles, c.normals);
    auto* points = vtkFloatArray::SafeDownCast(c.mesh->GetPoints()->GetData());
    std::memcpy(points->GetPointer(0), c.vertices.data(), c.vertices.size() * sizeof(Eigen::Vector3f));
    points->Modified();
    auto* normals = vtkFloatArray::SafeDownCast(c.mesh->GetPointData()->GetNormals());
    std::memcpy(normals->GetPointer(0), c.normals.data(), c.normals.size() * sizeof(Eigen::Vector3f));
    normals->Modified();
    c.mesh->Modified();
    joints.insert(joints.end(), pose.creatures[i].positions.begin(), pose.creatures[i].positions.end());
  }
  setPoints(joints_, joints, true);
}

void SceneActors::setHiddenParts(int creature, const std::vector<bool>& hidden) {
  if (creature < 0 || static_cast<std::size_t>(creature) >= creatures_.size()) return;
  Creature& c = creatures_[static_cast<std::size_t>(creature)];
  c.hidden = hidden;
  c.showParts();
}

void SceneActors::setMoving(bool moving) {
  for (Creature& c : creatures_) {
    const bool adopted = c.adoptCoarse();
    if (c.moving == moving && !(adopted && moving)) continue;
    c.moving = moving;
    c.showParts();
  }
}

bool SceneActors::levelOfDetailReady() const {
  return std::all_of(creatures_.begin(), creatures_.end(),
                     [](const Creature& c) { return c.coarseReady() || c.job->done.load(); });
}

void SceneActors::setHighlight(const anim::Vec3* position) {
  setPoints(highlight_, position ? std::vector<anim::Vec3>{*position} : std::vector<anim::Vec3>{}, true);
  highlightActor_->SetVisibility(position != nullptr);
}

void SceneActors::setSelection(const anim::Scene& scene, int creature, const std::vector<int>& parts) {
  for (std::size_t i = 0; i < creatures_.size() && i < scene.creatures.size(); ++i) {
    const anim::SkinBinding& skin = scene.creatures[i].skin;
    std::vector<bool> selected(scene.creatures[i].parts.size(), false);
    if (static_cast<int>(i) == creature) {
      for (const int p : parts) selected.at(static_cast<std::size_t>(p)) = true;
    }
    auto* colours = vtkUnsignedCharArray::SafeDownCast(creatures_[i].mesh->GetPointData()->GetScalars());
    for (std::size_t v = 0; v < skin.vertexCount(); ++v) {
      auto rgb = partColours_ ? creatures_[i].colours[static_cast<std::size_t>(skin.vertexPart[v])]
                              : std::array<unsigned char, 3>{219, 204, 189};
      if (selected[static_cast<std::size_t>(skin.vertexPart[v])]) {
        // Selected: toward a warm yellow, clearly apart from every part colour.
        rgb = {static_cast<unsigned char>((rgb[0] + 255) / 2), static_cast<unsigned char>((rgb[1] + 236) / 2),
               static_cast<unsigned char>(rgb[2] / 4)};
      }
      colours->SetTypedTuple(static_cast<vtkIdType>(v), rgb.data());
    }
    colours->Modified();
  }
}

void SceneActors::setPaintedMesh(const model::TriangleMesh& mesh) {
  vtkNew<vtkPoints> points;
  for (const auto& v : mesh.vertices) points->InsertNextPoint(v.data());
  vtkNew<vtkCellArray> triangles;
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    triangles->InsertNextCell(3, ids);
  }
  // Smooth shading: area-weighted vertex normals.
  std::vector<Eigen::Vector3f> vertices, normals(mesh.vertices.size());
  std::vector<std::array<std::uint32_t, 3>> faces;
  for (const auto& v : mesh.vertices) vertices.push_back(v.cast<float>());
  for (const auto& t : mesh.triangles) {
    faces.push_back({static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]),
                     static_cast<std::uint32_t>(t[2])});
  }
  anim::vertexNormals(vertices, faces, normals);
  vtkNew<vtkFloatArray> normalArray;
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(static_cast<vtkIdType>(normals.size()));
  for (std::size_t i = 0; i < normals.size(); ++i)
    normalArray->SetTypedTuple(static_cast<vtkIdType>(i), normals[i].data());
  painted_->SetPoints(points);
  painted_->SetPolys(triangles);
  painted_->GetPointData()->SetNormals(normalArray);
  painted_->Modified();
  paintedActor_->SetVisibility(!mesh.triangles.empty());
}

void SceneActors::setHandle(const anim::Vec3* position) {
  setPoints(handle_, position ? std::vector<anim::Vec3>{*position} : std::vector<anim::Vec3>{}, true);
  handleActor_->SetVisibility(position != nullptr);
}

void SceneActors::setStroke(const std::vector<anim::Vec3>& points) {
  setPoints(stroke_, points, false);
  strokeActor_->SetVisibility(points.size() >= 2);
}

void SceneActors::setGhost(const std::vector<anim::Vec3>& points) {
  setPoints(ghost_, points, false);
  ghostActor_->SetVisibility(points.size() >= 2);
}

std::vector<anim::Vec3> SceneActors::ghostPath() const {
  std::vector<anim::Vec3> path;
  for (vtkIdType i = 0; i < ghostPoints(); ++i) {
    double p[3];
    ghost_->GetPoint(i, p);
    path.emplace_back(p[0], p[1], p[2]);
  }
  return path;
}

std::pair<int, int> SceneActors::partOfCell(vtkActor* actor, vtkIdType cell) const {
  for (std::size_t i = 0; i < creatures_.size(); ++i) {
    if (creatures_[i].actor.Get() == actor && cell >= 0 &&
        cell < static_cast<vtkIdType>(creatures_[i].cellPart.size())) {
      return {static_cast<int>(i), creatures_[i].cellPart[static_cast<std::size_t>(cell)]};
    }
  }
  return {-1, -1};
}

std::vector<vtkActor*> SceneActors::meshActors() const {
  std::vector<vtkActor*> actors;
  for (const auto& c : creatures_) actors.push_back(c.actor.Get());
  return actors;
}

}  // namespace polyp::app
