#pragma once
/// @file
/// A run of a sequence case file (docs/multibody-case.md), as `drogue run CASE` and
/// drogue.run do it: the file read and validated, RunSequence (core/sequence/
/// sequence_runner.h) on it, the CSV of every node's state and every link's tension
/// (core/io/sequence_csv.h), and the summary text — the end, every event with its located
/// time and trigger, each link's peak tension overall and per phase — in the case's units.

#include <ostream>
#include <string>
#include <vector>

#include "core/app/option_checks.h"
#include "core/io/toml_sequence.h"
#include "core/models/work_limits.h"
#include "core/sequence/sequence_runner.h"

namespace drogue::core::app {

/// The options of a sequence run that a front end takes.
struct SequenceRunRequest {
  double rtol = 1e-8;  ///< DP5(4) relative tolerance
  double atol = 1e-8;  ///< DP5(4) absolute tolerance
  models::WorkLimits limits;
  bool allow_any_table_path = false;  ///< table files anywhere (core/io/input_file.h)
  /// The pair's --added-mass-terms (core::AddedMassTermsFromName's forms) where they apply to
  /// a sequence canopy's apparent mass (core/multibody/canopy_apparent_mass.h): "listing"
  /// (ṁ_a at constant density, the default) or "density-rate" (ṁ_a gains m_a·ρ̇/ρ; the 1962
  /// atmosphere). coupling and inertia-rates (so complete) need a lateral mass at an arm and
  /// apparent inertias, which an isotropic canopy has not: refused, naming the option.
  std::string added_mass_terms = "listing";
  /// Every beaded riser resolved throughout (SequenceOptions::reduce_risers = false).
  bool resolve_risers = false;
};

/// What a sequence run gives: the case as read, the options it ran with, how it ended (the
/// link peaks on the integration in result.peaks, ListSequenceNames' order).
struct SequenceCaseRun {
  io::SequenceCaseFile file;
  sequence::SequenceOptions options;
  sequence::SequenceResult result;
};

/// Refuses the options of the 1974 pair, which a sequence run has no use for, naming the
/// first: `model` "legacy", then each of `given` (keys: "dt1", "case", "double_trig",
/// "integrator", "apparent_mass_rates", "euler", "decelerator_damping", "added_mass_terms")
/// in order. Throws InputError "PATH: OPTION does not apply …".
void RefusePairOptions(const std::string& path, const std::string& model,
                       const std::vector<std::string>& given, OptionStyle style);

/// Refuses the options of a sequence run on the 1974 pair's case at `path`, which has no
/// risers: `resolve_risers` set throws InputError "PATH: OPTION applies to a sequence case …".
void RefuseSequenceOptions(const std::string& path, bool resolve_risers, OptionStyle style);

/// Sets `--added-mass-terms` `name` on every canopy of `sequence` (SequenceRunRequest::
/// added_mass_terms); InputError naming the option and the value where it does not apply.
void ApplyAddedMassTerms(const std::string& path, const std::string& name, OptionStyle style,
                         sequence::SequenceCase* sequence);

/// Runs the sequence case at `path`, writing its CSV to `csv_path` (empty: none; created at
/// the first row, so a case refused before its run leaves no file). InputError naming the
/// option (in `style`) or the file's item before any row; `report_path` (empty: none) is
/// only checked against the inputs and the CSV, the caller writes it. A run failing part-way
/// is returned (result.end = kError) with its rows written.
SequenceCaseRun RunSequenceCaseFile(const std::string& path, const SequenceRunRequest& request,
                                    const std::string& csv_path, const std::string& report_path,
                                    OptionStyle style);

/// The summary of a sequence run, in the case's units: the end, every event with its time
/// and trigger, the peak tension of each link (found on the integration, not at rows) and its
/// time, overall and in each phase it was present in.
void PrintSequenceRunSummary(std::ostream& out, const SequenceCaseRun& run);

/// The end's name in the summary: "t_end", "floor altitude" or "error".
const char* SequenceEndName(sequence::SequenceEnd end);

}  // namespace drogue::core::app
