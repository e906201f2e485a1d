#pragma once
/// Secondary motion (report §3.2.4, §3.3): a part's own velocity skinning, the motion its
/// ancestors induce (hierarchical velocity skinning), and the blend between own and induced motion.

#include <array>
#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "polyp/anim/types.h"

namespace polyp::anim {

/// Which model produces a part's secondary motion.
enum class SecondaryModel {
  VelocitySkinning,  ///< analytic, a pure function of time (the default)
  MassSpring,        ///< simulated over the loop and baked (report §3.3.1; see secondary_model.h)
  Plugin,            ///< a stateful model registered by a plugin, by name (pluginModel), baked too
  /// The report's prototype as it played (issue 29): own velocity skinning by its law
  /// (prototypeOwnVelocitySkinning), no induced motion (its parent velocity skinning is off by
  /// default). What a replayed log plays, so its author sees what they saw.
  Prototype,
};

/// Per-part settings ("how floppy it is").
struct SecondarySettings {
  bool enabled = true;
  SecondaryModel model = SecondaryModel::VelocitySkinning;
  double ownGain = 1.0;      ///< multiplies kOwnStiffness: lag of the joints past the effector
  double inducedGain = 1.0;  ///< multiplies kInducedStiffness: response to the ancestors' motion
  /// Blend own → induced motion (report eq. 6) as the attachment point's speed rises from
  /// blendLow to blendHigh, in part lengths per second (smoothstep in between).
  double blendLow = 0.4;
  double blendHigh = 1.6;
  /// The registered model's name when model is Plugin (kept even while no plugin provides it: the
  /// part then plays with velocity skinning, and saving keeps the choice).
  std::string pluginModel;
  bool operator==(const SecondarySettings&) const = default;
};

/// A part's model by name as files, the CLI and the window name it: velocity_skinning,
/// mass_spring, prototype, or the plugin model's name.
std::string secondaryModelName(const SecondarySettings& settings);
/// Sets a built-in model by its name; false (nothing changed) for any other name.
bool setBuiltInSecondaryModel(SecondarySettings& settings, std::string_view name);
/// The built-in models' names, for messages: "velocity_skinning, mass_spring, prototype".
constexpr const char* kBuiltInSecondaryModels = "velocity_skinning, mass_spring, prototype";

/// Scene-wide settings: one switch and one magnitude over every part's gains.
struct SceneSecondary {
  bool enabled = true;
  double magnitude = 1.0;
  /// Contact between parts (issue 30, collision.h): parts pushed out of the parts posed before
  /// them, when the creature has its collision shape (Creature::contact); `contactMargin` the
  /// clearance kept, in scene units.
  bool contact = false;
  double contactMargin = 0.0;
  bool operator==(const SceneSecondary&) const = default;
};

/// Base stiffness of own velocity skinning, in seconds: the bone at arc length s past the effector
/// turns by θ = k (‖v_e‖ / L)(s / L) (report eq. 5 with v in part lengths per second, along the
/// effector's descending chain), so one value fits every size and joint count. Set so the tip of a
/// tentacle lags as far as in the report's prototype for the same stroke (issue 29).
constexpr double kOwnStiffness = 1.6;
/// Time constant (s) of the running average of the effector's angular velocity that own velocity
/// skinning feels: the prototype's (0.05 a 16 ms frame), so the tip follows through after the
/// effector stops rather than snapping back with it.
constexpr double kOwnLag = 0.312;
/// Base stiffness of induced motion, in seconds (report eq. 8, v in ancestor lengths per second).
constexpr double kInducedStiffness = 0.045;
/// Base stiffness of trailing behind a translation, in seconds (θ per root length per second).
constexpr double kTrailStiffness = 0.25;
/// Half-width of the central difference that gives velocities from the pose function (s).
constexpr double kVelocityStep = 0.008;

/// Angular velocity (axis × rad/s, in the frame the rotations are expressed in) turning
/// `before` into `after` over `dt` seconds.
Vec3 angularVelocity(const Quat& before, const Quat& after, double dt);

/// Own velocity skinning (report §3.2.4, eq. 5, on the effector's descending hierarchy): with the
/// effector's velocity v_e = ω × (p_e − p_0) and s_i the rest arc length from the effector to joint
/// i, the bone ending at joint i turns by θ_i = −k (‖v_e‖ / L)(s_i / L) about ω's axis — the lag
/// grows along the chain past the effector, and the end of the chain trails behind its own motion.
/// Softly clamped as a whole (every θ_i scaled by one factor, so the curl keeps its shape): under
/// 90° at the tip and 35° between consecutive bones however fast the stroke.
/// @param[in]     restJoints  #J rest positions (part frame)
/// @param[in]     effector    the bones past it respond
/// @param[in]     omega       the effector frame's angular velocity (part frame, rad/s)
/// @param[in]     stiffness   k (s)
/// @param[in,out] rotations   #J joint rotations from rest (part frame)
/// @param[in,out] joints      #J positions: as bent in, after the extra turns out
void ownVelocitySkinning(std::span<const Vec3> restJoints, int effector, const Vec3& omega, double stiffness,
                         std::span<Quat> rotations, std::span<Vec3> joints);

/// Gauss–Laguerre quadrature, 8 nodes: ∫₀^∞ f(x) e^{−x} dx ≈ Σ w_q f(x_q), exact for f a
/// polynomial of degree up to 15. Gives a running average over the past as a pure function of t:
/// the exponential average of a rate dφ/dt with time constant τ is
/// (φ(t) − Σ w_q φ(t − τ x_q)) / τ.
constexpr std::array<double, 8> kLaguerreNodes = {0.170279632305101,  0.903701776799380, 2.251086629866131,
                                                  4.266700170287659,  7.045905402393466, 10.758516010180995,
                                                  15.740678641278005, 22.863131736889264};
constexpr std::array<double, 8> kLaguerreWeights = {
    3.69188589341638e-1, 4.18786780814343e-1, 1.75794986637172e-1, 3.33434922612157e-2,
    2.79453623522567e-3, 9.07650877335821e-5, 8.48574671627253e-7, 1.04800117487151e-9};

/// The prototype's clock step (s): its animation advances 16 ms a frame, and its velocities are
/// turns per frame.
constexpr double kPrototypeFrame = 0.016;
/// Its own velocity skinning's parameter (its "Own VS" setting, 2, over 10): radians of turn per
/// world unit of ‖ω × (p_i − p_e)‖, ω in radians per frame.
constexpr double kPrototypeOwnStiffness = 0.2;
/// Its smoothing of the effector's turn per frame (an exponential moving average, weight 0.05).
constexpr double kPrototypeSmoothing = 0.05;

/// The effector's turn per prototype frame at t, smoothed as the prototype smooths it, in the
/// part frame at t (axis × radians per frame): each frame's turn of the effector about the joint
/// before it — from where the previous frame's bending put it to where this frame's does, both
/// seen from this frame's joint, in the world — averaged with weights 0.05 × 0.95^m over the
/// frames m before t (the steady state of the prototype's running average, as a pure function of
/// t; 150 frames), then turned into the part's frame at t.
/// @param bend  the part's bending at a time: writes its #J joint positions (part frame) and
///              returns the turn of its root frame into the world
Vec3 prototypeEffectorTurn(const std::function<Quat(double, std::span<Vec3>)>& bend, int joints, int effector,
                           double t);

/// The prototype's own velocity skinning (its law, for replayed logs): for each joint i past the
/// effector e in turn, θ_i = −k ‖ω × (p_i − p_e)‖ (world units, ω per frame), and the joint before
/// i turns by α_i = 2Nθ_i/(N+1) − Σ_{k<i} α_k about ω's axis (as the frame of the joint before that
/// one sees it: rotations[i − 2] turns it), N the joints past the effector — so in a plane the
/// bone ending at i is turned 2Nθ_i/(N+1) in all.
/// @param[in]     effector  joints effector+1 … J−1 respond
/// @param[in]     omega     the effector's smoothed turn per frame (prototypeEffectorTurn), part frame
/// @param[in]     stiffness k (radians per world unit of ‖ω × arm‖)
/// @param[in,out] rotations #J joint rotations (part frame)
/// @param[in,out] joints    #J joint positions (part frame)
void prototypeOwnVelocitySkinning(int effector, const Vec3& omega, double stiffness,
                                  std::span<Quat> rotations, std::span<Vec3> joints);

/// Trailing behind a translation (issue 19: velocity skinning extended to translation, the
/// report's eqs. 7–10 with the creature's linear velocity V): joint i of a detail turns about the
/// detail's root, away from V, by θ_i = k (‖p_i − p_0‖ / L) ‖V‖ / L_r about V × (p_i − p_0),
/// softly clamped below 90°; a joint lying along V does not turn. The caller then rescales and
/// re-bends the chain through the displaced points, as for the induced motion.
/// @param[in,out] targets     #J joint positions (world), displaced in place; targets[0] stays
/// @param[in]     velocity    V, the creature's linear velocity (world, units/s)
/// @param[in]     detail      L, chain length of the detail
/// @param[in]     rootLength  L_r, chain length of the creature's root part
/// @param[in]     stiffness   k (s)
void trailingDisplacement(std::span<Vec3> targets, const Vec3& velocity, double detail, double rootLength,
                          double stiffness);

/// The motion an ancestor induces on a detail (report §3.3.2, eqs. 9–10), in world coordinates:
/// joint i of the rigidly carried chain is turned about `pivot` by θ_i = −k ‖v_i‖ / L_a around the
/// angular velocity's axis, with v_i = c (‖p_i − p_0‖/L)² ω × (p_i − pivot); the detail's root does
/// not move. The square (the report has the plain distance) makes the displacement grow faster
/// than the distance along the detail: its base keeps its direction and its tip curls behind
/// rather than the whole detail leaning like a rod (issue 29). Softly clamped as a whole — every θ_i
/// scaled by one factor — so that no joint moves further than 60% of the detail's length and the
/// curl keeps its shape however fast the ancestor moves.
/// The caller then re-bends the chain through the displaced points (rebendChain).
/// @param[in]  carried   #J joint positions of the detail carried rigidly (world)
/// @param[in]  omega     angular velocity of the detail's root frame (world, rad/s)
/// @param[in]  pivot     root of the first animated ancestor (world)
/// @param[in]  closeness c ∈ (0, 1]: where on its parent the detail sits, root 0 → tip 1
/// @param[in]  detail    L, chain length of the detail
/// @param[in]  ancestorLength  L_a, chain length of the first animated ancestor
/// @param[in]  stiffness k (s)
/// @param[out] targets   #J displaced positions (world)
void inducedDisplacement(std::span<const Vec3> carried, const Vec3& omega, const Vec3& pivot,
                         double closeness, double detail, double ancestorLength, double stiffness,
                         std::span<Vec3> targets);

/// report eq. 6: q = q_own (q_own⁻¹ q_induced)^α, one joint, as a normalized lerp (exact at α = 0
/// and 1, within 0.5° of the slerp for own and induced turns under 60° apart).
inline Quat blendOwnInduced(const Quat& own, const Quat& induced, double alpha) {
  return alpha <= 0.0 ? own : alpha >= 1.0 ? induced : nlerp(own, induced, alpha);
}

/// Blend weight α of induced motion (report eq. 6) for an attachment speed: 0 up to `low`,
/// 1 from `high`, smoothstep in between.
double inducedBlend(double speed, double low, double high);

}  // namespace polyp::anim
