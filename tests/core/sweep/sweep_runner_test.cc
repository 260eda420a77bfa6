// Tests core/sweep/sweep_runner.h: results are bit-identical for 1, 2 and 8 threads, a sample
// whose drawn value the case rejects (or whose run fails) is recorded and the rest complete,
// and the metrics follow the rows.
#include "core/sweep/sweep_runner.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/error.h"
#include "core/io/sweep_spec.h"
#include "core/io/toml_sequence.h"
#include "core/sweep/sequence_sweep.h"
#include "core/sweep/sweep_setup.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::RunQuaternion;
namespace col = drogue::core::output::col;

namespace drogue::core::sweep {
namespace {

const std::string kSample = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml";

// The sample to 0.4 s (past line stretch and the first tension peak of the snatch), 24
// samples, both formulations: a few tens of milliseconds per thread count.
const char* kSpec = R"(
[sweep]
base = "sample_54ft_drogue.toml"
samples = 24
seed = 42
latin_hypercube = true
[sweep.set]
"control.TTT" = 0.4
[[sweep.parameters]]
key = "inflation.PCT01"
distribution = "truncated-normal"
mean = 0.1
sigma = 0.03
min = 0.0
max = 0.2
[[sweep.parameters]]
key = "scale.decelerator.CCAP"
distribution = "normal"
mean = 1.0
sigma = 0.05
[[sweep.parameters]]
key = "initial.OMYBE"
distribution = "uniform"
min = -10
max = 10
)";

PreparedSweep Prepare(const std::string& text) {
  return PrepareSweep(io::ParseSweepSpec(text, std::string(DROGUE_DATA_DIR) + "/sample"));
}

/// Bitwise equality of two metric arrays (NaN equal to NaN of the same bits).
template <std::size_t N>
bool SameBits(const std::array<double, N>& a, const std::array<double, N>& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(SweepRunner, BitIdenticalForAnyThreadCount) {
  const PreparedSweep p = Prepare(kSpec);
  SweepRunOptions options;
  options.model = SweepModel::kBoth;
  std::vector<std::vector<SampleResult>> runs;
  for (int threads : {1, 2, 8}) {
    options.threads = threads;
    runs.push_back(RunSweep(p.base, p.targets, p.design, options));
  }
  ASSERT_EQ(runs[0].size(), 24u);
  for (std::size_t r = 1; r < runs.size(); ++r) {
    for (std::size_t i = 0; i < runs[0].size(); ++i) {
      const SampleResult& a = runs[0][i];
      const SampleResult& b = runs[r][i];
      ASSERT_EQ(a.ok, b.ok) << i;
      EXPECT_EQ(a.error, b.error);
      ASSERT_TRUE(a.quaternion && b.quaternion && a.legacy && b.legacy) << i << " " << a.error;
      EXPECT_TRUE(SameBits(*a.quaternion, *b.quaternion)) << "sample " << i;
      EXPECT_TRUE(SameBits(*a.legacy, *b.legacy)) << "sample " << i;
      ASSERT_TRUE(a.divergence && b.divergence) << i;
      EXPECT_TRUE(SameBits(*a.divergence, *b.divergence)) << "sample " << i;
    }
  }
  // The dispersion reaches the runs: the samples' peak tensions are not all one value.
  EXPECT_NE((*runs[0][0].quaternion)[kPeakTens], (*runs[0][1].quaternion)[kPeakTens]);
}

TEST(SweepRunner, RangeIsTheSameSamplesAsTheWholeSweep) {
  const PreparedSweep p = Prepare(kSpec);
  SweepRunOptions options;
  options.model = SweepModel::kBoth;
  const std::vector<SampleResult> all = RunSweep(p.base, p.targets, p.design, options);
  // Two chunks, the second on 2 threads: each result is the whole sweep's at its index.
  const std::vector<SampleResult> head = RunSweepRange(p.base, p.targets, p.design, 0, 7, options);
  options.threads = 2;
  const std::vector<SampleResult> tail = RunSweepRange(p.base, p.targets, p.design, 7, 24, options);
  ASSERT_EQ(head.size(), 7u);
  ASSERT_EQ(tail.size(), 17u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const SampleResult& r = i < 7 ? head[i] : tail[i - 7];
    ASSERT_TRUE(r.quaternion && r.legacy && all[i].quaternion) << i << " " << r.error;
    EXPECT_TRUE(SameBits(*r.quaternion, *all[i].quaternion)) << "sample " << i;
    EXPECT_TRUE(SameBits(*r.legacy, *all[i].legacy)) << "sample " << i;
  }
  EXPECT_TRUE(RunSweepRange(p.base, p.targets, p.design, 24, 24, options).empty());
  EXPECT_THROW(RunSweepRange(p.base, p.targets, p.design, 20, 25, options), InputError);
  EXPECT_THROW(RunSweepRange(p.base, p.targets, p.design, 5, 4, options), InputError);
}

TEST(SweepRunner, MetricsOfASampleMatchItsOwnRun) {
  const PreparedSweep p = Prepare(kSpec);
  SweepRunOptions options;
  const SampleResult r = RunSample(p.base, p.targets, p.design, 5, options);
  ASSERT_TRUE(r.ok) << r.error;
  // The same sample run directly: peak TENS and its time as RunQuaternion reports them.
  const Case c = SampleCase(p.base, p.targets, p.design, 5);
  const quaternion::RunSummary s = RunQuaternion(c, options.quaternion, [](const OutputRow&) {});
  EXPECT_EQ((*r.quaternion)[kPeakTens], s.peak_tens);
  EXPECT_EQ((*r.quaternion)[kPeakTensTime], s.peak_tens_time);
  EXPECT_EQ((*r.quaternion)[kEndTime], s.t_end);
  // Line stretch comes before the peak, the attitude there is finite, no freeze metric.
  EXPECT_LE((*r.quaternion)[kStretchTime], (*r.quaternion)[kPeakTensTime]);
  EXPECT_TRUE(std::isfinite((*r.quaternion)[kStretchTheta]));
  EXPECT_TRUE(std::isnan((*r.quaternion)[kFreezeWindows]));
}

// A sample's rows leave out the derivative's columns (RowColumns::kStateAndLoads): every
// metric is bit for bit the one from full rows, and an envelope of a left-out column (XDD)
// gets full rows.
TEST(SweepRunner, MetricsAndEnvelopesAreThoseOfFullRows) {
  const PreparedSweep p = Prepare(kSpec);
  SweepRunOptions options;
  options.envelope_grid = GridOf(p.base);
  options.envelope_columns = {col::TENS, col::XDD};
  const SampleResult r = RunSample(p.base, p.targets, p.design, 3, options);
  ASSERT_TRUE(r.ok) << r.error;
  const Case c = SampleCase(p.base, p.targets, p.design, 3);
  MetricsAccumulator full;
  RunQuaternion(c, options.quaternion, [&](const OutputRow& row) { full.Observe(row); });
  EXPECT_TRUE(SameBits(*r.quaternion, full.values()));
  ASSERT_FALSE(r.envelope.values().empty());
  for (std::size_t i = 1; i < r.envelope.values().size(); i += 2) {
    EXPECT_TRUE(std::isfinite(r.envelope.values()[i])) << "XDD at grid point " << i / 2;
  }
  // Without envelopes the lean rows give the same metrics.
  options.envelope_columns.clear();
  const SampleResult lean = RunSample(p.base, p.targets, p.design, 3, options);
  EXPECT_TRUE(SameBits(*lean.quaternion, full.values()));
}

// The examples in data/sweeps/ stay runnable: each spec reads and prepares, and its first
// sample runs (quaternion, metrics only).
TEST(SweepRunner, EveryExampleSpecPreparesAndItsFirstSampleRuns) {
  int specs = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(DROGUE_DATA_DIR) + "/sweeps")) {
    if (entry.path().extension() != ".toml") continue;
    ++specs;
    const io::SweepSpec spec = io::ReadSweepSpec(entry.path().string());
    if (io::IsSequenceCaseFile(spec.base_case_path)) {  // a sequence sweep: its own runner
      const SequenceSampleResult r = RunSequenceSample(PrepareSequenceSweep(spec), 0, {});
      EXPECT_TRUE(r.ok) << entry.path() << ": " << r.error;
      continue;
    }
    const PreparedSweep p = PrepareSweep(spec);
    const SampleResult r = RunSample(p.base, p.targets, p.design, 0, SweepRunOptions{});
    EXPECT_TRUE(r.ok) << entry.path() << ": " << r.error;
    ASSERT_TRUE(r.quaternion) << entry.path();
    EXPECT_GT((*r.quaternion)[kPeakTens], 0.0) << entry.path();
  }
  EXPECT_GE(specs, 2);
}

