#pragma once
/// @file
/// `drogue sweep SPEC.toml -o DIR [--threads N] [--model quaternion|legacy|both] [--progress
/// auto|always|never] [--keep K] [--keep-index I,J] [--no-envelopes] [--no-plots] [--resume]`
///
/// Runs every sample of a dispersion spec (core/io/sweep_spec.h) in-process on N threads
/// (core/sweep/sweep_runner.h) and writes into DIR samples.csv, summary.json and summary.txt
/// (core/sweep/sweep_report.h), envelopes.csv (core/sweep/envelopes.h), the trajectories of
/// the kept samples in DIR/trajectories/ (core/sweep/kept_trajectories.h) and the plots of
/// scripts/plot_sweep.py; summary.txt is also printed unless --quiet. A progress bar
/// (done/total, rate, ETA) goes to stderr when stderr is a terminal (--progress auto), never
/// into a pipe or a file.
///
/// A spec whose base is a recovery-sequence case (core/io/toml_sequence.h) runs the
/// multibody formulation (core/sweep/sequence_sweep.h) by core/app/sweep_request.h's stages:
/// the same files, envelopes.csv of the first body's altitude and every link's tension
/// (core/sweep/sequence_envelopes.h), --keep/--keep-index by the largest link peak into
/// DIR/trajectories/sample_<i>_sequence.csv, --sensitivities by central differences of
/// perturbed runs (core/sweep/sequence_sensitivity.h); --model legacy|both and --until are
/// refused (exit 2).
///
/// Exit codes: 0 every sample ran to its end; 2 bad use (a spec or base case that cannot be
/// read, a key the base case does not have, a bad option, an output directory that cannot
/// be created or written); 3 the sweep completed but one or more samples failed (a drawn
/// value the case rejects, or a run that failed part-way) — they are listed in the outputs,
/// which are written all the same; 4 the outputs are written but the plots could not be drawn
/// (no matplotlib: --no-plots skips them); 5 an output could not be written (a full disk),
/// naming the file; 130 / 143 SIGINT / SIGTERM stopped the sweep: the samples that ran are
/// written (summary.txt and summary.json say it was interrupted) with a checkpoint,
/// DIR/sweep_checkpoint.txt, from which `--resume` runs the rest, to outputs byte-identical
/// to an uninterrupted sweep's (core/sweep/sweep_checkpoint.h). --threads is 1 … 256; a
/// thread the system cannot create leaves the samples to those it could (said on stderr).

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/app/sweep_request.h"

namespace drogue::tools {

/// Options of `drogue sweep`: the sweep's own (core/app/sweep_request.h, shared with
/// drogue.sweep, defaults there) and the command line's output, progress, signals and plots.
struct SweepOptions {
  std::string spec_path;
  std::string output_dir = "sweep_out";
  /// --model, --threads, --sensitivities, --keep, --keep-index, --max-steps, --max-rows,
  /// --max-work (its `envelopes` is !no_envelopes, set by RunSweepCommand).
  core::app::SweepRequest request;
  std::string progress = "auto";      ///< auto (stderr is a terminal) | always | never
  bool quiet = false;                 ///< do not print summary.txt
  bool no_envelopes = false;          ///< metrics only: no envelopes.csv (and no band plot)
  bool no_plots = false;
  std::string python;                 ///< interpreter with matplotlib (plotting.h)
  bool resume = false;         ///< continue the interrupted sweep in output_dir
  std::string until;           ///< --until P:CONF:WIDTH (core/sweep/sweep_until.h); "" none
  std::int64_t until_block = 500;  ///< --until-block: samples per block
  /// --sensitivities [all-samples]: kNotGiven without the option, "" (or "base") for the
  /// base case's, "all-samples" for every sample's too (SweepRequestOf sets the request).
  std::string sensitivities = kNotGiven;
  static constexpr const char* kNotGiven = "(not given)";
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* RegisterSweepCommand(CLI::App& app, SweepOptions& options);

/// Runs it; returns the process exit code above (errors are printed on stderr).
int RunSweepCommand(const SweepOptions& options);

}  // namespace drogue::tools
