#include "polyp/model/rig/rig.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "polyp/anim/message.h"
#include "polyp/model/rig/bone_heat.h"
#include "polyp/model/rig/skeleton.h"
#include "rig/rig_graph.h"

namespace polyp::model {

using anim::Error;
using anim::message;
using anim::Vec3;
using namespace rig_graph;

namespace {

/// Node positions smoothed along the polyline (ends kept), for even joints.
std::vector<Vec3> smoothed(const CurveSkeleton& s, const std::vector<int>& nodes) {
  std::vector<Vec3> p;
  for (const int n : nodes) p.push_back(s.nodes[static_cast<std::size_t>(n)]);
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<Vec3> q = p;
    for (std::size_t k = 1; k + 1 < p.size(); ++k) q[k] = 0.25 * p[k - 1] + 0.5 * p[k] + 0.25 * p[k + 1];
    p = std::move(q);
  }
  return p;
}

}  // namespace

std::vector<Vec3> pointsAlong(const std::vector<Vec3>& p, double from, int bones) {
  std::vector<double> at{0.0};
  for (std::size_t k = 1; k < p.size(); ++k) at.push_back(at.back() + (p[k] - p[k - 1]).norm());
  std::vector<Vec3> out;
  std::size_t seg = 1;
  for (int j = 0; j <= bones; ++j) {
    const double want = from + (at.back() - from) * j / bones;
    while (seg + 1 < p.size() && at[seg] < want) ++seg;
    const double span = at[seg] - at[seg - 1];
    const double f = span > 0.0 ? std::clamp((want - at[seg - 1]) / span, 0.0, 1.0) : 0.0;
    out.push_back(p[seg - 1] + f * (p[seg] - p[seg - 1]));
  }
  return out;
}

int nearestJoint(const anim::Part& part, const Vec3& at) {
  int nearest = 0;
  double best = INFINITY;
  for (int j = 0; j < part.jointCount(); ++j) {
    const double dist = (part.restFrame * part.restJoints[static_cast<std::size_t>(j)] - at).norm();
    if (dist < best) {
      best = dist;
      nearest = j;
    }
  }
  return nearest;
}

void skinByBoneHeat(const TriangleMesh& mesh, anim::Creature& creature, const Progress& progress) {
  anim::SkinBinding& skin = creature.skin;
  skin = {};
  for (const auto& v : mesh.vertices) skin.restVertices.push_back(v.cast<float>());
  for (const auto& t : mesh.triangles) {
    skin.triangles.push_back({static_cast<std::uint32_t>(t[0]), static_cast<std::uint32_t>(t[1]),
                              static_cast<std::uint32_t>(t[2])});
  }
  std::vector<Bone> bones;
  const auto offsets = creature.jointOffsets();
  for (std::size_t p = 0; p < creature.parts.size(); ++p) {
    const anim::Part& part = creature.parts[p];
    for (int k = 0; k + 1 < part.jointCount(); ++k) {
      bones.push_back({part.restFrame * part.restJoints[static_cast<std::size_t>(k)],
                       part.restFrame * part.restJoints[static_cast<std::size_t>(k + 1)],
                       static_cast<std::uint32_t>(offsets[p] + k)});
    }
  }
  const SurfaceQueries surface(mesh);
  boneHeatWeights(mesh, bones, &surface, skin, progress);
}

std::vector<int> partDepths(const anim::Creature& creature) {
  std::vector<int> depth(creature.parts.size(), 0);
  for (std::size_t i = 1; i < creature.parts.size(); ++i) {
    depth[i] = depth[static_cast<std::size_t>(creature.parts[i].parent)] + 1;
  }
  return depth;
}

namespace {

/// Joins chains into parts through junctions where one continues another (thick enough,
/// straight), and hands out each chain once.
class ChainJoiner {
 public:
  ChainJoiner(const CurveSkeleton& s, const Tree& tree, const std::vector<std::vector<int>>& all,
              const RigOptions& options)
      : s_(s),
        tree_(tree),
        all_(all),
        options_(options),
        used_(all.size(), false),
        cosLimit_(std::cos(options.continuationDegrees * M_PI / 180.0)) {
    for (std::size_t c = 0; c < all.size(); ++c) {
      chainsAt_[all[c].front()].push_back(static_cast<int>(c));
      chainsAt_[all[c].back()].push_back(static_cast<int>(c));
    }
  }

  /// Takes chain c (false when it was already taken).
  bool take(std::size_t c) {
    if (used_[c]) return false;
    used_[c] = true;
    return true;
  }
  /// Chains ending at a node.
  const std::vector<int>& at(int node) { return chainsAt_[node]; }

