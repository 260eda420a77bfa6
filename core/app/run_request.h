#pragma once
/// @file
/// The options of one run of a forebody–decelerator case and of a comparison, as both front
/// ends take them (names as given, not enums): `drogue run` / `drogue.run` and `drogue
/// compare` / `drogue.compare` check and translate them here, once, so that an option the
/// command line refuses is refused from Python with the same words (naming the option in
/// the front end's spelling, OptionStyle).

#include <optional>
#include <string>

#include "core/app/option_checks.h"
#include "core/models/case.h"
#include "core/models/work_limits.h"
#include "core/quaternion/quaternion_options.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/legacy_model.h"
#include "legacy_euler/simulation.h"

namespace drogue::core::app {

/// The options of one run of a 1974-pair case (`drogue run`'s, drogue.run's).
struct PairRunRequest {
  /// legacy | quaternion; empty: legacy, or quaternion for a case with a body given
  /// directly (which the legacy formulation cannot run).
  std::string model;
  std::string integrator = "rk4";  ///< quaternion: rk4 | dopri5
  double rtol = 1e-8;              ///< quaternion DP5(4) relative tolerance
  double atol = 1e-8;              ///< quaternion DP5(4) absolute tolerance (SI state)
  std::optional<double> dt1;       ///< [s] step override (either model)
  bool double_trig = false;        ///< legacy trigonometry in double precision
  std::string apparent_mass_rates = "legacy";  ///< quaternion: legacy | kirchhoff
  std::string euler = "continuous";            ///< quaternion rows: continuous | principal
  std::string decelerator_damping = "roll-invariant";  ///< quaternion: roll-invariant | listing
  std::string added_mass_terms = "listing";  ///< core::AddedMassTermsFromName's forms
  models::WorkLimits limits;
};

/// Throws InputError naming the first option of `request` out of its range or choices.
void CheckPairRunRequest(const PairRunRequest& request, OptionStyle style);

/// The model that runs `c`: request.model, or its default for `c`.
std::string ModelToRun(const PairRunRequest& request, const models::Case& c);

/// The quaternion run's options (CheckPairRunRequest first).
quaternion::QuaternionOptions QuaternionOptionsOf(const PairRunRequest& request, OptionStyle style);

/// The legacy run's options (CheckPairRunRequest first).
legacy_euler::LegacyOptions LegacyOptionsOf(const PairRunRequest& request, OptionStyle style);

/// One run of a pair case as requested: which model ran and its summary.
struct PairRun {
  std::string model;  ///< "quaternion" or "legacy" (ModelToRun)
  std::optional<quaternion::RunSummary> quaternion;  ///< when model is quaternion
  std::optional<legacy_euler::RunSummary> legacy;  ///< when model is legacy
  /// The run failed part-way (its rows so far reached the sink).
  bool failed() const;
  /// The failure's message ("" when none).
  std::string error() const;
};

/// `drogue run` / drogue.run of `c`: the request checked (InputError naming the option in
/// `style`), the model it names (or c's default) run with its options, every row to `sink`
/// (empty: no rows are assembled). The one dispatch of both front ends.
PairRun RunPairCase(const models::Case& c, const PairRunRequest& request, OptionStyle style,
                    const quaternion::RowSink& sink);

/// A comparison's tolerances (`drogue compare --rtol --atol --error-factor --dt1`,
/// drogue.compare's): rtol, atol and dt1 positive finite, error_factor finite and above 1
/// (the error estimate reruns the reference that much looser). Throws InputError naming it.
void CheckComparisonTolerances(double rtol, double atol, double error_factor,
                               std::optional<double> dt1, OptionStyle style);

}  // namespace drogue::core::app
