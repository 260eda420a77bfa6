// Tests core/sweep/sweep_report.h on hand-made sample results (no runs but the base case's,
// for the circular reference): a failed run's metrics are censored at its bound and listed
// with its time; a circular metric of a part of a sweep is the whole's bit for bit; ρ is not
// given for a metric whose spread is rounding; the summary says in words what n cannot
// support.
#include "core/sweep/sweep_report.h"

#include <cmath>
#include <cstring>
#include <sstream>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/sweep/sweep_setup.h"

namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

constexpr int kSamples = 20;

// The sample case, 20 samples of one input; the runs are replaced by hand-made results.
const char* kSpec = R"(
[sweep]
base = "sample_54ft_drogue.toml"
samples = 20
seed = 3
[[sweep.parameters]]
key = "initial.OMYBE"
distribution = "uniform"
min = -10
max = 10
)";

struct Fixture {
  io::SweepSpec spec = io::ParseSweepSpec(kSpec, std::string(DROGUE_DATA_DIR) + "/sample");
  PreparedSweep prepared = PrepareSweep(spec);
  std::vector<SampleResult> results;

  Fixture() {
    for (int i = 0; i < kSamples; ++i) {
      MetricValues v;
      v.fill(std::nan(""));
      v[kPeakTens] = 1000.0 * (i + 1);            // [N]
      v[kMaxOmx] = 1.0 + i;                       // [rad/s]: a spread worth ranking
      v[kMaxOmz] = 1e-20 * (i % 7);               // [rad/s]: rounding beside it
      v[kMinZ] = 100.0 * (i + 1);                 // [m]
      SampleResult r;
      r.quaternion = v;
      results.push_back(r);
    }
  }
  SweepOutcome Outcome(const std::vector<SampleResult>* r) const {
    SweepOutcome o;
    o.spec = &spec;
    o.prepared = &prepared;
    o.model = SweepModel::kQuaternion;
    o.results = r;
    return o;
  }
};

const MetricStatistics& Find(const std::vector<MetricStatistics>& all, const std::string& name) {
  for (const MetricStatistics& m : all) {
    if (m.name == name) return m;
  }
  throw std::runtime_error("no metric " + name);
}

TEST(SweepReport, AFailedRunIsCensoredAtItsBoundAndListedWithItsTime) {
  Fixture f;
  // Sample 19 overran the tether table: its tension had passed 50 000 N at T = 1.5 s.
  f.results[19] = SampleResult{};
  f.results[19].ok = false;
  f.results[19].error = "quaternion: tether: elongation past the table";
  f.results[19].quaternion_failure = RunFailure{1.5, 50000.0};
  const SweepOutcome o = f.Outcome(&f.results);
  const std::vector<MetricStatistics> stats = SummarizeMetrics(o);
  const MetricSummary& tens = Find(stats, "quaternion.peak_TENS").summary;
  EXPECT_EQ(tens.count, 19u);
  EXPECT_EQ(tens.failed, 1u);
  // n = 20 with the failure at 50 000 N: P95 at h = 18.05 lies between the 19th value
  // (19 000 N) and the bound: "at least" 19 000 + 0.05·31 000 N, in lbf.
  const double expected =
      units::FromSi(19000.0 + 0.05 * 31000.0, units::Dimension::kForce, units::UnitSystem::kEnglish);
  EXPECT_EQ(tens.percentile_estimates[2].standing, Standing::kAtLeast);
  EXPECT_NEAR(tens.percentile_estimates[2].value, expected, 1e-9 * expected);  // a few ulp
  // Another metric of the failed run has no bound: its P95 is decided by +inf.
  const MetricSummary& om = Find(stats, "quaternion.max_OMXBE").summary;
  EXPECT_EQ(om.failed, 1u);
  EXPECT_EQ(om.percentile_estimates[2].standing, Standing::kUnbounded);
  // min_Z's tail is the low one: the failure at -inf decides P1 only, which 20 samples do
  // not support anyway.
  const MetricSummary& z = Find(stats, "quaternion.min_Z").summary;
  EXPECT_EQ(z.tail, Tail::kLower);
  EXPECT_EQ(z.percentile_estimates[1].standing, Standing::kValue);
  std::ostringstream text;
  WriteSummaryText(text, o);
  EXPECT_NE(text.str().find("sample 19 (at T = 1.5 s): quaternion: tether:"), std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("≥"), std::string::npos);
  EXPECT_NE(text.str().find("20 samples cannot support P99.865"), std::string::npos);
  std::ostringstream json;
  WriteSummaryJson(json, o);
  EXPECT_NE(json.str().find("\"t_s\": 1.5"), std::string::npos);
  EXPECT_NE(json.str().find("\"standing\": \"at_least\""), std::string::npos);
}

TEST(SweepReport, CircularMetricOfAPartIsTheWholesBitForBit) {
  Fixture f;
  // ψ at the peak around ±180°, as a planar case's 180° rounds either way: the whole's
  // circular mean is near 180°, the part {0, 1}'s near −179°, so unwrapping about either
  // mean puts the part's values 360° apart from the whole's.
  const double psi_deg[kSamples] = {-179, -178.5, 179, 178, 177.5, 179.5, 178.2, 177,
                                    176, 179.9, 178.8, 177.7, 176.6, 175.5, 179.1, 178.1,
                                    177.1, 176.1, 175.1, 174.1};
  for (int i = 0; i < kSamples; ++i) {
    (*f.results[static_cast<std::size_t>(i)].quaternion)[kPeakPsi] = psi_deg[i] * units::kPi / 180;
  }
  const std::vector<SampleResult> part(f.results.begin(), f.results.begin() + 2);
  const std::vector<MetricColumn> whole_cols = MetricColumns(f.Outcome(&f.results));
  const std::vector<MetricColumn> part_cols = MetricColumns(f.Outcome(&part));
  for (std::size_t c = 0; c < whole_cols.size(); ++c) {
    for (std::size_t i = 0; i < part.size(); ++i) {
      EXPECT_EQ(std::memcmp(&whole_cols[c].values[i], &part_cols[c].values[i], sizeof(double)), 0)
          << whole_cols[c].name << " sample " << i << ": " << whole_cols[c].values[i] << " vs "
          << part_cols[c].values[i];
    }
  }
}

TEST(SweepReport, NoRankCorrelationForASpreadBelowResolution) {
  Fixture f;
  const SweepOutcome o = f.Outcome(&f.results);
  for (const MetricCorrelations& m : RankCorrelations(o)) {
    if (m.metric == "quaternion.max_OMZBE") {
      EXPECT_TRUE(m.below_resolution);
      EXPECT_TRUE(std::isnan(m.rho[0]));
    }
    if (m.metric == "quaternion.max_OMXBE") {
      EXPECT_FALSE(m.below_resolution);
      EXPECT_FALSE(std::isnan(m.rho[0]));
    }
  }
}

}  // namespace
}  // namespace drogue::core::sweep
