#include "core/sweep/sequence_kept_trajectories.h"

#include <cmath>
#include <filesystem>
#include <memory>

#include "core/io/sequence_csv.h"
#include "core/models/error.h"
#include "core/sweep/kept_trajectories.h"

using drogue::core::models::InputError;

namespace drogue::core::sweep {

namespace mb = multibody;

std::vector<double> LargestLinkPeaks(const PreparedSequenceSweep& p,
                                     const std::vector<SequenceSampleResult>& results) {
  const std::vector<SequenceMetricInfo>& info = p.metrics.metrics();
  std::vector<double> peaks;
  for (const SequenceSampleResult& r : results) {
    double peak = std::nan("");
    if (r.metrics) {
      for (std::size_t m = 0; m < info.size(); ++m) {
        const double v = (*r.metrics)[m];
        if (info[m].name.rfind("peak_tension.", 0) == 0 && std::isfinite(v) &&
            !(v <= peak)) {
          peak = v;
        }
      }
    }
    peaks.push_back(peak);
  }
  return peaks;
}

std::vector<std::int64_t> SelectKeptSequenceSamples(const PreparedSequenceSweep& prepared,
                                                    const std::vector<SequenceSampleResult>& results,
                                                    std::int64_t k,
                                                    const std::vector<std::int64_t>& indices) {
  return SelectHighest(LargestLinkPeaks(prepared, results), k, indices);
}

std::vector<std::string> WriteKeptSequenceTrajectories(const PreparedSequenceSweep& p,
                                                       const SequenceSweepOptions& options,
                                                       const std::vector<std::int64_t>& samples,
                                                       const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  for (std::int64_t i : samples) {
    sequence::SequenceCase c;
    try {
      c = SampleSequence(p, i);
    } catch (const InputError&) {
      continue;
    }
    const std::string path = (fs::path(dir) / ("sample_" + std::to_string(i) + "_sequence.csv")).string();
    // OutputError (the writer's) names the file.
    io::SequenceCsvWriter csv(path, c, p.base.units);
    try {
      // A failure part-way is in the result; the rows so far stay written.
      sequence::RunSequence(c, options.run, [&](const sequence::SequenceRow& row) { csv.Write(row); });
    } catch (const InputError&) {  // refused by the validation: the header only
    }
    csv.Close();
    paths.push_back(path);
  }
  return paths;
}

}  // namespace drogue::core::sweep
