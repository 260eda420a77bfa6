#pragma once
/// @file
/// Options of the quaternion formulation that are not in a Case: how the apparent mass's
/// time rates enter, which of its terms take their complete form and which decelerator
/// damping law applies (model options:
/// MakeQuaternionModel reads them) and how a run integrates
/// (integrator, step, tolerances, end time: RunQuaternion reads them).

#include <optional>
#include <string>

#include "core/models/decelerator_damping.h"
#include "core/models/work_limits.h"

namespace drogue::core::quaternion {

/// Which integrator advances the quaternion state.
enum class QuaternionIntegrator {
  kRk4,              ///< classical RK4 at a fixed step (DT1 unless overridden)
  /// Adaptive DP5(4): output rows from its dense output (no restart at rows); steps end
  /// exactly on the inflation breakpoints, the slack/taut events and the last row.
  kDormandPrince54,
};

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

/// Which columns of an output row a run fills for its sink.
enum class RowColumns {
  kAll,  ///< every column the quaternion state defines
  /// The state, the 1974 attitude and every load (aerodynamic, weight, tether), as kAll bit
  /// for bit; NaN for what needs the derivative or more trigonometry: the accelerations
  /// (XDD…, XPDD…), the Euler rates and accelerations (PSIDE…, PSIDDE…), the path angles
  /// (GAME, CHIE, GAMPE) and the decelerator's angles and rates (PSIPE…). For consumers that
  /// read loads and attitude only (a sweep's metrics): no extra derivative per row.
  kStateAndLoads,
};

/// Which of the two solutions the output rows' 1974 Euler angles take (the quaternion state
/// has no angles: they are extracted from it at each row).
enum class EulerBranch {
  /// Nearest the previous row's (the first row: the case's initial angles), unwrapped:
  /// θ and θp pass ±90° continuously as the legacy's integrated angles do, and ψ, φ, ψp do
  /// not jump by 180° or 360° there. The default: both formulations' rows then overlay.
  kContinuous,
  /// θ, θp in [−90°, 90°], ψ, φ, ψp in (−180°, 180°] (atan2): a function of the attitude
  /// alone, with a jump of 180° in ψ and φ where θ passes ±90°.
  kPrincipal,
};

/// Options of a quaternion run that are not in the Case.
struct QuaternionOptions {
  QuaternionIntegrator integrator = QuaternionIntegrator::kRk4;
  /// [s] RK4 step; empty: the case's DT1. Output rows stay every DT1·DTP, so DT1·DTP must be
  /// an integer multiple of dt.
  std::optional<double> dt;
  double rtol = 1e-8;  ///< DP5(4) relative tolerance
  double atol = 1e-8;  ///< DP5(4) absolute tolerance (state in SI: m, m/s, rad/s, -)
  /// [s] end time; empty: the case's TTT.
  std::optional<double> t_end;
  /// A model option: MakeQuaternionModel builds it in; RunQuaternion of a built model
  /// requires the model's value here (it changes the physics, not the run).
  ApparentMassRates mass_rates = ApparentMassRates::kLegacyMassFlux;
  RowColumns row_columns = RowColumns::kAll;  ///< what the sink's rows hold
  EulerBranch euler_branch = EulerBranch::kContinuous;  ///< the rows' Euler angles
  /// A model option, as mass_rates.
  models::DeceleratorDamping decelerator_damping = models::DeceleratorDamping::kRollInvariant;
  /// A model option, as mass_rates: the listing's forms unless switched.
  AddedMassTerms added_mass_terms;
  /// Steps and rows a run may take; a case needing more is refused before the run.
  models::WorkLimits limits;
};

}  // namespace drogue::core::quaternion
