// Tests core/sweep/kept_trajectories.h: the kept samples are the K highest peak TENS plus the
// chosen indices; each kept trajectory is its sample's (its peak TENS is the sweep's metric)
// and the same file whatever thread count ran the sweep.

#include "core/sweep/kept_trajectories.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/models/error.h"

using drogue::core::models::InputError;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

namespace fs = std::filesystem;

const char* kSpec = R"(
[sweep]
base = "sample_54ft_drogue.toml"
samples = 12
seed = 9
[sweep.set]
"control.TTT" = 0.7
[[sweep.parameters]]
key = "scale.decelerator.CCAP"
distribution = "normal"
mean = 1.0
sigma = 0.05
)";

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The largest value of column `name` in a trajectory CSV (case units).
double ColumnMax(const std::string& path, const std::string& name) {
  std::istringstream in(ReadText(path));
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  std::size_t index = 0, found = 0;
  for (; std::getline(header, cell, ','); ++index) {
    if (cell == name) found = index;
  }
  double best = -1e300;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (std::size_t i = 0; std::getline(row, cell, ','); ++i) {
      if (i == found) best = std::max(best, std::stod(cell));
    }
  }
  return best;
}

TEST(KeptTrajectoriesTest, HighestPeaksAndChosenIndicesSameForAnyThreadCount) {
  const PreparedSweep p =
      PrepareSweep(io::ParseSweepSpec(kSpec, std::string(DROGUE_DATA_DIR) + "/sample"));
  std::vector<std::string> texts;
  for (int threads : {1, 2}) {
    SweepRunOptions options;
    options.threads = threads;
    const std::vector<SampleResult> results = RunSweep(p.base, p.targets, p.design, options);
    const std::vector<std::int64_t> kept = SelectKeptSamples(results, options.model, 2, {5, 0});
    ASSERT_GE(kept.size(), 3u);
    // The first two are the two highest peaks, in order; then 5 and 0 unless already there.
    std::vector<double> peaks;
    for (const SampleResult& r : results) peaks.push_back((*r.quaternion)[kPeakTens]);
    std::vector<double> sorted = peaks;
    std::sort(sorted.rbegin(), sorted.rend());
    EXPECT_EQ(peaks.at(static_cast<std::size_t>(kept.at(0))), sorted.at(0));
    EXPECT_EQ(peaks.at(static_cast<std::size_t>(kept.at(1))), sorted.at(1));
    EXPECT_NE(std::find(kept.begin(), kept.end(), 5), kept.end());
    const fs::path dir = fs::path(::testing::TempDir()) / ("kept_" + std::to_string(threads));
    fs::create_directories(dir);
    const std::vector<std::string> paths = WriteKeptTrajectories(p, options, kept, dir.string());
    ASSERT_EQ(paths.size(), kept.size());
    // The file is its sample's: its peak TENS [lbf] is the sweep's metric (CSV rounding).
    const double lbf = units::FromSi(1.0, units::Dimension::kForce, p.base.units);
    EXPECT_NEAR(ColumnMax(paths[0], "TENS"), sorted[0] * lbf, 1e-6 * sorted[0] * lbf);
    std::string all;
    for (const std::string& path : paths) all += fs::path(path).filename().string() + ReadText(path);
    texts.push_back(all);
    EXPECT_THROW(SelectKeptSamples(results, options.model, 0, {12}), InputError);
  }
  EXPECT_EQ(texts[0], texts[1]);
}

}  // namespace
}  // namespace drogue::core::sweep
