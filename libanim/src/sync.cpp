#include "polyp/anim/sync.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "polyp/anim/cycles.h"
#include "polyp/anim/message.h"
#include "polyp/anim/motion/drawn.h"
#include "polyp/anim/secondary_model.h"

namespace polyp::anim {

std::vector<double> cycleTurnTimes(const Trajectory& trajectory) {
  // Three laps of the cycle, so turns at its seam are seen whole; keep those of the middle lap.
  const auto n = static_cast<double>(trajectory.points.size());
  std::vector<Vec3> laps;
  for (int lap = 0; lap < 3; ++lap)
    laps.insert(laps.end(), trajectory.points.begin(), trajectory.points.end());
  std::vector<double> times;
  for (const double at : refinedTurns(laps)) {
    if (at >= n && at < 2.0 * n) times.push_back((at - n) * Trajectory::kStep);
  }
  return times;
}

SyncedCycle syncToParent(const Motion& child, const Motion& parent) {
  const Trajectory& drawn = child.trajectory;
  const Trajectory& lead = parent.played();
  const std::vector<double> own = cycleTurnTimes(drawn), theirs = cycleTurnTimes(lead);
  if (own.empty()) throw Error("cannot synchronize: this part's motion never turns back");
  if (theirs.empty()) throw Error("cannot synchronize: the parent's motion never turns back");
  const auto m = static_cast<long>(own.size()), q = static_cast<long>(theirs.size());
  const long turns = std::lcm(m, q);
  if (turns > 64) {
    throw Error(message("cannot synchronize: ", m, " turns against the parent's ", q,
                        " would need a cycle of ", turns, " turns"));
  }
  const double childPeriod = drawn.period(), parentPeriod = lead.period();
  // Scene time of the parent's k-th turn (k counts on across its cycles), and the child's
  // cycle time of its own i-th turn (i counts on across its cycles).
  const double parentStart = parent.synced ? parent.syncedStart : parent.startTime;
  auto parentTurn = [&](long k) {
    const long lap = k >= 0 ? k / q : -((-k + q - 1) / q);
    return parentStart + theirs[static_cast<std::size_t>(k - lap * q)] +
           static_cast<double>(lap) * parentPeriod;
  };
  auto childTurn = [&](long i) {
    return own[static_cast<std::size_t>(i % m)] + static_cast<double>(i / m) * childPeriod;
  };

  // The parent turn nearest to the child's first turn (as it plays now) takes it.
  const double firstTurn = child.startTime + own[0];
  long k0 = static_cast<long>(std::floor((firstTurn - parentStart) / parentPeriod)) * q;
  while (parentTurn(k0) > firstTurn) k0 -= q;
  while (parentTurn(k0 + 1) <= firstTurn) ++k0;
  if (std::abs(parentTurn(k0 + 1) - firstTurn) < std::abs(parentTurn(k0) - firstTurn)) ++k0;

  SyncedCycle out;
  out.parentCycles = static_cast<int>(turns / q);
  out.startTime = parentTurn(k0);
  const double span = parentTurn(k0 + turns) - out.startTime;  // (turns / q) parent cycles
  const auto samples = static_cast<std::size_t>(std::lround(span / Trajectory::kStep));
  out.trajectory.closed = true;
  out.trajectory.points.reserve(samples);
  long piece = 0;
  for (std::size_t s = 0; s < samples; ++s) {
    const double t = out.startTime + static_cast<double>(s) * Trajectory::kStep;
    while (piece + 1 < turns && parentTurn(k0 + piece + 1) <= t) ++piece;
    // Piecewise linear, increasing: the child's piece i plays over the parent's piece i.
    const double a = parentTurn(k0 + piece), b = parentTurn(k0 + piece + 1);
    const double f = (t - a) / (b - a);
    const double childTime = childTurn(piece) + f * (childTurn(piece + 1) - childTurn(piece));
    out.trajectory.points.push_back(drawn.sample(childTime));
    out.warp.push_back(childTime);
  }
  return out;
}

int repetitionsInLoop(double period, double loop) {
  // The smallest change of duration: compare the two whole counts around loop / period.
  const int below = std::max(1, static_cast<int>(std::floor(loop / period)));
  const int above = below + 1;
  return std::abs(loop / below - period) <= std::abs(loop / above - period) ? below : above;
}

namespace {

/// The rate that plays a cycle of `period` s a whole number of times, a multiple of `unit`,
/// within the loop (1 when there is no loop).
double loopRate(double period, long unit, double loop) {
  if (!(loop > 0.0) || !(period > 0.0)) return 1.0;
  const double whole = static_cast<double>(unit) * period;
  return static_cast<double>(repetitionsInLoop(whole, loop)) * whole / loop;
}

/// Syncs, then loop rates, for one creature. A synced cycle spans several of its parent's cycles
/// (lcm of their turn counts), so the parent must repeat a multiple of that within the loop: the
/// units are gathered from the details up, then the rates given from the root down.
void refreshCreature(Creature& creature, double loop) {
  const std::size_t n = creature.parts.size();
  std::vector<long> unit(n, 1);          // own (played) cycles the loop must hold a multiple of
  std::vector<int> spans(n, 0);          // parent cycles one synced cycle spans; 0: not synced
  std::vector<double> rawStart(n, 0);    // when each played cycle starts at rate 1
  for (std::size_t i = 0; i < n; ++i) {  // parents first: a parent is synced before its details
    Part& part = creature.parts[i];
    MotionLayer* base = part.layers.base();
    const Motion* m = base ? base->stroke() : nullptr;
    if (!m) continue;
    base->setSyncedCycle(nullptr, 0.0);
    rawStart[i] = m->startTime;
    const Motion* parent =
        part.parent >= 0 ? ownMotion(creature.parts[static_cast<std::size_t>(part.parent)]) : nullptr;
    if (!m->syncToParent || !parent) continue;
    try {
      // Warp on the parent's own clock (rate 1); the loop rates come after.
      Motion lead = *parent;
      lead.loopRate = 1.0;
      lead.syncedStart = rawStart[static_cast<std::size_t>(part.parent)];
      SyncedCycle synced = syncToParent(*m, lead);
      base->setSyncedCycle(std::make_shared<const Trajectory>(std::move(synced.trajectory)),
                           synced.startTime);
      rawStart[i] = synced.startTime;
      spans[i] = synced.parentCycles;
    } catch (const Error&) {
      // The parent's motion changed so that no sync exists (no turns): play as drawn; the
      // choice is kept and applies again once it can.
    }
  }
  for (std::size_t i = n; i-- > 0;) {  // details first: a synced cycle's span joins its parent's unit
    if (spans[i] == 0) continue;
    const auto p = static_cast<std::size_t>(creature.parts[i].parent);
    unit[p] = std::min<long>(std::lcm(unit[p], spans[i] * unit[i]), 1L << 20);
  }
  for (std::size_t i = 0; i < n; ++i) {
    Part& part = creature.parts[i];
    MotionLayer* base = part.layers.base();
    const Motion* m = base ? base->stroke() : nullptr;
    for (std::size_t k = 0; k < part.layers.size(); ++k) {
      MotionLayer& layer = part.layers.layer(k);
      if (&layer != base || !m) layer.setRate(loopRate(layer.madePeriod(), 1, loop));
    }
    if (!m) continue;
    if (spans[i] == 0) {
      base->setRate(loopRate(m->trajectory.period(), unit[i], loop));
      continue;
    }
    // A synced cycle shares its parent's rate, scaled about the parent's start so the turns
    // still meet in scene time.
    const auto p = static_cast<std::size_t>(part.parent);
    const Motion& lead = *ownMotion(creature.parts[p]);
    base->setRate(lead.loopRate);
    base->setSyncedCycle(m->synced, lead.playedStart() + (rawStart[i] - rawStart[p]) / lead.loopRate);
  }
}

}  // namespace

double fittingLoopLength(const Scene& scene) {
  std::vector<double> periods;
  for (const auto& c : scene.creatures) {
    for (const auto& p : c.parts) p.layers.madePeriods(periods);
  }
  std::erase_if(periods, [](double p) { return !(p > 0.0); });
  if (periods.empty()) return 0.0;
  const double longest = *std::max_element(periods.begin(), periods.end());
  double best = longest, bestChange = INFINITY;
  for (int k = 1; k <= 4; ++k) {
    const double length = k * longest;
    double change = 0.0;
    for (const double p : periods) {
      const double repeats = repetitionsInLoop(p, length);
      change = std::max(change, std::abs(length / (repeats * p) - 1.0));
    }
    if (change <= 0.05) return length;
    if (change < bestChange) best = length, bestChange = change;
  }
  return best;
}

void checkSync(const Creature& creature, int part) {
  const Part& p = creature.parts.at(static_cast<std::size_t>(part));
  const MotionLayer* base = p.layers.base();
  if (!base || !base->isSynced()) return;
  const Motion* lead =
      p.parent >= 0 ? ownMotion(creature.parts[static_cast<std::size_t>(p.parent)]) : nullptr;
  if (!lead)
    throw Error(message("part '", p.name, "' has no parent with a drawn motion to synchronize with"));
  (void)syncToParent(*base->stroke(), *lead);
}

double sceneLength(const Scene& scene) {
  if (scene.loopLength > 0.0) return scene.loopLength;
  double longest = 0.0;
  for (const auto& c : scene.creatures)
    for (const auto& p : c.parts) longest = std::max(longest, p.layers.longestCycle());
  return longest;
}

void refreshDerived(Scene& scene) {
  for (auto& creature : scene.creatures) {
    bindAttachments(creature);
    refreshCreature(creature, scene.loopLength);
  }
  refreshBakes(scene);
}

}  // namespace polyp::anim
