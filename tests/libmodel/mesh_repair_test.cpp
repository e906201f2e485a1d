// Mesh import (OpenMesh) and repair (CGAL) on the CGAL sample meshes in data/meshes: the good
// ones pass unchanged, the broken ones are repaired or refused with the documented message.

#include "polyp/model/shape/mesh_repair.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "polyp/anim/types.h"
#include "polyp/model/io/mesh_io.h"
#include "polyp/model/rig/rig.h"

using namespace polyp;
using model::TriangleMesh;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(POLYP_TEST_DATA) + "/meshes/" + name;
}
std::string refusal(const model::PolygonSoup& soup) {
  try {
    (void)model::repairMesh(soup);
  } catch (const anim::Error& e) {
    return e.what();
  }
  return "(accepted)";
}
/// Why reading a file was refused (empty when it was read).
std::string refused(const std::filesystem::path& file) {
  try {
    (void)model::readMesh(file);
  } catch (const anim::Error& e) {
    return e.what();
  }
  return {};
}
bool mentions(const model::RepairReport& report, const std::string& what) {
  for (const auto& line : report.fixes) {
    if (line.find(what) != std::string::npos) return true;
  }
  return false;
}
}  // namespace

TEST(MeshRepair, ClosedMeshesPassUnchanged) {
  for (const char* name : {"elephant.off", "cactus.off"}) {
    const model::PolygonSoup soup = model::readMesh(meshPath(name));
    model::RepairReport report;
    const TriangleMesh mesh = model::repairMesh(soup, &report);
    EXPECT_EQ(mesh.triangles.size(), soup.polygons.size()) << name;
    EXPECT_TRUE(report.fixes.empty()) << name << ": " << report.fixes.front();
    const auto t = model::topology(mesh);
    EXPECT_TRUE(t.closedManifold()) << name;
    EXPECT_EQ(t.components, 1);
    EXPECT_GT(model::signedVolume(mesh), 0.0) << name << " is outward oriented";
  }
  // The elephant keeps its genus 3; the cactus is a sphere.
  EXPECT_EQ(model::topology(model::repairMesh(model::readMesh(meshPath("elephant.off")))).eulerCharacteristic,
            -4);
  EXPECT_EQ(model::topology(model::repairMesh(model::readMesh(meshPath("cactus.off")))).eulerCharacteristic,
            2);
}

TEST(MeshRepair, HolesAreClosed) {
  model::RepairReport report;
  const TriangleMesh mushroom = model::repairMesh(model::readMesh(meshPath("mushroom.off")), &report);
  EXPECT_TRUE(model::topology(mushroom).closedManifold());
  EXPECT_EQ(model::topology(mushroom).eulerCharacteristic, 2);
  EXPECT_TRUE(mentions(report, "closed 1 holes (largest 64 edges)")) << report.fixes.size();

  report = {};
  const TriangleMesh elephant =
      model::repairMesh(model::readMesh(meshPath("elephant-with-holes.off")), &report);
  const auto t = model::topology(elephant);
  EXPECT_TRUE(t.closedManifold());
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.eulerCharacteristic, -4);  // genus 3, like the whole elephant
  EXPECT_TRUE(mentions(report, "merged 65 duplicate")) << (report.fixes.empty() ? "" : report.fixes[0]);
  EXPECT_TRUE(mentions(report, "closed 106 holes (largest 78 edges)"));
  EXPECT_GT(model::signedVolume(elephant), 0.0);
}

TEST(MeshRepair, BrokenMeshesAreRefusedWithTheReason) {
  EXPECT_NE(
      refusal(model::readMesh(meshPath("non_manifold_face_graph.off"))).find("mesh is non-manifold at edge"),
      std::string::npos);
  EXPECT_EQ(refusal(model::readMesh(meshPath("all_degen.off"))),
            "no surface: every face is degenerate (zero area)");
  // A hole larger than the limit: the open mushroom with a strict limit.
  model::RepairOptions strict;
  strict.maxHoleEdges = 40;
  try {
    (void)model::repairMesh(model::readMesh(meshPath("mushroom.off")), nullptr, strict);
    FAIL();
  } catch (const anim::Error& e) {
    EXPECT_STREQ(
        e.what(),
        "a hole of 64 edges is too large to close (the limit is 40): the surface is open, not a solid");
  }
  model::PolygonSoup nan = model::readMesh(meshPath("cactus.off"));
  nan.points[7].y() = std::nan("");
  EXPECT_EQ(refusal(nan), "vertex 7 has a NaN or infinite coordinate");
  model::PolygonSoup bad = nan;
  bad.points[7].y() = 0.0;
  bad.polygons[3][1] = 99999;
  EXPECT_EQ(refusal(bad), "face 3 uses vertex 99999, which does not exist");
  EXPECT_EQ(refusal({}), "no surface: the mesh has no faces");
}

