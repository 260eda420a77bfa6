// Tests core/sweep/sensitivity.h: the Jet derivatives of the sample's metrics with respect to
// every key of the parameter block agree with central differences taken through the sweep's
// own overlay and RunQuaternion, and with central differences of perturbed case files
// written and read back; the values are the plain run's; keys outside the block are central
// only, labelled so.

#include "core/sweep/sensitivity.h"

#include <cmath>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/io/toml_case.h"
#include "core/models/units.h"
#include "core/models/error.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/sweep/case_overlay.h"
#include "core/sweep/run_metrics.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RunQuaternion;
namespace units = drogue::core::models::units;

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

/// The metrics first differentiated (the tests below keep their figures); every other
/// metric's derivative is tested in sensitivity_metrics_test.cc.
constexpr std::array<Metric, 3> kFirst = {kPeakTens, kMinZ, kMaxOmy};
std::string NameOf(Metric m) { return std::string(sweep::Metrics()[m].name); }

Case Sample(double ttt) {
  Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  c.control.ttt = ttt;  // past the snatch and its first peak
  return c;
}

/// The keys of the parameter block the sample case has (its forebody damping is constant:
/// no CCLLP, CCLMQ, CCLNR tables), but the inflation ones (tested below: they move kinks).
std::vector<std::string> SampleJetKeys(const Case& c) {
  std::vector<std::string> keys;
  for (const std::string& k : SensitivityKeys()) {
    if (k.compare(0, 10, "inflation.") == 0) continue;
    try {
      CaseOverlayTarget::Resolve(k, c);
      keys.push_back(k);
    } catch (const InputError&) {
    }
  }
  return keys;
}

TEST(SensitivityTest, JetAgreesWithCentralDifferences) {
  const Case c = Sample(1.0);
  const std::vector<std::string> keys = SampleJetKeys(c);
  ASSERT_EQ(keys.size(), 11u);  // the tether's 2, the forebody's 6 tables, the decelerator's 3
  const Sensitivities s = CalcSensitivities(c, keys);
  ASSERT_EQ(s.metrics.size(), kSensitivityMetricCount);
  MetricsAccumulator acc;
  RunQuaternion(c, QuaternionOptions{}, [&](const OutputRow& r) { acc.Observe(r); });
  const double values[] = {acc.values()[kPeakTens], acc.values()[kMinZ], acc.values()[kMaxOmy]};
  for (std::size_t k = 0; k < kFirst.size(); ++k) {
    const MetricSensitivity& m = s.metrics[kFirst[k]];
    SCOPED_TRACE(NameOf(kFirst[k]));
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
  EXPECT_THROW(CalcSensitivities(Sample(0.1), {"forebody.NOPE"}), InputError);
  EXPECT_THROW(CalcSensitivities(Sample(0.1), {"scale.forebody.CCLLP"}), InputError);  // no table
  EXPECT_THROW(CalcSensitivities(Sample(0.1), {"tether.CCRIT", "tether.CCRIT"}), InputError);
}

TEST(SensitivityTest, ModelBuildKeysAgreeWithCentralDifferences) {
  // The forebody's mass properties (WT: M and the inertia about the c.g. by the parallel-axis
  // theorem; the inertias about O) and its reference area S (a drag area: the tables' force
  // and moment are linear in it), differentiated by the Jet run seeded with the model build's
  // derivative. Against the overlay's central differences at 1e-3 (kCentralDifferenceTolerance's
  // reasoning; measured for WT: 0.527337 from 1e-2 to 1e-6 of WT, the Jet 0.527337).
  const Case c = Sample(1.0);
  const std::vector<std::string> keys = {"forebody.WT",  "forebody.IXB", "forebody.IYB",
                                         "forebody.IZB", "forebody.IXZB", "forebody.S"};
  const Sensitivities s = CalcSensitivities(c, keys);
  for (const Metric k : kFirst) {
    const MetricSensitivity& m = s.metrics[k];
    SCOPED_TRACE(NameOf(k));
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      SCOPED_TRACE(s.keys[i]);
      ASSERT_TRUE(s.jet[i]);
      const double scale = std::max(std::abs(m.exact[i]), 1e-6 * std::abs(m.value));
      EXPECT_NEAR(m.exact[i], m.central[i], kCentralDifferenceTolerance * scale)
          << "exact " << m.exact[i] << " central " << m.central[i];
    }
  }
  // Not vacuous: the weight and the area drive the peak tension, and differently.
  const MetricSensitivity& peak = s.metrics[0];
  EXPECT_GT(std::abs(peak.exact[0]) * s.base_values[0], 1e-3 * peak.value);  // WT
  EXPECT_GT(std::abs(peak.exact[5]) * s.base_values[5], 1e-4 * peak.value);  // S
}