/// The legacy sweep's samples whose 4th parameter (the one each test appends to kSpec)
/// satisfies `rejected` are recorded as rejected, the error starting with `prefix` and
/// holding `detail`; the others run. Both kinds occur.
template <class Rejected>
void ExpectRejectedWhere(const std::vector<SampleResult>& results, const SampleDesign& design,
                         Rejected rejected, const std::string& prefix, const std::string& detail) {
  int rejected_count = 0, ok = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (rejected(design.value(static_cast<std::int64_t>(i), 3))) {
      ++rejected_count;
      EXPECT_FALSE(results[i].ok);
      EXPECT_EQ(results[i].error.find(prefix), 0u) << results[i].error;
      EXPECT_NE(results[i].error.find(detail), std::string::npos) << results[i].error;
      EXPECT_FALSE(results[i].legacy);
    } else {
      ++ok;
      EXPECT_TRUE(results[i].ok) << results[i].error;
      EXPECT_TRUE(results[i].legacy);
    }
  }
  EXPECT_GT(rejected_count, 0);
  EXPECT_GT(ok, 0);
}

TEST(SweepRunner, RejectedSampleIsRecordedAndTheRestComplete) {
  // CCRIT must not be negative: a normal about 0.01 with σ = 0.02 draws negatives often.
  std::string text = kSpec;
  text += R"(
[[sweep.parameters]]
key = "tether.CCRIT"
distribution = "normal"
mean = 0.01
sigma = 0.02
)";
  const PreparedSweep p = Prepare(text);
  SweepRunOptions options;
  options.model = SweepModel::kLegacy;
  options.threads = 2;
  const std::vector<SampleResult> results = RunSweep(p.base, p.targets, p.design, options);
  ExpectRejectedWhere(results, p.design, [](double ccrit) { return ccrit < 0; },
                      "rejected: tether.CCRIT = -", "");
}

