#pragma once
/// A mesh file rigged as its pieces (issue 28): one creature per separate closed piece, never a
/// silent drop of all but the largest.

#include <string>
#include <vector>

#include "polyp/anim/creature.h"
#include "polyp/model/rig/rig.h"
#include "polyp/model/shape/mesh_repair.h"

namespace polyp::model {

/// The creatures of a mesh: each separate piece repaired (repairPieces) and rigged (rigMesh),
/// largest first, named `name` when there is one piece, else name_1, name_2… Repairs and rig
/// notes go to `notes` ("repair: …", "rig: …", prefixed by the creature's name when there are
/// several); a piece that cannot be rigged is left out with the reason there. Throws Error when
/// no piece can be, Cancelled when `progress` says stop.
std::vector<anim::Creature> rigPieces(PolygonSoup soup, const std::string& name,
                                      std::vector<std::string>& notes, const RepairOptions& repair = {},
                                      const RigOptions& rig = {}, const Progress& progress = {});

}  // namespace polyp::model
