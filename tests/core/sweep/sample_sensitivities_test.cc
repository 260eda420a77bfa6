// Tests core/sweep/sample_sensitivities.h (`--sensitivities all-samples`): every completed
// sample's exact derivatives are those of a Jet run of that sample's own Case, bit-identical
// for 1 and 2 threads; central-only keys are left out; the importance is mean |dM/dp|·σ_p
// normalized per metric (recomputed here from the stored derivatives and the design).

#include "core/sweep/sample_sensitivities.h"

#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/models/error.h"
#include "core/sweep/sensitivity.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

namespace drogue::core::sweep {
namespace {

// The sample to 0.4 s (line stretch and the snatch's first peak), 6 samples: the tether's
// spring, the drogue's axial force table and the forebody's weight (Jet keys), the canopy
// weight (central only: left out).
const char* kSpec = R"(
[sweep]
base = "sample_54ft_drogue.toml"
samples = 6
seed = 7
[sweep.set]
"control.TTT" = 0.4
[[sweep.parameters]]
key = "scale.tether.spring"
distribution = "normal"
mean = 1.0
sigma = 0.1
[[sweep.parameters]]
key = "decelerator.WTC"
distribution = "normal"
mean = 219.0
sigma = 5.0
[[sweep.parameters]]
key = "scale.decelerator.CCAP"
distribution = "normal"
mean = 1.0
sigma = 0.03
[[sweep.parameters]]
key = "forebody.WT"
distribution = "normal"
mean = 163300.0
sigma = 3000.0
)";

TEST(SampleSensitivitiesTest, EverySampleBitIdenticalForAnyThreadCount) {
  const io::SweepSpec spec = io::ParseSweepSpec(kSpec, std::string(DROGUE_DATA_DIR) + "/sample");
  const PreparedSweep p = PrepareSweep(spec);
  SweepRunOptions run;
  const std::vector<SampleResult> results = RunSweep(p.base, p.targets, p.design, run);
  ASSERT_EQ(results.size(), 6u);
  const SampleSensitivities one = CalcSampleSensitivities(spec, p, results, 1);
  const SampleSensitivities two = CalcSampleSensitivities(spec, p, results, 2);
  ASSERT_EQ(one.keys, (std::vector<std::string>{"scale.tether.spring", "scale.decelerator.CCAP",
                                                 "forebody.WT"}));  // WTC: central only
  ASSERT_EQ(one.exact.size(), two.exact.size());
  EXPECT_EQ(std::memcmp(one.exact.data(), two.exact.data(), one.exact.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(one.importance.data(), two.importance.data(),
                        one.importance.size() * sizeof(double)), 0);

  // Sample 3's derivatives are a Jet run of its own Case's (not the base's).
  const models::Case c3 = SampleCase(p.base, p.targets, p.design, 3);
  const std::vector<MetricSensitivity> own = CalcExactSensitivities(c3, one.keys);
  const std::vector<MetricSensitivity> base = CalcExactSensitivities(p.base, one.keys);
  for (std::size_t q = 0; q < one.keys.size(); ++q) {
    EXPECT_EQ(one.at(3, kPeakTens, q), own[kPeakTens].exact[q]) << one.keys[q];
    EXPECT_EQ(one.at(3, kPeakForce, q), own[kPeakForce].exact[q]) << one.keys[q];
    EXPECT_NE(one.at(3, kPeakTens, q), base[kPeakTens].exact[q]) << one.keys[q];
  }

  // The importance: mean |dM/dp|·σ_p, normalized (σ of the drawn values, n − 1).
  for (std::size_t k : {kPeakTens, kMinZ, kPeakTetherAxial}) {
    ASSERT_EQ(one.used[k], 6);
    std::vector<double> sum(one.keys.size(), 0.0);
    for (std::size_t q = 0; q < one.keys.size(); ++q) {
      const std::size_t param = one.parameter[q];
      double mean = 0, ss = 0;
      for (std::int64_t i = 0; i < 6; ++i) mean += p.design.value(i, param) / 6;
      for (std::int64_t i = 0; i < 6; ++i) ss += std::pow(p.design.value(i, param) - mean, 2);
      const double sigma = std::sqrt(ss / 5);
      for (std::int64_t i = 0; i < 6; ++i) sum[q] += std::abs(one.at(i, k, q)) * sigma;
    }
    const double total = sum[0] + sum[1] + sum[2];
    for (std::size_t q = 0; q < one.keys.size(); ++q) {
      EXPECT_NEAR(one.importance[k * one.keys.size() + q], sum[q] / total, 1e-12) << one.keys[q];
    }
  }
  // A metric without a derivative (a row time) is not ranked.
  EXPECT_EQ(one.used[kPeakTensTime], 0);
  EXPECT_TRUE(std::isnan(one.importance[kPeakTensTime * one.keys.size()]));
}

TEST(SampleSensitivitiesTest, NoJetKeyIsAnError) {
  const io::SweepSpec spec = io::ParseSweepSpec(R"(
[sweep]
base = "sample_54ft_drogue.toml"
samples = 2
seed = 1
[sweep.set]
"control.TTT" = 0.1
[[sweep.parameters]]
key = "decelerator.WTC"
distribution = "uniform"
min = 210.0
max = 230.0
)", std::string(DROGUE_DATA_DIR) + "/sample");
  const PreparedSweep p = PrepareSweep(spec);
  const std::vector<SampleResult> results = RunSweep(p.base, p.targets, p.design, SweepRunOptions{});
  EXPECT_THROW(CalcSampleSensitivities(spec, p, results, 1), models::InputError);
}

}  // namespace
}  // namespace drogue::core::sweep
