#pragma once
/// @file
/// `drogue sweep` / drogue.sweep, once: the options both front ends take (checked here, named
/// in the front end's spelling, OptionStyle), which kind of sweep a spec is, and the stages of
/// a sweep of a recovery-sequence spec — prepare (the options it refuses, the grid of its
/// envelopes), the sensitivities, the outputs, the kept trajectories. The front ends keep
/// only what is theirs: the command line its progress bar, signals, checkpoint and plots;
/// Python its chunks.

#include <cstdint>
#include <string>
#include <vector>

#include "core/app/option_checks.h"
#include "core/io/sweep_spec.h"
#include "core/models/work_limits.h"
#include "core/sweep/sequence_sweep.h"
#include "core/sweep/sweep_outputs.h"
#include "core/sweep/sweep_runner.h"

namespace drogue::core::app {

/// The options of one sweep.
struct SweepRequest {
  std::string model = "quaternion";  ///< quaternion | legacy | both (a sequence: quaternion)
  int threads = 1;                   ///< 1 … kMaxSweepThreads
  bool envelopes = true;             ///< false: --no-envelopes / envelopes=False
  bool sensitivities = false;        ///< --sensitivities
  /// --sensitivities all-samples (sensitivities too): the exact derivatives at every sample
  /// and the linearized importance beside ρ (sweep/sample_sensitivities.h); a pair sweep
  /// running the quaternion model only.
  bool sensitivities_all_samples = false;
  std::int64_t keep = 0;             ///< --keep K (≥ 0)
  std::vector<std::int64_t> keep_index;  ///< --keep-index I,J
  models::WorkLimits limits;                 ///< each sample's run
  /// --added-mass-terms: a sequence sweep's canopies (ApplyAddedMassTerms, as `drogue run`);
  /// a pair sweep runs the listing's terms and refuses any other.
  std::string added_mass_terms = "listing";
  /// --resolve-risers: every sample's beaded risers resolved throughout, without the
  /// quasi-static reduction of settled risers (a sequence sweep; as `drogue run
  /// --resolve-risers`); a pair sweep refuses it.
  bool resolve_risers = false;
};

/// The sweep model named `name`; InputError "--model NAME: expected quaternion, legacy or
/// both" (Python: "model 'NAME': …").
sweep::SweepModel SweepModelOf(const std::string& name, OptionStyle style);

/// Throws InputError naming the first option of `request` out of its range (the model, the
/// thread count, a negative keep) before any file is read.
void CheckSweepRequest(const SweepRequest& request, OptionStyle style);

/// Refuses what only a sequence sweep takes (added_mass_terms other than "listing",
/// resolve_risers) for the pair spec whose base is `base_case_path`, naming the option.
void RefusePairSweepOptions(const SweepRequest& request, const std::string& base_case_path,
                            OptionStyle style);

/// Whether the spec's base is a recovery-sequence case (an unreadable base: false, so that
/// the pair-case reader reports it, as before sequence cases).
bool IsSequenceSweep(const io::SweepSpec& spec);

/// A sequence sweep ready to run: the prepared inputs and every sample's options.
struct SequenceSweepPlan {
  sweep::PreparedSequenceSweep prepared;
  sweep::SequenceSweepOptions run;
};

/// The base read and the samples designed (sweep::PrepareSequenceSweep); refuses a model
/// other than quaternion and --keep-index outside the sweep, naming the option.
SequenceSweepPlan PrepareSequenceSweepRequest(const io::SweepSpec& spec,
                                              const SweepRequest& request, OptionStyle style);

/// The outputs of a sequence sweep's results; with request.sensitivities the central
/// differences at the base (sweep/sequence_sensitivity.h) are computed here and added.
sweep::SweepTexts RenderSequenceSweepRequest(const io::SweepSpec& spec,
                                             const SequenceSweepPlan& plan,
                                             const std::vector<sweep::SequenceSampleResult>& results,
                                             const SweepRequest& request);

/// Reruns the kept samples (request.keep, request.keep_index) into `dir` (which exists);
/// returns the paths (none kept: none, and `dir` unused).
std::vector<std::string> KeepSequenceTrajectories(
    const SequenceSweepPlan& plan, const std::vector<sweep::SequenceSampleResult>& results,
    const SweepRequest& request, const std::string& dir);

}  // namespace drogue::core::app