  /// Extends `nodes` (which ends at a junction) forward through continuations. The body's are
  /// judged by their thickness outside the junction's ball, where a leg's chain, which starts in
  /// the middle of the body, is as thin as the leg.
  void extend(std::vector<int>& nodes, bool body = false) {
    while (true) {
      const int end = nodes.back();
      if (tree_.degree(end) < 3) return;  // a tip, or a radius jump: no continuation
      const double radius = meanRadius(s_, head(reversed(nodes), body ? end : -1));
      // Directions over whole parts (the part so far; the candidate followed through a close
      // junction), not near the junction, where the skeleton bends toward every branch.
      const double reach = INFINITY;
      const Vec3 arriving = -leaving(s_, reversed(nodes), reach);
      // The straightest chain leaving the junction that is thick enough near it.
      int best = -1;
      double bestCos = cosLimit_;
      for (const int c : chainsAt_[end]) {
        if (used_[static_cast<std::size_t>(c)]) continue;
        const auto chain = from(end, c);
        const double cos = leaving(s_, reachingPath(chain, reach), reach).dot(arriving);
        if (meanRadius(s_, head(chain, body ? end : -1)) >= options_.continuationRadius * radius &&
            cos >= bestCos) {
          best = c;
          bestCos = cos;
        }
      }
      if (best < 0) return;
      used_[static_cast<std::size_t>(best)] = true;
      const auto ahead = from(end, best);
      nodes.insert(nodes.end(), ahead.begin() + 1, ahead.end());
    }
  }

  /// The first 8 nodes of `chain`; outside the ball of `junction` (its first node) unless that is
  /// −1 or the chain never leaves it.
  std::vector<int> head(const std::vector<int>& chain, int junction) const {
    auto first = chain.begin();
    if (junction >= 0) {
      const auto j = static_cast<std::size_t>(junction);
      while (first != chain.end() &&
             (s_.nodes[static_cast<std::size_t>(*first)] - s_.nodes[j]).norm() <= s_.radius[j])
        ++first;
      if (first == chain.end()) first = chain.begin();
    }
    return {first, first + std::min<std::ptrdiff_t>(chain.end() - first, 8)};
  }

  /// Chain c, starting at `node` (one of its ends).
  std::vector<int> from(int node, int c) const {
    const auto& chain = all_[static_cast<std::size_t>(c)];
    return chain.front() == node ? chain : reversed(chain);
  }

 private:
  /// A chain shorter than `reach` that ends at a junction, followed on into the straightest
  /// chain there: a short piece between two close junctions is judged by where it leads.
  std::vector<int> reachingPath(const std::vector<int>& chain, double reach) {
    if (length(s_, chain) >= 4.0 * s_.radius[static_cast<std::size_t>(chain.front())] ||
        tree_.degree(chain.back()) < 3) {
      return chain;
    }
    const Vec3 direction = leaving(s_, chain, reach);
    std::vector<int> best = chain;
    double bestCos = -2.0;
    for (const int c : chainsAt_[chain.back()]) {
      const auto ahead = from(chain.back(), c);
      if (ahead.size() < 2 || ahead[1] == chain[chain.size() - 2]) continue;  // the chain itself
      const double cos = leaving(s_, ahead, reach).dot(direction);
      if (cos > bestCos) {
        bestCos = cos;
        best = chain;
        best.insert(best.end(), ahead.begin() + 1, ahead.end());
      }
    }
    return best;
  }

