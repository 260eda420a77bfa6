/// NESC atmospheric check cases (NASA/TM-2015-218675) run through the single-body quaternion
/// system on a flat, non-rotating earth, against the participating simulations' files in
/// validation/nesc_atmos01…02. Known differences, and how they are handled:
/// - Round rotating WGS-84 earth with J2 gravity (cases 1, 2). Case 1: the flat-earth run is
///   given the NESC gravity along the vertical through the external-load hook,
///   g(h) = GM/r² (1 + 1.5 J2 (a/r)²) − ω_E² r at the equator, r = a + h (gravitation with
///   J2 at latitude 0, less the centrifugal term). Left out: Coriolis (the 2.1 ft/s eastward
///   drift, not compared) and its second-order effect on altitude, bounded below.
/// - Attitude relative to the Earth-fixed local NED frame turning at ω_E about local north:
///   our inertial attitude is turned into that frame before the Euler angles are compared.
/// Cases 3 (aero damping) and 4 (drag, US 1976 atmosphere, inverse-square gravity) need
/// core/models/aero_loads.h and core/models/atmosphere.h through the same load hook; not run yet.

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/numerics/integrators.h"
#include "core/multibody/multibody_system.h"
#include "tests/core/multibody/single_body_system.h"
#include "tests/core/multibody/quat_test_util.h"

using drogue::core::models::BodyLoad;
using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::models::RigidBodyKinematics;
using drogue::core::models::RigidBodyParameters;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::models::Vector3;

