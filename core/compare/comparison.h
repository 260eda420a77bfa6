#pragma once
/// @file
/// One comparison run: the case through the 1974 formulation and through the quaternion
/// reference (DP5(4) at a tight tolerance, rows on the legacy's DT1/5 grid), with the
/// reference's own error estimated by a looser rerun, and their divergence (core/compare).
/// Shared by `drogue compare` and `drogue study freeze`.

#include <optional>
#include <vector>

#include "core/models/case.h"
#include "core/compare/attribution.h"
#include "core/compare/compare_report.h"
#include "core/compare/divergence.h"
#include "core/compare/exact_reference.h"
#include "core/io/trajectory_csv.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue::core::compare {

/// How to run a comparison.
struct ComparisonSettings {
  double rtol = 1e-10;          ///< reference DP5(4) relative tolerance
  double atol = 1e-10;          ///< reference DP5(4) absolute tolerance (SI state)
  double error_factor = 100.0;  ///< the error-estimate rerun is this much looser; 0: none
  /// Trigonometry precision, DT1 override …; its work limits bound the reference runs too.
  legacy_euler::LegacyOptions legacy;
  core::compare::Thresholds thresholds = core::compare::DefaultThresholds();
  /// An exact single-body history to measure both formulations against (not owned; null:
  /// none), and how it is evaluated between its samples.
  const core::compare::ExactReference* exact = nullptr;
  core::compare::ExactInterpolation exact_interpolation =
      core::compare::ExactInterpolation::kTorqueFree;
  /// Attribute the divergences (core/compare/attribution.h): reruns the legacy at DT1/2
  /// when a quantity diverges outside every freeze window.
  bool attribute = true;
  /// The reference rows' Euler angles (the divergence compares attitudes, not angles).
  core::quaternion::EulerBranch euler_branch = core::quaternion::EulerBranch::kContinuous;
  /// The reference's decelerator damping law. The listing's by default: a comparison measures
  /// the formulations, so both share the physics (the 1974 program has only that law).
  core::models::DeceleratorDamping reference_damping = core::models::DeceleratorDamping::kListing;
};

/// What a comparison produced.
struct Comparison {
  legacy_euler::RunSummary legacy;
  core::quaternion::RunSummary reference;
  core::quaternion::RunSummary loose;  ///< the error-estimate rerun (empty when not run)
  std::vector<core::output::OutputRow> legacy_rows, reference_rows;
  core::compare::Divergence divergence;
  std::optional<core::compare::ExactErrors> exact;  ///< with ComparisonSettings::exact
  /// With ComparisonSettings::attribute: what each divergence is.
  std::optional<core::compare::Attribution> attribution;
  /// The legacy rerun at DT1/2 when the attribution needed it (its summary; rows not kept).
  std::optional<legacy_euler::RunSummary> half_step_legacy;
  double t_end = 0;  ///< [s] compared up to here (the earlier of TTT and the legacy's end)
  bool failed() const;  ///< a run stopped with a RunError part-way
};

/// Which run of `c` failed, where and why: "the half-step legacy rerun (DT1/2) failed at
/// T = 2.1 s: …" (the first failed of legacy, reference, error estimate, half step); "" when
/// none did.
std::string FailedRunMessage(const Comparison& c);

/// Throws core::InputError when the case cannot be converted between the formulations: a
/// start at θ = ±90°, where the 1974 Euler rates of the initial body rates are undefined.
void CheckConvertible(const core::models::Case& c);

/// Throws core::InputError when the reference's finest row grid (DT1/5, DT1/10 with the
/// error estimate) from T0 to TTT needs more rows than `settings.legacy.limits.max_rows`
/// allows: the check the reference runs make, done before anything runs (the legacy run
/// comes first and may take minutes). TTT bounds it, as every work limit
/// (docs/reliability.md): a legacy run that HHH ends early is not foreseen.
void CheckReferenceRows(const core::models::Case& c, const ComparisonSettings& settings);

/// Runs both formulations on `c` and compares them. Rows also go to the CSV writers when
/// given. Calls CheckConvertible and CheckReferenceRows first.
Comparison RunComparison(const core::models::Case& c, const ComparisonSettings& settings,
                         core::io::TrajectoryCsvWriter* legacy_csv = nullptr,
                         core::io::TrajectoryCsvWriter* reference_csv = nullptr);

/// What the reports say about the runs of `cmp` (made from `c`, read from `case_path`, with
/// `settings`) besides the divergence: how each run ended, steps, tolerances, peak tensions.
CompareContext MakeCompareContext(const core::models::Case& c, const std::string& case_path,
                                  const ComparisonSettings& settings, const Comparison& cmp);

}  // namespace drogue::core::compare
