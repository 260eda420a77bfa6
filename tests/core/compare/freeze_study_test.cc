// The physics of the 1974 freeze-window error (core/compare/freeze_study.h), on a planar
// tumble of the sample booster through vertical (data/cases/free_tumble_slow_planar.toml).
//
// Inside the window the held θ̈ misses its own change θ⃛ = (∂θ̈/∂θ)·θ̇ (the aerodynamic
// pitching moment varies with attitude). The window lasts τ = 2·√(2·EPSI)/θ̇ (1 − |sin θ| ≈
// δ²/2 for θ = 90° − δ), so the rate error is θ⃛τ²/2 ∝ EPSI/θ̇ and the attitude error
// θ⃛τ³/6 ∝ EPSI^{3/2}/θ̇². The test fits both exponents over the sweep: the error falls as
// EPSI falls and — per passage — falls as the passage gets faster (a faster passage spends
// less time frozen), contrary to the naive expectation that it grows with rate.

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/units.h"
#include "core/compare/freeze_study.h"

namespace drogue::core::compare {
namespace {

constexpr double kDeg = core::models::units::kRadianPerDegree;
// Small enough that the window error is the freeze's, not the step's: halving DT1 below
// 0.002 s changes the attitude growth by < 3 % (docs/freeze-window.md, step column).
constexpr double kStudyStep = 0.002;  // [s]
// Exponents from the window model above; the tolerance covers the model's second-order terms
// (θ⃛ itself varies across the window and with θ̇ through the aerodynamic damping). Measured
// when this test was written: EPSI exponents 1.49 (attitude) and 0.99 (rates); rate
// exponents −1.92 and −1.99 at EPSI 6.1e-6 and 3e-5.
constexpr double kExponentTol = 0.2;
// The held accelerations change only at SUBR calls (every half sub-step DT1/10 near
// vertical), so a window must span enough sub-steps for its duration to be resolved: at
// EPSI = 1e-6 and 80 deg/s it spans 5 and the fitted rate exponent drops to −1.77.
constexpr double kMinSubstepsPerWindow = 10.0;

double Slope(double x0, double y0, double x1, double y1) {
  return std::log(y1 / y0) / std::log(x1 / x0);
}

std::vector<FreezeStudyRow> Sweep(const std::string& name, std::vector<double> rates_deg,
                                  std::vector<double> epsi) {
  const core::models::Case c =
      core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/cases/" + name);
  FreezeStudySweep s;
  for (double r : rates_deg) s.pitch_rates.push_back(r * kDeg);
  s.epsi = epsi;
  s.dt1 = {kStudyStep};
  ComparisonSettings settings;
  settings.error_factor = 0;
  settings.legacy.single_precision_trig = false;  // the freeze, not the 1974 rounding
  return RunFreezeStudy(c, s, settings);
}

TEST(FreezeStudyTest, PlanarWindowErrorScalesAsEpsi32OverRateSquared) {
  const std::vector<double> rates = {20.0, 40.0, 80.0};
  const std::vector<double> epsi = {1e-6, 6.1e-6, 3e-5};
  const std::vector<FreezeStudyRow> rows = Sweep("free_tumble_slow_planar.toml", rates, epsi);
  // First window of each sweep point: (rate, EPSI) → row.
  std::map<std::pair<double, double>, FreezeStudyRow> first;
  for (const auto& r : rows) {
    ASSERT_GE(r.window, 1) << "every point of this sweep passes vertical";
    if (r.window == 1) first[{r.initial_pitch_rate, r.epsi}] = r;
  }
  ASSERT_EQ(first.size(), rates.size() * epsi.size());
  for (double rate : rates) {
    const double w = rate * kDeg;
    auto at = [&](double e) { return first[std::make_pair(w, e)]; };
    // Smaller EPSI, smaller error: monotonic over the sweep.
    for (std::size_t i = 1; i < epsi.size(); ++i) {
      EXPECT_LT(at(epsi[i - 1]).attitude_growth, at(epsi[i]).attitude_growth);
      EXPECT_LT(at(epsi[i - 1]).rates_growth, at(epsi[i]).rates_growth);
    }
    const FreezeStudyRow& lo = first[{w, epsi.front()}];
    const FreezeStudyRow& hi = first[{w, epsi.back()}];
    EXPECT_NEAR(Slope(lo.epsi, lo.attitude_growth, hi.epsi, hi.attitude_growth), 1.5, kExponentTol);
    EXPECT_NEAR(Slope(lo.epsi, lo.rates_growth, hi.epsi, hi.rates_growth), 1.0, kExponentTol);
    // The window lasts 2√(2 EPSI)/θ̇ (to 10 %: θ̇ varies across it).
    EXPECT_NEAR(hi.true_duration * hi.passage_rate / (2.0 * std::sqrt(2.0 * hi.epsi)), 1.0, 0.1);
  }
  int rate_fits = 0;
  for (double e : epsi) {
    const FreezeStudyRow& slow = first[std::make_pair(rates.front() * kDeg, e)];
    const FreezeStudyRow& fast = first[std::make_pair(rates.back() * kDeg, e)];
    EXPECT_GT(slow.attitude_growth, fast.attitude_growth) << "EPSI " << e;
    if (fast.true_duration / (kStudyStep / 5.0) < kMinSubstepsPerWindow) continue;
    ++rate_fits;
    EXPECT_NEAR(Slope(slow.passage_rate, slow.attitude_growth, fast.passage_rate,
                      fast.attitude_growth),
                -2.0, kExponentTol)
        << "EPSI " << e;
    EXPECT_NEAR(Slope(slow.passage_rate, slow.rates_growth, fast.passage_rate, fast.rates_growth),
                -1.0, kExponentTol)
        << "EPSI " << e;
  }
  EXPECT_GE(rate_fits, 2);
}

TEST(FreezeStudyTest, NonPlanarPassageIsWhereTheHackBreaksDown) {
  // Off-plane, ψ and φ swing by ~180° within the window while their accelerations are held:
  // the attitude error after one window is of order 0.1–1°, where the planar passage at the
  // same EPSI and rate leaves ~1e-6°.
  const auto planar = Sweep("free_tumble_slow_planar.toml", {40.0}, {6.1e-6});
  const auto nonplanar = Sweep("free_tumble_nonplanar.toml", {40.0}, {6.1e-6});
  ASSERT_FALSE(planar.empty());
  ASSERT_FALSE(nonplanar.empty());
  ASSERT_GE(planar.front().window, 1);
  ASSERT_GE(nonplanar.front().window, 1);
  constexpr double kBreakdown = 0.05 * kDeg;  // [rad] half the compare default threshold
  EXPECT_GT(nonplanar.front().attitude_growth, kBreakdown);
  EXPECT_LT(planar.front().attitude_growth, 1e-3 * kBreakdown);
}

}  // namespace
}  // namespace drogue::core::compare
