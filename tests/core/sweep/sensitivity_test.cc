// Tests core/sweep/sensitivity.h: the Jet derivatives of the sample's metrics with respect to
// the tether's load scale and CCRIT agree with central differences taken through the sweep's
// own overlay and RunQuaternion, and the values are the plain run's.

#include "core/sweep/sensitivity.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/error.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/sweep/case_overlay.h"
#include "core/sweep/run_metrics.h"

namespace drogue::core::sweep {
namespace {

/// Central differences at h = 1e-3 relative (sensitivity.cc): truncation h²·f'''/6 and the
/// run's rounding noise over h leave ~5e-6 of the derivative on the sample (measured); 1e-4
/// of the derivative's size (or 1e-6 of the metric, for a derivative near zero) is 20x that
/// and still far below any error a wrong seed or a missed term would make (the load scale's
/// derivative vs "scale.tether.load", which leaves PS out, differed by 200x).
constexpr double kCentralDifferenceTolerance = 1e-4;

/// The Jet's value is the double run's: the same arithmetic, to rounding in a different
/// evaluation order of a few Jet operations.
constexpr double kValueTolerance = 1e-9;

Case Sample(double ttt) {
  Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  c.control.ttt = ttt;  // past the snatch and its first peak
  return c;
}

TEST(SensitivityTest, JetAgreesWithCentralDifferences) {
  const Case c = Sample(1.0);
  const Sensitivities s = CalcSensitivities(c, SensitivityKeys());
  ASSERT_EQ(s.metrics.size(), static_cast<std::size_t>(kSensitivityMetricCount));
  MetricsAccumulator acc;
  RunQuaternion(c, QuaternionOptions{}, [&](const OutputRow& r) { acc.Observe(r); });
  const double values[] = {acc.values()[kPeakTens], acc.values()[kMinZ], acc.values()[kMaxOmy]};
  for (int k = 0; k < kSensitivityMetricCount; ++k) {
    const MetricSensitivity& m = s.metrics[static_cast<std::size_t>(k)];
    SCOPED_TRACE(SensitivityMetricName(static_cast<SensitivityMetric>(k)));
    EXPECT_NEAR(m.value, values[k], kValueTolerance * std::abs(values[k]));
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      SCOPED_TRACE(s.keys[i]);
      const double scale = std::max(std::abs(m.exact[i]), 1e-6 * std::abs(m.value));
      EXPECT_NEAR(m.exact[i], m.central[i], kCentralDifferenceTolerance * scale)
          << "exact " << m.exact[i] << " central " << m.central[i];
    }
  }
  // Not trivially equal: the peak tension depends on both, and the two derivatives are
  // different numbers (a Jet seeded wrongly would give one for both, or zero).
  const MetricSensitivity& peak = s.metrics[0];
  EXPECT_GT(std::abs(peak.exact[0]), 1e-3 * peak.value);
  EXPECT_NE(peak.exact[0], peak.exact[1]);
  EXPECT_NE(peak.exact[0], peak.central[0]);  // two computations, not one
}

TEST(SensitivityTest, UnsupportedKeyIsAnError) {
  EXPECT_THROW(CalcSensitivities(Sample(0.1), {"forebody.WT"}), InputError);
}


TEST(SensitivityTest, PeakTensionNearASwitchBetweenMaximaIsFlagged) {
  // The sample's tension has two competing maxima, at the snatch (~0.58 s) and at the
  // overinflation (~2.1 s). With the tether's spring scaled 1.38 the global peak sits where
  // the two trade places: the exact derivative (of one maximum) and the central difference
  // (whose ±h runs peak at different times) disagree, and the metric is flagged. At the base
  // spring (1.0) it is not: one maximum dominates, the derivatives agree (the test above).
  Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  const CaseOverlayTarget spring = CaseOverlayTarget::Resolve("scale.tether.spring", c);
  Case scaled = c;
  spring.Apply(scaled, 1.38);
  const Sensitivities near = CalcSensitivities(scaled, {"scale.tether.spring"});
  const MetricSensitivity& peak = near.metrics[0];
  EXPECT_TRUE(peak.near_switch);
  ASSERT_FALSE(peak.competing.empty());
  // The competing maximum is another time's, within 10 % of the global one.
  EXPECT_GT(std::abs(peak.competing[0].time - peak.time), 0.5);
  EXPECT_GE(peak.competing[0].value, (1 - kCompetingFraction) * peak.value);
  const Sensitivities base = CalcSensitivities(c, {"scale.tether.spring"});
  EXPECT_FALSE(base.metrics[0].near_switch);
}

}  // namespace
}  // namespace drogue::core::sweep
