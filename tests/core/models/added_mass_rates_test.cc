// Exact time rates of the decelerator's mass properties (core/models/added_mass_rates.h,
// through core/models/time_dual.h) and the density rate of the 1962 atmosphere
// (CalcDensityRate1962): against ceres::Jet (an independent forward mode), against the
// central time difference the Kirchhoff equations used (kInertiaRateTimeStep, v_P held)
// within a stage of the sample's reefed inflation, to that difference's truncation and
// rounding bound, and instantiated for a ceres::Jet.

#include <cmath>
#include <limits>
#include <string>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/added_mass_rates.h"
#include "core/models/atmosphere.h"
#include "core/models/case_models.h"
#include "core/models/parachute_inflation.h"

using drogue::core::models::CalcAtmosphere1962;
using drogue::core::models::CalcDeceleratorMassProperties;
using drogue::core::models::CalcDeceleratorMassRates;
using drogue::core::models::CalcDensityRate1962;
using drogue::core::models::Case;
using drogue::core::models::DeceleratorMassModel;
using drogue::core::models::DeceleratorMassProperties;
using drogue::core::models::DeceleratorMassRates;
using drogue::core::models::EvaluateInflation;
using drogue::core::models::InflationOutput;
using drogue::core::models::InflationParams;
using drogue::core::models::InflationPhase;
using drogue::core::models::InflationState;
using drogue::core::models::MakeDeceleratorMassModel;
using drogue::core::models::MakeDeceleratorMassParams;
using drogue::core::models::MakeInflationParams;

