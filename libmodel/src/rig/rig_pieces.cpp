// A mesh file rigged as its pieces (rig_pieces.h).

#include "polyp/model/rig/rig_pieces.h"

#include "polyp/anim/message.h"

namespace polyp::model {

using anim::Error;
using anim::message;

std::vector<anim::Creature> rigPieces(PolygonSoup soup, const std::string& name,
                                      std::vector<std::string>& notes, const RepairOptions& repair,
                                      const RigOptions& rig, const Progress& progress) {
  RepairReport repairs;
  const std::vector<TriangleMesh> pieces = repairPieces(std::move(soup), &repairs, repair);
  for (const auto& line : repairs.fixes) notes.push_back("repair: " + line);
  std::vector<anim::Creature> creatures;
  std::string first;
  const auto n = static_cast<double>(pieces.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const std::string own = pieces.size() == 1 ? name : message(name, "_", k + 1);
    const std::string prefix = pieces.size() == 1 ? "rig: " : message("rig: ", own, ": ");
    RigReport report;
    try {
      creatures.push_back(rigMesh(pieces[k], own, rig, &report, [&](double f, const char* stage) {
        return !progress || progress((static_cast<double>(k) + f) / n, stage);
      }));
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& e) {
      if (pieces.size() == 1) throw;
      if (first.empty()) first = e.what();
      notes.push_back(message(prefix, "left out: ", e.what()));
      continue;
    }
    for (const auto& line : report.notes) notes.push_back(prefix + line);
  }
  if (creatures.empty())
    throw Error(message("none of the ", pieces.size(), " pieces can be rigged: ", first));
  return creatures;
}

}  // namespace polyp::model