  const CurveSkeleton& s_;
  const Tree& tree_;
  const std::vector<std::vector<int>>& all_;
  const RigOptions& options_;
  std::vector<bool> used_;
  std::map<int, std::vector<int>> chainsAt_;  // node → chains ending there
  const double cosLimit_;
};

/// A part as skeleton nodes, before it has joints.
struct Draft {
  std::vector<int> nodes;
  int parent = -1;
};

/// The parts as node paths: the root from the most voluminous chain, extended both ways, its
/// joint at the free end; then breadth-first over junctions, each chain leaving one a detail.
std::vector<Draft> draftParts(const CurveSkeleton& s, const Tree& tree,
                              const std::vector<std::vector<int>>& all, const std::set<int>& jumps,
                              const RigOptions& options) {
  ChainJoiner joiner(s, tree, all, options);
  std::vector<Draft> drafts;
  std::size_t root = 0;
  for (std::size_t c = 1; c < all.size(); ++c) root = volume(s, all[c]) > volume(s, all[root]) ? c : root;
  joiner.take(root);
  std::vector<int> nodes = all[root];
  joiner.extend(nodes, true);
  nodes = reversed(nodes);
  joiner.extend(nodes, true);
  // The root joint at the free end (a tip rather than a junction), else the thicker, else the lower.
  const auto score = [&](int n) {
    return std::tuple(tree.degree(n) == 1 ? 1 : 0, s.radius[static_cast<std::size_t>(n)],
                      -s.nodes[static_cast<std::size_t>(n)].y());
  };
  if (score(nodes.back()) > score(nodes.front())) nodes = reversed(nodes);
  // A root that runs on from the thick body into a thin limb (the palm's chain into the thumb:
  // the most voluminous chain, since the palm is in it) is the body; the limb is its detail. A
  // thin side that branches is more body (an octopus's hub under its head), not a limb.
  const std::size_t cut = rig_graph::abruptThinning(s, nodes, options.radiusJump);
  std::vector<int> thick, thin;
  if (cut < nodes.size()) {
    thick.assign(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(cut) + 1);
    thin.assign(nodes.begin() + static_cast<std::ptrdiff_t>(cut), nodes.end());
    if (meanRadius(s, thick) < meanRadius(s, thin)) std::swap(thick, thin);
  }
  const bool limb = !thin.empty() && std::all_of(thin.begin(), thin.end(), [&](int n) {
    return n == nodes[cut] || (tree.degree(n) < 3 && jumps.count(n) == 0);
  });
  if (limb) {
    if (thin.front() != nodes[cut]) thin = reversed(thin);    // the limb from the cut…
    if (thick.back() != nodes[cut]) thick = reversed(thick);  // … the body's root joint at its far end
    drafts.push_back({thick, -1});
    drafts.push_back({thin, 0});
  } else {
    drafts.push_back({nodes, -1});
  }
  const auto branching = [&](int node) { return tree.degree(node) >= 3 || jumps.count(node) > 0; };
  for (std::size_t p = 0; p < drafts.size(); ++p) {  // breadth-first over junctions
    const std::vector<int> along = drafts[p].nodes;
    for (const int junction : along) {
      if (!branching(junction)) continue;
      for (const int c : joiner.at(junction)) {
        if (!joiner.take(static_cast<std::size_t>(c))) continue;
        auto child = joiner.from(junction, c);
        joiner.extend(child);
        drafts.push_back({child, static_cast<int>(p)});
      }
    }
  }
  return drafts;
}

/// Parts with joints, frames and attachments, named body, limb_k, limb_k_m…; `nodePart` gets
/// each skeleton node's part.
void addParts(const CurveSkeleton& s, const std::vector<Draft>& drafts, const RigOptions& options,
              anim::Creature& creature, std::vector<int>& nodePart) {
  std::vector<int> childCount(drafts.size(), 0);
  std::vector<std::string> names(drafts.size());
  nodePart.assign(s.nodes.size(), -1);
  for (std::size_t p = 0; p < drafts.size(); ++p) {
    const Draft& d = drafts[p];
    if (d.parent < 0) {
      names[p] = "body";
    } else {
      const int k = childCount[static_cast<std::size_t>(d.parent)]++;
      names[p] =
          d.parent == 0 ? message("limb_", k) : message(names[static_cast<std::size_t>(d.parent)], "_", k);
    }
    for (const int n : d.nodes) {
      if (nodePart[static_cast<std::size_t>(n)] < 0)
        nodePart[static_cast<std::size_t>(n)] = static_cast<int>(p);
    }
    const std::vector<Vec3> line = smoothed(s, d.nodes);
    std::vector<double> at{0.0};
    for (std::size_t k = 1; k < line.size(); ++k) at.push_back(at.back() + (line[k] - line[k - 1]).norm());
    const double total = at.back();
    // A detail starts where it leaves its parent's surface, not at the parent's axis.
    double from = 0.0;
    if (d.parent >= 0) from = std::min(s.radius[static_cast<std::size_t>(d.nodes.front())], 0.5 * total);
    const double span = total - from;
    const double radius = meanRadius(s, d.nodes);
    const int bones =
        std::clamp(static_cast<int>(std::lround(span / std::max(options.jointSpacing * radius, 1e-12))),
                   options.minBones, options.maxBones);
    const std::vector<Vec3> joints = pointsAlong(line, from, bones);
    anim::Part part;
    part.name = names[p];
    part.parent = d.parent;
    part.restFrame = anim::frameAlong(joints.front(), joints.back());
    for (const auto& j : joints) part.restJoints.push_back(part.restFrame.inverse() * j);
    part.restJoints.front() = Vec3::Zero();
    if (d.parent >= 0) {
      const int nearest = nearestJoint(creature.parts[static_cast<std::size_t>(d.parent)], joints.front());
      part.attachment.parentJoint = nearest;
      part.attachment.offset = creature.restJointFrame(d.parent, nearest).inverse() * part.restFrame;
    }
    creature.parts.push_back(std::move(part));
  }
}

/// Every vertex labelled by its skeleton node's part (pruned nodes count for what absorbed them;
/// a vertex whose node belongs to no part takes the part of its heaviest joint).
void labelVertices(const TriangleMesh& mesh, const CurveSkeleton& s, const Tree& tree,
                   const std::vector<int>& nodePart, anim::Creature& creature) {
  anim::SkinBinding& skin = creature.skin;
  std::vector<int> jointPart;
  for (std::size_t p = 0; p < creature.parts.size(); ++p)
    jointPart.insert(jointPart.end(), creature.parts[p].jointCount(), static_cast<int>(p));
  skin.vertexPart.clear();
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    int node = s.vertexNode[v];
    for (int hops = 0; hops < 64 && node >= 0 && tree.owner[static_cast<std::size_t>(node)] != node; ++hops)
      node = tree.owner[static_cast<std::size_t>(node)];
    const int part = node >= 0 ? nodePart[static_cast<std::size_t>(node)] : -1;
    skin.vertexPart.push_back(part >= 0 ? part : jointPart[skin.joints[v][0]]);
  }
}