TEST(MeshRepair, TwoPiecesKeepTheLargestOrAsk) {
  // The cactus and a small copy of it beside: two pieces.
  model::PolygonSoup soup = model::readMesh(meshPath("cactus.off"));
  const std::size_t n = soup.points.size(), faces = soup.polygons.size();
  for (std::size_t i = 0; i < n; ++i) soup.points.push_back(0.3 * soup.points[i] + anim::Vec3(5, 0, 0));
  for (std::size_t f = 0; f < faces; ++f) {
    auto p = soup.polygons[f];
    for (auto& v : p) v += n;
    soup.polygons.push_back(p);
  }
  model::RepairReport report;
  const TriangleMesh kept = model::repairMesh(soup, &report);
  EXPECT_EQ(kept.triangles.size(), faces);
  EXPECT_TRUE(mentions(report, "kept the largest of 2 pieces"));
  model::RepairOptions ask;
  ask.keepLargestComponent = false;
  EXPECT_THROW((void)model::repairMesh(soup, nullptr, ask), anim::Error);
}

// issue 28: a file of separate closed bones (tests/fixtures/pieces/make_pieces.py) gives every
// bone as a solid of its own, largest first; a piece that is no solid (a flat sheet beside them)
// is left out with the reason, and a file of nothing but such pieces is refused.
TEST(MeshRepair, EveryPieceIsASolidOfItsOwn) {
  model::PolygonSoup soup =
      model::readMesh(std::string(POLYP_TEST_DATA) + "/../tests/fixtures/pieces/bones.obj");
  model::RepairReport report;
  const std::vector<TriangleMesh> bones = model::repairPieces(soup, &report);
  ASSERT_EQ(bones.size(), 5u);
  for (const auto& b : bones) EXPECT_TRUE(model::topology(b).closedManifold());
  for (std::size_t k = 1; k < bones.size(); ++k)
    EXPECT_GE(bones[k - 1].triangles.size(), bones[k].triangles.size());
  EXPECT_TRUE(mentions(report, "5 separate pieces"));
  // A lone triangle far away: no solid, said.
  const std::size_t n = soup.points.size();
  for (const auto& p : {anim::Vec3(100, 0, 0), anim::Vec3(101, 0, 0), anim::Vec3(100, 1, 0)})
    soup.points.push_back(p);
  soup.polygons.push_back({n, n + 1, n + 2});
  model::RepairReport withSheet;
  EXPECT_EQ(model::repairPieces(soup, &withSheet).size(), 5u);
  EXPECT_TRUE(mentions(withSheet, "piece 6 of 6 left out"));
}

TEST(MeshIo, WritesAndReadsEveryFormat) {
  const TriangleMesh cactus = model::repairMesh(model::readMesh(meshPath("cactus.off")));
  const auto dir = std::filesystem::temp_directory_path() / "polyp_mesh_io";
  std::filesystem::create_directories(dir);
  for (const char* ext : {".obj", ".off", ".ply", ".stl"}) {
    const auto path = dir / (std::string("cactus") + ext);
    model::writeMesh(cactus, path);
    const TriangleMesh back = model::repairMesh(model::readMesh(path));
    EXPECT_EQ(back.triangles.size(), cactus.triangles.size()) << ext;
    EXPECT_TRUE(model::topology(back).closedManifold()) << ext;
    EXPECT_NEAR(model::signedVolume(back), model::signedVolume(cactus), 1e-4 * model::signedVolume(cactus))
        << ext;
  }
  std::ofstream(dir / "broken.off") << "OFF\n3 1 0\n0 0 0\n1 0";
  EXPECT_THROW((void)model::readMesh(dir / "broken.off"), anim::Error);
  EXPECT_THROW((void)model::readMesh(dir / "missing.obj"), anim::Error);
  EXPECT_THROW((void)model::readMesh(dir / "cactus.txt"), anim::Error);
  std::filesystem::remove_all(dir);
}

// Found by the fuzz_mesh target: a cube whose faces were mangled into a degenerate piece made
// CGAL's orientation check assert (an exception that used to end the process). Refused instead.
TEST(MeshRepair, AMeshThatTripsACgalAssertionIsRefused) {
  const std::string file =
      std::string(POLYP_TEST_DATA) + "/../tests/fuzz/seeds/mesh/regression_coplanar_orientation.off";
  model::TriangleMesh repaired;
  try {
    repaired = model::repairMesh(model::readMesh(file));
  } catch (const anim::Error& e) {
    // Polyp's OFF reader refuses its mangled face line before CGAL sees it; without that check,
    // debug builds (CGAL's assertions on) say "too degenerate to repair (CGAL: …)" and release
    // builds find the missing volume. Either way a reason, not a crash.
    const std::string why = e.what();
    EXPECT_TRUE(why.find("degenerate") != std::string::npos || why.find("volume") != std::string::npos ||
                why.find("line 15: a face's vertex is not a whole number") != std::string::npos)
        << why;
    return;
  }
  EXPECT_TRUE(model::topology(repaired).closedManifold());  // repaired is fine too, if closed
}

