/// NESC atmospheric check cases 7 (steady wind) and 8 (wind shear) through the full Case
/// pipeline (TOML → Case → both formulations), against validation/nesc_atmos07, 08 and the
/// no-wind case 6.
///
/// What is compared, and why (docs/validation.md, "NESC cases 7 and 8"): NESC flies these
/// over a rotating WGS-84 Earth with J2; drogue's Earth is flat and fixed with the 1974
/// inverse-square g(Z). That alone moves the absolute quantities far outside the
/// simulations' spread (case 6 against drogue's still-air run: 33 ft in altitude, 1.84 ft/s
/// of Coriolis drift east). So the tests compare what the wind causes: drogue's (windy −
/// still) difference of altitude, east and down velocity against (case N − case 6) of each
/// simulation. What the gravity and the rotation still change in that difference is measured
/// with a point-mass model of the sphere run twice, under drogue's Earth and under NESC's
/// (J2 gravity less the centrifugal term on the equator, Coriolis), and subtracted, as the
/// gravity-model effect is for cases 1–4.
///
/// Frames: drogue's inertial axes are NESC's local NED turned half a turn about north:
/// x north, y west, z up (vE = −YD, vD = −ZD).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/atmosphere.h"
#include "core/models/environment.h"
#include "core/numerics/integrators.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"
#include "tests/acceptance/nesc_environment.h"
#include "tests/core/multibody/quat_test_util.h"

