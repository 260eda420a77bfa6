#include "tools/drogue/sweep_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>

#include "core/app/sweep_request.h"
#include "core/io/input_file.h"
#include "core/io/sweep_spec.h"
#include "core/io/toml_case.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/sweep/envelopes.h"
#include "core/sweep/kept_trajectories.h"
#include "core/sweep/sample_pool.h"
#include "core/sweep/sequence_sweep.h"
#include "core/sweep/sweep_checkpoint.h"
#include "core/sweep/sweep_outputs.h"
#include "core/sweep/sweep_report.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"
#include "core/sweep/sweep_until.h"
#include "tools/drogue/exit_codes.h"
#include "tools/drogue/interrupt_signals.h"
#include "tools/drogue/output_directory.h"
#include "tools/drogue/option_checks.h"
#include "tools/drogue/plotting.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// The progress line on stderr: "[#####.....]  412/1000  41 %  830 /s  ETA 0.7 s".
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled), start_(Clock::now()) {}
  void Update(std::int64_t done, std::int64_t total) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    // Redraw at most every 0.1 s (and at the end): a terminal is slower than a sample.
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / std::max<std::int64_t>(total, 1));
    std::fprintf(stderr, "\r[%s%s] %lld/%lld %3d %%  %.0f /s  ETA %.1f s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(),
                 static_cast<long long>(done), static_cast<long long>(total),
                 static_cast<int>(100 * done / std::max<std::int64_t>(total, 1)), rate, eta);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  Clock::time_point start_;
  Clock::time_point last_{};
};

constexpr core::app::OptionStyle kStyle = core::app::OptionStyle::kCommandLine;

/// The sweep's options as core/app checks them and the pipelines take them.
core::app::SweepRequest SweepRequestOf(const SweepOptions& o) {
  core::app::SweepRequest r = o.request;
  r.envelopes = !o.no_envelopes;
  if (o.sensitivities != SweepOptions::kNotGiven) {
    if (o.sensitivities == "all-samples") {
      r.sensitivities_all_samples = true;
    } else if (!o.sensitivities.empty() && o.sensitivities != "base") {
      throw core::models::InputError("--sensitivities " + o.sensitivities +
                                     ": expected all-samples, base or no value");
    }
    r.sensitivities = true;
  }
  return r;
}

bool ProgressWanted(const std::string& mode) {
  if (mode == "always") return true;
  if (mode == "never") return false;
  if (mode == "auto") return isatty(fileno(stderr)) != 0;
  throw core::models::InputError("--progress " + mode + ": expected auto, always or never");
}

}  // namespace

CLI::App* RegisterSweepCommand(CLI::App& app, SweepOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "sweep", "Monte Carlo or grid sweep of a dispersion spec: per-sample metrics, statistics");
  sub->add_option("SPEC", options.spec_path, "Dispersion spec (*.toml)")->required();
  sub->add_option("-o,--output", options.output_dir,
                  "Output directory (created): samples.csv, summary.json, summary.txt")
      ->capture_default_str();
  sub->add_option("--threads", options.request.threads, "Worker threads")->capture_default_str();
  sub->add_option("--model", options.request.model, "quaternion, legacy or both")->capture_default_str();
  sub->add_option("--progress", options.progress,
                  "Progress bar on stderr: auto (when stderr is a terminal), always, never")
      ->capture_default_str();
  sub->add_flag("-q,--quiet", options.quiet, "Do not print summary.txt");
  sub->add_option("--keep", options.request.keep,
                  "Write the full trajectories of the K samples with the highest peak TENS "
                  "(DIR/trajectories/sample_<i>_<model>.csv)");
  sub->add_option("--keep-index", options.request.keep_index, "Also keep these samples (I,J,...)")
      ->delimiter(',');
  sub->add_flag("--no-envelopes", options.no_envelopes,
                "Metrics only: no envelopes.csv (the samples keep no time series)");
  sub->add_flag("--no-plots", options.no_plots, "Do not draw the PNG plots");
  sub->add_option("--added-mass-terms", options.request.added_mass_terms,
                  "A sequence sweep's canopies: listing (default) or density-rate, as drogue run")
      ->capture_default_str();
  sub->add_flag("--resolve-risers", options.request.resolve_risers,
                "A sequence sweep: every sample's beaded risers resolved throughout, as drogue "
                "run --resolve-risers");
  sub->add_flag("--resume", options.resume,
                "Continue an interrupted sweep in DIR (same spec, base case and options): run "
                "only the samples its checkpoint does not hold");
  sub->add_option("--sensitivities", options.sensitivities,
                "[all-samples] Exact derivatives (ceres::Jet through the RK4 run, central differences "
                "beside) of every metric at the base case (with all-samples: also at every "
                "sample, exact only, and a linearized importance ranking beside rho) for the spec's "
                "sensitivities keys (default: the spec's parameters; keys outside the Jet "
                "parameter block, e.g. masses, get central differences only, labelled so); a sequence "
                "spec: central differences of perturbed runs of every sequence metric (default: "
                "the spec's parameters)")
      ->expected(0, 1);
  sub->add_option("--python", options.python,
                  "Python interpreter with matplotlib for the plots (default: $DROGUE_PYTHON, "
                  "/usr/bin/python3, python3)");
  sub->add_option("--until", options.until,
                  "Run the spec's samples in blocks until the upper tolerance bound of a "
                  "percentile of the peak tension is within a width of it, e.g. "
                  "P99.865:0.9:2% (the spec's samples are the budget)");
  sub->add_option("--until-block", options.until_block, "Samples per block with --until")
      ->capture_default_str();
  AddWorkLimitOptions(sub, &options.request.limits);
  return sub;
}

