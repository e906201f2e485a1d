#include "polyp/anim/sync.h"

#include <cmath>
#include <numeric>

#include "polyp/anim/cycles.h"
#include "polyp/anim/message.h"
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

void refreshDerived(Scene& scene) {
  for (auto& creature : scene.creatures) {
    for (auto& part : creature.parts) {  // parents come first: a parent is done before its details
      if (!part.motion) continue;
      Motion& m = *part.motion;
      m.synced.reset();
      const double period = m.trajectory.period();
      m.loopRate = scene.loopLength > 0.0 && period > 0.0
                       ? repetitionsInLoop(period, scene.loopLength) * period / scene.loopLength
                       : 1.0;
      const Part* parent =
          part.parent >= 0 ? &creature.parts[static_cast<std::size_t>(part.parent)] : nullptr;
      if (!m.syncToParent || !parent || !parent->motion) continue;
      const Motion& lead = *parent->motion;
      try {
        // Warp on the parent's own clock, then share its loop rate, scaling about its start so
        // the turns still meet in scene time.
        Motion unscaled = lead;
        unscaled.loopRate = 1.0;
        const double leadStart = lead.synced ? lead.syncedStart : lead.startTime;
        SyncedCycle synced = syncToParent(m, unscaled);
        m.synced = std::make_shared<const Trajectory>(std::move(synced.trajectory));
        m.loopRate = lead.loopRate;
        m.syncedStart = leadStart + (synced.startTime - leadStart) / lead.loopRate;
      } catch (const Error&) {
        // The parent's motion changed so that no sync exists (no turns): play as drawn; the
        // choice is kept and applies again once it can.
      }
    }
  }
  refreshBakes(scene);
}

}  // namespace polyp::anim