TEST(SweepRunner, RunErrorIsRecorded) {
  // A zero RK4 step cannot be run: every sample's quaternion model fails with its message,
  // the legacy model still runs.
  const PreparedSweep p = Prepare(kSpec);
  SweepRunOptions options;
  options.model = SweepModel::kBoth;
  options.quaternion.dt = 0.0;
  const SampleResult r = RunSample(p.base, p.targets, p.design, 0, options);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.find("quaternion: "), 0u) << r.error;
  EXPECT_FALSE(r.quaternion);
  EXPECT_TRUE(r.legacy);
}

TEST(SweepRunner, BothComparesAndKeepsTheLegacyMetrics) {
  const PreparedSweep p = Prepare(kSpec);
  SweepRunOptions both, legacy;
  both.model = SweepModel::kBoth;
  legacy.model = SweepModel::kLegacy;
  const SampleResult rb = RunSample(p.base, p.targets, p.design, 3, both);
  const SampleResult rl = RunSample(p.base, p.targets, p.design, 3, legacy);
  ASSERT_TRUE(rb.ok && rl.ok) << rb.error << rl.error;
  ASSERT_TRUE(rb.divergence.has_value());
  // The comparison's legacy run is the legacy run: the same metrics to the bit.
  EXPECT_TRUE(SameBits(*rb.legacy, *rl.legacy));
  // Its divergence is the comparison's, measured by drogue compare's machinery.
  const Case c = SampleCase(p.base, p.targets, p.design, 3);
  compare::ComparisonSettings settings;
  settings.error_factor = 0;
  const compare::Comparison cmp = compare::RunComparison(c, settings);
  const auto k = static_cast<std::size_t>(compare::Quantity::kTension);
  EXPECT_EQ((*rb.divergence)[k], cmp.divergence.stats[k].max);
  EXPECT_GT((*rb.divergence)[k], 0.0);
}

