#include "tools/drogue/sweep_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "core/io/sweep_spec.h"
#include "core/models/error.h"
#include "core/sweep/envelopes.h"
#include "core/io/toml_sequence.h"
#include "core/sweep/kept_trajectories.h"
#include "core/sweep/sequence_sweep.h"
#include "core/sweep/sweep_outputs.h"
#include "core/sweep/sweep_report.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"
#include "core/sweep/sweep_until.h"
#include "tools/drogue/exit_codes.h"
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

core::sweep::SweepModel ParseModel(const std::string& name) {
  if (name == "quaternion") return core::sweep::SweepModel::kQuaternion;
  if (name == "legacy") return core::sweep::SweepModel::kLegacy;
  if (name == "both") return core::sweep::SweepModel::kBoth;
  throw core::InputError("--model " + name + ": expected quaternion, legacy or both");
}

bool ProgressWanted(const std::string& mode) {
  if (mode == "always") return true;
  if (mode == "never") return false;
  if (mode == "auto") return isatty(fileno(stderr)) != 0;
  throw core::InputError("--progress " + mode + ": expected auto, always or never");
}

}  // namespace

CLI::App* RegisterSweepCommand(CLI::App& app, SweepOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "sweep", "Monte Carlo or grid sweep of a dispersion spec: per-sample metrics, statistics");
  sub->add_option("SPEC", options.spec_path, "Dispersion spec (*.toml)")->required();
  sub->add_option("-o,--output", options.output_dir,
                  "Output directory (created): samples.csv, summary.json, summary.txt")
      ->capture_default_str();
  sub->add_option("--threads", options.threads, "Worker threads")->capture_default_str();
  sub->add_option("--model", options.model, "quaternion, legacy or both")->capture_default_str();
  sub->add_option("--progress", options.progress,
                  "Progress bar on stderr: auto (when stderr is a terminal), always, never")
      ->capture_default_str();
  sub->add_flag("-q,--quiet", options.quiet, "Do not print summary.txt");
  sub->add_option("--keep", options.keep,
                  "Write the full trajectories of the K samples with the highest peak TENS "
                  "(DIR/trajectories/sample_<i>_<model>.csv)");
  sub->add_option("--keep-index", options.keep_index, "Also keep these samples (I,J,...)")
      ->delimiter(',');
  sub->add_flag("--no-envelopes", options.no_envelopes,
                "Metrics only: no envelopes.csv (the samples keep no time series)");
  sub->add_flag("--no-plots", options.no_plots, "Do not draw the PNG plots");
  sub->add_flag("--sensitivities", options.sensitivities,
                "Exact derivatives (ceres::Jet through the RK4 run, central differences "
                "beside) of peak_TENS, min_Z, max_OMYBE at the base case for the spec's "
                "sensitivities keys (default: scale.tether.spring, tether.CCRIT)");
  sub->add_option("--python", options.python,
                  "Python interpreter with matplotlib for the plots (default: $DROGUE_PYTHON, "
                  "/usr/bin/python3, python3)");
  sub->add_option("--until", options.until,
                  "Run the spec's samples in blocks until the upper tolerance bound of a "
                  "percentile of the peak tension is within a width of it, e.g. "
                  "P99.865:0.9:2% (the spec's samples are the budget)");
  sub->add_option("--until-block", options.until_block, "Samples per block with --until")
      ->capture_default_str();
  AddWorkLimitOptions(sub, &options.limits);
  return sub;
}