namespace {

/// Writes `text` to `path`, checked after the close: a full disk shows at the flush, which
/// the close makes. OutputError naming the path.
void WriteOutputFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw core::models::OutputError(path.string() + ": cannot be opened for writing");
  out << text;
  out.close();
  if (!out) throw core::models::OutputError(path.string() + ": write failed (disk full or I/O error)");
}

/// The files a sweep writes into -o DIR (checked against the spec and the base before the run).
std::vector<std::string> SweepFileNames() {
  return {"samples.csv", "summary.json", "summary.txt", "envelopes.csv",
          core::sweep::kCheckpointFileName};
}

/// samples.csv, summary.json, summary.txt (and envelopes.csv when it has one) into `dir`.
void WriteSweepTexts(const fs::path& dir, const core::sweep::SweepTexts& texts) {
  WriteOutputFile(dir / "samples.csv", texts.samples_csv);
  WriteOutputFile(dir / "summary.json", texts.summary_json);
  WriteOutputFile(dir / "summary.txt", texts.summary_txt);
  if (!texts.envelopes_csv.empty()) WriteOutputFile(dir / "envelopes.csv", texts.envelopes_csv);
}

std::string Number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

/// What a sweep's samples depend on besides their index, named as the user gives it:
/// --resume refuses a folder whose samples had another.
core::sweep::CheckpointKey SweepKey(const SweepOptions& options, const std::string& base_text,
                                    std::int64_t samples, bool envelopes) {
  return {{"the spec's contents (FNV-1a)",
           core::sweep::TextHash(core::io::ReadInputFile(options.spec_path, "the sweep spec"))},
          {"the base case (FNV-1a)", core::sweep::TextHash(base_text)},
          {"samples", std::to_string(samples)},
          {"--model", options.request.model},
          {"--no-envelopes", envelopes ? "no" : "yes"},
          {"--max-steps", Number(options.request.limits.max_steps)},
          {"--max-rows", Number(options.request.limits.max_rows)}};
}

/// The interruption and the pool's notices of one sweep command.
struct SweepSession {
  InterruptSignals signals;
  core::sweep::PoolControl Control() {
    core::sweep::PoolControl c;
    c.stop = [this]() { return signals.requested(); };
    c.fewer_threads = [](int created, int asked) {
      std::cerr << "drogue sweep: --threads " << asked << ": only " << created
                << " threads could be created (a process or memory limit); running on " << created
                << "\n";
    };
    return c;
  }
};

