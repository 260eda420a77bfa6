#pragma once
/// @file
/// Exact time rates of the decelerator's mass properties (core/models/added_mass.h) while the
/// canopy inflates and the air density changes: the chain rule d/dt I(SP, ρ) =
/// ∂I/∂SP·SPD + ∂I/∂ρ·ρ̇, taken through TimeDual from the one copy of the formulas. The
/// quaternion formulation's Kirchhoff equations read them (AddedMassTerms::exact_inertia_rates,
/// ::density_rate); the 1974 program has none of them (its DMD is dMPAL/dt at constant
/// density, and it has no İXPB, İYPB).

#include "core/models/added_mass.h"
#include "core/models/time_dual.h"

namespace drogue::core::models {

/// Time rates of DeceleratorMassProperties' fields (the same names, per second).
template <typename T>
struct DeceleratorMassRates {
  T mpal{};  ///< [kg/s] dMPAL/dt (at constant density: DMD)
  T mpas{};  ///< [kg/s] dMPAS/dt
  T ixpb{};  ///< [kg m²/s] dIXPB/dt
  T iypb{};  ///< [kg m²/s] dIYPB/dt
  /// [kg m/s] d(MPAS·d)/dt, d the canopy arm: the rate of the v–ω coupling of the lateral
  /// added mass riding at the canopy c.m.
  T lateral_moment{};
};

/// The rates for drag area sp [m²] changing at spd [m²/s] in air of density rho [kg/m³]
/// changing at rho_rate [kg/m³/s] (0: constant density, as the listing's DMD). Templated for
/// ceres::Jet. At sp = 0 the rates are 0, as DMD is (CalcDeceleratorMassProperties).
template <typename T>
DeceleratorMassRates<T> CalcDeceleratorMassRates(const DeceleratorMassModel& model,
                                                 const T& sp, const T& spd, const T& rho,
                                                 const T& rho_rate) {
  using D = TimeDual<T>;
  const D zero(T(0.0), T(0.0));
  // SPD as the properties' own rate input only feeds DMD and QMAXPB, which are not read here.
  const DeceleratorMassProperties<D> p =
      CalcDeceleratorMassProperties(model, D(sp, spd), D(spd, T(0.0)), D(rho, rho_rate), zero);
  DeceleratorMassRates<T> r;
  r.mpal = p.mpal.d;
  r.mpas = p.mpas.d;
  r.ixpb = p.ixpb.d;
  r.iypb = p.iypb.d;
  r.lateral_moment = (p.mpas * p.canopy_arm).d;
  return r;
}

}  // namespace drogue::core::models
