// The rig's skeleton graph (rig.cpp builds the parts from it): the curve skeleton as a tree with
// its loops cut, tip spurs pruned, close junctions merged, chains between junctions, and the
// measures of a chain that both steps use.

#include "rig/rig_graph.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>

#include "polyp/anim/message.h"

namespace polyp::model::rig_graph {

using anim::message;

namespace {

std::string point(const Vec3& p) {
  return message("(", std::round(p.x() * 1000) / 1000, ", ", std::round(p.y() * 1000) / 1000, ", ",
                 std::round(p.z() * 1000) / 1000, ")");
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i)
    i = parent[static_cast<std::size_t>(i)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}

/// How far a tip chain's material reaches past its junction's ball: max over its nodes of
/// (distance to the junction + radius) − the junction's radius. A spurious branch (MCF's path to
/// a bump of the surface) stays nearly inside the ball; a stubby but thick part (the lower half
/// of a body under a junction) reaches far out of it, even when its skeleton is short.
double protrusion(const CurveSkeleton& s, const std::vector<int>& chain, int junction) {
  const auto j = static_cast<std::size_t>(junction);
  double reach = 0.0;
  for (const int n : chain) {
    const auto i = static_cast<std::size_t>(n);
    reach = std::max(reach, (s.nodes[i] - s.nodes[j]).norm() + s.radius[i]);
  }
  return reach - s.radius[j];
}

/// A tip chain's mean radius outside its junction's ball (its tip's radius when it never leaves
/// it): how thick the limb is, not the body it starts in.
double radiusOutside(const CurveSkeleton& s, const std::vector<int>& chain, int junction) {
  const auto j = static_cast<std::size_t>(junction);
  double sum = 0.0;
  int count = 0;
  for (const int n : chain) {
    const auto i = static_cast<std::size_t>(n);
    if ((s.nodes[i] - s.nodes[j]).norm() <= s.radius[j]) continue;
    sum += s.radius[i];
    ++count;
  }
  if (count > 0) return sum / count;
  return s.radius[static_cast<std::size_t>(chain.front() == junction ? chain.back() : chain.front())];
}

}  // namespace

void note(RigReport* report, std::string line) {
  if (report) report->notes.push_back(std::move(line));
}

Tree spanningTree(const CurveSkeleton& s, RigReport* report) {
  const int n = static_cast<int>(s.nodes.size());
  std::vector<std::pair<int, int>> edges;
  for (auto [a, b] : s.edges) {
    if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  // Kruskal, thickest first: the edge that would close a loop is the loop's thinnest.
  auto thickness = [&s](const std::pair<int, int>& e) {
    return std::min(s.radius[static_cast<std::size_t>(e.first)],
                    s.radius[static_cast<std::size_t>(e.second)]);
  };
  std::stable_sort(edges.begin(), edges.end(),
                   [&](const auto& x, const auto& y) { return thickness(x) > thickness(y); });
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  Tree tree{std::vector<std::set<int>>(static_cast<std::size_t>(n)),
            std::vector<int>(static_cast<std::size_t>(n))};
  std::iota(tree.owner.begin(), tree.owner.end(), 0);
  for (const auto& e : edges) {
    const int ra = findRoot(parent, e.first), rb = findRoot(parent, e.second);
    if (ra == rb) {
      const Vec3 at =
          0.5 * (s.nodes[static_cast<std::size_t>(e.first)] + s.nodes[static_cast<std::size_t>(e.second)]);
      note(report, message("cut a skeleton loop at ", point(at), ", where it is thinnest (radius ",
                           std::round(thickness(e) * 1e4) / 1e4, ")"));
      if (report) ++report->loopsCut;
      continue;
    }
    parent[static_cast<std::size_t>(ra)] = rb;
    tree.next[static_cast<std::size_t>(e.first)].insert(e.second);
    tree.next[static_cast<std::size_t>(e.second)].insert(e.first);
  }
  // Keep the largest piece (the skeleton of one closed surface is connected; be safe).
  std::map<int, int> size;
  for (int i = 0; i < n; ++i) ++size[findRoot(parent, i)];
  const int keep =
      std::max_element(size.begin(), size.end(), [](auto& x, auto& y) { return x.second < y.second; })->first;
  for (int i = 0; i < n; ++i) {
    if (findRoot(parent, i) != keep) {
      tree.next[static_cast<std::size_t>(i)].clear();
      tree.owner[static_cast<std::size_t>(i)] = -1;
    }
  }
  return tree;
}

/// Linear chains between branch nodes (degree ≠ 2), as node lists.
std::vector<std::vector<int>> chains(const Tree& tree) {
  std::vector<std::vector<int>> out;
  std::set<std::pair<int, int>> used;
  const int n = static_cast<int>(tree.next.size());
  auto walk = [&](int from, int to) {
    std::vector<int> chain{from};
    int previous = from, current = to;
    used.insert({from, to});
    while (true) {
      chain.push_back(current);
      if (tree.degree(current) != 2) break;
      const int ahead = *tree.next[static_cast<std::size_t>(current)].begin() == previous
                            ? *tree.next[static_cast<std::size_t>(current)].rbegin()
                            : *tree.next[static_cast<std::size_t>(current)].begin();
      used.insert({current, ahead});
      previous = current;
      current = ahead;
    }
    used.insert({current, previous});
    out.push_back(std::move(chain));
  };
  for (int i = 0; i < n; ++i) {
    if (!tree.alive(i) || tree.degree(i) == 2 || tree.degree(i) == 0) continue;
    for (const int j : tree.next[static_cast<std::size_t>(i)]) {
      if (!used.count({i, j})) walk(i, j);
    }
  }
  return out;
}

double length(const CurveSkeleton& s, const std::vector<int>& chain) {
  double l = 0.0;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    l += (s.nodes[static_cast<std::size_t>(chain[k])] - s.nodes[static_cast<std::size_t>(chain[k - 1])])
             .norm();
  }
  return l;
}

double meanRadius(const CurveSkeleton& s, const std::vector<int>& chain) {
  double r = 0.0;
  for (const int n : chain) r += s.radius[static_cast<std::size_t>(n)];
  return r / static_cast<double>(chain.size());
}

double volume(const CurveSkeleton& s, const std::vector<int>& chain) {
  double v = 0.0;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const double r = 0.5 * (s.radius[static_cast<std::size_t>(chain[k])] +
                            s.radius[static_cast<std::size_t>(chain[k - 1])]);
    v += M_PI * r * r *
         (s.nodes[static_cast<std::size_t>(chain[k])] - s.nodes[static_cast<std::size_t>(chain[k - 1])])
             .norm();
  }
  return v;
}