/// With --resume, the samples the folder's checkpoint holds (restored); then the rest, run
/// by run_from(first). Stopped by a signal, fewer than `total`.
template <typename Result, typename Restore, typename RunFrom>
std::vector<Result> RunOrResume(const SweepOptions& options, const fs::path& dir,
                                const core::sweep::CheckpointKey& key, std::int64_t total,
                                const Restore& restore, const RunFrom& run_from) {
  std::vector<Result> results;
  if (options.resume) {
    for (const core::sweep::StoredSample& s :
         core::sweep::ReadCheckpoint((dir / core::sweep::kCheckpointFileName).string(), key)) {
      results.push_back(restore(s));
    }
  }
  if (static_cast<std::int64_t>(results.size()) < total) {
    std::vector<Result> rest = run_from(static_cast<std::int64_t>(results.size()));
    results.insert(results.end(), std::make_move_iterator(rest.begin()),
                   std::make_move_iterator(rest.end()));
  }
  return results;
}

/// The end of a sweep a signal cut short: the checkpoint (for --resume), the outputs of the
/// samples that ran marked as interrupted, exit 128 + the signal's number.
template <typename Result>
int FinishInterrupted(const fs::path& dir, const core::sweep::CheckpointKey& key,
                      const std::vector<Result>& results, core::sweep::SweepTexts texts,
                      int signal, std::int64_t total) {
  std::vector<core::sweep::StoredSample> stored;
  stored.reserve(results.size());
  for (const Result& r : results) stored.push_back(core::sweep::StoreSample(r));
  core::sweep::WriteCheckpoint((dir / core::sweep::kCheckpointFileName).string(), key, stored);
  const auto done = static_cast<std::int64_t>(results.size());
  core::sweep::MarkInterrupted(&texts, {SignalName(signal), done, total});
  WriteSweepTexts(dir, texts);
  std::cerr << "drogue sweep: interrupted by " << SignalName(signal) << ": " << done << " of "
            << total << " samples ran; their outputs are in " << dir.string()
            << " (the same command with --resume runs the rest)\n";
  return InterruptedExitCode(signal);
}

/// The end of a sweep whose every sample ran: no checkpoint left (the folder is that of an
/// uninterrupted sweep).
void RemoveCheckpoint(const fs::path& dir) {
  std::error_code ec;
  fs::remove(dir / core::sweep::kCheckpointFileName, ec);
  if (ec) throw core::models::OutputError((dir / core::sweep::kCheckpointFileName).string() + ": cannot be removed (" + ec.message() + ")");
}

/// The plot script, started as soon as the output folder exists so that matplotlib loads
/// while the samples run (PlotJob); none with --no-plots.
std::unique_ptr<PlotJob> StartPlots(const SweepOptions& options, const fs::path& dir) {
  if (options.no_plots) return nullptr;
  return std::make_unique<PlotJob>(options.python, "plot_sweep.py", dir.string());
}

/// The end of either kind of sweep: summary.txt printed, the failures' exit code, the plots.
int FinishSweep(const SweepOptions& options, const fs::path& dir, const std::string& summary_txt,
                std::size_t failed, std::size_t total, const InterruptSignals& signals,
                PlotJob* plot_job) {
  if (!options.quiet) std::cout << summary_txt;
  if (signals.requested()) {  // after the last sample: the outputs are whole
    std::cerr << "drogue sweep: interrupted by " << SignalName(signals.signal())
              << " after every sample ran: the outputs are complete; no plots drawn\n";
    return InterruptedExitCode(signals.signal());
  }
  if (failed > 0) {
    std::cerr << "drogue sweep: " << failed << " of " << total
              << " samples failed (listed in " << (dir / "summary.txt").string() << ")\n";
    return 3;
  }
  if (plot_job == nullptr) return 0;  // --no-plots
  std::string cmd;
  const PlotOutcome plots = plot_job->Draw(&cmd);
  if (plots == PlotOutcome::kNoBackend) {
    std::cerr << "drogue sweep: no plotting backend: "
              << (options.python.empty() ? std::string("python3") : options.python)
              << " with matplotlib was not found (install python3-matplotlib, or pass "
                 "--python PY or set DROGUE_PYTHON; --no-plots skips the plots). The outputs "
                 "are written.\n";
    return 4;
  }
  if (plots == PlotOutcome::kFailed) {
    std::cerr << "drogue sweep: the plot script failed (" << cmd << "); the outputs are written.\n";
    return 4;
  }
  return 0;
}