namespace drogue {
namespace {

namespace col = core::output::col;
using core::output::OutputRow;
using core::test::CsvTable;
using core::test::NescSimRow;
using core::test::ReferencePath;

constexpr double kFt = core::models::units::kMetrePerFoot;
constexpr double kSphereCd = 0.1;  ///< [-] the sphere's drag coefficient (nesc_common/README.md)
/// DP5(4) tolerance of the quaternion runs: integration error far below every difference.
constexpr double kQuaternionTolerance = 1e-11;
/// The legacy runs' step [s]: RK4 at 0.01 s on this smooth drop errs by < 1e-8 ft/s.
constexpr double kLegacyDt1 = 0.01;
/// The point-mass model's RK4 step [s]: 1e-3 s, error ~1e-12 over 30 s (smooth ODE).
constexpr double kPointMassStep = 1e-3;
constexpr int kRows = 301;       ///< the 0.1 s rows of 0 … 30 s
constexpr int kStepsPerRow = 100;  ///< 0.1 s / kPointMassStep

/// The three compared quantities, in NESC's units: altitude [ft], vE and vD [ft/s].
using Quantities = std::array<double, 3>;
constexpr std::array<const char*, 3> kColumns = {"altitudeMsl_ft", "feVelocity_ft_s_Y",
                                                 "feVelocity_ft_s_Z"};
constexpr std::array<const char*, 3> kNames = {"altitude [ft]", "vE [ft/s]", "vD [ft/s]"};

Quantities FromRow(const OutputRow& r) { return {r[col::Z] / kFt, -r[col::YD] / kFt, -r[col::ZD] / kFt}; }

/// The sphere as a point mass over drogue's Earth, in its axes (SI): the 1974 g(Z) along −z,
/// drag −(ρ/2)(CD S/m) |v − w| (v − w) with drogue's atmosphere and wind. State (p, v).
struct PointMass {
  const core::models::Environment* environment = nullptr;
  double cds_over_m = 0;  ///< [m²/kg]
  using State = Eigen::Matrix<double, 6, 1>;
  void operator()(double, const State& x, State& xdot) const {
    const Eigen::Vector3d v = x.tail<3>();
    const double z = x(2);
    // Spelled out (not Environment::AirRelative): the pipeline's own subtraction is under test.
    const Eigen::Vector3d v_air = v - environment->Wind(z);
    const double rho = environment->Atmosphere(z).density;
    Eigen::Vector3d a = -0.5 * rho * cds_over_m * v_air.norm() * v_air;
    a.z() -= core::models::CalcGravity(z);
    xdot.head<3>() = v;
    xdot.tail<3>() = a;
  }
  void Project(State*) const {}
};

/// The point mass from rest at altitude z0 [m], at the 0.1 s rows.
std::vector<Quantities> RunPointMass(const PointMass& model, double z0) {
  PointMass::State x = PointMass::State::Zero();
  x(2) = z0;
  std::vector<Quantities> out;
  double t = 0;
  for (int row = 0; row < kRows; ++row) {
    out.push_back({x(2) / kFt, -x(4) / kFt, -x(5) / kFt});
    for (int k = 0; k < kStepsPerRow; ++k, t += kPointMassStep) {
      core::numerics::Rk4Step(model, t, kPointMassStep, &x);
    }
  }
  return out;
}

/// The sphere over NESC's Earth, in Earth-fixed axes of the equatorial plane (SI): X through
/// the start (longitude 0), Y east, Z north (the axis of rotation). J2 gravitation (radial in
/// that plane), the centrifugal and Coriolis accelerations, drag on the velocity relative to
/// the air, which turns with the Earth and blows along the local east (the case's wind, from
/// drogue's environment at the height |r| − a). It has what drogue's flat model lacks: the
/// rotation and the curvature (the local vertical turns as the sphere drifts east).
struct NescPointMass {
  const core::models::Environment* environment = nullptr;
  double cds_over_m = 0;  ///< [m²/kg]
  using State = Eigen::Matrix<double, 6, 1>;
  static constexpr double kA = test::kWgs84A * kFt;  ///< [m]
  struct Local {
    Eigen::Vector3d up, east;
    double height;
  };
  static Local LocalAxes(const Eigen::Vector3d& p) {
    const Eigen::Vector3d up = p.normalized();
    return {up, Eigen::Vector3d::UnitZ().cross(up).normalized(), p.norm() - kA};
  }
  void operator()(double, const State& x, State& xdot) const {
    const Eigen::Vector3d p = x.head<3>(), v = x.tail<3>();
    const Local l = LocalAxes(p);
    // drogue's wind is in (north, west, up) axes.
    const Eigen::Vector3d w_dr = environment->Wind(l.height);
    const Eigen::Vector3d w = w_dr.x() * Eigen::Vector3d::UnitZ() - w_dr.y() * l.east + w_dr.z() * l.up;
    const Eigen::Vector3d v_air = v - w;
    const double rho = environment->Atmosphere(l.height).density;
    const Eigen::Vector3d omega(0.0, 0.0, test::kEarthRate);
    Eigen::Vector3d a = -0.5 * rho * cds_over_m * v_air.norm() * v_air;
    a -= test::NescEquatorGravitation(p.norm() / kFt) * kFt * l.up;
    a -= omega.cross(omega.cross(p)) + 2.0 * omega.cross(v);
    xdot.head<3>() = v;
    xdot.tail<3>() = a;
  }
  void Project(State*) const {}
};

std::vector<Quantities> RunNescPointMass(const NescPointMass& model, double z0) {
  NescPointMass::State x = NescPointMass::State::Zero();
  x(0) = NescPointMass::kA + z0;
  std::vector<Quantities> out;
  double t = 0;
  for (int row = 0; row < kRows; ++row) {
    const NescPointMass::Local l = NescPointMass::LocalAxes(x.head<3>());
    const Eigen::Vector3d v = x.tail<3>();
    out.push_back({l.height / kFt, v.dot(l.east) / kFt, -v.dot(l.up) / kFt});
    for (int k = 0; k < kStepsPerRow; ++k, t += kPointMassStep) {
      core::numerics::Rk4Step(model, t, kPointMassStep, &x);
    }
  }
  return out;
}


std::vector<Quantities> QuaternionRun(const core::models::Case& c) {
  core::quaternion::QuaternionOptions o;
  o.integrator = core::quaternion::QuaternionIntegrator::kDormandPrince54;
  o.rtol = o.atol = kQuaternionTolerance;
  std::vector<Quantities> out;
  const core::quaternion::RunSummary s =
      core::quaternion::RunQuaternion(c, o, [&](const OutputRow& r) { out.push_back(FromRow(r)); });
  EXPECT_EQ(s.reason, core::quaternion::EndReason::kTime) << s.error;
  return out;
}

std::vector<Quantities> LegacyRun(const core::models::Case& c) {
  legacy_euler::LegacyOptions o;
  o.single_precision_trig = false;  // the formulation, not the 1974 REAL*4 trigonometry
  o.dt1_override = kLegacyDt1;
  std::vector<Quantities> out;
  const legacy_euler::RunSummary s =
      legacy_euler::RunLegacy(c, o, [&](const OutputRow& r) { out.push_back(FromRow(r)); });
  EXPECT_EQ(s.reason, legacy_euler::EndReason::kTime) << s.error;
  return out;
}

std::vector<Quantities> Difference(const std::vector<Quantities>& a, const std::vector<Quantities>& b) {
  std::vector<Quantities> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) d[i][k] = a[i][k] - b[i][k];
  }
  return d;
}