/// Removes tip branches that protrude less than (pruneRatio − 1) × their junction's radius out
/// of it (for a thin branch: shorter than pruneRatio × that radius) and less than their own
/// radius there, until none is left.
void prune(const CurveSkeleton& s, Tree& tree, const RigOptions& options, RigReport* report) {
  int pruned = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& chain : chains(tree)) {
      const int a = chain.front(), b = chain.back();
      const bool tipA = tree.degree(a) == 1, tipB = tree.degree(b) == 1;
      if (tipA == tipB) continue;  // an inner chain, or the whole tree
      const int junction = tipA ? b : a;
      // A limb reaches out of its junction's ball by a share of the ball's radius (a leg of a
      // slim body), or by more than its own half-thickness (a short leg of a fat one).
      const double out = protrusion(s, chain, junction);
      if (out >= (options.pruneRatio - 1.0) * s.radius[static_cast<std::size_t>(junction)] ||
          out >= radiusOutside(s, chain, junction))
        continue;
      for (const int node : chain) {
        if (node == junction) continue;
        for (const int m : tree.next[static_cast<std::size_t>(node)])
          tree.next[static_cast<std::size_t>(m)].erase(node);
        tree.next[static_cast<std::size_t>(node)].clear();
        tree.owner[static_cast<std::size_t>(node)] = junction;
      }
      ++pruned;
      changed = true;
      break;  // the chains changed: list them again
    }
  }
  if (pruned > 0) note(report, message("pruned ", pruned, " spurious skeleton branches"));
  if (report) report->branchesPruned = pruned;
}

/// Contracts inner chains (junction to junction) shorter than `ratio` × their junctions' radius
/// into one junction: the skeleton of a head with ears, tusks and a trunk has a cluster of close
/// junctions that are one branching place.
void contractShortInnerChains(const CurveSkeleton& s, Tree& tree, double ratio, RigReport* report) {
  int contracted = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& chain : chains(tree)) {
      const int a = chain.front(), b = chain.back();
      if (a == b || tree.degree(a) < 3 || tree.degree(b) < 3) continue;
      double r = 0.0;  // the thickest point between them: junctions inside one thick place merge
      for (const int n : chain) r = std::max(r, s.radius[static_cast<std::size_t>(n)]);
      if (length(s, chain) >= ratio * r) continue;
      for (std::size_t k = 1; k < chain.size(); ++k) {
        const int node = chain[k];
        for (const int m : tree.next[static_cast<std::size_t>(node)]) {
          tree.next[static_cast<std::size_t>(m)].erase(node);
          if (m != a && std::find(chain.begin(), chain.end(), m) == chain.end()) {
            tree.next[static_cast<std::size_t>(m)].insert(a);
            tree.next[static_cast<std::size_t>(a)].insert(m);
          }
        }
        tree.next[static_cast<std::size_t>(node)].clear();
        tree.owner[static_cast<std::size_t>(node)] = a;
      }
      ++contracted;
      changed = true;
      break;
    }
  }
  if (contracted > 0) note(report, message("merged ", contracted, " close junctions"));
}