/// The creature without part `p` (not the root): its joints' weights go to the parent joint it
/// hangs on, its details hang there too.
anim::Creature withoutPart(const anim::Creature& c, int p) {
  const auto offsets = c.jointOffsets();
  const anim::Part& gone = c.parts[static_cast<std::size_t>(p)];
  const int parent = gone.parent, at = gone.attachment.parentJoint;
  const auto first = static_cast<std::uint32_t>(offsets[static_cast<std::size_t>(p)]);
  const auto count = static_cast<std::uint32_t>(gone.jointCount());
  const std::uint32_t heir = static_cast<std::uint32_t>(offsets[static_cast<std::size_t>(parent)] + at);
  anim::Creature out = c;
  out.parts.erase(out.parts.begin() + p);
  const auto index = [p](int i) { return i > p ? i - 1 : i; };
  for (std::size_t i = 0; i < out.parts.size(); ++i) {
    anim::Part& part = out.parts[i];
    if (part.parent == p) {
      part.parent = parent;
      part.attachment.parentJoint = at;
      part.attachment.offset = c.restJointFrame(parent, at).inverse() * part.restFrame;
    }
    if (part.parent >= 0) part.parent = index(part.parent);
  }
  for (auto& joints : out.skin.joints) {
    for (auto& j : joints) {
      if (j >= first && j < first + count)
        j = heir;
      else if (j >= first + count)
        j -= count;
    }
  }
  for (auto& v : out.skin.vertexPart) v = index(v);
  for (auto& g : out.groups) {
    std::erase(g.parts, p);
    for (auto& i : g.parts) i = index(i);
  }
  return out;
}

}  // namespace

anim::Creature rigMesh(const TriangleMesh& mesh, const std::string& name, const RigOptions& options,
                       RigReport* report, const Progress& progress) {
  const CurveSkeleton s = curveSkeleton(
      mesh, [&](double f, const char* stage) { return !progress || progress(0.6 * f, stage); },
      options.maxSkeletonFaces);
  Tree tree = spanningTree(s, report);
  prune(s, tree, options, report);
  contractShortInnerChains(s, tree, options.contractRatio, report);
  std::vector<std::vector<int>> all = chains(tree);
  if (all.empty()) throw Error("the skeleton has no branch to make a part of");
  // A chain whose thickness jumps (a thin tentacle straight out of a thick body) is two parts.
  std::set<int> jumps;
  all = splitAtRadiusJumps(s, all, options.radiusJump, jumps, report);
  const std::vector<Draft> drafts = draftParts(s, tree, all, jumps, options);
  reportProgress(progress, 0.6, 0.65, 0.0, "parts");

  anim::Creature creature;
  creature.name = name;
  std::vector<int> nodePart;
  addParts(s, drafts, options, creature, nodePart);
  const auto depths = partDepths(creature);
  note(report, message(creature.parts.size(), " parts, ", *std::max_element(depths.begin(), depths.end()) + 1,
                       " levels"));
  reportProgress(progress, 0.6, 0.65, 1.0, "parts");
  skinByBoneHeat(mesh, creature,
                 [&](double f, const char* stage) { return !progress || progress(0.65 + 0.35 * f, stage); });
  labelVertices(mesh, s, tree, nodePart, creature);
  // A part no vertex belongs to (a short chain inside a junction) moves nothing of its own: it goes
  // into its parent, so no part is ever empty.
  for (bool merged = true; merged;) {
    merged = false;
    std::vector<int> vertices(creature.parts.size(), 0);
    for (const int p : creature.skin.vertexPart) ++vertices[static_cast<std::size_t>(p)];
    for (std::size_t p = creature.parts.size(); p-- > 1;) {
      if (vertices[p] > 0) continue;
      note(report, message("merged ", creature.parts[p].name, " (no vertex of its own) into its parent"));
      creature = withoutPart(creature, static_cast<int>(p));
      merged = true;
      break;
    }
  }
  creature.validate();
  reportProgress(progress, 0.0, 1.0, 1.0, "done");
  return creature;
}

}  // namespace polyp::model
