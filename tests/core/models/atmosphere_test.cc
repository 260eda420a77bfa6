#include "core/models/atmosphere.h"
#include "core/models/atmosphere_1976.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/models/error.h"

using drogue::core::models::AtmosphereLayer1962;
using drogue::core::models::AtmosphereSample;
using drogue::core::models::CalcAtmosphere1962;
using drogue::core::models::CalcAtmosphere1976;
using drogue::core::models::CalcGravity;
using drogue::core::models::RunError;
namespace atmosphere_1962 = drogue::core::models::atmosphere_1962;
namespace atmosphere_1976 = drogue::core::models::atmosphere_1976;
using drogue::core::models::kListingEarthRadius;
using drogue::core::models::kListingGravity;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

namespace a62 = atmosphere_1962;
constexpr double kFt = units::kMetrePerFoot;
constexpr double kPsf = units::kNewtonPerPoundForce / (kFt * kFt);

// Whole copies of the shared tables (data/validation/reference/README.md).
const std::string kAtmosDir =
    std::string(DROGUE_DATA_DIR) + "/validation/reference/us_standard_atmosphere/";

// A CSV file as rows of strings (the printed digits matter: tolerances come from them).
std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      if (!cell.empty() && cell.back() == '\r') cell.pop_back();  // CRLF files
      cells.push_back(cell);
    }
    rows.push_back(cells);
  }
  return rows;
}

// Half a unit in the last printed digit of a decimal string ("1.1673" → 5e-5,
// "4.1351e-1" → 5e-6): the rounding uncertainty of a printed reference value. The factor
// 1 + 1e-9 admits an exact tie (216.65 K printed 216.6) whose binary form lands a hair over.
double HalfLastDigit(const std::string& printed) {
  std::string mantissa = printed;
  int exponent = 0;
  const auto e = printed.find_first_of("eE");
  if (e != std::string::npos) {
    mantissa = printed.substr(0, e);
    exponent = std::stoi(printed.substr(e + 1));
  }
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return 0.5 * (1 + 1e-9) * std::pow(10.0, exponent - decimals);
}

TEST(Atmosphere1962Test, SeaLevelIsTheStandardsDefiningValues) {
  const AtmosphereSample<double> s = CalcAtmosphere1962(0.0);
  // PB(1) = 2116.217 lbf/ft² is 101325 Pa to its 7 printed digits (±0.0005 lbf/ft²).
  constexpr double kPrintedPb1 = 0.0005 * kPsf;
  EXPECT_NEAR(s.pressure, 101325.0, kPrintedPb1);
  EXPECT_EQ(s.temperature, 288.15);
  // ρ0 = 1.2250 kg/m³ (1962 and 1976, 5 digits); a0 = 340.294 m/s (6 digits).
  EXPECT_NEAR(s.density, 1.2250, 0.00005);
  EXPECT_NEAR(s.speed_of_sound, 340.294, 0.0005);
}

// The 1962 report's test points (poliastro, "directly taken from COESA62 report").
TEST(Atmosphere1962Test, MatchesThe1962ReportBelow88km) {
  for (const auto& row : ReadCsv(kAtmosDir + "poliastro_coesa62_report_testpoints_T_p_rho.csv")) {
    const double z = std::stod(row[0]) * 1000.0;
    if (z > 88743.0) continue;  // exact form of the standard below the first geometric layer
    const AtmosphereSample<double> s = CalcAtmosphere1962(z);
    // Tolerance: half the last printed digit of the reference plus the listing's own
    // table precision (PB rounded by the 1962 report to 5 digits: up to 4e-5 relative,
    // see the continuity test; A and B to 8 digits).
    constexpr double kTablePressureRel = 4e-5;
    const double p_ref = std::stod(row[2]) * 100.0;
    const double rho_ref = std::stod(row[3]);
    // T: the report's value at 77 km (192.340 K) is 4 mK above the closed form at
    // H = r0·Z/(r0+Z) (192.336 K), i.e. its geopotential altitude differs by 1 m; we allow
    // that 1 m (4 mK at the steepest layer below 88 km, −4 K/km).
    constexpr double kReportAltitudeSlack = 1.0;  // [m]
    constexpr double kSteepestGradient = 4e-3;    // [K/m]
    EXPECT_NEAR(s.temperature, std::stod(row[1]),
                HalfLastDigit(row[1]) + kReportAltitudeSlack * kSteepestGradient)
        << "z " << z;
    EXPECT_NEAR(s.pressure, p_ref, HalfLastDigit(row[2]) * 100.0 + kTablePressureRel * p_ref)
        << "z " << z;
    EXPECT_NEAR(s.density, rho_ref, HalfLastDigit(row[3]) + kTablePressureRel * rho_ref)
        << "z " << z;
  }
}

