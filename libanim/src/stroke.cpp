#include "polyp/anim/stroke.h"

#include <cmath>

#include "polyp/anim/message.h"
#include "polyp/anim/trajectory.h"

namespace polyp::anim {

bool Stroke::operator==(const Stroke& o) const {
  if (samples.size() != o.samples.size()) return false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].t != o.samples[i].t || samples[i].p != o.samples[i].p) return false;
  }
  return true;
}

void validateStroke(const Stroke& stroke) {
  const auto& s = stroke.samples;
  if (s.size() < 2) {
    throw Error(
        message("stroke has ", s.size(), " sample", s.size() == 1 ? "" : "s", "; at least 2 are needed"));
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i].t) || !s[i].p.allFinite()) {
      throw Error(message("stroke sample ", i, " has a NaN or infinite value"));
    }
    if (i > 0 && s[i].t < s[i - 1].t) {
      throw Error(message("stroke time goes backwards at sample ", i, " (", s[i].t * 1e3, " ms after ",
                          s[i - 1].t * 1e3, " ms)"));
    }
  }
  const double duration = s.back().t - s.front().t;
  if (duration < Trajectory::kStep) {
    throw Error(message("stroke lasts ", duration * 1e3, " ms; at least ", Trajectory::kStep * 1e3,
                        " ms are needed"));
  }
  bool moves = false;
  for (const auto& sample : s) moves = moves || sample.p != s.front().p;
  if (!moves) throw Error("stroke does not move: all its points are equal");
}

}  // namespace polyp::anim