TEST(SensitivityTest, ModelBuildKeysAreSplitIntoJetRunsOfAtMost26) {
  // 29 Jet keys (the sample's slots but TR2 = TR3, which no step can move either way, and
  // the forebody's 8 build keys): two Jet runs, of 26 and 3 keys; the second run's
  // derivatives are those of a run of its keys alone.
  const Case c = Sample(0.3);
  std::vector<std::string> keys;
  for (const std::string& k : SensitivityKeys()) {
    if (k == "inflation.TR2" || k == "inflation.TR3") continue;
    try {
      CaseOverlayTarget::Resolve(k, c);
      keys.push_back(k);
    } catch (const InputError&) {
    }
  }
  for (const char* k : {"forebody.WT", "forebody.IXB", "forebody.IYB", "forebody.IZB",
                        "forebody.IXYB", "forebody.IXZB", "forebody.IYZB", "forebody.S"}) {
    keys.push_back(k);
  }
  ASSERT_EQ(keys.size(), 29u);
  const Sensitivities all = CalcSensitivities(c, keys);
  const Sensitivities last = CalcSensitivities(c, {keys[26], keys[27], keys[28]});
  for (const Metric k : kFirst) {
    ASSERT_EQ(all.metrics[k].exact.size(), 29u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(all.metrics[k].exact[26 + i], last.metrics[k].exact[i]);
    EXPECT_NE(all.metrics[k].exact[26], all.metrics[k].exact[28]);
  }
}

TEST(SensitivityTest, KeyOutsideTheBlockIsCentralOnlyAndLabelled) {
  // The canopy's weight WTC also moves the confluence distance AP (the tether point, the
  // initial placement), which the right-hand side reads as a model double: central only.
  const Sensitivities s = CalcSensitivities(Sample(1.0), {"decelerator.WTC", "tether.CCRIT"});
  EXPECT_FALSE(CalcSensitivities(Sample(0.1), {"initial.VP"}).jet[0]);  // moves the snatch
  ASSERT_EQ(s.jet.size(), 2u);
  EXPECT_FALSE(s.jet[0]);
  EXPECT_TRUE(s.jet[1]);
  for (const Metric k : kFirst) {
    const MetricSensitivity& m = s.metrics[k];
    EXPECT_TRUE(std::isnan(m.exact[0]));
    EXPECT_FALSE(std::isnan(m.exact[1]));
    EXPECT_TRUE(std::isfinite(m.central[0]));
  }
  EXPECT_NE(s.metrics[0].central[0], 0.0);  // the canopy's weight moves the snatch
}

/// The sample with one quantity changed in the Case itself (not through the overlay),
/// written as a TOML case file and read back.
Case WrittenAndRead(Case c, const std::function<void(Case&)>& change, const std::string& name) {
  change(c);
  const io::TomlOutput out = io::WriteTomlCase(c);
  const std::string path = testing::TempDir() + "sensitivity_" + name + ".toml";
  std::ofstream(path) << out.toml;
  return io::ReadCase(path);
}

std::array<double, kFirst.size()> FirstMetrics(const Case& c) {
  MetricsAccumulator acc;
  RunQuaternion(c, QuaternionOptions{}, [&](const OutputRow& r) { acc.Observe(r); });
  return {acc.values()[kPeakTens], acc.values()[kMinZ], acc.values()[kMaxOmy]};
}

TEST(SensitivityTest, AgreesWithCentralDifferencesOfPerturbedCaseFiles) {
  // The whole sample run (TTT = 5 s: both tension maxima, the global one at ~2.1 s). Each
  // key's quantity is changed by ±0.1 % in the Case (SI), the case written as TOML (its own
  // units) and read back; the difference is taken over the values read back (the writer's
  // rounding changes the step, not the quotient's meaning). 2 %: the acceptance figure; the
  // O(h²) truncation at h = 1e-3 is ~1e-6 and rounding ~1e-9, so anything beyond 2 % is a
  // missing or wrong term (a flipped seed is 200 %, a dropped one 100 %).
  const Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  struct Perturbation {
    std::string key;
    std::function<double&(Case&)> at;  // the SI quantity (for a scale: a reference entry)
    bool scale;                        // the key is a factor on a whole table
  };
  const auto cap = [](Case& x) -> std::vector<double>& { return x.decelerator->aero->cap.values; };
  const std::vector<Perturbation> ps = {
      {"inflation.SPR1", [](Case& x) -> double& { return x.decelerator->inflation.spr[1]; }, false},
      {"scale.decelerator.CCAP", [&](Case& x) -> double& { return cap(x)[0]; }, true},
      {"forebody.WT", [](Case& x) -> double& { return x.forebody.weight; }, false},
      {"forebody.S", [](Case& x) -> double& { return x.forebody.ref_area; }, false},
  };
  std::vector<std::string> keys;
  for (const Perturbation& p : ps) keys.push_back(p.key);
  const Sensitivities s = CalcSensitivities(c, keys);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Perturbation& p = ps[i];
    SCOPED_TRACE(p.key);
    // The inflation keys' step (kKinkRelativeStep: it averages the fixed-step map's sawtooth
    // in the kink times), the others' (kRelativeStep).
    const double h = p.key.compare(0, 10, "inflation.") == 0 ? 1e-2 : 1e-3;
    const auto perturbed = [&](double sign) {
      return WrittenAndRead(c, [&](Case& x) {
        if (p.scale) {
          for (double& v : cap(x)) v *= 1 + sign * h;
        } else {
          p.at(x) *= 1 + sign * h;
        }
      }, p.key + (sign > 0 ? "_plus" : "_minus"));
    };
    Case plus = perturbed(+1), minus = perturbed(-1);
    // The key's change in its own units, as read back: a factor, or SI over the unit factor.
    Case base = c;
    const double to_case = p.scale ? 1.0 / p.at(base) : 1.0;
    const double si_per_case = p.scale ? 1.0 : [&] {
      const io::ScalarField* f = io::FindScalarField(p.key.substr(p.key.rfind('.') + 1));
      return units::ToSiFactor(f->dimension, c.units);
    }();
    const double dk = (p.at(plus) - p.at(minus)) * to_case / si_per_case;
    const auto fp = FirstMetrics(plus), fm = FirstMetrics(minus);
    for (std::size_t k = 0; k < kFirst.size(); ++k) {
      SCOPED_TRACE(NameOf(kFirst[k]));
      const MetricSensitivity& m = s.metrics[kFirst[k]];
      const double file_central = (fp[static_cast<std::size_t>(k)] - fm[static_cast<std::size_t>(k)]) / dk;
      // The derivative used: exact where the key has a slot, else the central difference.
      const double d = s.jet[i] ? m.exact[i] : m.central[i];
      const double floor = 1e-6 * std::abs(m.value);  // a derivative at the rounding level
      EXPECT_NEAR(d, file_central, 0.02 * std::max(std::abs(file_central), floor))
          << "sensitivity " << d << ", from the files " << file_central << " overlay central " << m.central[i];
    }
  }
  EXPECT_TRUE(s.jet[0] && s.jet[1]);    // SPR1 and CCAP by Jet
  EXPECT_TRUE(s.jet[2] && s.jet[3]);    // WT (a mass) and S (a drag area): by Jet too
  for (const Metric k : kFirst) EXPECT_FALSE(s.metrics[k].near_switch);
}