// Above 88.743 km geopotential the 1962 standard is linear in geometric altitude; the
// listing uses the secant in geopotential altitude. Z(H) = r0·H/(r0 − H) is convex, so the
// secant's deviation in Z over a layer of geopotential depth ΔH is at most
// ΔH²/(4·r0)·(r0/(r0 − H_top))³ ≈ ΔH²/(4·r0), and in T at most |dT/dZ|·that bound.
TEST(Atmosphere1962Test, ListingSecantFormAbove88kmStaysWithinItsAnalyticBound) {
  const auto layers = ReadCsv(kAtmosDir + "poliastro_coesa62_layer_base_table.csv");
  constexpr double kR0 = a62::kGeopotentialRadius;
  for (const auto& row : ReadCsv(kAtmosDir + "poliastro_coesa62_report_testpoints_T_p_rho.csv")) {
    const double z = std::stod(row[0]) * 1000.0;
    if (z <= 90000.0) continue;
    // Find the 1962 layer (geometric bases from 90 km up are round numbers in that table).
    double dh = 0, lapse = 0;
    for (std::size_t b = 8; b + 1 < layers.size(); ++b) {
      const double z0 = std::stod(layers[b][1]) * 1000, z1 = std::stod(layers[b + 1][1]) * 1000;
      if (z >= z0 && z < z1) {
        dh = (std::stod(layers[b + 1][2]) - std::stod(layers[b][2])) * 1000;
        lapse = std::stod(layers[b][4]) / 1000.0;  // K per geometric m above 90 km
      }
    }
    const double h_top = kR0 * z / (kR0 + z) + dh;
    const double bound_z = dh * dh / (4 * kR0) * std::pow(kR0 / (kR0 - h_top), 3);
    const double bound_t = std::abs(lapse) * bound_z + HalfLastDigit(row[1]);
    const AtmosphereSample<double> s = CalcAtmosphere1962(z);
    EXPECT_NEAR(s.temperature, std::stod(row[1]), bound_t) << "z " << z;
  }
}

