// The 1974 freeze at θ = ±90°: within EPSI of the singularity the forebody accelerations are
// held (FROZEN = 1), TNINY counts DT at every SUBR call there, and the run passes vertical.
// The sample booster pitches through vertical twice in its 5 s run (at ≈ 1.75 s and 4.7 s).

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/output/output_schema.h"
#include "legacy_euler/simulation.h"

namespace drogue::legacy_euler {
namespace {

core::models::Case SampleCase() {
  return core::io::ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck")
      .at(0);
}

TEST(FreezeWindowTest, SampleRunPassesVerticalWithHeldAccelerations) {
  const core::models::Case c = SampleCase();
  std::vector<core::output::OutputRow> rows;
  const RunSummary s = RunLegacy(c, LegacyOptions{}, [&](const core::output::OutputRow& r) {
    rows.push_back(r);
  });
  ASSERT_EQ(s.reason, EndReason::kTime) << s.error;
  ASSERT_GE(s.windows.size(), 1u);
  for (const FreezeWindow& w : s.windows) {
    EXPECT_GT(w.frozen_evaluations, 0);
    EXPECT_LT(w.t_enter, w.t_exit);
    // The true window (interpolated crossings) overlaps the SUBR-resolution one.
    EXPECT_LE(w.true_enter, w.t_exit);
    EXPECT_GE(w.true_exit, w.t_enter);
    // Each SUBR call inside adds DT (DT1/5 there: the ETA1 cut is active around EPSI):
    // TNINY is a whole number of DT1/5 increments and exceeds the true time spent inside.
    const double dt = s.dt1 / 5.0;
    EXPECT_NEAR(w.tniny / dt, std::round(w.tniny / dt), 1e-9);
    EXPECT_GT(w.tniny, w.true_exit - w.true_enter);
  }
  // The listing counts about four SUBR calls per step, so TNINY ≈ 4× the true time; allow
  // 2–6× for the entry and exit steps' partial counts.
  EXPECT_GT(s.tniny, 2.0 * s.true_frozen_time);
  EXPECT_LT(s.tniny, 6.0 * s.true_frozen_time);
  // Rows flagged FROZEN are those inside the window (1974 single-precision sine).
  int frozen_rows = 0;
  for (const auto& r : rows) {
    const double w = 1.0 - std::abs(std::sin(static_cast<float>(r[core::output::col::THEE])));
    if (r[core::output::col::FROZEN] == 1.0) {
      ++frozen_rows;
      EXPECT_LT(w, c.control.epsi) << "T = " << r[core::output::col::T];
    } else {
      EXPECT_GE(w, c.control.epsi) << "T = " << r[core::output::col::T];
    }
  }
  EXPECT_GT(frozen_rows, 0);
}

TEST(FreezeWindowTest, HeldEulerAccelerationsStayConstantInsideTheWindow) {
  const core::models::Case c = SampleCase();
  std::vector<core::output::OutputRow> rows;
  RunLegacy(c, LegacyOptions{}, [&](const core::output::OutputRow& r) { rows.push_back(r); });
  // Consecutive FROZEN rows print the same held θ̈ (OPOS = 1 holds all six accelerations).
  int pairs = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][core::output::col::FROZEN] == 1.0 && rows[i - 1][core::output::col::FROZEN] == 1.0) {
      EXPECT_EQ(rows[i][core::output::col::THEDDE], rows[i - 1][core::output::col::THEDDE]);
      EXPECT_EQ(rows[i][core::output::col::ZDD], rows[i - 1][core::output::col::ZDD]);
      ++pairs;
    }
  }
  EXPECT_GT(pairs, 0) << "the sample should hold accelerations over at least two rows";
}

TEST(FreezeWindowTest, WithoutTheWindowTheRunStillPassesButNothingIsHeld) {
  core::models::Case c = SampleCase();
  c.control.epsi = 0.0;  // 1 − |sin θ| < 0 never holds
  const RunSummary s = RunLegacy(c, LegacyOptions{}, [](const core::output::OutputRow&) {});
  EXPECT_TRUE(s.windows.empty());
  EXPECT_EQ(s.tniny, 0.0);
}

}  // namespace
}  // namespace drogue::legacy_euler
