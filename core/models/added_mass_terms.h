#pragma once
/// @file
/// Which forms of the decelerator's apparent-mass terms a model uses: the 1974 listing's
/// approximations or the physically complete ones (docs/quaternion-formulation.md,
/// "Apparent-mass rates"). Model options of every law that carries apparent mass (the 1974
/// decelerator law of core/multibody), named on the command line and in reports.

#include <string>

namespace drogue::core::models {

/// How the time rates of the decelerator's apparent mass and inertia enter.
enum class ApparentMassRates {
  /// As the 1974 program: the apparent masses and inertias are frozen in the equations of
  /// motion (no Ṁv, J̇ω terms) and the mass flux enters as the axial load QMAXPB = DMD·XPBDR
  /// (zero while the canopy shrinks). The default: the two formulations then share physics.
  kLegacyMassFlux,
  /// Kirchhoff with time-varying apparent mass: Ṁ v_B and J̇ ω in the decelerator equations,
  /// QMAXPB not applied (Ṁ v_B carries it). Ṁ_axial = DMD and Ṁ_lateral = ½·AY·MPAS·SPD/SP
  /// (at constant density, as DMD); İXPB, İYPB by a central difference in time of the
  /// inflation-driven mass properties (half-width kInertiaRateTimeStep).
  kKirchhoff,
};

/// Which forms of the decelerator's added-mass terms apply where the 1974 program
/// approximates them (docs/quaternion-formulation.md, "Apparent-mass rates"): each flag
/// false is the listing's form (the default; the two formulations then share physics), true
/// the physically complete one, so that each approximation can be measured alone.
struct AddedMassTerms {
  /// The v–ω coupling block of the lateral added mass MPAS riding at the canopy c.m., a
  /// distance d = canopy_arm from Po along X_pb: P_B += MPAS·d·(ω × e_x), H_B += MPAS·d·
  /// (e_x × v_B), i.e. the 6×6 mass matrix of T = ½·MPAS·[(v_y + d·ω_z)² + (v_z − d·ω_y)²]
  /// (the listing keeps only its MPAS·d² in IYPB). With kKirchhoff, d(MPAS·d)/dt enters too.
  bool coupling = false;
  /// The density's rate in the added masses' rates: DMD = dMPAL/dt gains MPAL·ρ̇/ρ (so does
  /// QMAXPB), and with kKirchhoff the lateral mass, inertia and coupling rates their ∂/∂ρ·ρ̇
  /// (ρ̇ = dρ/dZ·Ż at O, where the density is taken). The listing: constant density.
  bool density_rate = false;
  /// kKirchhoff only: İXPB, İYPB (and d(MPAS·d)/dt) by the exact chain rule ∂I/∂SP·SPD
  /// (core/models/added_mass_rates.h) instead of the central time difference with v_P held
  /// (kInertiaRateTimeStep).
  bool exact_inertia_rates = false;

  bool operator==(const AddedMassTerms& o) const {
    return coupling == o.coupling && density_rate == o.density_rate &&
           exact_inertia_rates == o.exact_inertia_rates;
  }
  bool operator!=(const AddedMassTerms& o) const { return !(*this == o); }
};

/// The terms' name on the command line and in reports: "listing" (none), "complete" (all),
/// else the comma-separated set of "coupling", "density-rate", "inertia-rates".
std::string AddedMassTermsName(const AddedMassTerms& terms);

/// The terms named `name` (AddedMassTermsName's forms, any order); throws InputError naming
/// the choices.
AddedMassTerms AddedMassTermsFromName(const std::string& name);

}  // namespace drogue::core::models