/// A sweep whose base is a recovery-sequence case: core/app/sweep_request.h's stages, the
/// command line's checkpoint, signals and plots around them.
int RunSequenceSweepCommand(const SweepOptions& options, const core::io::SweepSpec& spec,
                            bool progress) {
  if (!options.until.empty()) {
    throw core::models::InputError("--until: for a 1974 pair case (the base " + spec.base_case_path +
                           " is a sequence case)");
  }
  const core::app::SweepRequest request = SweepRequestOf(options);
  core::app::SequenceSweepPlan plan = core::app::PrepareSequenceSweepRequest(spec, request, kStyle);
  const fs::path dir(options.output_dir);
  CreateOutputDirectory(options.output_dir, SweepFileNames(), {options.spec_path, spec.base_case_path});
  const std::unique_ptr<PlotJob> plots = StartPlots(options, dir);
  const std::int64_t total = plan.prepared.design.samples;
  const core::sweep::CheckpointKey key = SweepKey(
      options, core::io::ReadInputFile(spec.base_case_path, "the base case"), total, request.envelopes);
  SweepSession session;
  plan.run.pool = session.Control();
  ProgressBar bar(progress);
  plan.run.progress = [&bar](std::int64_t done, std::int64_t count) { bar.Update(done, count); };
  const std::size_t metric_count = plan.prepared.metrics.metrics().size();
  const std::size_t envelope_columns = plan.prepared.envelopes.columns().size();
  const std::vector<core::sweep::SequenceSampleResult> results =
      RunOrResume<core::sweep::SequenceSampleResult>(
          options, dir, key, total,
          [&](const core::sweep::StoredSample& s) {
            return core::sweep::RestoreSequenceSample(s, metric_count, plan.run, envelope_columns);
          },
          [&](std::int64_t first) { return core::sweep::RunSequenceSweep(plan.prepared, plan.run, first); });
  const bool interrupted = static_cast<std::int64_t>(results.size()) < total;
  // An interrupted sweep's outputs: no sensitivities (their runs would delay the checkpoint).
  core::app::SweepRequest render = request;
  render.sensitivities = request.sensitivities && !interrupted;
  const core::sweep::SweepTexts texts =
      core::app::RenderSequenceSweepRequest(spec, plan, results, render);
  if (interrupted) {
    return FinishInterrupted(dir, key, results, texts, session.signals.signal(), total);
  }
  WriteSweepTexts(dir, texts);
  RemoveCheckpoint(dir);
  if (request.keep > 0 || !request.keep_index.empty()) {
    const fs::path tdir = dir / "trajectories";
    CreateOutputDirectory(tdir.string());
    const std::vector<std::string> paths =
        core::app::KeepSequenceTrajectories(plan, results, request, tdir.string());
    if (!options.quiet) std::cout << "kept " << paths.size() << " trajectories in " << tdir.string() << "\n";
  }
  std::size_t failed = 0;
  for (const core::sweep::SequenceSampleResult& r : results) failed += r.ok ? 0 : 1;
  return FinishSweep(options, dir, texts.summary_txt, failed, results.size(), session.signals,
                     plots.get());
}

/// --until's rule, on the peak tension of the model the sweep runs first.
core::sweep::StopRule UntilRule(const std::string& text, core::sweep::SweepModel model) {
  core::sweep::StopRule rule = core::sweep::ParseStopRule(text, "--until");
  rule.metric = (core::sweep::RunsQuaternion(model) ? "quaternion" : "legacy") + std::string(".peak_TENS");
  return rule;
}

