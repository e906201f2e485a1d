#include "polyp/model/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "polyp/anim/message.h"

namespace polyp::model {

using anim::Error;
using anim::message;

namespace {
using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

std::string extension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}
/// OpenMesh's OFF reader believes a face's vertex count and reserves that much: a count of a
/// billion exhausts memory (found by the fuzz_mesh target). Checks an ASCII OFF's counts first.
void checkOff(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  const auto next = [&](std::string& out) {
    while (std::getline(in, line)) {
      const auto hash = line.find('#');
      if (hash != std::string::npos) line.resize(hash);
      if (line.find_first_not_of(" \t\r") != std::string::npos) {
        out = line;
        return true;
      }
    }
    return false;
  };
  std::string header;
  if (!next(header)) return;  // OpenMesh says what is wrong
  std::istringstream words(header);
  std::string keyword;
  words >> keyword;
  if (keyword.find("OFF") == std::string::npos || header.find("BINARY") != std::string::npos) return;
  long long vertices = -1, faces = -1;
  if (!(words >> vertices >> faces)) {
    std::string counts;
    if (!next(counts)) return;
    std::istringstream(counts) >> vertices >> faces;
  }
  if (vertices < 0 || faces < 0 || vertices > 100'000'000 || faces > 100'000'000)
    throw Error(message(path.string(), ": the OFF header's counts (", vertices, " vertices, ", faces,
                        " faces) are not valid"));
  std::string row;
  for (long long v = 0; v < vertices; ++v) {
    if (!next(row)) throw Error(message(path.string(), ": the file ends before vertex ", v));
  }
  for (long long f = 0; f < faces; ++f) {
    if (!next(row)) throw Error(message(path.string(), ": the file ends before face ", f));
    long long n = -1;
    if (!(std::istringstream(row) >> n))
      throw Error(message(path.string(), ": face ", f, " does not start with its vertex count"));
    if (n < 1 || n > vertices)
      throw Error(message(path.string(), ": face ", f, " says it has ", n, " vertices (the file has ",
                          vertices, ")"));
  }
}
}  // namespace

bool isMeshFile(const std::filesystem::path& path) {
  const std::string e = extension(path);
  return e == ".obj" || e == ".off" || e == ".ply" || e == ".stl";
}

PolygonSoup readMesh(const std::filesystem::path& path) {
  if (!isMeshFile(path)) {
    throw Error(message(path.string(), ": not a mesh file Polyp reads (OBJ, OFF, PLY or STL)"));
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(message(path.string(), ": no such file"));
  if (extension(path) == ".off") checkOff(path);
  OmMesh mesh;
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::read_mesh(mesh, path.string(), options)) {
    throw Error(message(path.string(), ": could not be read as ", extension(path).substr(1),
                        " (broken or truncated file)"));
  }
  PolygonSoup soup;
  soup.points.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    soup.points.emplace_back(p[0], p[1], p[2]);
  }
  for (const auto f : mesh.faces()) {
    std::vector<std::size_t> polygon;
    for (const auto v : mesh.fv_range(f)) polygon.push_back(static_cast<std::size_t>(v.idx()));
    soup.polygons.push_back(std::move(polygon));
  }
  if (soup.polygons.empty()) throw Error(message(path.string(), ": the file has no faces"));
  return soup;
}

void writeMesh(const TriangleMesh& mesh, const std::filesystem::path& path) {
  if (!isMeshFile(path)) throw Error(message(path.string(), ": write OBJ, OFF, PLY or STL"));
  OmMesh out;
  std::vector<OmMesh::VertexHandle> handles;
  handles.reserve(mesh.vertices.size());
  for (const auto& p : mesh.vertices) handles.push_back(out.add_vertex(OmMesh::Point(p.x(), p.y(), p.z())));
  for (const auto& t : mesh.triangles) {
    out.add_face(handles[static_cast<std::size_t>(t[0])], handles[static_cast<std::size_t>(t[1])],
                 handles[static_cast<std::size_t>(t[2])]);
  }
  // Atomic: OpenMesh picks the writer by extension, so the temporary keeps it.
  std::string name = path.stem().string();  // built in place: GCC 12 warns wrongly on "." + …
  name.insert(name.begin(), '.');
  name.append(".tmp");
  name.append(path.extension().string());
  const std::filesystem::path tmp = path.parent_path() / name;
  if (!OpenMesh::IO::write_mesh(out, tmp.string())) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw Error(message(path.string(), ": could not be written"));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error(message(path.string(), ": could not be written (", ec.message(), ")"));
  }
}

}  // namespace polyp::model