std::vector<CsvTable> LoadCase(const std::string& folder, int number) {
  std::vector<CsvTable> sims;
  char stem[32];
  for (int id = 1; id <= 6; ++id) {
    std::snprintf(stem, sizeof stem, "/Atmos_%02d_sim_%02d.csv", number, id);
    sims.emplace_back(ReferencePath(folder + stem));
  }
  return sims;
}

struct Excursions {
  Quantities outside{-1e9, -1e9, -1e9};  ///< worst excursion outside the SIMs' range
  Quantities spread{0, 0, 0};            ///< widest SIM range
};

/// How far `ours` (per 0.1 s row) lies outside the range of the six simulations' (case N −
/// case 6), per quantity, at every row.
Excursions Compare(const std::vector<Quantities>& ours, const std::vector<CsvTable>& windy,
                   const std::vector<CsvTable>& calm) {
  Excursions e;
  for (std::size_t row = 0; row < windy[0].rows(); ++row) {
    const double t = windy[0](row, "time");
    for (std::size_t k = 0; k < 3; ++k) {
      std::vector<double> d;
      for (std::size_t s = 0; s < windy.size(); ++s) {
        d.push_back(windy[s](NescSimRow(windy[s], row, t), kColumns[k]) -
                    calm[s](NescSimRow(calm[s], row, t), kColumns[k]));
      }
      const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
      e.outside[k] = std::max(e.outside[k], std::max(*lo - ours.at(row)[k], ours.at(row)[k] - *hi));
      e.spread[k] = std::max(e.spread[k], *hi - *lo);
    }
  }
  return e;
}

struct WindCase {
  const char* toml;
  const char* folder;
  int number;
};

/// How well the Earth-model correction is known, relative to its size: in still air the NESC
/// point mass reproduces case 6 (SIM 01) to 0.28 ft of the 33.6 ft altitude difference and
/// 0.041 of the 1.95 ft/s sink-rate difference it corrects (≤ 2.1 %, inside case 6's own
/// spread of 0.9 ft and 0.14 ft/s); 5 % is more than twice that.
constexpr double kEarthCorrectionRel = 0.05;
/// Two printed digits of a difference of two files: SIM 02 prints 1e-5 ft and 1e-8 ft/s.
constexpr Quantities kPrintedDigits = {2e-5, 2e-8, 2e-8};
/// drogue's drag on the tabulated (CD cos α, CD sin α), linear between 0.5° nodes, is short
/// by ≤ h²/8 (case 4): the pipeline's wind effect against its own point mass, relative.
constexpr double kTableShortening = (0.5 * M_PI / 180.0) * (0.5 * M_PI / 180.0) / 8.0;

