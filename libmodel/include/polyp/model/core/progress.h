#pragma once
/// Progress and cancellation of long steps (rigging, painting), without Qt: the caller passes a
/// callback that gets the fraction done and returns false to cancel.

#include <functional>

#include "polyp/anim/types.h"

namespace polyp::model {

/// Fraction done in [0, 1] and a short stage name; return false to cancel.
using Progress = std::function<bool(double fraction, const char* stage)>;

/// Thrown by a step that was cancelled through its Progress callback; nothing was changed.
class Cancelled : public anim::Error {
 public:
  Cancelled() : anim::Error("cancelled") {}
};

/// Reports progress in [from, to] of a sub-step to `progress` (which may be empty).
inline void reportProgress(const Progress& progress, double from, double to, double fraction,
                           const char* stage) {
  if (progress && !progress(from + (to - from) * fraction, stage)) throw Cancelled();
}

}  // namespace polyp::model
