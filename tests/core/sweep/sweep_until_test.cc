// Tests core/sweep/sweep_until.h: the rule's parsing and its errors, a run that stops when the
// bound is reached (its samples the full sweep's, bit for bit) and one whose budget runs out.
#include "core/sweep/sweep_until.h"

#include <cstring>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/models/error.h"
#include "core/sweep/statistics.h"

using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

// The sample to 0.6 s (past the snatch), 100 samples of the overinflation.
const char* kSpec = R"(
[sweep]
base = "sample_54ft_drogue.toml"
samples = 100
seed = 11
[sweep.set]
"control.TTT" = 0.6
[[sweep.parameters]]
key = "inflation.PCT01"
distribution = "uniform"
min = 0.05
max = 0.15
)";

TEST(StopRule, ParsesAndNamesWhatIsWrong) {
  const StopRule r = ParseStopRule("P99.865:0.9:2%", "--until");
  EXPECT_EQ(r.quantile, 2u);
  EXPECT_EQ(r.confidence, 0u);
  EXPECT_DOUBLE_EQ(r.relative_width, 0.02);
  EXPECT_DOUBLE_EQ(ParseStopRule("P95:0.95:0.5", "--until").relative_width, 0.5);
  for (const char* bad : {"P99.865", "P98:0.9:2%", "P99:0.8:2%", "P99:0.9:-1%", "P99:0.9:x"}) {
    try {
      ParseStopRule(bad, "--until");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--until ") + bad), std::string::npos) << e.what();
    }
  }
}

TEST(SweepUntil, StopsWhenTheBoundIsWithinItsWidthWithTheFullSweepsSamples) {
  const io::SweepSpec spec = io::ParseSweepSpec(kSpec, std::string(DROGUE_DATA_DIR) + "/sample");
  const PreparedSweep prepared = PrepareSweep(spec);
  SweepRunOptions options;
  // P95 at 90 % needs 45 samples; with a width of 50 % any bound will do: blocks of 20 stop
  // after the third (60 samples).
  const UntilOutcome u = RunSweepUntil(spec, prepared, options, SweepModel::kQuaternion,
                                       ParseStopRule("P95:0.9:50%", "--until"), 20);
  ASSERT_EQ(u.results.size(), 60u);
  EXPECT_NE(u.stopped.find("stopped after 60 of 100 samples"), std::string::npos) << u.stopped;
  const std::vector<SampleResult> whole =
      RunSweepRange(prepared.base, prepared.targets, prepared.design, 0, 60, options);
  for (std::size_t i = 0; i < whole.size(); ++i) {
    ASSERT_TRUE(u.results[i].quaternion && whole[i].quaternion);
    EXPECT_EQ(std::memcmp(u.results[i].quaternion->data(), whole[i].quaternion->data(),
                          sizeof(MetricValues)),
              0)
        << "sample " << i;
  }
  // P99.865 cannot be bounded by 100 samples: the budget runs out, and the reason says so.
  const UntilOutcome all = RunSweepUntil(spec, prepared, options, SweepModel::kQuaternion,
                                         ParseStopRule("P99.865:0.9:2%", "--until"), 50);
  EXPECT_EQ(all.results.size(), 100u);
  EXPECT_NE(all.stopped.find("budget of 100 samples"), std::string::npos) << all.stopped;
  EXPECT_NE(all.stopped.find("needs n >= 1705"), std::string::npos) << all.stopped;
}

}  // namespace
}  // namespace drogue::core::sweep
