#pragma once
/// @file
/// The immutable 1974 model of a Case (Pinocchio's Model beside its Data): everything SUBR
/// and the main program read and no run changes — the forebody's mass properties, the
/// shared core models (aero tables, inflation, added mass, tether spring), the step DT1,
/// the run control (T0, TTT, HHH, DTP, EPSI, ETA1) and the initial state. It holds no
/// pointer, not even to its Case, so one model may be shared by any number of threads; what
/// a run changes is its LegacyRunState (legacy_euler/legacy_run_state.h).

#include <optional>

#include "core/models/added_mass.h"
#include "core/models/aero_loads.h"
#include "core/models/aero_table.h"
#include "core/models/case.h"
#include "core/models/environment.h"
#include "core/models/parachute_inflation.h"
#include "core/models/tether_spring.h"
#include "core/models/work_limits.h"
#include "legacy_euler/equations_of_motion.h"
#include "legacy_euler/euler_kinematics.h"
#include "legacy_euler/state.h"

namespace drogue::legacy_euler {

/// Options of the port that are not in a 1974 deck.
struct LegacyOptions {
  /// Evaluate sin/cos in single precision as the 1974 program did (SIN(SNGL(X))).
  bool single_precision_trig = true;
  /// Replace DT1 (for step-refinement studies); empty: the case's (or OPDT's) DT1.
  std::optional<double> dt1_override;
  /// Clamp the tether load at zero when the damper would push (TPD < 0: slack, TENS = 0), as
  /// the quaternion pair does; the listing lets TPD go negative. For cross-formulation
  /// studies (docs/cross-formulation.md), where it isolates that one physics difference.
  bool tension_only_tether = false;
  /// Steps and rows a run may take; a case needing more is refused before the run, and a
  /// run that takes more steps (DT1/5 cuts, halvings) ends with a RunError.
  core::models::WorkLimits limits;
};

/// Everything a 1974 run reads and never changes (MakeLegacyModel).
struct LegacyModel {
  LegacyOptions options;
  Trig74 trig;               ///< SIN/COS, single precision unless the options say otherwise
  core::models::RunControl control;  ///< T0, TTT, HHH, DTP, EPSI, ETA1 of the case (item mm …)
  double dt1 = 0;            ///< [s] the integration step: the override, the case's or OPDT's
  ForebodyMass fmass;
  Vector3 p_BoBt_B = Vector3::Zero();  ///< [m] tether attachment from O (1974: A, B, C)
  std::optional<core::models::ForebodyAeroTables> f_tables;
  core::models::ForebodyAeroParams f_params;
  /// The atmosphere and the wind (an extension beyond the 1974 program, which had the 1962
  /// atmosphere and still air: docs/legacy-reconstruction.md, "Environment").
  core::models::Environment environment;
  // Decelerator models (present when the case has a decelerator).
  bool has_decelerator = false;
  core::models::InflationParams inflation;
  core::models::DeceleratorMassModel mass_model;
  std::optional<core::models::DeceleratorAeroTables> p_tables;
  core::models::DeceleratorAeroParams p_params;
  std::optional<core::models::QuasilinearTetherParams> tether_q;
  std::optional<core::models::LinearTetherParams> tether_lin;
  double tether_rest_length = 0;  ///< [m] (1974: LTO) below it PULAN is listed as 180°
  bool added_mass = false;        ///< OPAM = 1: the decelerator's added-mass equations
  LegacyState initial;            ///< the state at T0 (InitialLegacyState)
  core::models::GravityData gravity;      ///< the case's gravity law (the 1974 inverse-square default)
};

/// Builds the model of a case: masses as the listing (M = WT/GO), tables, inflation, added
/// mass, tether law, gravity, DT1 and the initial state. Throws core::InputError, also for a
/// case with a body given directly (Case::bodies): the 1974 equations hold only the
/// parametrized bodies (the decelerator with 5 degrees of freedom, no roll, its inertia from
/// canopy data; the forebody from WT, IXB … about O), so such a case is refused, naming the
/// key, rather than mapped (a direct forebody could be, but one formulation of a pair could
/// then not be compared with the other on the same case).
LegacyModel MakeLegacyModel(const core::models::Case& c, const LegacyOptions& options);

/// Confluence distance AP [m] of the model (0 without decelerator).
double ConfluenceDistance(const LegacyModel& m);

/// Initial legacy state from the case (listing lines ~2230–2780), with the model's SIN/COS
/// and confluence distance. Throws core::InputError at θ = ±90°.
LegacyState InitialLegacyState(const core::models::Case& c, const LegacyModel& m);

}  // namespace drogue::legacy_euler
