#include "polyp/model/io/mesh_io.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdlib>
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
/// The words of an OFF file, across lines as the format allows, '#' comments skipped; line
/// numbers kept for messages.
class OffWords {
 public:
  explicit OffWords(std::string text) : text_(std::move(text)) {}
  /// The next word, or empty at the end of the file.
  std::string_view next() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        break;
      }
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
           text_[pos_] != '#')
      ++pos_;
    return std::string_view(text_).substr(start, pos_ - start);
  }
  /// Skips what is left of the current line (a vertex's colour or normal, a face's colour).
  void skipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  long long line() const { return line_; }
  std::size_t size() const { return text_.size(); }

 private:
  std::string text_;
  std::size_t pos_ = 0;
  long long line_ = 1;
};

/// ASCII OFF read by Polyp itself ([ST][C][N][4]OFF, counts and numbers across lines, comments,
/// per-vertex and per-face extras ignored): OpenMesh's reader believes the counts it reads and
/// reserves that much (a 110-byte file grew it to 6.9 GB, found by the fuzz_mesh target). Every
/// count is checked against what the file's size can hold before anything is kept.
PolygonSoup readOff(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(message(path.string(), ": cannot be opened"));
  std::ostringstream content;
  content << in.rdbuf();
  OffWords words(std::move(content).str());
  const auto fail = [&](const auto&... what) {
    return Error(message(path.string(), ": line ", words.line(), ": ", what...));
  };
  const std::string keyword(words.next());
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
    throw fail("an OFF file starts with OFF (it starts with '", keyword.substr(0, 20), "')");
  const std::string prefix = keyword.substr(0, keyword.size() - 3);
  if (prefix.find_first_not_of("STCN4") != std::string::npos)
    throw fail("'", keyword, "' is not an OFF flavour Polyp reads ([ST][C][N][4]OFF)");
  const bool extras = prefix.find_first_of("STCN") != std::string::npos;
  const int coordinates = prefix.find('4') != std::string::npos ? 4 : 3;
  const auto toInteger = [&](std::string_view w, const char* what) {
    long long value = 0;
    const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
    if (w.empty() || ec != std::errc() || end != w.data() + w.size())
      throw fail(what, " is not a whole number ('", std::string(w.substr(0, 20)), "')");
    return value;
  };
  const auto integer = [&](const char* what) { return toInteger(words.next(), what); };
  const std::string_view first = words.next();
  if (first == "BINARY")
    throw Error(message(path.string(), ": binary OFF is not read; save it as ASCII OFF, OBJ, PLY or STL"));
  const long long vertices = toInteger(first, "the vertex count"), faces = integer("the face count");
  integer("the edge count");
  // A vertex takes at least 2 bytes a coordinate, a face at least 2 a corner and 2 for its count.
  const auto room = static_cast<long long>(words.size());
  if (vertices < 0 || faces < 0 || vertices > room / (2 * coordinates) || faces > room / 8)
    throw fail("the header's counts (", vertices, " vertices, ", faces, " faces) are more than the file's ",
               room, " bytes can hold");
  PolygonSoup soup;
  for (long long v = 0; v < vertices; ++v) {
    double x[4] = {0.0, 0.0, 0.0, 1.0};
    for (int k = 0; k < coordinates; ++k) {
      const std::string w(words.next());
      if (w.empty()) throw fail("the file ends before vertex ", v, " of ", vertices);
      char* end = nullptr;
      x[k] = std::strtod(w.c_str(), &end);
      if (end != w.c_str() + w.size()) throw fail("vertex ", v, ": '", w.substr(0, 20), "' is not a number");
    }
    if (extras) words.skipLine();
    const double w = coordinates == 4 && x[3] != 0.0 ? x[3] : 1.0;
    soup.points.emplace_back(x[0] / w, x[1] / w, x[2] / w);
  }
  for (long long f = 0; f < faces; ++f) {
    const long long n = integer("a face's vertex count");
    if (n < 3 || n > vertices || n > room / 2)
      throw fail("face ", f, " says it has ", n, " vertices (the file has ", vertices, ")");
    std::vector<std::size_t> polygon;
    for (long long k = 0; k < n; ++k) {
      const long long i = integer("a face's vertex");
      if (i < 0 || i >= vertices) throw fail("face ", f, " uses vertex ", i, " of ", vertices);
      polygon.push_back(static_cast<std::size_t>(i));
    }
    words.skipLine();  // a face's colour, if any
    soup.polygons.push_back(std::move(polygon));
  }
  if (soup.polygons.empty()) throw Error(message(path.string(), ": the file has no faces"));
  return soup;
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
  if (extension(path) == ".off") return readOff(path);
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