namespace drogue::core {
namespace {

using test::RigidBodyStated;
using test::SingleBodySystem;

using Idx = RigidBodyStateIndex;
using test::CsvTable;
using test::NescSimRow;
using test::ReferencePath;

constexpr double kFt = 0.3048;                    // m per ft, exact
constexpr double kSlug = 4.4482216152605 / kFt;   // kg per slug
constexpr double kDeg = M_PI / 180.0;
// NESC environment constants (nesc_common/README.md, spreadsheet rows 5–13).
constexpr double kGm = 1.407644311e16 * kFt * kFt * kFt;  // [m³/s²]
constexpr double kEquatorialRadius = 20925646.99508 * kFt;  // [m] WGS-84 a
constexpr double kJ2 = 1.08262982e-3;
constexpr double kEarthRate = 7.2921130238677e-5;  // [rad/s]

/// NESC gravity along the local vertical at the equator (see file comment), as a load on a
/// system whose own uniform gravity is zero.
struct NescEquatorGravity {
  double mass;  ///< [kg]
  template <typename T>
  void CalcLoads(double, const RigidBodyKinematics<T>& body, const RigidBodyKinematics<T>*,
                 BodyLoad<T>* load, BodyLoad<T>*) const {
    const T r = kEquatorialRadius + body.p_IBcm_I.z();
    const T ratio = kEquatorialRadius / r;
    const T g = kGm / (r * r) * (1.0 + 1.5 * kJ2 * ratio * ratio) - kEarthRate * kEarthRate * r;
    const Vector3<T> f_I(T(0.0), T(0.0), -mass * g);
    load->f_B = body.R_IB.transpose() * f_I;
  }
};

/// Our value must lie inside the participating simulations' range, widened by `margin`.
/// Returns the worst excursion outside the range (≤ 0 inside).
double ExcursionOutsideRange(double ours, const std::vector<double>& sims) {
  double lo = sims.front(), hi = sims.front();
  for (double v : sims) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return std::max(lo - ours, ours - hi);
}

std::vector<CsvTable> LoadSims(const std::string& folder, const std::string& stem,
                               const std::vector<int>& ids) {
  std::vector<CsvTable> sims;
  for (int id : ids) {
    sims.emplace_back(ReferencePath(folder + "/" + stem + std::to_string(id) + ".csv"));
  }
  return sims;
}

/// Integrates and stores the state on a 0.01 s grid (every file's rows lie on it).
template <class System>
std::vector<RigidBodyStated> RunOnGrid(const System& system, RigidBodyStated x, double rtol) {
  DormandPrinceOptions options;
  options.rtol = rtol;
  options.atol = rtol;
  DormandPrince54<System, RigidBodyStated> dp(system, options);
  std::vector<double> out;
  for (int i = 0; i <= 3000; ++i) out.push_back(0.01 * i);
  std::vector<RigidBodyStated> rows;
  dp.Integrate(0.0, &x, 30.0, out, [&](double, const RigidBodyStated& y) { rows.push_back(y); });
  return rows;
}

std::size_t GridIndex(double t) { return static_cast<std::size_t>(std::lround(t / 0.01)); }

TEST(NescCheckCases, Case01DroppedSphereAltitudeAndSinkRate) {
  const double mass = 1.0 * kSlug;
  RigidBodyParameters body;
  body.mass = mass;
  body.I_Bcm_B = Eigen::Matrix3d::Identity() * 3.6 * kSlug * kFt * kFt;
  const SingleBodySystem<NescEquatorGravity> system(body, Eigen::Vector3d::Zero(),
                                                    NescEquatorGravity{mass});
  RigidBodyStated x = RigidBodyStated::Zero();
  x(Idx::kPx + 2) = 30000.0 * kFt;
  x(Idx::kQ0) = 1.0;
  const auto ours = RunOnGrid(system, x, 1e-12);
  const auto sims = LoadSims("nesc_atmos01_dropped_sphere_no_drag", "Atmos_01_sim_0",
                             {1, 2, 3, 4, 5, 6});
  // Neglected Coriolis: the eastward drift v_E ≈ 2.33e-3 t² ft/s feeds back a vertical
  // acceleration 2 ω_E v_E, i.e. Δz ≈ 2.8e-8 t⁴ ft = 0.023 ft and Δv ≈ 0.003 ft/s at 30 s.
  // Twice that is the margin outside the simulations' own spread.
  constexpr double kAltitudeMarginFt = 0.05;
  constexpr double kSinkRateMarginFtS = 0.006;
  double worst_alt = -1e9, worst_vz = -1e9, max_spread_alt = 0.0;
  for (std::size_t row = 0; row < sims[0].rows(); ++row) {
    const double t = sims[0](row, "time");
    const RigidBodyStated& y = ours.at(GridIndex(t));
    std::vector<double> alt, vd;
    for (const CsvTable& s : sims) {
      const std::size_t r = NescSimRow(s, row, t);
      alt.push_back(s(r, "altitudeMsl_ft"));
      vd.push_back(s(r, "feVelocity_ft_s_Z"));
    }
    const double alt_ours = y(Idx::kPx + 2) / kFt;
    const double vd_ours = -y(Idx::kVx + 2) / kFt;  // NED down = −Z up
    worst_alt = std::max(worst_alt, ExcursionOutsideRange(alt_ours, alt));
    worst_vz = std::max(worst_vz, ExcursionOutsideRange(vd_ours, vd));
    max_spread_alt = std::max(max_spread_alt, *std::max_element(alt.begin(), alt.end()) -
                                                  *std::min_element(alt.begin(), alt.end()));
  }
  std::printf("case 1: worst excursion outside SIM range: altitude %.4f ft (spread %.4f ft), "
              "sink rate %.5f ft/s; final altitude %.4f ft\n",
              worst_alt, max_spread_alt, worst_vz, ours.back()(Idx::kPx + 2) / kFt);
  EXPECT_LT(worst_alt, kAltitudeMarginFt);
  EXPECT_LT(worst_vz, kSinkRateMarginFtS);
}

/// 3-2-1 Euler angles (yaw, pitch, roll) [deg] of R (body → reference axes).
std::array<double, 3> Euler321Deg(const Eigen::Matrix3d& R) {
  return {std::atan2(R(1, 0), R(0, 0)) / kDeg, -std::asin(std::clamp(R(2, 0), -1.0, 1.0)) / kDeg,
          std::atan2(R(2, 1), R(2, 2)) / kDeg};
}

double WrapDeg(double a) { return std::remainder(a, 360.0); }

TEST(NescCheckCases, Case02TumblingBrickRatesAndAttitude) {
  // Rotation only (gravity exerts no moment, no aero): the inertial axes are taken as the
  // initial local NED axes, body aligned with them, inertial rates (10, 20, 30) deg/s.
  RigidBodyParameters body;
  body.mass = 0.155404754 * kSlug;
  const double kI = kSlug * kFt * kFt;
  body.I_Bcm_B = Eigen::Vector3d(0.00189422 * kI, 0.006211019 * kI, 0.007194665 * kI).asDiagonal();
  const SingleBodySystem<> system(body, Eigen::Vector3d::Zero());
  RigidBodyStated x = RigidBodyStated::Zero();
  x(Idx::kQ0) = 1.0;
  x.segment<3>(Idx::kWx) << 10.0 * kDeg, 20.0 * kDeg, 30.0 * kDeg;
  const auto ours = RunOnGrid(system, x, 1e-12);
  // SIM 02 is left out of the attitude comparison: it deviates by up to 3.7° from the
  // closed form while SIM 01/04/05 agree with it to < 1e-4° (validation README); its rates are
  // kept.
  const auto rate_sims = LoadSims("nesc_atmos02_tumbling_brick_no_damping", "Atmos_02_sim_0",
                                  {1, 2, 4, 5, 6});
  const std::vector<std::size_t> attitude_sims = {0, 2, 3, 4};  // SIM 01, 04, 05, 06
  // Margins outside the ensemble range: our integration error (rtol 1e-12, < 1e-8 deg/s) and
  // the files' printed digits (SIM 02 writes ~6 significant digits: 1e-4 deg/s on 30 deg/s;
  // the angles are written to ≥ 1e-6°, and wrap at ±180°).
  constexpr double kRateMarginDegS = 1e-4;
  constexpr double kAngleMarginDeg = 1e-4;
  const char* kRateCols[3] = {"bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
                              "bodyAngularRateWrtEi_deg_s_Yaw"};
  const char* kAngleCols[3] = {"eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll"};
  double worst_rate = -1e9, worst_angle = -1e9;
  for (std::size_t row = 0; row < rate_sims[0].rows(); ++row) {
    const double t = rate_sims[0](row, "time");
    const RigidBodyStated& y = ours.at(GridIndex(t));
    for (int i = 0; i < 3; ++i) {
      std::vector<double> v;
      for (const CsvTable& s : rate_sims) v.push_back(s(NescSimRow(s, row, t), kRateCols[i]));
      worst_rate = std::max(worst_rate, ExcursionOutsideRange(y(Idx::kWx + i) / kDeg, v));
    }
    // Local NED turns about its north (x) axis at ω_E: R_NB = Rx(ω_E t)ᵀ R_IB.
    const Eigen::Quaterniond q_IB(y(Idx::kQ0), y(Idx::kQ0 + 1), y(Idx::kQ0 + 2), y(Idx::kQ0 + 3));
    const Eigen::Matrix3d R_NB =
        Eigen::AngleAxisd(-kEarthRate * t, Eigen::Vector3d::UnitX()).toRotationMatrix() *
        q_IB.toRotationMatrix();
    const std::array<double, 3> euler = Euler321Deg(R_NB);
    for (int i = 0; i < 3; ++i) {
      // Differences, wrapped to ±180°, must straddle zero within the margin.
      std::vector<double> d;
      for (std::size_t k : attitude_sims) {
        const CsvTable& s = rate_sims[k];
        d.push_back(WrapDeg(euler[static_cast<std::size_t>(i)] -
                            s(NescSimRow(s, row, t), kAngleCols[i])));
      }
      worst_angle = std::max(worst_angle, ExcursionOutsideRange(0.0, d));
    }
  }
  std::printf("case 2: worst excursion outside SIM range: rates %.2e deg/s, Euler angles %.2e deg\n",
              worst_rate, worst_angle);
  EXPECT_LT(worst_rate, kRateMarginDegS);
  EXPECT_LT(worst_angle, kAngleMarginDeg);
}

}  // namespace
}  // namespace drogue::core
