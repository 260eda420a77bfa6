#include "core/sweep/kept_trajectories.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include "core/io/trajectory_csv.h"
#include "core/models/error.h"
#include "legacy_euler/simulation.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::models::OutputError;
using drogue::core::output::OutputRow;
using drogue::core::models::RunError;
using drogue::core::quaternion::RunQuaternion;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

using RowSink = std::function<void(const OutputRow&)>;

/// Runs `run` into the CSV at `path`. A run that fails part-way keeps its rows up to the
/// failure, as `drogue run` does; a case a model cannot build leaves its header only (the
/// error is in the sweep's outputs). A file that cannot be written (a full disk) is an
/// OutputError naming it, seen at the close at the latest.
void WriteTrajectory(const std::string& path, units::UnitSystem system,
                     const std::function<void(const RowSink&)>& run) {
  try {
    io::TrajectoryCsvWriter csv(path, system);
    try {
      run([&](const OutputRow& r) { csv.Write(r); });
    } catch (const InputError&) {
    }
    csv.Close();
  } catch (const RunError& e) {  // the writer's: its file could not be written
    throw OutputError(e.what());
  }
}

}  // namespace

void CheckKeptIndices(const std::vector<std::int64_t>& indices, std::int64_t samples) {
  for (std::int64_t i : indices) {
    if (i < 0 || i >= samples) {
      throw InputError("--keep-index " + std::to_string(i) + ": the sweep has samples 0.." +
                       std::to_string(samples - 1));
    }
  }
}

std::vector<std::int64_t> SelectHighest(const std::vector<double>& values, std::int64_t k,
                                        const std::vector<std::int64_t>& indices) {
  const auto n = static_cast<std::int64_t>(values.size());
  std::vector<std::pair<double, std::int64_t>> peaks;
  for (std::int64_t i = 0; i < n; ++i) {
    const double v = values[static_cast<std::size_t>(i)];
    if (std::isfinite(v)) peaks.emplace_back(v, i);
  }
  std::stable_sort(peaks.begin(), peaks.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::int64_t> out;
  for (std::size_t j = 0; j < peaks.size() && static_cast<std::int64_t>(j) < k; ++j) {
    out.push_back(peaks[j].second);
  }
  CheckKeptIndices(indices, n);
  for (std::int64_t i : indices) {
    if (std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  }
  return out;
}

std::vector<std::int64_t> SelectKeptSamples(const std::vector<SampleResult>& results,
                                            SweepModel model, std::int64_t k,
                                            const std::vector<std::int64_t>& indices) {
  std::vector<double> peaks;
  for (const SampleResult& r : results) {
    const std::optional<MetricValues>& v = RunsQuaternion(model) ? r.quaternion : r.legacy;
    peaks.push_back(v ? (*v)[kPeakTens] : std::nan(""));
  }
  return SelectHighest(peaks, k, indices);
}

std::vector<std::string> WriteKeptTrajectories(const PreparedSweep& p,
                                               const SweepRunOptions& options,
                                               const std::vector<std::int64_t>& samples,
                                               const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  for (std::int64_t i : samples) {
    Case c;
    try {
      c = SampleCase(p.base, p.targets, p.design, i);
    } catch (const InputError&) {
      continue;
    }
    const std::string stem = (fs::path(dir) / ("sample_" + std::to_string(i) + "_")).string();
    if (RunsQuaternion(options.model)) {
      paths.push_back(stem + "quaternion.csv");
      WriteTrajectory(paths.back(), c.units, [&](const RowSink& sink) {
        RunQuaternion(c, options.quaternion, sink);
      });
    }
    if (RunsLegacy(options.model)) {
      paths.push_back(stem + "legacy.csv");
      WriteTrajectory(paths.back(), c.units, [&](const RowSink& sink) {
        legacy_euler::RunLegacy(c, options.legacy, sink);
      });
    }
  }
  return paths;
}

}  // namespace drogue::core::sweep
