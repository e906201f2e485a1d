// Rigging a painted creature again after an edit of its painting, keeping its parts' motion
// (repaint.h).

#include "polyp/model/rig/repaint.h"

#include <algorithm>

#include "polyp/anim/message.h"
#include "rig/rig_graph.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using rig_graph::note;

namespace {

/// What moved the old part, on the new one: as it was when the chain is unchanged, else carried
/// onto the repainted chain (scaled to it, its joints at the same fractions of it), with a note for
/// each layer that cannot follow.
anim::MotionStack carried(const anim::Part& from, const anim::Part& to, RigReport* report) {
  if (from.layers.empty() || from.restJoints == to.restJoints) return from.layers;
  std::vector<std::string> refused;
  anim::MotionStack layers;
  try {
    layers = from.layers.carriedTo(from, to, &refused);
  } catch (const Error&) {
  }
  for (const auto& why : refused) note(report, message("the repainted stroke: ", why));
  return layers;
}

}  // namespace

anim::Creature repaintCreature(const anim::Creature& old, const std::vector<PaintStroke>& painting,
                               const TriangleMesh& mesh, RigReport* report, const Progress& progress) {
  anim::Creature c = rigPainted(painting, mesh, old.name, {}, report, progress);
  c.placement = old.placement;
  std::vector<int> newIndex(old.parts.size(), -1);
  for (std::size_t i = 0; i < c.parts.size(); ++i) {
    anim::Part& part = c.parts[i];
    const auto was = std::find_if(old.parts.begin(), old.parts.end(),
                                  [&](const anim::Part& p) { return p.paintStroke == part.paintStroke; });
    if (was == old.parts.end()) continue;
    newIndex[static_cast<std::size_t>(was - old.parts.begin())] = static_cast<int>(i);
    part.name = was->name;
    part.kind = was->kind;
    part.rigid = was->rigid;
    part.secondary = was->secondary;
    part.layers = carried(*was, part, report);
  }
  for (std::size_t i = 0; i < old.parts.size(); ++i) {
    if (newIndex[i] < 0 && old.parts[i].animated())
      note(report, message(old.parts[i].name, "'s stroke is gone, and its motion with it"));
  }
  c.groups = old.groups;
  for (auto& g : c.groups) {
    std::vector<int> kept;
    for (const int p : g.parts)
      if (newIndex[static_cast<std::size_t>(p)] >= 0) kept.push_back(newIndex[static_cast<std::size_t>(p)]);
    g.parts = std::move(kept);
  }
  c.validate();
  return c;
}

std::vector<PaintStroke> withoutStrokes(const std::vector<PaintStroke>& painting,
                                        const std::vector<int>& ids) {
  std::vector<PaintStroke> out;
  for (const int id : ids) {
    if (std::none_of(painting.begin(), painting.end(), [id](const PaintStroke& s) { return s.id == id; }))
      throw Error(message("no painted stroke has id ", id));
  }
  for (const auto& s : painting)
    if (std::find(ids.begin(), ids.end(), s.id) == ids.end()) out.push_back(s);
  if (out.empty()) throw Error("removing every stroke leaves nothing to rig");
  return out;
}

}  // namespace polyp::model