// Found by the fuzz_mesh target: an OFF face claiming a huge vertex count made OpenMesh's reader
// reserve gigabytes. The counts are checked first and the file refused with the reason.
TEST(MeshRepair, AnOffWithAnImpossibleFaceSizeIsRefused) {
  try {
    (void)model::readMesh(std::string(POLYP_TEST_DATA) +
                          "/../tests/fuzz/seeds/mesh/regression_huge_face_count.off");
    FAIL() << "read";
  } catch (const anim::Error& e) {
    EXPECT_NE(std::string(e.what()).find("vertices (the file has 7)"), std::string::npos) << e.what();
  }
}

// Also from the fuzzer: binary OFF headers with absurd counts; binary OFF is refused outright, and
// binary STL / PLY counts larger than the file can hold are refused before reading.
TEST(MeshRepair, ImpossibleCountsInBinaryHeadersAreRefused) {
  const auto dir = std::filesystem::temp_directory_path();
  {
    std::ofstream(dir / "polyp_bin.off", std::ios::binary) << "OFF BINARY\n" << std::string(16, '\xff');
    EXPECT_NE(refused(dir / "polyp_bin.off").find("binary OFF is not read"), std::string::npos);
  }
  {
    std::string stl(84, '\0');
    const std::uint32_t count = 100000000;
    std::memcpy(stl.data() + 80, &count, 4);
    std::ofstream(dir / "polyp_bin.stl", std::ios::binary) << stl;
    EXPECT_NE(refused(dir / "polyp_bin.stl").find("says it has 100000000 triangles"), std::string::npos);
  }
  {
    std::ofstream(dir / "polyp_bin.ply", std::ios::binary)
        << "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n";
    EXPECT_NE(refused(dir / "polyp_bin.ply").find("says it has 4000000000 vertex elements"),
              std::string::npos)
        << refused(dir / "polyp_bin.ply");
  }
}

// From the fuzzer: a malformed OBJ made OpenMesh's reader abort the process (an assert in the
// library). Polyp reads OBJ itself now: the file is refused with the line that is wrong.
TEST(MeshRepair, AMalformedObjIsRefusedWithItsLine) {
  try {
    (void)model::readMesh(std::string(POLYP_TEST_DATA) +
                          "/../tests/fuzz/seeds/mesh/regression_obj_assert.obj");
    FAIL() << "read";
  } catch (const anim::Error& e) {
    EXPECT_NE(std::string(e.what()).find(": line "), std::string::npos) << e.what();
  }
  const auto dir = std::filesystem::temp_directory_path();
  std::ofstream(dir / "polyp_quad.obj")
      << "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/2 -2 -1\n";
  const auto soup = model::readMesh(dir / "polyp_quad.obj");
  ASSERT_EQ(soup.points.size(), 4u);
  ASSERT_EQ(soup.polygons.size(), 1u);
  EXPECT_EQ(soup.polygons[0], (std::vector<std::size_t>{0, 1, 2, 3}));
}