// The 1976 standard has the same defining layers as 1962 below 51 km geopotential.
// PDAS prints 4–5 significant digits, some truncated rather than rounded (79.77 Pa for the
// standard's 79.779 Pa at 50 km; 250.4 K for 250.3497 K at 40 km the other way), so the
// tolerance is one full unit in the last printed digit (2 × HalfLastDigit), plus the 1962
// table's own base-pressure rounding (4e-5 relative) for p and ρ.
/// Checks `atmosphere` against both PDAS 1976 tables up to `max_altitude` [m]: one unit in
/// the last printed digit, plus `pressure_rel` of p and ρ; returns the rows checked.
int CheckAgainstPdas(AtmosphereSample<double> (*atmosphere)(const double&), double max_altitude,
                     double pressure_rel) {
  int checked = 0;
  for (const auto& row : ReadCsv(kAtmosDir + "pdas_us1976_SI_geometric_-2_to_86km_step2km.csv")) {
    const double z = std::stod(row[0]) * 1000.0;
    if (z > max_altitude) continue;
    const AtmosphereSample<double> s = atmosphere(z);
    EXPECT_NEAR(s.temperature, std::stod(row[4]), 2 * HalfLastDigit(row[4])) << z;
    const double p = std::stod(row[5]), rho = std::stod(row[6]);
    EXPECT_NEAR(s.pressure, p, 2 * HalfLastDigit(row[5]) + pressure_rel * p) << z;
    EXPECT_NEAR(s.density, rho, 2 * HalfLastDigit(row[6]) + pressure_rel * rho) << z;
    EXPECT_NEAR(s.speed_of_sound, std::stod(row[7]), 2 * HalfLastDigit(row[7])) << z;
    ++checked;
  }
  for (const auto& row : ReadCsv(kAtmosDir + "pdas_us1976_US_geometric_-1_to_65kft_step1kft.csv")) {
    const double z = std::stod(row[0]) * 1000.0 * kFt;
    const AtmosphereSample<double> s = atmosphere(z);
    EXPECT_NEAR(s.temperature * 1.8, std::stod(row[4]), 2 * HalfLastDigit(row[4])) << row[0];
    const double p = std::stod(row[5]), rho = std::stod(row[6]);
    EXPECT_NEAR(s.pressure / kPsf, p, 2 * HalfLastDigit(row[5]) + pressure_rel * p) << row[0];
    const double slug_ft3 = units::kKilogramPerSlug / (kFt * kFt * kFt);
    EXPECT_NEAR(s.density / slug_ft3, rho, 2 * HalfLastDigit(row[6]) + pressure_rel * rho)
        << row[0];
    EXPECT_NEAR(s.speed_of_sound / kFt, std::stod(row[7]), 2 * HalfLastDigit(row[7])) << row[0];
    ++checked;
  }
  return checked;
}

TEST(Atmosphere1962Test, Matches1976PdasTablesBelow51km) {
  constexpr double kTablePressureRel = 4e-5;
  EXPECT_GT(CheckAgainstPdas(CalcAtmosphere1962<double>, 51000.0, kTablePressureRel), 80);
}

// The reconstructed DATA tables must join up: T and p at the top of each layer equal TB
// and PB of the next. T: A is printed to 8 digits, so the mismatch is ≤ ~1e-7 relative.
// p: the 1962 report rounds its base pressures to 5 significant digits (226.32 mbar at
// 11 km, 0.010377 mbar at 79 km), so the listing's exponents cannot join them better than
// ~4e-5; every other layer joins to < 1e-6, which is what catches a misread digit.
TEST(Atmosphere1962Test, LayersAreContinuousAtTheirBases) {
  for (int i = 0; i + 1 < a62::kLayerCount; ++i) {
    const double h = a62::kLayers[static_cast<std::size_t>(i + 1)].base_altitude;
    const AtmosphereSample<double> below = a62::EvaluateLayer(i, h);
    const AtmosphereSample<double> above = a62::EvaluateLayer(i + 1, h);
    constexpr double kTemperatureRel = 1e-7;
    const double pressure_rel = (i == 1 || i == 7) ? 4e-5 : 1e-6;
    EXPECT_NEAR(below.temperature / above.temperature, 1.0, kTemperatureRel) << "base " << i + 2;
    EXPECT_NEAR(below.pressure / above.pressure, 1.0, pressure_rel) << "base " << i + 2;
  }
}

// Isothermal exponents B = −g0/(R·TB) and gradient exponents B = −g0/(R·TB·A) must share
// one g0/R (the listing's is 0.0104129 K/ft, i.e. g0 = 9.80665, R ≈ 287.05): a misread
// digit in B shows as a different g0/R. Agreement to 3e-5 relative: the listing's g0/R
// is 7e-6 below 9.80665/287.053 and B is printed to 8 digits; a misread digit is ≥ 1e-4.
TEST(Atmosphere1962Test, ExponentsShareOneGasConstant) {
  const double g_over_r = 9.80665 / 287.053;  // [K/m] the 1962 standard's constants
  // Layers 1–8 (below 88.743 km), where the 1962 temperature is linear in H and B follows
  // from g0/R exactly; above, T is linear in geometric altitude and the listing's B are fits.
  for (int i = 0; i < 8; ++i) {
    const AtmosphereLayer1962& l = a62::kLayers[static_cast<std::size_t>(i)];
    const double implied = l.gradient == 0.0 ? -l.exponent * l.base_temperature
                                             : -l.exponent * l.base_temperature * l.gradient;
    EXPECT_NEAR(implied / g_over_r, 1.0, 3e-5) << "layer " << i + 1;
  }
}

