#pragma once
/// @file
/// SUBR: one evaluation of the 1974 model at (t, q, q̇) — the shared core models (atmosphere,
/// inflation, added mass, aerodynamics, tether spring) followed by the Euler-angle equations
/// of motion — as a function of the immutable model and the run's state, with the listing's
/// side effects made explicit in that run state: the freeze of the forebody accelerations
/// within EPSI of θ = ±90°, the TNINY count, the stage latches of the inflation model, the
/// step halving it asks for, and the spring constant KS kept while the tether is slack.

#include "core/output/output_schema.h"
#include "legacy_euler/legacy_model.h"
#include "legacy_euler/legacy_run_state.h"
#include "legacy_euler/state.h"

namespace drogue::legacy_euler {

/// Evaluates the accelerations at (t, state) and records the evaluation in `run` (its
/// latches, KS, the freeze and TNINY, the clamping log, the row record). `dt` is the
/// listing's DT: the inflation model may halve it (as the listing does inside SUBR). Counts
/// TNINY by `dt` when in the window.
LegacyAccelerations EvaluateSubr(const LegacyModel& m, double t, const LegacyState& state,
                                 double& dt, LegacyRunState& run);

/// Fills the 98 output variables (SI, radians) of the run's last evaluation, plus FROZEN.
void FillRow(const LegacyRunState& run, double t, const LegacyState& state,
             core::output::OutputRow& row);

}  // namespace drogue::legacy_euler