TEST(SweepRunner, BothCountsFreezeCausedDivergences) {
  // The non-planar free tumble diverges in its freeze window (core/compare/attribution_test);
  // dispersed in its roll rate it still does, in every sample.
  const PreparedSweep p = PrepareSweep(io::ParseSweepSpec(R"(
[sweep]
base = "free_tumble_nonplanar.toml"
samples = 3
seed = 1
[[sweep.parameters]]
key = "initial.OMXBE"
distribution = "uniform"
min = 9
max = 11
)", std::string(DROGUE_DATA_DIR) + "/cases"));
  SweepRunOptions options;
  options.model = SweepModel::kBoth;
  options.threads = 2;
  for (const SampleResult& r : RunSweep(p.base, p.targets, p.design, options)) {
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(r.divergence.has_value());
    EXPECT_GT((*r.divergence)[kDivergingFreeze], 0.0);
    EXPECT_EQ((*r.divergence)[kDivergingStep], 0.0);
    EXPECT_GT((*r.divergence)[kWindowAttitudeAtExit], 0.0);
  }
}

TEST(SweepRunner, BaseWithoutTheKeyIsAnError) {
  std::string text = kSpec;
  const std::string from = "sample_54ft_drogue.toml";
  text.replace(text.find(from), from.size(), "../cases/free_tumble_slow_planar.toml");
  // The single-body case has no [inflation]: the first parameter is named.
  try {
    Prepare(text);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "sweep.parameters[1].key: inflation.PCT01: the base case has no [inflation]"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepRunner, SampleThatBreaksARelationIsRejectedAndTheRestComplete) {
  // TTT drawn around the base's TO = 0: each value passes its own checks (TTT may be any
  // number), but a TTT at or below TO is a case neither reader accepts. Before, such a
  // sample ran as it was (one row, reported as a success).
  std::string text = kSpec;
  const std::string set = "[sweep.set]\n\"control.TTT\" = 0.4\n";
  ASSERT_NE(text.find(set), std::string::npos);
  text.replace(text.find(set), set.size(), "");
  text += R"(
[[sweep.parameters]]
key = "control.TTT"
distribution = "uniform"
min = -0.3
max = 0.3
)";
  const PreparedSweep p = Prepare(text);
  ASSERT_EQ(p.base.control.t0, 0.0);
  SweepRunOptions options;
  options.model = SweepModel::kLegacy;
  options.threads = 2;
  const std::vector<SampleResult> results = RunSweep(p.base, p.targets, p.design, options);
  ExpectRejectedWhere(results, p.design, [](double ttt) { return ttt <= 0; },
                      "rejected: TTT = ", "must be greater than TO = 0");
}

TEST(SweepRunner, ReefedStageAboveTheFullOneIsARejectedSample) {
  // Issue 24: SPR1 (the reefed stage's area) drawn above SPR2 = 2290.203 ft² (the full one)
  // was a sample whose run failed ("legacy: inflation: …"); it is refused before the run
  // by the check the models build their inflation with, as other rejected samples are.
  std::string text = kSpec;
  text += R"(
[[sweep.parameters]]
key = "inflation.SPR1"
distribution = "uniform"
min = 1800.0
max = 2600.0
)";
  const PreparedSweep p = Prepare(text);
  SweepRunOptions options;
  options.model = SweepModel::kLegacy;
  options.threads = 2;
  const std::vector<SampleResult> results = RunSweep(p.base, p.targets, p.design, options);
  ExpectRejectedWhere(results, p.design, [](double spr1) { return spr1 > 2290.203; },
                      "rejected: inflation: SPR[2] = ", "a reefed stage must not end smaller than it starts");
}

}  // namespace
}  // namespace drogue::core::sweep
