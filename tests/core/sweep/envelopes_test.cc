// Tests core/sweep/envelopes.h on a case whose enveloped quantities are analytic functions of
// its input: the slow planar free tumble with every forebody aerodynamic table scaled to 0
// is a torque-free rigid body spinning about a principal axis, so OMYBE(t) = OMYBE0 and
// THEE(t) = 70° − OMYBE0·t (θ̇ = −ω_y at φ = ω_z = 0). Each band at each grid point must be
// the type-7 percentile of those values over the drawn inputs, and close to the analytic
// quantile of the input distribution.

#include "core/sweep/envelopes.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/sweep/statistics.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

using drogue::core::output::OutputRow;
namespace col = drogue::core::output::col;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

constexpr double kDeg = units::kPi / 180.0;
constexpr int kSamples = 40;

// OMYBE ~ U(10, 30) deg/s, Latin hypercube; 2 s: THEE goes from 70° down to 10° at the most.
const char* kSpec = R"(
[sweep]
base = "free_tumble_slow_planar.toml"
samples = 40
seed = 7
latin_hypercube = true
[sweep.set]
"control.TTT" = 2.0
"scale.forebody.CCA" = 0
"scale.forebody.CCN" = 0
"scale.forebody.CCLM" = 0
"scale.forebody.CCY" = 0
"scale.forebody.CCLL" = 0
"scale.forebody.CCLN" = 0
[[sweep.parameters]]
key = "initial.OMYBE"
distribution = "uniform"
min = 10
max = 30
)";

/// RK4 at DT1 = 0.01 s on a constant-rate rotation: the step's error is ~(ω h)⁵/2880 ≈ 1e-15
/// rad for ω h ≤ 0.0052 rad, ~1e-13 over 200 steps; 1e-10 rad leaves room for the
/// projection and the Euler-angle extraction's rounding.
constexpr double kIntegrationTolerance = 1e-10;

TEST(EnvelopesTest, BandsOfAnAnalyticFunctionOfTheInput) {
  const PreparedSweep p = PrepareSweep(
      io::ParseSweepSpec(kSpec, std::string(DROGUE_DATA_DIR) + "/cases"));
  SweepRunOptions options;
  options.threads = 2;
  options.envelope_columns = {col::THEE, col::OMYBE};
  options.envelope_grid = GridOf(p.base);
  ASSERT_EQ(options.envelope_grid.points, 201u);
  const std::vector<SampleResult> results = RunSweep(p.base, p.targets, p.design, options);
  std::vector<const EnvelopeTrace*> traces;
  for (const SampleResult& r : results) {
    ASSERT_TRUE(r.ok) << r.error;
    traces.push_back(&r.envelope);
  }
  const Envelopes e = CalcEnvelopes(options.envelope_grid, options.envelope_columns, traces);
  ASSERT_EQ(e.bands.size(), 2u);
  std::vector<double> omega;  // [rad/s] the drawn inputs
  for (int i = 0; i < kSamples; ++i) omega.push_back(p.design.value(i, 0) * kDeg);
  for (std::size_t k = 0; k < e.grid.points; k += 20) {
    const double t = e.grid.t0 + static_cast<double>(k) * e.grid.interval;
    EXPECT_EQ(e.count[k], static_cast<std::size_t>(kSamples));
    std::vector<double> theta, rate;
    for (double w : omega) {
      theta.push_back(70.0 * kDeg - w * t);
      rate.push_back(w);
    }
    std::sort(theta.begin(), theta.end());
    std::sort(rate.begin(), rate.end());
    const EnvelopeBand& th = e.bands[0];
    EXPECT_NEAR(th.min[k], theta.front(), kIntegrationTolerance) << t;
    EXPECT_NEAR(th.max[k], theta.back(), kIntegrationTolerance) << t;
    EXPECT_NEAR(th.p50[k], Percentile(theta, 0.5), kIntegrationTolerance) << t;
    EXPECT_NEAR(th.p99[k], Percentile(theta, 0.99), kIntegrationTolerance) << t;
    const EnvelopeBand& om = e.bands[1];
    EXPECT_NEAR(om.p50[k], Percentile(rate, 0.5), kIntegrationTolerance) << t;
    EXPECT_NEAR(om.p99[k], Percentile(rate, 0.99), kIntegrationTolerance) << t;
    // Against the distribution: θ's quantile p is 70° − t·(10 + 20(1 − p)) deg/s. A Latin
    // hypercube puts one draw in each of the 40 strata, so an order statistic is within one
    // stratum, 20/40 deg/s, of its quantile: times t.
    const double stratum = 20.0 / kSamples * kDeg;
    EXPECT_NEAR(th.p50[k], 70.0 * kDeg - t * 20.0 * kDeg, stratum * t + 1e-12) << t;
    EXPECT_NEAR(th.p99[k], 70.0 * kDeg - t * (10.0 + 20.0 * 0.01) * kDeg, stratum * t + 1e-12);
  }
  std::ostringstream csv;
  WriteEnvelopesCsv(csv, e, p.base.units);
  EXPECT_EQ(csv.str().find("T,n,THEE_min,THEE_P50,THEE_P99,THEE_max,OMYBE_min,"), 0u);
}

TEST(EnvelopesTest, SamplesEndingEarlyCountOnlyWhereTheyHaveRows) {
  EnvelopeGrid g;
  g.t0 = 0;
  g.interval = 0.1;
  g.points = 4;
  const std::vector<std::size_t> cols = {col::TENS};
  EnvelopeTrace full(g, cols), early(g, cols);
  OutputRow row{};
  for (int k = 0; k < 4; ++k) {
    row[col::T] = 0.1 * k;
    row[col::TENS] = 10.0 + k;
    full.Observe(row);
    row[col::TENS] = 20.0 + k;
    if (k < 2) early.Observe(row);
  }
  row[col::T] = 0.05;  // off the grid: ignored
  row[col::TENS] = 1e9;
  full.Observe(row);
  const Envelopes e = CalcEnvelopes(g, cols, {&full, &early});
  EXPECT_EQ(e.count, (std::vector<std::size_t>{2, 2, 1, 1}));
  EXPECT_EQ(e.bands[0].max[1], 21.0);
  EXPECT_EQ(e.bands[0].max[3], 13.0);
  EXPECT_EQ(e.bands[0].p50[0], 15.0);
}

}  // namespace
}  // namespace drogue::core::sweep