void CheckWindCase(const WindCase& wc) {
  const core::models::Case windy = core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/validation/" + wc.toml);
  core::models::Case calm = windy;
  calm.wind = core::models::WindData{};  // the same case in still air: NESC case 6's counterpart
  const std::vector<CsvTable> sims = LoadCase(wc.folder, wc.number);
  const std::vector<CsvTable> case6 = LoadCase("nesc_atmos06_sphere_drag_ellipsoidal_earth", 6);

  // What drogue's flat, fixed Earth changes in the wind's effect: the point mass under
  // drogue's Earth and under NESC's, with and without the wind.
  const core::models::Environment env_windy = core::models::MakeEnvironment(windy), env_calm = core::models::MakeEnvironment(calm);
  const double cds_over_m = kSphereCd * windy.forebody.ref_area / (windy.forebody.weight / core::models::kListingG0);
  const double z0 = windy.initial.p_IBo_I[2];
  const auto point_mass = [&](const core::models::Environment& e, bool nesc_earth) {
    return nesc_earth ? RunNescPointMass(NescPointMass{&e, cds_over_m}, z0)
                      : RunPointMass(PointMass{&e, cds_over_m}, z0);
  };
  const std::vector<Quantities> ours_effect = Difference(point_mass(env_windy, false), point_mass(env_calm, false));
  const std::vector<Quantities> nesc_effect = Difference(point_mass(env_windy, true), point_mass(env_calm, true));
  const std::vector<Quantities> earth_effect = Difference(ours_effect, nesc_effect);

  // The residual rotation effect on the absolute quantities, for the record: NESC's point
  // mass in still air against case 6 (SIM 01), and drogue's against it.
  const std::vector<Quantities> nesc_calm = point_mass(env_calm, true);
  const std::vector<Quantities> ours_calm = point_mass(env_calm, false);
  const std::size_t last = kRows - 1;
  std::printf("NESC %d: at 30 s, still air: drogue's Earth - NESC's (point mass): altitude %.3f ft, "
              "vE %.4f ft/s, vD %.4f ft/s; NESC's point mass - case 6 SIM 01: %.3f ft, %.5f ft/s, "
              "%.5f ft/s\n",
              wc.number, ours_calm[last][0] - nesc_calm[last][0], ours_calm[last][1] - nesc_calm[last][1],
              ours_calm[last][2] - nesc_calm[last][2],
              nesc_calm[last][0] - case6[0](last, kColumns[0]), nesc_calm[last][1] - case6[0](last, kColumns[1]),
              nesc_calm[last][2] - case6[0](last, kColumns[2]));

  for (int formulation = 0; formulation < 2; ++formulation) {
    const bool quaternion = formulation == 0;
    const std::vector<Quantities> effect =
        quaternion ? Difference(QuaternionRun(windy), QuaternionRun(calm))
                   : Difference(LegacyRun(windy), LegacyRun(calm));
    ASSERT_EQ(effect.size(), static_cast<std::size_t>(kRows));
    double pipeline = 0, largest = 0;  // the full pipeline against its own point mass
    std::vector<Quantities> corrected(effect.size());
    for (std::size_t i = 0; i < effect.size(); ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        pipeline = std::max(pipeline, std::abs(effect[i][k] - ours_effect[i][k]));
        largest = std::max(largest, std::abs(ours_effect[i][k]));
        corrected[i][k] = effect[i][k] - earth_effect[i][k];
      }
    }
    const Excursions raw = Compare(effect, sims, case6);
    const Excursions fixed = Compare(corrected, sims, case6);
    EXPECT_LT(pipeline, kTableShortening * largest);
    for (std::size_t k = 0; k < 3; ++k) {
      double correction = 0;
      for (const Quantities& q : earth_effect) correction = std::max(correction, std::abs(q[k]));
      const double margin = kEarthCorrectionRel * correction + kPrintedDigits[k];
      std::printf("NESC %d %s: wind effect on %s at 30 s %.5f; Earth-model effect up to %.5f; outside "
                  "the SIMs' range raw %.2e, corrected %.2e (margin %.2e, spread %.5f); pipeline vs point mass %.2e\n",
                  wc.number, quaternion ? "quaternion" : "legacy", kNames[k], effect[last][k],
                  correction, raw.outside[k], fixed.outside[k], margin, fixed.spread[k], pipeline);
      EXPECT_LT(fixed.outside[k], margin) << kNames[k];
      // And the run itself, uncorrected, is off by no more than the Earth-model effect.
      EXPECT_LT(raw.outside[k], correction + margin) << kNames[k];
    }
  }
}

TEST(NescWindCases, Case07SteadyWind) {
  CheckWindCase({"nesc_case07_sphere_drag_steady_wind.toml", "nesc_atmos07_sphere_drag_steady_wind", 7});
}

TEST(NescWindCases, Case08WindShear) {
  CheckWindCase({"nesc_case08_sphere_drag_wind_shear.toml", "nesc_atmos08_sphere_drag_wind_shear", 8});
}

}  // namespace
}  // namespace drogue
