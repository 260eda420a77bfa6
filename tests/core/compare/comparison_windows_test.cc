// Every tumbling-booster case of data/cases/ through core/compare/comparison.h: the
// comparison finds every window the legacy run spent frozen — each window's span of FROZEN
// rows is reported, and no FROZEN row is left outside a reported window.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/compare/comparison.h"

namespace drogue::core::compare {
namespace {

namespace fs = std::filesystem;

TEST(ComparisonWindowsTest, EveryFrozenSpanOfEveryCaseIsAReportedWindow) {
  std::vector<fs::path> cases;
  for (const auto& e : fs::directory_iterator(fs::path(DROGUE_DATA_DIR) / "cases")) {
    if (e.path().extension() == ".toml") cases.push_back(e.path());
  }
  ASSERT_GE(cases.size(), 6u);
  ComparisonSettings settings;
  settings.error_factor = 0;  // windows only
  settings.attribute = false;
  for (const fs::path& path : cases) {
    SCOPED_TRACE(path.filename().string());
    const Comparison cmp = RunComparison(core::io::ReadCase(path.string()), settings);
    ASSERT_FALSE(cmp.failed());
    // Every case in data/cases/ passes vertical (tests/legacy_euler/through_vertical_cases_test).
    ASSERT_GE(cmp.divergence.windows.size(), 1u);
    EXPECT_EQ(cmp.divergence.windows.size(), cmp.legacy.windows.size());
    EXPECT_TRUE(cmp.divergence.unmatched_frozen_spans.empty());
    for (const auto& w : cmp.divergence.windows) {
      // The FROZEN column's view agrees with the run summary's window to one output row.
      ASSERT_TRUE(w.row_enter.has_value());
      ASSERT_TRUE(w.row_exit.has_value());
      const double row_dt = cmp.legacy.dt1;  // rows are at most one (possibly cut) step apart
      EXPECT_NEAR(*w.row_enter, w.window.t_enter, row_dt);
      EXPECT_NEAR(*w.row_exit, w.window.t_exit, row_dt);
    }
  }
}

}  // namespace
}  // namespace drogue::core::compare
