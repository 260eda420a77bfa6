// Tests that the through-vertical dispersion's failed legacy runs count in its tail: a tether
// table overrun carries its bound from the RunError to the sample's result and the summary
// (no message parsing), and a comparison whose half-step rerun failed attributes nothing and
// says which run failed (data/sweeps/through_vertical_freeze_dispersion.toml, --model both).
#include <cmath>

#include <gtest/gtest.h>

#include "core/compare/comparison.h"
#include "core/io/sweep_spec.h"
#include "core/models/units.h"
#include "core/sweep/sweep_report.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

using drogue::core::models::Case;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

const std::string kSpec = std::string(DROGUE_DATA_DIR) + "/sweeps/through_vertical_freeze_dispersion.toml";

PreparedSweep Prepare(io::SweepSpec* spec) {
  *spec = io::ReadSweepSpec(kSpec);
  return PrepareSweep(*spec);
}

TEST(Censoring, ThroughVerticalLegacyOverrunsCountInTheTail) {
  io::SweepSpec spec;
  const PreparedSweep prepared = Prepare(&spec);
  SweepRunOptions options;
  options.model = SweepModel::kBoth;
  // Samples 20 … 39: 24 and 28 overrun the legacy's load–strain table (the table's last load
  // PX = 2.66893e6 N = 600 000 lbf); the rest complete.
  const std::vector<SampleResult> r =
      RunSweepRange(prepared.base, prepared.targets, prepared.design, 20, 40, options);
  ASSERT_EQ(r.size(), 20u);
  for (const std::size_t k : {4u, 8u}) {
    ASSERT_TRUE(r[k].legacy_failure.has_value()) << r[k].error;
    EXPECT_NEAR(r[k].legacy_failure->tension_exceeded, 2.66893e6, 1e1);  // printed to 6 digits
    EXPECT_GT(r[k].legacy_failure->t, 1.7);
  }
  SweepOutcome o;
  o.spec = &spec;
  o.prepared = &prepared;
  o.model = SweepModel::kBoth;
  o.results = &r;
  for (const MetricStatistics& m : SummarizeMetrics(o)) {
    if (m.name != "legacy.peak_TENS") continue;
    EXPECT_EQ(m.summary.failed, 2u);
    EXPECT_EQ(m.summary.count, 18u);
    // n = 20 (20/21 reaches P95): P50 at h = 9.5 is the completed runs'; P95 at h = 18.05
    // lies between the two failures, at their bound 600 000 lbf and possibly above: "at
    // least". Dropping them, as before, put P95 among the completed runs (below 600 000).
    const Estimate& p95 = m.summary.percentile_estimates[2];
    EXPECT_EQ(p95.standing, Standing::kAtLeast);
    // PX printed to 6 digits in the message; the bound itself is exact: 5 lbf covers both.
    EXPECT_NEAR(p95.value, units::FromSi(2.66893e6, units::Dimension::kForce, units::UnitSystem::kEnglish), 5);
    EXPECT_EQ(m.summary.percentile_estimates[1].standing, Standing::kValue);
    EXPECT_LT(m.summary.max, 600000);  // the completed runs' largest
  }
}

TEST(Censoring, AFailedHalfStepRerunAttributesNothingAndIsNamed) {
  // Sample 116: the legacy at DT1 completes, its rerun at DT1/2 overruns the table at
  // T = 1.801 s. Its divergences outside a window are unattributed (a truncated rerun's
  // maximum is not a step-error measure), and the sweep's message names that rerun.
  io::SweepSpec spec;
  const PreparedSweep prepared = Prepare(&spec);
  const Case c = SampleCase(prepared.base, prepared.targets, prepared.design, 116);
  compare::ComparisonSettings settings;
  settings.error_factor = 0;  // as the sweep
  const compare::Comparison cmp = compare::RunComparison(c, settings);
  ASSERT_TRUE(cmp.half_step_legacy.has_value());
  ASSERT_EQ(cmp.half_step_legacy->reason, legacy_euler::EndReason::kError);
  ASSERT_TRUE(cmp.attribution.has_value());
  EXPECT_EQ(cmp.attribution->Count(compare::DivergenceCause::kLegacyStep), 0);
  EXPECT_GE(cmp.attribution->Count(compare::DivergenceCause::kUnattributed), 1);
  EXPECT_NE(compare::FailedRunMessage(cmp).find("the half-step legacy rerun (DT1/2) failed at T = 1.801"),
            std::string::npos)
      << compare::FailedRunMessage(cmp);
}

}  // namespace
}  // namespace drogue::core::sweep
