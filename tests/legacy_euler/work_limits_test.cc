// Tests the legacy run's work limits and its every-step end (issue 9, defects 2 and 4): a
// case needing more steps or rows than the limits is refused before the run (DT1 = 1e-300
// never ended), a run that takes more steps than the limit ends with an error, and with an
// output interval longer than the run (DTP1 = 1e300) TTT and HHH still end it at the step
// where they first hold (it ran on to T = 32.8 s past TTT = 2 s and failed).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/error.h"
#include "core/output/output_schema.h"
#include "legacy_euler/simulation.h"

namespace drogue::legacy_euler {
namespace {

const std::string kFreeTumble =
    std::string(DROGUE_DATA_DIR) + "/cases/free_tumble_through_vertical.toml";

core::models::Case FreeTumble() { return core::io::ReadCases(kFreeTumble).at(0); }

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// The InputError message of a run, or "" when it is not refused.
std::string Refusal(const core::models::Case& c, const LegacyOptions& o) {
  try {
    RunLegacy(c, o, nullptr);
  } catch (const core::models::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LegacyWorkLimits, TinyDt1IsRefusedBeforeTheRun) {
  core::models::Case c = FreeTumble();  // OPDT = 0
  c.control.dt1 = 1e-300;
  const std::string m = Refusal(c, LegacyOptions{});
  EXPECT_TRUE(Has(m, "DT1 = 1e-300")) << m;
  EXPECT_TRUE(Has(m, "--max-steps")) << m;
}

TEST(LegacyWorkLimits, HugeTttIsRefusedBeforeTheRun) {
  core::models::Case c = FreeTumble();
  c.control.ttt = 1e300;
  const std::string m = Refusal(c, LegacyOptions{});
  EXPECT_TRUE(Has(m, "TTT = 1e+300")) << m;
  EXPECT_TRUE(Has(m, "--max-steps")) << m;
}

TEST(LegacyWorkLimits, TheLimitRaisesAndLowers) {
  const core::models::Case c = FreeTumble();  // TTT/DT1 = 200 nominal steps
  LegacyOptions o;
  o.limits.max_steps = 199;
  EXPECT_TRUE(Has(Refusal(c, o), "200 legacy steps")) << Refusal(c, o);
  o.limits.max_steps = 1000;
  EXPECT_EQ(Refusal(c, o), "");
  o.limits.max_rows = 100;
  EXPECT_TRUE(Has(Refusal(c, o), "--max-rows"));
}

TEST(LegacyWorkLimits, StepsBeyondTheLimitEndTheRunNamingTheOption) {
  // 200 nominal steps pass the check before the run, but the DT1/5 cut near θ = 90° takes
  // 252: the run ends with an error at the limit, its rows kept.
  const core::models::Case c = FreeTumble();
  LegacyOptions o;
  o.limits.max_steps = 200;
  std::size_t rows = 0;
  const RunSummary s = RunLegacy(c, o, [&](const core::output::OutputRow&) { ++rows; });
  EXPECT_EQ(s.reason, EndReason::kError);
  EXPECT_TRUE(Has(s.error, "--max-steps")) << s.error;
  EXPECT_EQ(s.steps, 201);
  EXPECT_EQ(rows, 201u);
}

TEST(LegacyWorkLimits, HugeDtp1EndsAtTheFirstStepPastTtt) {
  core::models::Case c = FreeTumble();  // TTT = 2 s, DT1 = 0.01 s
  c.control.dtp = 1e300;
  std::vector<double> t;
  const RunSummary s =
      RunLegacy(c, LegacyOptions{}, [&](const core::output::OutputRow& r) { t.push_back(r[core::output::col::T]); });
  EXPECT_EQ(s.reason, EndReason::kTime) << s.error;
  ASSERT_EQ(t.size(), 2u);  // T0 and the step where T > TTT first holds
  EXPECT_EQ(t.front(), c.control.t0);
  EXPECT_GT(s.t_end, c.control.ttt);
  EXPECT_LE(s.t_end, c.control.ttt + c.control.dt1);
}

TEST(LegacyWorkLimits, HugeDtp1EndsAtTheFirstStepBelowHhh) {
  core::models::Case c = FreeTumble();
  c.control.dtp = 1e300;
  c.control.ttt = 100.0;   // falls below HHH first (Z = 0 at about T = 21 s)
  c.control.hhh = 5000.0;  // [m] (SI in a Case): reached at about T = 9 s
  const RunSummary s = RunLegacy(c, LegacyOptions{}, nullptr);
  EXPECT_EQ(s.reason, EndReason::kAltitude) << s.error;
  EXPECT_LT(s.t_end, 21.0);
}

TEST(LegacyWorkLimits, ACoarseGridWithinTheRunKeepsTheListingsRowRule) {
  // DTP1 = 7: the interval 0.07 s ≤ TTT − T0, so the listing's rule holds: the run ends at
  // the first output row after T > TTT, a whole number of DTP1 steps from the last row.
  core::models::Case c = FreeTumble();
  c.control.dtp = 7;
  std::vector<double> t;
  const RunSummary s =
      RunLegacy(c, LegacyOptions{}, [&](const core::output::OutputRow& r) { t.push_back(r[core::output::col::T]); });
  EXPECT_EQ(s.reason, EndReason::kTime) << s.error;
  EXPECT_EQ(s.steps % 7, 0);
  EXPECT_EQ(static_cast<std::size_t>(s.steps / 7 + 1), t.size());
  EXPECT_GT(t.back(), c.control.ttt);
}

}  // namespace
}  // namespace drogue::legacy_euler
