#pragma once
/// Synchronizing a detail to its parent (report §3.3.3, generalized chunk-wise as its §5 asks):
/// the detail's cycle is time-warped, piece by piece, so that each of its turns lands on a turn
/// of its parent. The path is unchanged; only its timing is, monotonically.

#include <vector>

#include "polyp/anim/scene.h"

namespace polyp::anim {

struct SyncedCycle {
  Trajectory trajectory;     ///< the warped cycle (closed), sampled every kStep
  double startTime = 0.0;    ///< scene time of its first point (a turn, on a parent turn)
  int parentCycles = 1;      ///< parent cycles it spans (lcm of the turn counts / the parent's)
  std::vector<double> warp;  ///< per sample, the drawn cycle's time it shows (increasing)
};

/// Turn times of a motion's played cycle, in [0, period) of its cycle time, ascending.
std::vector<double> cycleTurnTimes(const Trajectory& trajectory);

/// The child's cycle warped onto the parent's turns. With m child turns and q parent turns per
/// cycle, the warped cycle spans lcm(m, q) turns — lcm/m child cycles over lcm/q parent cycles —
/// so every child turn meets a parent turn, cycle after cycle, instead of drifting. The first
/// child turn goes to the parent turn nearest to it in time. Throws Error when either motion has
/// no turn, or when the turn counts would need a cycle of more than 64 turns.
SyncedCycle syncToParent(const Motion& child, const Motion& parent);

/// The number of whole repetitions of a cycle of `period` s that fits a scene loop best: the
/// one whose period changes least (report §3.4, "a scene-wide loop length").
int repetitionsInLoop(double period, double loop);

/// A scene loop for the cycles the scene has (drawn ones, and imported clips): the fewest whole
/// repeats (up to four) of the longest cycle that retime every other cycle by 5% or less when
/// fitted into it, else the one of those that retimes least; 0 when nothing moves.
double fittingLoopLength(const Scene& scene);

/// Throws Error, with the reason, when part `part` is synchronized to its parent but cannot be (no
/// parent with a drawn motion, or a motion without turns on either side); nothing when it is not
/// synchronized or can be.
void checkSync(const Creature& creature, int part);

/// Seconds the scene plays before it repeats, as far as it knows: its loop when it has one, else
/// its longest played cycle (0 when nothing moves). What an export or a render covers.
double sceneLength(const Scene& scene);

/// Re-derives what is derived from the scene: synchronized cycles (parents first), the rate that
/// fits each cycle to the scene loop — drawn and synced cycles, imported clips — so that
/// pose(t) = pose(t + loop) for the whole scene (a parent repeats a multiple of the cycles its
/// synced details span), then the bakes of stateful secondary-motion models. Call after any edit. A part
/// whose sync cannot be made (its parent no longer turns) plays as drawn until it can.
void refreshDerived(Scene& scene);

}  // namespace polyp::anim
