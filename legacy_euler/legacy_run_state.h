#pragma once
/// @file
/// What one 1974 run changes (the listing's COMMON carried between SUBR calls), kept apart
/// from the immutable LegacyModel (legacy_euler/legacy_model.h): each run owns one and
/// passes it by reference to EvaluateSubr (legacy_euler/subr.h), which updates it.

#include <string>
#include <vector>

#include "core/models/aero_table.h"
#include "core/models/parachute_inflation.h"
#include "core/output/output_schema.h"
#include "legacy_euler/equations_of_motion.h"

namespace drogue::legacy_euler {

/// The per-run mutable state of the 1974 formulation.
struct LegacyRunState {
  core::models::InflationState inflation;               ///< stage latches (XPBDI of each stage)
  core::models::InflationOutput<double> inflation_prev; ///< the previous call's drag area (step control)
  ForebodyAccelerations held{};  ///< EE(1..6): kept while frozen
  double ks = 0;                 ///< [N/m] KS: kept while the tether is slack
  double tniny = 0;              ///< [s] TNINY: DT summed over the calls inside the window
  bool frozen = false;           ///< the last call held the forebody accelerations
  core::models::ClampLog clamp;          ///< table lookups clamped at a table's edge
  core::output::OutputRow record{};      ///< everything the last call computed, as the rows print it
};

/// Table lookups that fell outside a table and were clamped, one line per table/axis.
std::vector<std::string> ClampingReport(const LegacyRunState& run);

}  // namespace drogue::legacy_euler
