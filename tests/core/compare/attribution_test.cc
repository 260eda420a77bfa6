// Tests core/compare/attribution.h: the sample's tension divergence at the overinflation kink
// is the legacy's step error, a tumbling case's attitude divergence is its freeze window's
// (and what follows it), and the rules on hand-made divergences (a difference that does not
// shrink with the step is the formulation's).

#include "core/compare/attribution.h"

#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/compare/compare_report.h"
#include "core/compare/comparison.h"
#include "core/io/read_case.h"

namespace drogue::core::compare {
namespace {

const std::string kData = DROGUE_DATA_DIR;

std::size_t Index(Quantity q) { return static_cast<std::size_t>(q); }

Comparison Compare(const std::string& path) {
  ComparisonSettings settings;
  settings.error_factor = 0;  // the reference's error estimate is not what is tested
  return RunComparison(io::ReadCase(path), settings);
}

TEST(AttributionTest, SampleTensionAtTheOverinflationKinkIsLegacyStepError) {
  const Comparison cmp = Compare(kData + "/sample/sample_54ft_drogue.toml");
  ASSERT_TRUE(cmp.attribution.has_value());
  ASSERT_TRUE(cmp.half_step_legacy.has_value());  // the tension diverges outside a window
  const Attribution& a = *cmp.attribution;
  const auto& tension = a.quantities[Index(Quantity::kTension)];
  ASSERT_TRUE(tension.has_value());
  EXPECT_EQ(tension->cause, DivergenceCause::kLegacyStep);
  EXPECT_FALSE(tension->window.has_value());
  // Measured: x 4.3 from DT1 = 0.01 to 0.005 s.
  EXPECT_GE(*tension->shrink, kStepErrorShrink);
  EXPECT_EQ(a.Count(DivergenceCause::kLegacyStep), 1);
  EXPECT_EQ(a.Count(DivergenceCause::kFreezeWindow), 0);
  EXPECT_EQ(a.Count(DivergenceCause::kFormulation), 0);
  std::ostringstream text;
  CompareContext ctx;
  WriteTextReport(text, ctx, cmp.divergence, nullptr, &a);
  EXPECT_NE(text.str().find("OVERALL: DIVERGE (tension: legacy step error)"), std::string::npos)
      << text.str();
}

TEST(AttributionTest, NonplanarTumbleDivergesInItsFreezeWindow) {
  const Comparison cmp = Compare(kData + "/cases/free_tumble_nonplanar.toml");
  ASSERT_TRUE(cmp.attribution.has_value());
  const Attribution& a = *cmp.attribution;
  const auto& attitude = a.quantities[Index(Quantity::kAttitude)];
  ASSERT_TRUE(attitude.has_value());
  EXPECT_EQ(attitude->cause, DivergenceCause::kFreezeWindow);
  ASSERT_TRUE(attitude->window.has_value());
  EXPECT_EQ(*attitude->window, 0u);
  EXPECT_FALSE(attitude->follows_window);
  // The position error grows out of the window's attitude error: after it, not shrinking
  // with the step.
  const auto& position = a.quantities[Index(Quantity::kPosition)];
  ASSERT_TRUE(position.has_value());
  EXPECT_EQ(position->cause, DivergenceCause::kFreezeWindow);
  EXPECT_TRUE(position->follows_window);
  EXPECT_LT(*position->shrink, kStepErrorShrink);
  EXPECT_EQ(a.Count(DivergenceCause::kFormulation), 0);
  EXPECT_EQ(a.Count(DivergenceCause::kLegacyStep), 0);
}

/// A divergence with one diverging quantity (tension: max 10, threshold 1, first above at
/// t_exceed) and one window [1, 1.1] seen at the row t = 1.2.
Divergence Synthetic(double t_exceed) {
  Divergence d;
  QuantityStats& s = d.stats[Index(Quantity::kTension)];
  s.applicable = true;
  s.max = 10;
  s.threshold = 1;
  s.t_exceed = t_exceed;
  WindowReport w;
  w.window.t_enter = 1.0;
  w.window.t_exit = 1.1;
  w.t_after = 1.2;
  d.windows.push_back(w);
  return d;
}

Divergence HalfStep(double max) {
  Divergence d = Synthetic(0.5);
  d.stats[Index(Quantity::kTension)].max = max;
  return d;
}

TEST(AttributionTest, RulesOnHandMadeDivergences) {
  const std::size_t k = Index(Quantity::kTension);
  // Inside the window, to the first row after its exit: the window's, no rerun needed.
  for (double t : {1.0, 1.05, 1.2}) {
    const Divergence d = Synthetic(t);
    EXPECT_FALSE(NeedsHalfStepRun(d)) << t;
    const Attribution a = AttributeDivergence(d, 0.01, nullptr);
    EXPECT_EQ(a.quantities[k]->cause, DivergenceCause::kFreezeWindow) << t;
  }
  // Before the window: shrinks x 2 (first order) → step error; x 1.2 → formulation.
  const Divergence before = Synthetic(0.5);
  EXPECT_TRUE(NeedsHalfStepRun(before));
  const Divergence half_first_order = HalfStep(5.0), half_same = HalfStep(10.0 / 1.2);
  EXPECT_EQ(AttributeDivergence(before, 0.01, &half_first_order).quantities[k]->cause,
            DivergenceCause::kLegacyStep);
  EXPECT_EQ(AttributeDivergence(before, 0.01, &half_same).quantities[k]->cause,
            DivergenceCause::kFormulation);
  // No rerun: what is outside a window is the formulation's.
  EXPECT_EQ(AttributeDivergence(before, 0.01, nullptr).quantities[k]->cause,
            DivergenceCause::kFormulation);
  // An agreeing quantity is not attributed.
  Divergence agree = before;
  agree.stats[k].max = 0.5;
  EXPECT_FALSE(AttributeDivergence(agree, 0.01, nullptr).quantities[k].has_value());
}

}  // namespace
}  // namespace drogue::core::compare