namespace drogue::core {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// Two forward modes of the same formulas agree to rounding: a few ulps per operation over
/// the ~30 operations of the mass properties.
constexpr double kForwardModesRelative = 1e3 * kEps;
/// [s] half-width of the central time difference, as the quaternion model's
/// kInertiaRateTimeStep.
constexpr double kTimeStep = 1e-6;
/// [s] half-width of the wide difference that estimates the third time derivative.
constexpr double kWideStep = 1e-3;
/// [kg/m³] air density at 3 km (about) and its rate for a 300 m/s descent (about).
constexpr double kDensity = 0.909;
constexpr double kDensityRate = 0.03;

struct SampleMass {
  DeceleratorMassModel model;
  InflationParams inflation;
  InflationState latch;
};

SampleMass LoadSample() {
  const Case c = io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck");
  SampleMass s;
  s.model = MakeDeceleratorMassModel(MakeDeceleratorMassParams(c));
  s.inflation = MakeInflationParams(c);
  for (int k = 0; k < 3; ++k) {  // every stage latched at a typical axial speed
    s.latch.stage_start_velocity[static_cast<std::size_t>(k)] = 150.0;
    s.latch.latched[static_cast<std::size_t>(k)] = true;
  }
  return s;
}

DeceleratorMassProperties<double> PropertiesAt(const SampleMass& s, double t) {
  const InflationOutput<double> in = EvaluateInflation<double>(s.inflation, s.latch, t, 150.0);
  return CalcDeceleratorMassProperties(s.model, in.area, in.area_rate, kDensity,
                                       in.inflow_velocity);
}

/// The middle of the first growth phase of stage `stage` (scanning at 1 ms).
double MidGrowth(const SampleMass& s, int stage) {
  double first = -1, last = -1;
  for (double t = 0; t < 10.0; t += 1e-3) {
    const InflationOutput<double> in = EvaluateInflation<double>(s.inflation, s.latch, t, 150.0);
    if (in.stage == stage && in.phase == InflationPhase::kGrowth) {
      if (first < 0) first = t;
      last = t;
    } else if (first >= 0) {
      break;
    }
  }
  return 0.5 * (first + last);
}

TEST(AddedMassRates, TimeDualEqualsJetChainRule) {
  const SampleMass s = LoadSample();
  const double sp = 120.0, spd = 400.0;  // [m²], [m²/s]
  const DeceleratorMassRates<double> r =
      CalcDeceleratorMassRates(s.model, sp, spd, kDensity, kDensityRate);
  using J = ceres::Jet<double, 1>;
  const DeceleratorMassProperties<J> p = CalcDeceleratorMassProperties(
      s.model, J(sp, Eigen::Matrix<double, 1, 1>(spd)), J(spd),
      J(kDensity, Eigen::Matrix<double, 1, 1>(kDensityRate)), J(0.0));
  EXPECT_NEAR(r.mpal, p.mpal.v[0], kForwardModesRelative * std::abs(p.mpal.v[0]));
  EXPECT_NEAR(r.mpas, p.mpas.v[0], kForwardModesRelative * std::abs(p.mpas.v[0]));
  EXPECT_NEAR(r.ixpb, p.ixpb.v[0], kForwardModesRelative * std::abs(p.ixpb.v[0]));
  EXPECT_NEAR(r.iypb, p.iypb.v[0], kForwardModesRelative * std::abs(p.iypb.v[0]));
  const J moment = p.mpas * p.canopy_arm;
  EXPECT_NEAR(r.lateral_moment, moment.v[0], kForwardModesRelative * std::abs(moment.v[0]));
  // At constant density dMPAL/dt is the listing's DMD.
  const DeceleratorMassRates<double> r0 = CalcDeceleratorMassRates(s.model, sp, spd, kDensity, 0.0);
  const double dmd = CalcDeceleratorMassProperties(s.model, sp, spd, kDensity, 0.0).dmd;
  EXPECT_NEAR(r0.mpal, dmd, kForwardModesRelative * dmd);
  // Not trivial: the density's part is a visible fraction of the rate.
  EXPECT_GT(std::abs(r.mpal - r0.mpal), 1e-4 * dmd);
}

/// Within a growth phase of each reefed stage, the exact İXPB, İYPB equal the central
/// difference with half-width kTimeStep to its error bound: truncation h²·|I'''|/6 (I''' from
/// a wide third difference, ×2 margin) plus rounding 2·ε·|I|/h.
TEST(AddedMassRates, ExactInertiaRatesEqualTheTimeDifferenceInsideAStage) {
  const SampleMass s = LoadSample();
  for (int stage = 1; stage <= 3; ++stage) {
    const double t = MidGrowth(s, stage);
    if (t < 0) continue;
    SCOPED_TRACE("stage " + std::to_string(stage) + ", t = " + std::to_string(t));
    const InflationOutput<double> in = EvaluateInflation<double>(s.inflation, s.latch, t, 150.0);
    ASSERT_GT(in.area_rate, 0.0);
    const DeceleratorMassRates<double> r =
        CalcDeceleratorMassRates(s.model, in.area, in.area_rate, kDensity, 0.0);
    const auto check = [&](auto field, double exact, const char* name) {
      const double h = kTimeStep, H = kWideStep;
      const double central = (field(PropertiesAt(s, t + h)) - field(PropertiesAt(s, t - h))) / (2 * h);
      const double third = (field(PropertiesAt(s, t + 2 * H)) - 2 * field(PropertiesAt(s, t + H)) +
                            2 * field(PropertiesAt(s, t - H)) - field(PropertiesAt(s, t - 2 * H))) /
                           (2 * H * H * H);
      const double bound = 2.0 * h * h * std::abs(third) / 6.0 +
                           2.0 * kEps * std::abs(field(PropertiesAt(s, t))) / h;
      EXPECT_NEAR(exact, central, bound) << name;
      EXPECT_GT(std::abs(exact), 1e3 * bound) << name << ": the rate is resolved";
    };
    check([](const DeceleratorMassProperties<double>& p) { return p.ixpb; }, r.ixpb, "IXPB");
    check([](const DeceleratorMassProperties<double>& p) { return p.iypb; }, r.iypb, "IYPB");
    check([](const DeceleratorMassProperties<double>& p) { return p.mpas * p.canopy_arm; },
          r.lateral_moment, "MPAS*d");
  }
}

TEST(AddedMassRates, DensityRateIsTheAltitudeDerivativeTimesClimbRate) {
  const double climb = -300.0;  // [m/s]
  const double dz = 1e-2;       // [m] central difference: ρ varies on the 8 km scale
  // Truncation (dz/8 km)²/6 ~ 1e-13 and rounding ε·ρ/dz, relative to ρ̇ ~ 3e-2: ≤ 1e-9.
  constexpr double kDifferenceRelative = 1e-8;
  for (const double z : {0.0, 3000.0, 11500.0, 25000.0}) {  // troposphere to isothermal layers
    const double exact = CalcDensityRate1962(z, climb);
    const double fd = (CalcAtmosphere1962(z + dz).density - CalcAtmosphere1962(z - dz).density) /
                      (2 * dz) * climb;
    EXPECT_NEAR(exact, fd, kDifferenceRelative * std::abs(fd)) << "Z = " << z;
    EXPECT_GT(exact, 0.0) << "descending into denser air";
  }
}

TEST(AddedMassRates, InstantiatedForJet) {
  const SampleMass s = LoadSample();
  using J = ceres::Jet<double, 2>;
  const J sp(120.0, 0), rho(kDensity, 1);
  const DeceleratorMassRates<J> rj = CalcDeceleratorMassRates(s.model, sp, J(400.0), rho, J(kDensityRate));
  const DeceleratorMassRates<double> r =
      CalcDeceleratorMassRates(s.model, 120.0, 400.0, kDensity, kDensityRate);
  EXPECT_EQ(rj.iypb.a, r.iypb);
  EXPECT_EQ(rj.lateral_moment.a, r.lateral_moment);
  // ∂İYPB/∂SP by the Jet against a central difference in SP.
  const double dsp = 1e-4;
  const double fd = (CalcDeceleratorMassRates(s.model, 120.0 + dsp, 400.0, kDensity, kDensityRate).iypb -
                     CalcDeceleratorMassRates(s.model, 120.0 - dsp, 400.0, kDensity, kDensityRate).iypb) /
                    (2 * dsp);
  // Truncation (dsp/SP)² ~ 1e-12 and rounding ε·İYPB/dsp, relative: ≤ 1e-7.
  constexpr double kJetVsDifferenceRelative = 1e-6;
  EXPECT_NEAR(rj.iypb.v[0], fd, kJetVsDifferenceRelative * std::abs(fd));
  const double t = CalcDensityRate1962(J(3000.0, 0), J(-300.0)).v[0];
  EXPECT_TRUE(std::isfinite(t));
}

}  // namespace
}  // namespace drogue::core
