#pragma once
/// @file
/// Options of the quaternion formulation that are not in a Case: how the apparent mass's
/// time rates enter, which of its terms take their complete form (core/models/
/// added_mass_terms.h) and which decelerator damping law applies (model options:
/// MakeQuaternionModel reads them) and how a run integrates
/// (integrator, step, tolerances, end time: RunQuaternion reads them).

#include <optional>
#include <string>

#include "core/models/added_mass_terms.h"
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
  models::ApparentMassRates mass_rates = models::ApparentMassRates::kLegacyMassFlux;
  RowColumns row_columns = RowColumns::kAll;  ///< what the sink's rows hold
  EulerBranch euler_branch = EulerBranch::kContinuous;  ///< the rows' Euler angles
  /// A model option, as mass_rates.
  models::DeceleratorDamping decelerator_damping = models::DeceleratorDamping::kRollInvariant;
  /// A model option, as mass_rates: the listing's forms unless switched.
  models::AddedMassTerms added_mass_terms;
  /// Steps and rows a run may take; a case needing more is refused before the run.
  models::WorkLimits limits;
};

}  // namespace drogue::core::quaternion
