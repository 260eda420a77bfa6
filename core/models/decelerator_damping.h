#pragma once
/// @file
/// The decelerator's aerodynamic damping torque, by one of two laws: the 1974 listing's
/// (a pitch-rate term resolved by the cross-flow angle, eq. 146–147 as SUBR computes it) or a
/// roll-invariant, dissipative law with the listing's coefficient. Both formulations call
/// CalcDampedDeceleratorAeroLoads, for their derivative and their printed row alike; the
/// legacy port always uses the listing's law (its decelerator has no roll angle).
/// docs/quaternion-formulation.md ("Decelerator damping") gives the reasons and the measured
/// differences.

#include <string>
#include <string_view>

#include "core/models/aero_loads.h"
#include "core/models/error.h"
#include "core/models/scalar_part.h"

namespace drogue::core::models {

/// Which law gives the decelerator's aerodynamic damping torque.
enum class DeceleratorDamping {
  /// Roll-invariant and dissipative (CalcDeceleratorDampingTorque): the listing's coefficient
  /// on the transverse part of ω_P. The quaternion default: its decelerator rolls freely on
  /// its swivel, so a law that depends on its roll angle is not physical there.
  kRollInvariant,
  /// As the 1974 listing (CalcDeceleratorAeroLoads): −k·θ̇p·DP/V with θ̇p = −ω_P,y (exact in
  /// the 1974 kinematics), resolved by the cross-flow angle φ_pi. legacy_euler's law, and the
  /// quaternion formulation's for like-for-like comparison.
  kListing,
};

/// The law's name on the command line and in reports: "roll-invariant" or "listing".
inline const char* DeceleratorDampingName(DeceleratorDamping d) {
  return d == DeceleratorDamping::kListing ? "listing" : "roll-invariant";
}

/// The law named `name` (DeceleratorDampingName); throws InputError naming the choices.
inline DeceleratorDamping DeceleratorDampingFromName(std::string_view name) {
  if (name == "listing") return DeceleratorDamping::kListing;
  if (name == "roll-invariant") return DeceleratorDamping::kRollInvariant;
  throw InputError("decelerator damping '" + std::string(name) +
                   "': expected roll-invariant or listing");
}

/// Roll-invariant decelerator damping torque [N·m] about Po in decelerator axes: the listing's
/// coefficient applied to the whole transverse rate, τ = −qS·DP·k·(DP/V)·(0, ω_y, ω_z), with
/// k = params.pitch_damping, `v_P` [m/s] the air-relative velocity of Po and `w_IP_P` [rad/s]
/// the decelerator's body rates, both in P axes. Unlike the listing's law it is a vector
/// function of ω_P and the decelerator axis only, so it does not depend on the decelerator's
/// roll about that axis, and its power τ·ω = −C(ω_y² + ω_z²) is never positive. It equals the
/// listing's damping part in planar motion with φ_pi = 0 (cross flow along −Z_pb) and
/// θ̇p = −ω_y; with φ_pi = π the listing's has the opposite sign and produces power.
template <typename T>
Vector3<T> CalcDeceleratorDampingTorque(const DeceleratorAeroParams& params,
                                        const Vector3<T>& v_P, const Vector3<T>& w_IP_P,
                                        const T& dynamic_pressure, const T& reference_area) {
  using std::sqrt;
  const T v2 = v_P.squaredNorm();
  if (!(ScalarPart(v2) > 0.0)) return Vector3<T>::Zero();  // q = 0 at rest anyway
  const double dp = params.reference_length;
  const T c = dynamic_pressure * reference_area * dp * (params.pitch_damping * dp) / sqrt(v2);
  return Vector3<T>(T(0.0), -c * w_IP_P.y(), -c * w_IP_P.z());
}

/// The decelerator's aerodynamic loads (CalcDeceleratorAeroLoads' arguments, with the body
/// rates `w_IP_P` [rad/s, P axes] in place of the pitch rate) under damping law `law`: the
/// listing's with θ̇p = −ω_P,y, or the static part with the roll-invariant torque added.
template <typename T>
DeceleratorAeroLoads<T> CalcDampedDeceleratorAeroLoads(
    DeceleratorDamping law, const DeceleratorAeroParams& params,
    const DeceleratorAeroTables& tables, const Vector3<T>& v_P, const Vector3<T>& w_IP_P,
    const T& dynamic_pressure, const T& mach, const T& reference_area,
    const T& added_mass_drag, ClampLog* log = nullptr,
    const DeceleratorTableScales<T>* scales = nullptr) {
  const bool listing = law == DeceleratorDamping::kListing;
  const T pitch_rate = listing ? T(-w_IP_P.y()) : T(0.0);
  DeceleratorAeroLoads<T> aero =
      CalcDeceleratorAeroLoads<T>(params, tables, v_P, pitch_rate, dynamic_pressure, mach,
                                  reference_area, added_mass_drag, log, scales);
  if (!listing) {
    aero.t_Po_P += CalcDeceleratorDampingTorque<T>(params, v_P, w_IP_P, dynamic_pressure,
                                                   reference_area);
  }
  return aero;
}

}  // namespace drogue::core::models
