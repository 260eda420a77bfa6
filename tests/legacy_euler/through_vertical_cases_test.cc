// The tumbling-booster cases of data/cases/ do what their headers say they exercise: each
// passes θ = ±90° in the legacy run (a freeze window), the quaternion run covers the same
// span, and the case-specific property holds (repeated passages, off-plane passage, slack
// tether, drogue load).

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/models/units.h"
#include "legacy_euler/simulation.h"

namespace drogue::legacy_euler {
namespace {

struct Runs {
  core::models::Case c;
  RunSummary legacy;
  std::vector<core::output::OutputRow> rows;
  core::quaternion::RunSummary quaternion;
};

Runs RunBoth(const std::string& name) {
  Runs r;
  r.c = core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/cases/" + name);
  r.legacy = RunLegacy(r.c, LegacyOptions{}, [&](const core::output::OutputRow& row) {
    r.rows.push_back(row);
  });
  r.quaternion = core::quaternion::RunQuaternion(r.c, core::quaternion::QuaternionOptions{}, [](const core::output::OutputRow&) {});
  return r;
}

void ExpectCompleteRuns(const Runs& r) {
  EXPECT_EQ(r.legacy.reason, EndReason::kTime) << r.legacy.error;
  EXPECT_EQ(r.quaternion.reason, core::quaternion::EndReason::kTime) << r.quaternion.error;
  EXPECT_GE(r.legacy.windows.size(), 1u) << r.c.title << ": no passage through vertical";
}

TEST(ThroughVerticalCasesTest, DrogueLoadedPassage) {
  const Runs r = RunBoth("drogue_loaded_passage.toml");
  ExpectCompleteRuns(r);
  ASSERT_TRUE(r.c.decelerator.has_value());
  // The tether carries the drogue load through the passage.
  for (const auto& row : r.rows) {
    if (row[core::output::col::FROZEN] == 1.0) {
      EXPECT_GT(row[core::output::col::TENS], 0.0);
    }
  }
}

TEST(ThroughVerticalCasesTest, SlowAndFastPlanarFreeTumbles) {
  const Runs slow = RunBoth("free_tumble_slow_planar.toml");
  const Runs fast = RunBoth("free_tumble_fast_planar.toml");
  ExpectCompleteRuns(slow);
  ExpectCompleteRuns(fast);
  EXPECT_FALSE(slow.c.decelerator.has_value());
  // A slower passage spends longer in the window.
  EXPECT_GT(slow.legacy.true_frozen_time, 2.0 * fast.legacy.true_frozen_time);
  for (const Runs* r : {&slow, &fast}) {
    // Planar: Y stays zero up to rounding of terms like sin(0)·1e5 m.
    constexpr double kPlanarRoundingTol = 1e-9;  // [m]
    for (const auto& row : r->rows) EXPECT_NEAR(row[core::output::col::Y], 0.0, kPlanarRoundingTol);
  }
}

TEST(ThroughVerticalCasesTest, RepeatedPassages) {
  const Runs r = RunBoth("free_tumble_repeated.toml");
  ExpectCompleteRuns(r);
  EXPECT_GE(r.legacy.windows.size(), 3u);
}

TEST(ThroughVerticalCasesTest, NonPlanarPassageSwingsPsiAndPhi) {
  const Runs r = RunBoth("free_tumble_nonplanar.toml");
  ExpectCompleteRuns(r);
  double psi_max = 0, phi_max = 0;
  for (const auto& row : r.rows) {
    psi_max = std::max(psi_max, std::abs(row[core::output::col::PSIE]));
    phi_max = std::max(phi_max, std::abs(row[core::output::col::PHIE]));
  }
  // Near vertical ψ and φ are ill-defined and swing by large angles: > 90° each.
  EXPECT_GT(psi_max, core::models::units::kPi / 2);
  EXPECT_GT(phi_max, core::models::units::kPi / 2);
}

TEST(ThroughVerticalCasesTest, SlackTetherGoesTautAndSlack) {
  const Runs r = RunBoth("slack_tether_tumble.toml");
  ExpectCompleteRuns(r);
  int slack = 0, taut = 0;
  for (const auto& row : r.rows) (row[core::output::col::TENS] == 0.0 ? slack : taut)++;
  EXPECT_GT(slack, 0);
  EXPECT_GT(taut, 0);
  EXPECT_EQ(r.rows.front()[core::output::col::TENS], 0.0) << "slack at the start";
}

}  // namespace
}  // namespace drogue::legacy_euler
