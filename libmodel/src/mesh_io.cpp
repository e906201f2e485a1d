#include "polyp/model/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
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
  if (keyword.find("OFF") == std::string::npos) return;
  if (header.find("BINARY") != std::string::npos)
    throw Error(message(path.string(), ": binary OFF is not read; save it as ASCII OFF, OBJ, PLY or STL"));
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
/// Binary STL and PLY headers give element counts OpenMesh reserves memory for: a count larger
/// than the file could hold is refused before reading.
void checkCounts(const std::filesystem::path& path, const std::string& ext) {
  std::error_code ec;
  const auto size = static_cast<unsigned long long>(std::filesystem::file_size(path, ec));
  if (ec) return;
  std::ifstream in(path, std::ios::binary);
  if (ext == ".stl") {
    char head[84] = {};
    in.read(head, sizeof head);
    if (in.gcount() < 84 || std::string_view(head, 5) == "solid") return;  // ASCII, or OpenMesh says
    std::uint32_t count = 0;
    std::memcpy(&count, head + 80, 4);
    if (84ULL + 50ULL * count > size + 2)
      throw Error(message(path.string(), ": the STL says it has ", count, " triangles but holds at most ",
                          (size - 84) / 50));
    return;
  }
  std::string line;
  for (int k = 0; k < 200 && std::getline(in, line) && line.rfind("end_header", 0) != 0; ++k) {
    std::istringstream words(line);
    std::string element, name;
    unsigned long long count = 0;
    if (words >> element >> name >> count && element == "element" && count > size)
      throw Error(message(path.string(), ": the PLY says it has ", count, " ", name,
                          " elements, more than its ", size, " bytes can hold"));
  }
}
/// OBJ read by Polyp itself (vertices and faces; `f a/b/c`, negative indices): OpenMesh's OBJ
/// reader aborts the process on some malformed files (an assert in the library, found by the
/// fuzz_mesh target). Texture coordinates, normals, groups and materials are ignored.
PolygonSoup readObj(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(message(path.string(), ": cannot be opened"));
  PolygonSoup soup;
  std::string line;
  for (long long number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string kind;
    if (!(words >> kind)) continue;
    if (kind == "v") {
      anim::Vec3 p;
      if (!(words >> p.x() >> p.y() >> p.z()))
        throw Error(message(path.string(), ": line ", number, ": a vertex needs three numbers"));
      soup.points.push_back(p);
    } else if (kind == "f") {
      std::vector<std::size_t> polygon;
      for (std::string corner; words >> corner;) {
        long long i = 0;
        std::size_t used = 0;
        try {
          i = std::stoll(corner, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        const auto n = static_cast<long long>(soup.points.size());
        if (used == 0 || i == 0 || i > n || i < -n)
          throw Error(message(path.string(), ": line ", number, ": face corner '", corner,
                              "' is not one of the ", n, " vertices so far"));
        polygon.push_back(static_cast<std::size_t>(i > 0 ? i - 1 : n + i));
      }
      if (polygon.size() < 3)
        throw Error(message(path.string(), ": line ", number, ": a face needs 3 corners"));
      soup.polygons.push_back(std::move(polygon));
    }
  }
  if (soup.polygons.empty()) throw Error(message(path.string(), ": the file has no faces"));
  return soup;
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
  if (extension(path) == ".obj") return readObj(path);
  if (extension(path) == ".off") checkOff(path);
  if (extension(path) == ".stl" || extension(path) == ".ply") checkCounts(path, extension(path));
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
