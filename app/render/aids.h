#pragma once
// The viewport aids' geometry (issue 8): each animated part's trajectory drawn in its part frame
// as posed now, so it travels with the parent (report Fig. 5), the joint each motion drives and
// the target it reaches for at this time. Pure: the viewport draws it, the benchmark times it.

#include <vector>

#include "polyp/anim/evaluate.h"

namespace polyp::app {

struct AidGeometry {
  std::vector<std::vector<anim::Vec3>> trajectories;  ///< world polylines, one per animated part
  std::vector<anim::Vec3> effectors, targets;         ///< world, one each per animated part
};

/// The aids of `scene` posed as `pose` at scene time t (storage of `out` reused).
void aidGeometry(const anim::Scene& scene, const anim::ScenePose& pose, double t, bool trajectories,
                 bool effectors, AidGeometry& out);

}  // namespace polyp::app