TEST(Atmosphere1962Test, SampleProblemDensityFromPrintedDynamicPressure) {
  // Sample output T = 0.42 s: Z = 18770 ft, V = 545.28 ft/s, DYPR = 196.37 lbf/ft², so the
  // program's RHO = 2·DYPR/V². Printed digits: DYPR ±0.005 (2.5e-5), V ±0.005 (1.8e-5
  // twice), Z ±0.5 ft (1.6e-5 in ρ): 8e-5 relative in all.
  const double rho_printed_slug = 2.0 * 196.37 / (545.28 * 545.28);
  const double slug_ft3 = units::kKilogramPerSlug / (kFt * kFt * kFt);
  const AtmosphereSample<double> s = CalcAtmosphere1962(18770.0 * kFt);
  EXPECT_NEAR(s.density / slug_ft3 / rho_printed_slug, 1.0, 8e-5);
  // AM = V/VS = .523 (±0.0005).
  EXPECT_NEAR(545.28 * kFt / s.speed_of_sound, 0.523, 0.0005);
}

TEST(Atmosphere1962Test, OutOfRangeAndNanNameTheValue) {
  try {
    CalcAtmosphere1962(-6000.0);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("-6000"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CalcAtmosphere1962(700001.0), RunError);
  EXPECT_THROW(CalcAtmosphere1962(std::nan("")), RunError);
  EXPECT_NO_THROW(CalcAtmosphere1962(a62::kMinAltitude));
  EXPECT_NO_THROW(CalcAtmosphere1962(a62::kMaxAltitude));
}

TEST(Atmosphere1962Test, JetDerivativeMatchesCentralDifference) {
  using Jet = ceres::Jet<double, 1>;
  for (double z : {500.0, 5721.1, 15000.0, 40000.0, 77000.0, 140000.0}) {
    const AtmosphereSample<Jet> s = CalcAtmosphere1962(Jet(z, 0));
    const double step = 1.0;  // [m]; ρ's scale height is ≥ 6 km, so O(step²/H²) ≈ 3e-8
    const double drho = (CalcAtmosphere1962(z + step).density -
                         CalcAtmosphere1962(z - step).density) / (2 * step);
    const double dt = (CalcAtmosphere1962(z + step).temperature -
                       CalcAtmosphere1962(z - step).temperature) / (2 * step);
    constexpr double kCentralDiffRel = 1e-6;  // truncation 3e-8 + rounding ~1e-10/step
    EXPECT_NEAR(s.density.v[0] / drho, 1.0, kCentralDiffRel) << z;
    EXPECT_NEAR(s.temperature.v[0], dt, kCentralDiffRel * 1e-2 + 1e-9) << z;
    EXPECT_LT(s.density.v[0], 0.0);  // not trivially zero: density falls with height
    // Same formula; ceres' pow(Jet, double) rounds differently, and TEMP^B amplifies a
    // base's rounding by |B| ≤ 35: allow 64 ε.
    const double rho = CalcAtmosphere1962(z).density;
    EXPECT_NEAR(s.density.a, rho, 64 * 2.2e-16 * rho);
  }
}

// ---- the 1976 standard (core/models/atmosphere_1976.h) ----------------------------------

// The PDAS tables print 4–5 significant digits: one unit in the last printed digit is the
// tolerance (the 1976 model is the tables' own, so no model term is added), −2 … 86 km and
// −1 … 65 kft; above 51 km this is what tells 1976 from 1962 (they differ by up to 1.5 %).
TEST(Atmosphere1976Test, MatchesPdasTablesTo86km) {
  // Above 50 km the PDAS SI table's p and ρ depart from the standard's own printed values by
  // up to 4.8e-4 (86 km: the standard's 0.37338 Pa, PDAS 0.3732; ours 0.37338, and an
  // independent evaluation of the standard's layers agrees with ours to 1e-6): 5e-4.
  constexpr double kPdasPressureRel = 5e-4;
  EXPECT_EQ(CheckAgainstPdas(CalcAtmosphere1976<double>, 86000.0, kPdasPressureRel), 45 + 67);
  // The standard's printed value at 86 km (Table I: 3.7338E-1 Pa), to its last digit.
  EXPECT_NEAR(CalcAtmosphere1976(86000.0).pressure, 0.37338, 0.5e-5);
}

// The base pressures the layers imply, against the standard's Table I values (printed to
// 6–7 digits: 22632.06 Pa at 11 km … 3.956420 Pa at 71 km geopotential); half a unit in the
// last printed digit, relative 3e-7 at most.
TEST(Atmosphere1976Test, BasePressuresAreTheStandards) {
  constexpr std::array<double, atmosphere_1976::kLayerCount> kPrinted = {
      101325.0, 22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420};
  constexpr double kPrintedRel = 3e-7;
  for (std::size_t i = 0; i < kPrinted.size(); ++i) {
    EXPECT_NEAR(atmosphere_1976::Layers()[i].base_pressure / kPrinted[i], 1.0, kPrintedRel) << i;
  }
  // And the profile is continuous at every base (the layers are built from their tops).
  for (std::size_t i = 1; i < kPrinted.size(); ++i) {
    const double h = atmosphere_1976::kBaseAltitude[i];
    const double z = atmosphere_1976::kEarthRadius * h / (atmosphere_1976::kEarthRadius - h);
    const double below = CalcAtmosphere1976(z * (1 - 1e-12)).pressure;
    EXPECT_NEAR(below / atmosphere_1976::Layers()[i].base_pressure, 1.0, 1e-9) << i;
  }
}

TEST(Atmosphere1976Test, OutOfRangeAndNanNameTheValue) {
  try {
    CalcAtmosphere1976(86001.0);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("86001 m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1976"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CalcAtmosphere1976(-5001.0), RunError);
  EXPECT_THROW(CalcAtmosphere1976(std::nan("")), RunError);
  EXPECT_NO_THROW(CalcAtmosphere1976(atmosphere_1976::kMaxAltitude));
}

TEST(Atmosphere1976Test, JetDerivativeMatchesCentralDifference) {
  using Jet = ceres::Jet<double, 1>;
  for (double z : {500.0, 15000.0, 40000.0, 80000.0}) {
    const AtmosphereSample<Jet> s = CalcAtmosphere1976(Jet(z, 0));
    const double step = 1.0;  // [m], as for 1962
    const double drho = (CalcAtmosphere1976(z + step).density -
                         CalcAtmosphere1976(z - step).density) / (2 * step);
    constexpr double kCentralDiffRel = 1e-6;  // as for 1962
    EXPECT_NEAR(s.density.v[0] / drho, 1.0, kCentralDiffRel) << z;
  }
}

TEST(GravityTest, ListingConstantsAndInverseSquare) {
  EXPECT_NEAR(kListingGravity, 9.805416, 5e-7);          // the metric deck's printed value
  EXPECT_NEAR(kListingEarthRadius, 6378377.0, 0.5);      // printed to 1 m
  EXPECT_EQ(CalcGravity(0.0), kListingGravity);
  const double z = 10000.0;
  const double expected = kListingGravity * std::pow(kListingEarthRadius / (kListingEarthRadius + z), 2);
  EXPECT_NEAR(CalcGravity(z), expected, 4 * 2.2e-16 * expected);
  using Jet = ceres::Jet<double, 1>;
  const Jet g = CalcGravity(Jet(z, 0));
  EXPECT_NEAR(g.v[0], -2.0 * g.a / (kListingEarthRadius + z), 1e-15);
}

}  // namespace
}  // namespace drogue::core
