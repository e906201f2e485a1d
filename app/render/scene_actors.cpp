#include "scene_actors.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkProperty.h>

#include <algorithm>
#include <array>
#include <memory>

#include "creature_actor.h"
#include "steady_index_mapper.h"

namespace polyp::app {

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

vtkNew<SteadyIndexMapper> mapperFor(vtkPolyData* data) {
  vtkNew<SteadyIndexMapper> mapper;
  mapper->SetInputData(data);
  return mapper;
}

void setPoints(vtkPolyData* data, const std::vector<anim::Vec3>& points, bool asVertices) {
  const auto n = static_cast<vtkIdType>(points.size());
  if (vtkPoints* old = data->GetPoints(); old && old->GetNumberOfPoints() == n && n > 0) {
    // The same number of points: they move, the cells stay (and VTK keeps their index buffer).
    for (vtkIdType i = 0; i < n; ++i) old->SetPoint(i, points[static_cast<std::size_t>(i)].data());
    old->Modified();
    data->Modified();
    return;
  }
  vtkNew<vtkPoints> p;
  p->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) p->SetPoint(i, points[static_cast<std::size_t>(i)].data());
  vtkNew<vtkCellArray> cells;
  if (asVertices) {
    for (vtkIdType i = 0; i < n; ++i) cells->InsertNextCell(1, &i);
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
    renderer_->RemoveActor(c->actor());
    c->cancelDetail();  // all old jobs stop together, then each is joined
  }
  creatures_.clear();
  partColourTable_.clear();
  for (const anim::Creature& creature : scene.creatures) {
    partColourTable_.push_back(partColours(creature));
    creatures_.push_back(std::make_unique<CreatureActor>(
        creature, shownColours(creature, partColourTable_.size() - 1), levelOfDetail_));
    renderer_->AddActor(creatures_.back()->actor());
  }
}

void SceneActors::update(const anim::Scene& scene, const anim::ScenePose& pose) {
  std::vector<anim::Vec3> joints;
  for (std::size_t i = 0; i < creatures_.size() && i < scene.creatures.size(); ++i) {
    creatures_[i]->update(scene.creatures[i], pose.creatures[i]);
    joints.insert(joints.end(), pose.creatures[i].positions.begin(), pose.creatures[i].positions.end());
  }
  setPoints(joints_, joints, true);
}

void SceneActors::setHiddenParts(int creature, const std::vector<bool>& hidden) {
  if (creature < 0 || static_cast<std::size_t>(creature) >= creatures_.size()) return;
  creatures_[static_cast<std::size_t>(creature)]->setHidden(hidden);
}

void SceneActors::setMoving(bool moving) {
  for (auto& c : creatures_) c->show(moving, moving ? pixelsCovered(c->actor()) : 0.0);
  // In motion the aids are drawn the cheap way: lines a pixel wide (wider ones go through a
  // geometry shader on software GL), and a crowd of dots as plain points rather than shaded balls,
  // half the size (a thousand parts' 21,000 joint dots of 4×4 pixels would cover the view again).
  trajectoriesActor_->GetProperty()->SetLineWidth(moving ? 1.0f : 1.5f);
  constexpr vtkIdType kCrowd = 2000;
  const bool crowd = moving && joints_->GetNumberOfPoints() + effectors_->GetNumberOfPoints() > kCrowd;
  const std::pair<vtkActor*, float> dots[] = {
      {jointsActor_.Get(), 4.0f}, {effectorsActor_.Get(), 8.0f}, {targetsActor_.Get(), 6.0f}};
  for (const auto& [actor, size] : dots) {
    actor->GetProperty()->SetRenderPointsAsSpheres(!crowd);
    actor->GetProperty()->SetPointSize(crowd ? size / 2.0f : size);
  }
}

double SceneActors::pixelsCovered(vtkActor* actor) const {
  const int* size = renderer_->GetSize();
  const double screen = static_cast<double>(size[0]) * static_cast<double>(size[1]);
  double bounds[6];
  actor->GetBounds(bounds);
  if (!(bounds[0] <= bounds[1])) return 0.0;
  const Eigen::Vector3d low(bounds[0], bounds[2], bounds[4]), high(bounds[1], bounds[3], bounds[5]);
  const Eigen::Vector3d centre = 0.5 * (low + high);
  const double radius = 0.5 * (high - low).norm();
  vtkCamera* camera = renderer_->GetActiveCamera();
  double pixelRadius = 0.0;
  if (camera->GetParallelProjection()) {
    pixelRadius = radius / camera->GetParallelScale() * 0.5 * size[1];
  } else {
    double eye[3];
    camera->GetPosition(eye);
    const double distance = (centre - Eigen::Map<const Eigen::Vector3d>(eye)).norm();
    if (distance <= radius) return screen;
    pixelRadius = radius / (distance * std::tan(camera->GetViewAngle() * M_PI / 360.0)) * 0.5 * size[1];
  }
  return std::min(screen, M_PI * pixelRadius * pixelRadius);
}

bool SceneActors::levelOfDetailReady() const {
  return std::all_of(creatures_.begin(), creatures_.end(), [](const auto& c) { return c->detailReady(); });
}

void SceneActors::setHighlight(const anim::Vec3* position) {
  setPoints(highlight_, position ? std::vector<anim::Vec3>{*position} : std::vector<anim::Vec3>{}, true);
  highlightActor_->SetVisibility(position != nullptr);
}

std::vector<CreatureActor::Rgb> SceneActors::shownColours(const anim::Creature& creature,
                                                          std::size_t i) const {
  std::vector<CreatureActor::Rgb> colours = partColourTable_.at(i);
  // A creature with a look of its own (its colours, its texture) shows it, tinted lightly by
  // the part colours when they are on.
  const bool ownLook = !creature.skin.look.empty();
  if (!partColours_)
    std::fill(colours.begin(), colours.end(), ownLook ? CreatureActor::kWhite : CreatureActor::kClay);
  if (partColours_ && ownLook) {
    for (auto& rgb : colours) {
      for (auto& channel : rgb) channel = static_cast<unsigned char>(255 - (255 - channel) * 35 / 100);
    }
  }
  return colours;
}

void SceneActors::setSelection(const anim::Scene& scene, int creature, const std::vector<int>& parts) {
  for (std::size_t i = 0; i < creatures_.size() && i < scene.creatures.size() && i < partColourTable_.size();
       ++i) {
    std::vector<CreatureActor::Rgb> colours = shownColours(scene.creatures[i], i);
    if (static_cast<int>(i) == creature) {
      for (const int p : parts) {
        // Selected: toward a warm yellow, clearly apart from every part colour.
        auto& rgb = colours.at(static_cast<std::size_t>(p));
        rgb = {static_cast<unsigned char>((rgb[0] + 255) / 2), static_cast<unsigned char>((rgb[1] + 236) / 2),
               static_cast<unsigned char>(rgb[2] / 4)};
      }
    }
    creatures_[i]->setPartColours(colours);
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
    if (creatures_[i]->actor() != actor) continue;
    const int part = creatures_[i]->partOfCell(cell);
    return part >= 0 ? std::pair<int, int>{static_cast<int>(i), part} : std::pair<int, int>{-1, -1};
  }
  return {-1, -1};
}

std::vector<vtkActor*> SceneActors::meshActors() const {
  std::vector<vtkActor*> actors;
  for (const auto& c : creatures_) actors.push_back(c->actor());
  return actors;
}

}  // namespace polyp::app