namespace {

/// samples.csv, summary.json, summary.txt (and envelopes.csv when `envelopes`) into `dir`.
void WriteSweepTexts(const SweepOptions& options, const fs::path& dir,
                     const core::sweep::SweepTexts& texts, bool envelopes) {
  {
    std::ofstream csv(dir / "samples.csv");
    csv << texts.samples_csv;
    std::ofstream json(dir / "summary.json");
    json << texts.summary_json;
    std::ofstream txt(dir / "summary.txt");
    txt << texts.summary_txt;
    if (!csv || !json || !txt) throw core::InputError("-o " + options.output_dir + ": cannot write the outputs");
  }
  if (envelopes) {
    std::ofstream env(dir / "envelopes.csv");
    env << texts.envelopes_csv;
    if (!env) throw core::InputError("-o " + options.output_dir + ": cannot write envelopes.csv");
  }
}

/// The end of either kind of sweep: summary.txt printed, the failures' exit code, the plots.
int FinishSweep(const SweepOptions& options, const fs::path& dir, const std::string& summary_txt,
                std::size_t failed, std::size_t total) {
  if (!options.quiet) std::cout << summary_txt;
  if (failed > 0) {
    std::cerr << "drogue sweep: " << failed << " of " << total
              << " samples failed (listed in " << (dir / "summary.txt").string() << ")\n";
    return 3;
  }
  if (options.no_plots) return 0;
  std::string cmd;
  const PlotOutcome plots = DrawPlots(options.python, "plot_sweep.py", dir.string(), &cmd);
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

/// A sweep whose base is a recovery-sequence case (core/sweep/sequence_sweep.h): the
/// multibody formulation only, metrics without envelopes, kept trajectories or sensitivities.
int RunSequenceSweepCommand(const SweepOptions& options, const core::io::SweepSpec& spec,
                            bool progress) {
  const auto refuse = [&](const std::string& option, const std::string& why) {
    throw core::InputError(option + ": " + why + " (the base " + spec.base_case_path +
                           " is a sequence case)");
  };
  if (options.model != "quaternion") refuse("--model " + options.model, "a sequence case runs the multibody (quaternion) formulation only");
  if (options.keep != 0 || !options.keep_index.empty()) refuse("--keep", "kept trajectories are for a 1974 pair case");
  if (options.sensitivities) refuse("--sensitivities", "the exact derivatives are for a 1974 pair case");
  const core::sweep::PreparedSequenceSweep prepared = core::sweep::PrepareSequenceSweep(spec);
  const fs::path dir(options.output_dir);
  CreateOutputDirectory(options.output_dir);
  core::sweep::SequenceSweepOptions run;
  run.threads = options.threads;
  run.run.limits = options.limits;
  ProgressBar bar(progress);
  run.progress = [&bar](std::int64_t done, std::int64_t total) { bar.Update(done, total); };
  const std::vector<core::sweep::SequenceSampleResult> results = core::sweep::RunSequenceSweep(prepared, run);
  const core::sweep::SweepTexts texts = core::sweep::RenderSequenceSweepOutputs(spec, prepared, results);
  WriteSweepTexts(options, dir, texts, false);
  std::size_t failed = 0;
  for (const core::sweep::SequenceSampleResult& r : results) failed += r.ok ? 0 : 1;
  return FinishSweep(options, dir, texts.summary_txt, failed, results.size());
}

/// --until's rule, on the peak tension of the model the sweep runs first.
core::sweep::StopRule UntilRule(const std::string& text, core::sweep::SweepModel model) {
  core::sweep::StopRule rule = core::sweep::ParseStopRule(text, "--until");
  rule.metric = (core::sweep::RunsQuaternion(model) ? "quaternion" : "legacy") + std::string(".peak_TENS");
  return rule;
}

}  // namespace

int RunSweepCommand(const SweepOptions& options) {
  try {
    const core::sweep::SweepModel model = ParseModel(options.model);
    if (options.threads < 1) {
      throw core::InputError("--threads " + std::to_string(options.threads) + ": must be at least 1");
    }
    const bool progress = ProgressWanted(options.progress);
    const core::io::SweepSpec spec = core::io::ReadSweepSpec(options.spec_path);
    bool sequence = false;
    try {
      sequence = core::io::IsSequenceCaseFile(spec.base_case_path);
    } catch (const core::InputError&) {
      // An unreadable base is reported by the pair-case reader, as before sequence cases.
    }
    if (sequence) return RunSequenceSweepCommand(options, spec, progress);
    const core::sweep::PreparedSweep prepared = core::sweep::PrepareSweep(spec);
    const fs::path dir(options.output_dir);
    CreateOutputDirectory(options.output_dir);

    if (options.keep < 0) throw core::InputError("--keep " + std::to_string(options.keep) + ": must not be negative");
    core::sweep::SweepRunOptions run =
        core::sweep::SweepRunOptionsFor(prepared, model, options.threads, !options.no_envelopes);
    run.quaternion.limits = options.limits;
    run.legacy.limits = options.limits;
    ProgressBar bar(progress);
    run.progress = [&bar](std::int64_t done, std::int64_t total) { bar.Update(done, total); };
    core::sweep::UntilOutcome until;
    if (options.until.empty()) {
      until.results = core::sweep::RunSweep(prepared.base, prepared.targets, prepared.design, run);
    } else {
      until = core::sweep::RunSweepUntil(spec, prepared, run, model,
                                         UntilRule(options.until, model), options.until_block);
    }
    const std::vector<core::sweep::SampleResult>& results = until.results;

    std::optional<core::sweep::Sensitivities> sensitivities;
    if (options.sensitivities) sensitivities = core::sweep::SpecSensitivities(spec, prepared);
    core::sweep::SweepOutcome outcome;
    outcome.sensitivities = sensitivities ? &*sensitivities : nullptr;
    outcome.spec = &spec;
    outcome.prepared = &prepared;
    outcome.model = model;
    outcome.results = &results;
    outcome.stopped = until.stopped;
    const core::sweep::SweepTexts texts = core::sweep::RenderSweepOutputs(outcome, run);
    WriteSweepTexts(options, dir, texts, !options.no_envelopes);
    const std::vector<std::int64_t> kept =
        core::sweep::SelectKeptSamples(results, model, options.keep, options.keep_index);
    if (!kept.empty()) {
      const fs::path tdir = dir / "trajectories";
      CreateOutputDirectory(tdir.string());
      const std::vector<std::string> paths =
          core::sweep::WriteKeptTrajectories(prepared, run, kept, tdir.string());
      if (!options.quiet) std::cout << "kept " << paths.size() << " trajectories in " << tdir.string() << "\n";
    }
    std::size_t failed = 0;
    for (const core::sweep::SampleResult& r : results) failed += r.ok ? 0 : 1;
    return FinishSweep(options, dir, texts.summary_txt, failed, results.size());
  } catch (...) {
    return ReportFailure("drogue sweep");
  }
}

}  // namespace drogue::tools
