// Tests core/sweep/sensitivity.h for every metric of a pair sweep (run_metrics.h): the Jet
// run's values are the plain run's, its derivatives agree with central differences of the
// plain run (RunQuaternion through the sweep's overlay) for keys that move no kink, each
// extremum over time gets its competing extrema, and a metric without a derivative says why.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/case.h"
#include "core/models/units.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/sweep/case_overlay.h"
#include "core/sweep/run_metrics.h"
#include "core/sweep/sensitivity.h"

using drogue::core::models::Case;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RunQuaternion;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

Case Sample() {
  return io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
}

std::string NameOf(std::size_t k) { return std::string(Metrics()[k].name); }

/// The Jet's value is the double run's: the same laws, to rounding in a different order of
/// a few operations (|F| from body axes, TB as the total less the weight's couple): 1e-9,
/// as sensitivity_test.cc's kValueTolerance.
constexpr double kValueTolerance = 1e-9;

/// Central differences at 1e-3 relative agree with the Jet to ~5e-6 of the derivative away
/// from a switch (sensitivity_test.cc); 1e-4 of the derivative (or 1e-6 of the metric's
/// magnitude per unit of the key, for a derivative near zero) is far below what a dropped
/// or flipped term gives (100 %, 200 %).
constexpr double kCentralTolerance = 1e-4;

TEST(SensitivityMetricsTest, EveryMetricDifferentiatedOrSaysWhyNot) {
  Case c = Sample();
  c.control.ttt = 1.0;  // the snatch and its first peak, as sensitivity_test's JetAgrees…
  const std::vector<std::string> keys = {"scale.tether.spring", "tether.CCRIT",
                                         "scale.decelerator.CCAP", "forebody.WT", "forebody.S"};
  const Sensitivities s = CalcSensitivities(c, keys);
  ASSERT_EQ(s.metrics.size(), kNumMetrics);
  MetricsAccumulator acc;
  RunQuaternion(c, QuaternionOptions{}, [&](const OutputRow& r) { acc.Observe(r); });
  int differentiated = 0;
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    const MetricSensitivity& m = s.metrics[k];
    SCOPED_TRACE(NameOf(k));
    if (!m.no_derivative.empty()) {
      for (double e : m.exact) EXPECT_TRUE(std::isnan(e));
      continue;
    }
    ++differentiated;
    EXPECT_NEAR(m.value, acc.values()[k], kValueTolerance * std::abs(acc.values()[k]));
    for (std::size_t i = 0; i < keys.size(); ++i) {
      SCOPED_TRACE(keys[i]);
      const double scale = std::max(std::abs(m.exact[i]), 1e-6 * std::abs(m.value) / s.base_values[i]);
      EXPECT_NEAR(m.exact[i], m.central[i], kCentralTolerance * scale)
          << "exact " << m.exact[i] << " central " << m.central[i];
    }
  }
  // The row times, the legacy's freeze metrics and the planar case's rounding-noise rates
  // and ψ, φ have none: the other 11 (the 7 loads, |ω_y|, θ at the stretch and the peak, min_Z) have one.
  EXPECT_EQ(differentiated, 11);
  for (std::size_t k : {kPeakTensTime, kStretchTime, kEndTime, kFreezeWindows, kTniny}) {
    EXPECT_FALSE(s.metrics[k].no_derivative.empty()) << NameOf(k);
  }
  for (std::size_t k : {kPeakForce, kPeakMoment, kPeakDecelForce, kPeakDecelMoment,
                        kPeakTetherAxial, kPeakTetherRadial, kStretchTheta, kPeakTheta}) {
    EXPECT_TRUE(s.metrics[k].no_derivative.empty()) << NameOf(k);
  }
  // Not vacuous: the new loads depend on the keys, each differently.
  for (std::size_t k : {kPeakForce, kPeakDecelForce, kPeakTetherAxial, kPeakTetherRadial}) {
    const MetricSensitivity& m = s.metrics[k];
    EXPECT_GT(std::abs(m.exact[2]), 1e-3 * m.value) << NameOf(k);  // CCAP
    EXPECT_NE(m.exact[0], m.exact[1]) << NameOf(k);
  }
}

TEST(SensitivityMetricsTest, AttitudePastVerticalKeepsItsBranch) {
  // Over the whole sample the forebody pitches past 90° (THEE_peak 118° at 2.13 s): the rows'
  // θ is there the second solution π − asin C13 (ExtractEulerAnglesNear1974), whose
  // derivative is −d asin C13. Against the central difference (a flipped sign is 200 % off),
  // for two keys that move no kink.
  const Case c = Sample();
  const Sensitivities s = CalcSensitivities(c, {"scale.tether.spring", "scale.decelerator.CCAP"});
  const MetricSensitivity& m = s.metrics[kPeakTheta];
  ASSERT_TRUE(m.no_derivative.empty());
  ASSERT_GT(m.value, 0.5 * units::kPi);
  for (std::size_t i = 0; i < s.keys.size(); ++i) {
    SCOPED_TRACE(s.keys[i]);
    EXPECT_NEAR(m.exact[i], m.central[i], kCentralTolerance * std::abs(m.exact[i]));
    EXPECT_GT(std::abs(m.exact[i]), 1e-5);  // [rad per unit factor] not vacuous
  }
  // Every extremum follows its competing extrema, not only peak_TENS: the decelerator's
  // force peaks at the overinflation (~2.2 s) and, within 10 %, at the snatch (~0.56 s).
  const MetricSensitivity& fp = s.metrics[kPeakDecelForce];
  ASSERT_FALSE(fp.competing.empty());
  EXPECT_GT(std::abs(fp.competing[0].time - fp.time), 0.5);
  EXPECT_GE(fp.competing[0].value, (1 - kCompetingFraction) * fp.value);
  EXPECT_LT(fp.competing[0].value, fp.value);
  ASSERT_EQ(fp.competing[0].exact.size(), 2u);
  EXPECT_NE(fp.competing[0].exact[1], fp.exact[1]);  // its own derivative
}

}  // namespace
}  // namespace drogue::core::sweep