/// A sweep of a 1974 pair case.
int RunPairSweepCommand(const SweepOptions& options, const core::io::SweepSpec& spec,
                        core::sweep::SweepModel model, bool progress) {
  const core::sweep::PreparedSweep prepared = core::sweep::PrepareSweep(spec);
  const std::int64_t total = prepared.design.samples;
  core::sweep::CheckKeptIndices(options.request.keep_index, total);
  const fs::path dir(options.output_dir);
  CreateOutputDirectory(options.output_dir, SweepFileNames(), {options.spec_path, spec.base_case_path});
  const std::unique_ptr<PlotJob> plots = StartPlots(options, dir);
  const core::app::SweepRequest request = SweepRequestOf(options);
  // Before the samples: its errors (a case without a decelerator) cost no sweep.
  std::optional<core::sweep::Sensitivities> sensitivities;
  if (request.sensitivities) sensitivities = core::sweep::SpecSensitivities(spec, prepared);

  core::sweep::SweepRunOptions run =
      core::sweep::SweepRunOptionsFor(prepared, model, options.request.threads, !options.no_envelopes);
  run.quaternion.limits = options.request.limits;
  run.legacy.limits = options.request.limits;
  // The base as read and overridden (every table it refers to included), written out.
  const core::sweep::CheckpointKey key =
      SweepKey(options, core::io::WriteTomlCase(prepared.base).toml, total, !options.no_envelopes);
  SweepSession session;
  run.pool = session.Control();
  ProgressBar bar(progress);
  run.progress = [&bar](std::int64_t done, std::int64_t count) { bar.Update(done, count); };
  core::sweep::UntilOutcome until;
  if (options.until.empty()) {
    until.results = RunOrResume<core::sweep::SampleResult>(
        options, dir, key, total,
        [&](const core::sweep::StoredSample& s) { return core::sweep::RestoreSample(s, run); },
        [&](std::int64_t first) {
          return core::sweep::RunSweepRange(prepared.base, prepared.targets, prepared.design,
                                            first, total, run);
        });
  } else {
    // --until decides the sample count as it goes; a cut-short one resumes without it.
    if (options.resume) throw core::models::InputError("--resume: not with --until (resume the interrupted sweep without --until)");
    until = core::sweep::RunSweepUntil(spec, prepared, run, model, UntilRule(options.until, model),
                                       options.until_block);
  }
  const std::vector<core::sweep::SampleResult>& results = until.results;

  const bool cut_short =
      until.interrupted || (options.until.empty() && static_cast<std::int64_t>(results.size()) < total);
  // Every sample's derivatives: not for an interrupted sweep (they would delay its checkpoint).
  std::optional<core::sweep::SampleSensitivities> sample_sensitivities;
  if (request.sensitivities_all_samples && !cut_short) {
    sample_sensitivities = core::sweep::CalcSampleSensitivities(
        spec, prepared, results, request.threads);
  }
  core::sweep::SweepOutcome outcome;
  outcome.sensitivities = sensitivities ? &*sensitivities : nullptr;
  outcome.sample_sensitivities = sample_sensitivities ? &*sample_sensitivities : nullptr;
  outcome.spec = &spec;
  outcome.prepared = &prepared;
  outcome.model = model;
  outcome.results = &results;
  outcome.stopped = until.stopped;
  const core::sweep::SweepTexts texts = core::sweep::RenderSweepOutputs(outcome, run);
  if (cut_short) return FinishInterrupted(dir, key, results, texts, session.signals.signal(), total);
  WriteSweepTexts(dir, texts);
  RemoveCheckpoint(dir);
  const std::vector<std::int64_t> kept =
      core::sweep::SelectKeptSamples(results, model, options.request.keep, options.request.keep_index);
  if (!kept.empty()) {
    const fs::path tdir = dir / "trajectories";
    CreateOutputDirectory(tdir.string());
    const std::vector<std::string> paths =
        core::sweep::WriteKeptTrajectories(prepared, run, kept, tdir.string());
    if (!options.quiet) std::cout << "kept " << paths.size() << " trajectories in " << tdir.string() << "\n";
  }
  std::size_t failed = 0;
  for (const core::sweep::SampleResult& r : results) failed += r.ok ? 0 : 1;
  return FinishSweep(options, dir, texts.summary_txt, failed, results.size(), session.signals,
                     plots.get());
}


}  // namespace

int RunSweepCommand(const SweepOptions& options) {
  try {
    core::app::CheckSweepRequest(SweepRequestOf(options), kStyle);
    const core::sweep::SweepModel model = core::app::SweepModelOf(options.request.model, kStyle);
    const bool progress = ProgressWanted(options.progress);
    const core::io::SweepSpec spec = core::io::ReadSweepSpec(options.spec_path);
    if (core::app::IsSequenceSweep(spec)) return RunSequenceSweepCommand(options, spec, progress);
    core::app::RefusePairSweepOptions(options.request, spec.base_case_path, kStyle);
    return RunPairSweepCommand(options, spec, model, progress);
  } catch (...) {
    return ReportFailure("drogue sweep");
  }
}

}  // namespace drogue::tools
