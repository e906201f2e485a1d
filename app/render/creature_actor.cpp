#include "creature_actor.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageConstantPad.h>
#include <vtkImageData.h>
#include <vtkJPEGReader.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <vtkTexture.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <thread>

#include "polyp/model/shape/level_of_detail.h"
#include "steady_index_mapper.h"

namespace polyp::app {

namespace {
using Triangle = std::array<std::uint32_t, 3>;

/// A linear colour channel in [0, 1] as the display's sRGB byte.
unsigned char srgbByte(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return static_cast<unsigned char>(std::lround(255.0f * s));
}

/// Where the look's image covers only some vertices, the others sample a white band added to its
/// right: the image then spans [0, kImageShare] of the texture's width.
double imageShare(const anim::SkinLook& look, int width) {
  return look.textured.empty() ? 1.0 : static_cast<double>(width) / (width + std::max(2, width / 8));
}

/// The look's image as a VTK texture (decoded from its PNG or JPEG bytes), or null when it
/// decodes to nothing. `share` is the image's part of the texture's width.
vtkSmartPointer<vtkTexture> lookTexture(const anim::SkinLook& look, double& share) {
  vtkSmartPointer<vtkImageReader2> reader;
  if (look.imageType == "image/png")
    reader = vtkSmartPointer<vtkPNGReader>::New();
  else
    reader = vtkSmartPointer<vtkJPEGReader>::New();
  reader->SetMemoryBuffer(look.image.data());
  reader->SetMemoryBufferLength(static_cast<vtkIdType>(look.image.size()));
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3] = {0, 0, 0};
  image->GetDimensions(dims);
  if (dims[0] <= 0 || dims[1] <= 0 || image->GetNumberOfScalarComponents() < 1) return nullptr;
  share = imageShare(look, dims[0]);
  auto texture = vtkSmartPointer<vtkTexture>::New();
  if (share < 1.0) {
    vtkNew<vtkImageConstantPad> pad;
    pad->SetInputConnection(reader->GetOutputPort());
    pad->SetConstant(255.0);
    pad->SetOutputWholeExtent(0, static_cast<int>(std::lround(dims[0] / share)) - 1, 0, dims[1] - 1, 0, 0);
    pad->Update();
    texture->SetInputData(pad->GetOutput());
    texture->RepeatOff();  // the band must not wrap onto the image
  } else {
    texture->SetInputData(image);
    texture->RepeatOn();  // glTF's default wrap
    texture->MipmapOn();
  }
  texture->SetInterpolate(!look.nearest);
  return texture;
}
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
  /// The look's texture coordinates, flipped to VTK's (origin bottom left); vertices the image
  /// does not cover take the white band at `share`'s right.
  void setTextureCoordinates(const anim::SkinLook& look, double share) {
    vtkNew<vtkFloatArray> st;
    st->SetName("st");
    st->SetNumberOfComponents(2);
    st->SetNumberOfTuples(static_cast<vtkIdType>(vertices.size()));
    const auto band = static_cast<float>((1.0 + share) / 2.0);
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const std::uint32_t v = skinVertex(i);
      const float at[2] = {look.covers(v) ? look.uvs[v].x() * static_cast<float>(share) : band,
                           look.covers(v) ? 1.0f - look.uvs[v].y() : 0.5f};
      st->SetTypedTuple(static_cast<vtkIdType>(i), at);
    }
    mesh->GetPointData()->SetTCoords(st);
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
  if (!skin_->look.image.empty()) {
    texture_ = lookTexture(skin_->look, textureShare_);
    if (texture_) {
      actor_->SetTexture(texture_);
      levels_[0]->setTextureCoordinates(skin_->look, textureShare_);
    }
  }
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
    if (texture_) levels_[i + 1]->setTextureCoordinates(skin_->look, textureShare_);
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
  const std::vector<Eigen::Vector4f>& look = skin_->look.colours;
  for (vtkIdType i = 0; i < n; ++i) {
    const std::uint32_t v = level.skinVertex(static_cast<std::size_t>(i));
    const auto p = static_cast<std::size_t>(skin_->vertexPart[v]);
    Rgb rgb = p < colours_.size() ? colours_[p] : kClay;
    if (!look.empty()) {  // the part's colour (white unless tinted) times the vertex's own
      for (int k = 0; k < 3; ++k)
        rgb[static_cast<std::size_t>(k)] =
            static_cast<unsigned char>(rgb[static_cast<std::size_t>(k)] * srgbByte(look[v][k]) / 255);
    }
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