/// Splits a skeleton that is one chain and whose thickness changes by `ratio` or more along it
/// (a single thin tentacle straight out of a thick body) where its radius crosses the geometric mean of the
/// thickest and thinnest (ends excluded: they shrink); the nodes where chains were cut go to `cuts`.
std::vector<std::vector<int>> splitAtRadiusJumps(const CurveSkeleton& s,
                                                 const std::vector<std::vector<int>>& chains, double ratio,
                                                 std::set<int>& cuts, RigReport* report) {
  std::vector<std::vector<int>> out;
  auto r = [&s](int n) { return s.radius[static_cast<std::size_t>(n)]; };
  for (const auto& chain : chains) {
    // Only a skeleton without junctions: elsewhere junctions separate the parts, and tapering
    // limbs must stay whole.
    if (chain.size() < 8 || chains.size() > 1) {
      out.push_back(chain);
      continue;
    }
    double lo = INFINITY, hi = 0.0;
    for (std::size_t k = 2; k + 2 < chain.size(); ++k) {
      lo = std::min(lo, r(chain[k]));
      hi = std::max(hi, r(chain[k]));
    }
    if (!(hi >= ratio * lo)) {
      out.push_back(chain);
      continue;
    }
    const double middle = std::log(std::sqrt(hi * lo));
    std::size_t cut = 2;
    for (std::size_t k = 2; k + 2 < chain.size(); ++k) {
      if (std::abs(std::log(r(chain[k])) - middle) < std::abs(std::log(r(chain[cut])) - middle)) cut = k;
    }
    out.emplace_back(chain.begin(), chain.begin() + static_cast<std::ptrdiff_t>(cut) + 1);
    out.emplace_back(chain.begin() + static_cast<std::ptrdiff_t>(cut), chain.end());
    cuts.insert(chain[cut]);
  }
  if (!cuts.empty()) note(report, message("split ", cuts.size(), " chains where their thickness changes"));
  return out;
}

/// Direction of a chain leaving its first node, toward its point `distance` along it (or its
/// end): measured away from the junction, whose skeleton bends toward every branch.
Vec3 leaving(const CurveSkeleton& s, const std::vector<int>& chain, double distance) {
  const Vec3& start = s.nodes[static_cast<std::size_t>(chain.front())];
  double walked = 0.0;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    walked += (s.nodes[static_cast<std::size_t>(chain[k])] - s.nodes[static_cast<std::size_t>(chain[k - 1])])
                  .norm();
    if (walked >= distance) return (s.nodes[static_cast<std::size_t>(chain[k])] - start).normalized();
  }
  return (s.nodes[static_cast<std::size_t>(chain.back())] - start).normalized();
}

std::size_t abruptThinning(const CurveSkeleton& s, const std::vector<int>& chain, double ratio) {
  const std::size_t n = chain.size();
  if (n < 8) return n;
  const auto r = [&](std::size_t k) { return s.radius[static_cast<std::size_t>(chain[k])]; };
  const auto at = [&](std::size_t k) { return s.nodes[static_cast<std::size_t>(chain[k])]; };
  std::size_t top = 2;  // the ends shrink: not counted
  for (std::size_t k = 2; k + 2 < n; ++k) top = r(k) > r(top) ? k : top;
  const double hi = r(top);
  for (const int step : {1, -1}) {
    // Walk from the thickest node toward one end: where it starts to thin, where it is thin.
    double walked = 0.0, thinning = -1.0;
    std::size_t cut = n;
    for (std::size_t k = top; k >= 2 && k + 2 < n; k += static_cast<std::size_t>(step)) {
      if (k != top) walked += (at(k) - at(k - static_cast<std::size_t>(step))).norm();
      if (thinning < 0.0 && r(k) < 0.75 * hi) thinning = walked;
      if (cut == n && r(k) <= hi / std::sqrt(ratio)) cut = k;
      if (r(k) > hi / ratio) continue;
      if (walked - thinning > 2.0 * hi) break;  // a gradual taper
      // The thin side, from here to the end: a limb, longer than its diameter.
      double length = 0.0, radius = 0.0;
      std::size_t count = 0;
      for (std::size_t m = k; m < n; m += static_cast<std::size_t>(step)) {
        if (m != k) length += (at(m) - at(m - static_cast<std::size_t>(step))).norm();
        radius += r(m);
        ++count;
        if (m == 0) break;
      }
      if (length > 2.0 * radius / static_cast<double>(count)) return cut;
      break;
    }
  }
  return n;
}

std::vector<int> reversed(std::vector<int> c) {
  std::reverse(c.begin(), c.end());
  return c;
}

}  // namespace polyp::model::rig_graph
