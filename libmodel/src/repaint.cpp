// Rigging a painted creature again after an edit of its painting, keeping its parts' motion
// (repaint.h).

#include "polyp/model/repaint.h"

#include <algorithm>

#include "polyp/anim/message.h"
#include "rig_graph.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using rig_graph::note;

namespace {

/// The old part's motion on the new part: unchanged when the chain is, else re-derived.
std::optional<anim::Motion> carried(const anim::Part& from, const anim::Part& to, RigReport* report) {
  if (!from.motion) return std::nullopt;
  const anim::Motion& m = *from.motion;
  if (from.restJoints == to.restJoints) return m;
  try {
    anim::Motion again = anim::makeMotion(to, std::min(m.effector, to.jointCount() - 1), m.stroke,
                                          m.processing, m.startTime, m.edits);
    again.syncToParent = m.syncToParent;
    again.orientation = m.orientation;
    again.mirror = m.mirror;
    again.deform = m.deform;
    return again;
  } catch (const Error& e) {
    note(report, message("the motion of ", from.name, " does not fit its repainted stroke: ", e.what()));
    return std::nullopt;
  }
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
    part.motion = carried(*was, part, report);
    part.wave = was->wave;  // in part lengths: it fits the repainted chain as it is
    if (part.parent < 0) part.travel = was->travel;
    if (was->restJoints == part.restJoints)
      part.jointMotions = was->jointMotions;
    else if (!was->jointMotions.empty())
      note(report, message(was->name, "'s chain changed: its per-joint motions are gone (draw them again)"));
    if (was->keyframes && was->keyframes->joints == part.jointCount()) part.keyframes = was->keyframes;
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