TEST(SensitivityTest, InflationKeysCarryTheirMovingKinks) {
  // SPR1 and PCT01 move TINF, TOI, TOIR, where the mass-flux load switches: the Jet adds
  // the sensitivity's jump (f⁻ − f⁺)·dt*/dp there (CorrectForMovingKinks). Over the whole
  // sample the global peak (2.13 s) and the other metrics then agree with the central
  // difference at kKinkRelativeStep within kKinkDerivativeAgreement (measured for SPR1:
  // 0.3 %, 0.8 %, 1.4 %); without the jump term min_Z and max_OMYBE were 3.5 % and 5.8 % off.
  const Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  const Sensitivities s = CalcSensitivities(c, {"inflation.SPR1"});
  for (const Metric k : kFirst) {
    const MetricSensitivity& m = s.metrics[k];
    EXPECT_NEAR(m.exact[0], m.central[0],
                kKinkDerivativeAgreement * std::max(std::abs(m.exact[0]), std::abs(m.central[0])))
        << "exact " << m.exact[0] << " central " << m.central[0];
    EXPECT_FALSE(m.disagree[0]);
  }
  // A key on its bound gets a one-sided difference (TR0 = 0 cannot go below 0).
  const Sensitivities tr0 = CalcSensitivities(c, {"inflation.TR0"});
  EXPECT_TRUE(tr0.forward[0]);
  EXPECT_TRUE(std::isfinite(tr0.metrics[0].central[0]));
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
