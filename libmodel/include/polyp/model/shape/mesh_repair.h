#pragma once
/// Repair of an imported or painted mesh into what the rig needs: one closed, manifold,
/// outward-oriented triangle surface enclosing a volume (CGAL Polygon Mesh Processing). What
/// cannot be repaired is refused with a message saying why — never passed on to the skeleton,
/// whose preconditions (closed, manifold) would otherwise crash the process.

#include <string>
#include <vector>

#include "polyp/model/core/mesh.h"

namespace polyp::model {

struct RepairOptions {
  /// Holes with at most this many boundary edges are closed (triangulated, refined, faired);
  /// a larger one means the surface is open, not a solid, and is refused.
  int maxHoleEdges = 200;
  /// Several pieces: keep the largest (by faces), else refuse so the caller can ask.
  bool keepLargestComponent = true;
  /// Several pieces: each made a solid of its own (repairPieces sets it).
  bool eachPiece = false;
};

/// What repairMesh did, one line per fix ("merged 65 duplicate vertices", …).
struct RepairReport {
  std::vector<std::string> fixes;
};

/// Throws Error with the reason when the input cannot become a closed solid:
/// a NaN coordinate, no faces, every face degenerate, an edge shared by three faces or more
/// ("non-manifold at edge …"), a hole too large, several pieces when not keeping the largest,
/// a surface enclosing no volume.
TriangleMesh repairMesh(PolygonSoup soup, RepairReport* report = nullptr, const RepairOptions& options = {});

/// Every separate piece of the mesh repaired as repairMesh repairs one, largest (by faces) first:
/// a mesh of 26 separate bones gives 26 solids. A piece that cannot be made a solid is left out
/// with the reason in the report; throws when none can.
std::vector<TriangleMesh> repairPieces(PolygonSoup soup, RepairReport* report = nullptr,
                                       RepairOptions options = {});

}  // namespace polyp::model
