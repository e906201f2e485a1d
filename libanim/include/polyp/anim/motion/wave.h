#pragma once
/// Travelling waves along a part (issue 19; the report's §5: "I was not able to animate the
/// tentacles like the ones of the euglena"): a sine of the bones' direction that runs from the
/// root to the tip, laid over whatever else moves the part (its bend, its clip).

#include <memory>
#include <span>

#include "polyp/anim/motion/layer.h"
#include "polyp/anim/stroke.h"
#include "polyp/anim/types.h"

namespace polyp::anim {

/// θ(u, t) = A · D^u · sin(2π (u / W − (t − t0) / T)): the angle (rad) the bone starting at the
/// fraction u of the chain's rest length turns from where the rest of the motion puts it, about
/// `axis`. The phase falls with t at every u, so a crest at u moves to u + W in one period: the
/// wave runs from the root (u = 0) to the tip (u = 1) at W / T part lengths per second.
struct TravellingWave {
  double amplitude = 0.0;     ///< A, radians (the largest turn of a bone where D^u = 1)
  double wavelength = 1.0;    ///< W, in part lengths (> 0)
  double period = 1.0;        ///< T, seconds (> 0)
  double decay = 1.0;         ///< D: the amplitude at the tip over that at the root (> 0)
  double startTime = 0.0;     ///< t0: scene time at which the root's phase is 0
  Vec3 axis = Vec3::UnitZ();  ///< the turn's axis in the part frame (unit, across the rest axis)
  bool operator==(const TravellingWave&) const = default;
};

/// θ(u, t) of the wave (see TravellingWave), played `rate` times as fast as made.
double waveAngle(const TravellingWave& wave, double u, double t, double rate = 1.0);

/// Throws Error naming the field when the wave cannot play: a non-finite value, W, T or D not
/// positive, an axis of no length.
void checkWave(const TravellingWave& wave);

/// The wave a wavy stroke drawn along a part asks for (the Animate bar's Wave tool), its samples
/// measured along the part's rest axis (root → tip, in part lengths) and across it, toward the side
/// it waves to: the wavelength from how often it crosses its mean line (twice a wavelength), the
/// amplitude from its steepest slope (a path y = Y sin(2πx/W) gives atan(2πY/W)), the turn's axis
/// normal to the part and to that side, and the period from how fast it was drawn along the part
/// (the wave runs as fast as the hand: T = W / v). Starts at `startTime`. Throws Error for a stroke
/// that does not wave (fewer than two crossings) or does not go along the part.
/// @param restJoints  the part's rest chain (part frame); the stroke is in the same frame
TravellingWave waveFromStroke(std::span<const Vec3> restJoints, const Stroke& stroke, double startTime = 0.0);

/// The wave laid over a posed chain: bone k, starting at the fraction u_k of the rest length,
/// turns by θ(u_k, t) about the wave's axis (carried by the bone's posed frame) relative to the
/// posed chain, so its turn relative to the bone before it is θ(u_k) − θ(u_{k−1}); the joints past
/// it follow. Bone lengths never change; the root stays.
/// @param[in]     restJoints  #J rest positions of the part's chain (part frame)
/// @param[in,out] joints      #J posed positions (part frame)
/// @param[in,out] rotations   #J posed joint frames from rest (part frame)
void applyWave(const TravellingWave& wave, double t, std::span<const Vec3> restJoints, std::span<Vec3> joints,
               std::span<Quat> rotations, double rate = 1.0);

/// A wave as a layer, played with a turn (its axis mirrored, then turned about the rest axis).
std::unique_ptr<MotionLayer> waveLayer(TravellingWave wave, Turn turn = {});
/// The wave of a wave layer as made (before its turn), or null for another kind.
const TravellingWave* waveOf(const MotionLayer& layer);
/// The part's wave layer, or null.
const MotionLayer* waveLayerOf(const Part& part);
/// The part's wave as made (before its turn), or null.
const TravellingWave* waveOf(const Part& part);

}  // namespace polyp::anim
