#pragma once
// The rig's skeleton graph, between the curve skeleton and the parts (rig_graph.cpp).

#include <set>
#include <string>
#include <vector>

#include "polyp/model/rig/rig.h"
#include "polyp/model/rig/skeleton.h"

namespace polyp::model::rig_graph {

using anim::Vec3;

/// Adds a line to the report (when there is one).
void note(RigReport* report, std::string line);

/// The skeleton as a tree: adjacency lists, with loops cut where they are thinnest.
struct Tree {
  std::vector<std::set<int>> next;
  std::vector<int> owner;  ///< node → the node it was merged into by pruning (itself when kept)
  int degree(int n) const { return static_cast<int>(next[static_cast<std::size_t>(n)].size()); }
  bool alive(int n) const { return owner[static_cast<std::size_t>(n)] == n; }
};

/// The skeleton as a tree: each loop cut at its thinnest edge (reported), the largest piece kept.
Tree spanningTree(const CurveSkeleton& s, RigReport* report);

/// Linear chains between branch nodes (degree ≠ 2), as node lists.
std::vector<std::vector<int>> chains(const Tree& tree);

/// Arc length of a chain of nodes.
double length(const CurveSkeleton& s, const std::vector<int>& chain);

/// Mean radius of a chain's nodes.
double meanRadius(const CurveSkeleton& s, const std::vector<int>& chain);

/// The volume of material along a chain (its tube of the nodes' radii).
double volume(const CurveSkeleton& s, const std::vector<int>& chain);

/// Removes tip branches that protrude less than (pruneRatio − 1) × their junction's radius out
/// of it (for a thin branch: shorter than pruneRatio × that radius), until none is left.
void prune(const CurveSkeleton& s, Tree& tree, const RigOptions& options, RigReport* report);

/// Contracts inner chains (junction to junction) shorter than `ratio` × their junctions' radius
/// into one junction: the skeleton of a head with ears, tusks and a trunk has a cluster of close
/// junctions that are one branching place.
void contractShortInnerChains(const CurveSkeleton& s, Tree& tree, double ratio, RigReport* report);

/// Splits a skeleton that is one chain and whose thickness changes by `ratio` or more along it
/// (a single thin tentacle straight out of a thick body) where its radius crosses the geometric mean of the
/// thickest and thinnest (ends excluded: they shrink); the nodes where chains were cut go to `cuts`.
std::vector<std::vector<int>> splitAtRadiusJumps(const CurveSkeleton& s,
                                                 const std::vector<std::vector<int>>& chains, double ratio,
                                                 std::set<int>& cuts, RigReport* report);

/// Direction of a chain leaving its first node, toward its point `distance` along it (or its
/// end): measured away from the junction, whose skeleton bends toward every branch.
Vec3 leaving(const CurveSkeleton& s, const std::vector<int>& chain, double distance);

/// Where a chain goes abruptly from thick to thin (the root's chain running from the palm on into
/// the thumb): the index in `chain` of the node where, walking from its thickest node, the radius
/// falls to the geometric mean of the thick and the thin side, when the thin side is `ratio` ×
/// thinner or more, the change happens within twice the thick radius, and the thin side is longer
/// than it is thick (a limb, not a bump). chain.size() when there is no such place.
std::size_t abruptThinning(const CurveSkeleton& s, const std::vector<int>& chain, double ratio);

/// The chain the other way round.
std::vector<int> reversed(std::vector<int> c);

}  // namespace polyp::model::rig_graph