// issue 16: the fuzzer found a 110-byte OFF whose counts and numbers ran across lines, which
// OpenMesh's reader answered by growing to 6.9 GB. Polyp reads OFF itself: words across lines as
// the format allows, every count checked against what the file's size can hold.
TEST(MeshRepair, OffIsReadAcrossLinesAndItsCountsCheckedAgainstItsSize) {
  const auto dir = std::filesystem::temp_directory_path();
  EXPECT_NE(
      refused(std::string(POLYP_TEST_DATA) + "/../tests/fuzz/seeds/mesh/regression_counts_across_lines.off")
          .find("line 4: the header's counts (3 vertices, 99999999 faces) are more than the file's"),
      std::string::npos);
  // A tetrahedron written every way the format allows: counts on their own lines, a vertex split
  // over two lines, comments, vertex colours (COFF) and face colours.
  std::ofstream(dir / "polyp_tetra.off")
      << "COFF # coloured\n4\n4 6\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
         "0 1 0 0 0 255 255\n0 0 1 9 9 9 255\n3 0 2 1 0.5 0.5 0.5\n3 0\n1 3\n"
         "3 1 2 3 # last two\n3 2 0 3 1 1 1\n";
  const model::PolygonSoup tetra = model::readMesh(dir / "polyp_tetra.off");
  ASSERT_EQ(tetra.points.size(), 4u);
  ASSERT_EQ(tetra.polygons.size(), 4u);
  EXPECT_EQ(tetra.points[3], anim::Vec3(0, 0, 1));
  EXPECT_EQ(tetra.polygons[1], (std::vector<std::size_t>{0, 1, 3}));
  EXPECT_TRUE(model::topology(model::repairMesh(tetra)).closedManifold());
  // Bad words say where they are.
  std::ofstream(dir / "polyp_bad.off") << "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n";
  EXPECT_NE(refused(dir / "polyp_bad.off").find("line 4: vertex 1: 'zero' is not a number"),
            std::string::npos)
      << refused(dir / "polyp_bad.off");
  std::ofstream(dir / "polyp_bad.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  EXPECT_NE(refused(dir / "polyp_bad.off").find("face 0 uses vertex 7 of 3"), std::string::npos);
  std::ofstream(dir / "polyp_bad.off") << "PLY\n";
  EXPECT_NE(refused(dir / "polyp_bad.off").find("an OFF file starts with OFF"), std::string::npos);
}

// issue 16: a mesh that is closed and manifold as given, with coincident vertices where two sheets
// touch (libigl's cow): welding them made an edge border four faces, and the repair then refused
// the mesh it had broken. The weld is undone and the mesh kept.
TEST(MeshRepair, CoincidentVerticesOfAFineMeshAreNotWeldedIntoANonManifoldEdge) {
  // Two cubes touching along the edge x = 1, y = 1, each with its own vertices there.
  model::PolygonSoup soup;
  const auto cube = [&soup](const anim::Vec3& at) {
    const std::size_t o = soup.points.size();
    for (int k = 0; k < 8; ++k) soup.points.push_back(at + anim::Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
    for (const auto& q : std::vector<std::array<std::size_t, 4>>{
             {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}})
      soup.polygons.push_back({o + q[0], o + q[1], o + q[2], o + q[3]});
  };
  cube(anim::Vec3(0, 0, 0));
  cube(anim::Vec3(1, 1, 0));
  model::RepairReport report;
  const TriangleMesh repaired = model::repairMesh(soup, &report);
  EXPECT_TRUE(model::topology(repaired).closedManifold());
  EXPECT_EQ(repaired.vertices.size(), 8u);  // one whole cube (the largest piece), not refused
  const auto fixes = ::testing::PrintToString(report.fixes);
  EXPECT_NE(fixes.find("kept coincident vertices apart"), std::string::npos) << fixes;
  // Where welding is what makes the mesh whole (a cube with its corners duplicated per face), it
  // still welds.
  model::PolygonSoup split;
  for (const auto& polygon : soup.polygons) {
    if (polygon[0] >= 8) break;
    std::vector<std::size_t> corners;
    for (const auto v : polygon) {
      corners.push_back(split.points.size());
      split.points.push_back(soup.points[v]);
    }
    split.polygons.push_back(corners);
  }
  const TriangleMesh welded = model::repairMesh(split);
  EXPECT_EQ(welded.vertices.size(), 8u);
  EXPECT_TRUE(model::topology(welded).closedManifold());
}

// issue 16: a few edges bordering three faces or more are split apart (the faces around each
// become manifold sheets) and the mesh repaired, rather than refused; a mesh that split is still
// no solid is refused, saying where it was non-manifold.
TEST(MeshRepair, AFewNonManifoldEdgesAreSplitIntoManifoldSheets) {
  // The cactus with a fin: one triangle hung on one of its edges (that edge borders three faces).
  const model::PolygonSoup cactus = model::readMesh(meshPath("cactus.off"));
  model::PolygonSoup fin = cactus;
  const std::size_t a = cactus.polygons[0][0], b = cactus.polygons[0][1];
  fin.points.push_back(cactus.points[a] +
                       3.0 * (cactus.points[b] - cactus.points[a]).norm() * anim::Vec3(0, 0, 1));
  fin.polygons.push_back({a, b, fin.points.size() - 1});
  model::RepairReport report;
  const TriangleMesh repaired = model::repairMesh(fin, &report);
  EXPECT_TRUE(model::topology(repaired).closedManifold());
  EXPECT_EQ(repaired.triangles.size(), cactus.polygons.size());  // the cactus whole, the fin dropped
  const auto fixes = ::testing::PrintToString(report.fixes);
  EXPECT_NE(fixes.find("split into manifold sheets"), std::string::npos) << fixes;
  // The repaired cactus rigs as the cactus does.
  EXPECT_NO_THROW((void)model::rigMesh(repaired, "cactus"));

  // A sheet of three fins on one edge and nothing else: split, it is no solid.
  model::PolygonSoup fins;
  fins.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fins.polygons = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const std::string why = refusal(fins);
  EXPECT_NE(why.find("mesh is non-manifold at edge (0, 0, 0) – (1, 0, 0): it borders 3 faces"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("still not a solid"), std::string::npos) << why;
}
