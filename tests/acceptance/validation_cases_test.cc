/// The single-body validation cases of data/validation/ run through the full Case pipeline
/// (TOML reader → Case → RunQuaternion with DP5(4), and RunLegacy at a small DT1), against
/// the NESC atmospheric check cases 1–4 (validation/nesc_atmos01…04) and the torque-free
/// references (validation/torque_free_rigid_body). Known differences, their sizes and the
/// error tables: docs/validation.md.
///
/// Frames: the NESC (and brick/top reference) axes map to the 1974 ones by a half turn about
/// x, T = diag(1, −1, −1), for the inertial and the body axes alike: R_IB(1974) = T R T,
/// ω(1974) = T ω, and the 1974 angles (ψ, θ, φ) equal the 3-2-1 (yaw, pitch, roll). The Drake
/// cylinder's world is already x, y, z-up: no mapping.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "core/models/atmosphere.h"
#include "core/io/read_case.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"
#include "tests/acceptance/nesc_environment.h"
#include "tests/core/multibody/quat_test_util.h"

namespace drogue {
namespace {

using core::output::OutputRow;
using core::test::CsvTable;
using core::test::NescSimRow;
using core::test::ReferencePath;
namespace col = core::output::col;

constexpr double kFt = 0.3048;  // [m/ft], exact
constexpr double kDeg = M_PI / 180.0;
using test::kEarthRate;
using test::kNescGm;
using test::kRoundEarthRadius;
using test::NescEquatorGravity;

/// Relative and absolute DP5(4) tolerance of every quaternion run: tight enough that the
/// integration error (≲ 1e-9 relative over the runs) is far below every difference compared.
constexpr double kQuaternionTolerance = 1e-11;

core::models::Case ReadValidationCase(const std::string& name) {
  return core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/validation/" + name);
}

std::vector<OutputRow> RunQuaternionRows(const core::models::Case& c) {
  core::quaternion::QuaternionOptions options;
  options.integrator = core::quaternion::QuaternionIntegrator::kDormandPrince54;
  options.rtol = kQuaternionTolerance;
  options.atol = kQuaternionTolerance;
  std::vector<OutputRow> rows;
  const core::quaternion::RunSummary s =
      core::quaternion::RunQuaternion(c, options, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_EQ(s.reason, core::quaternion::EndReason::kTime) << s.error;
  return rows;
}

std::vector<OutputRow> RunLegacyRows(const core::models::Case& c, double dt1,
                                     legacy_euler::RunSummary* summary = nullptr,
                                     bool may_fail = false) {
  legacy_euler::LegacyOptions options;
  options.single_precision_trig = false;  // the formulation's error, not the 1974 REAL*4 trig
  options.dt1_override = dt1;
  std::vector<OutputRow> rows;
  const legacy_euler::RunSummary s =
      legacy_euler::RunLegacy(c, options, [&](const OutputRow& r) { rows.push_back(r); });
  if (!may_fail) {
    EXPECT_EQ(s.reason, legacy_euler::EndReason::kTime) << s.error;
  }
  if (summary != nullptr) *summary = s;
  return rows;
}

/// R_IB (body → inertial, 1974 axes) of a row: from Q0..Q3 when present (quaternion model),
/// else from the 1974 Euler angles (legacy model).
Eigen::Matrix3d RotationIB(const OutputRow& r) {
  if (!std::isnan(r[col::Q0])) {
    return Eigen::Quaterniond(r[col::Q0], r[col::Q1], r[col::Q2], r[col::Q3])
        .normalized()
        .toRotationMatrix();
  }
  return core::models::RotationBIFrom1974({r[col::PSIE], r[col::THEE], r[col::PHIE]}).transpose();
}

/// Rotation angle [rad] between two attitudes; atan2 form, no sqrt of zero.
double AngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return core::test::AttitudeErrorAngle(Eigen::Quaterniond(a), Eigen::Quaterniond(b));
}

const Eigen::Matrix3d kHalfTurnX = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();

/// Rows of `rows` at the times of a reference grid: index by round(t / grid), keeping only
/// rows within kGridMatch of a grid point (legacy rows after a DT1/5 cut may be off it).
constexpr double kGridMatch = 1e-8;  // [s] ≫ accumulated rounding of t += DT, ≪ DT1/5
std::vector<const OutputRow*> OnGrid(const std::vector<OutputRow>& rows, double grid,
                                     std::size_t n) {
  std::vector<const OutputRow*> out(n, nullptr);
  for (const OutputRow& r : rows) {
    const double k = std::round(r[col::T] / grid);
    if (k < 0 || k >= static_cast<double>(n)) continue;
    if (std::abs(r[col::T] - k * grid) < kGridMatch) out[static_cast<std::size_t>(k)] = &r;
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Torque-free references.
// ---------------------------------------------------------------------------------------

/// Errors of one run against a torque-free reference, maxima over the compared rows.
struct TorqueFreeErrors {
  double attitude = 0;   ///< [rad] rotation angle between ours and the reference
  double rate = 0;       ///< [rad/s] |ω_ours − ω_ref|
  std::size_t rows = 0;  ///< rows compared
};

/// Compares `rows` with a reference whose quaternion columns are `q0…` and rates `p,q,r`
/// (rad/s), mapped to 1974 axes by `map` (T or identity). `select(t, row)` picks the rows
/// to include.
TorqueFreeErrors CompareTorqueFree(const std::vector<OutputRow>& rows, const CsvTable& ref,
                                   double grid, const Eigen::Matrix3d& map,
                                   const std::array<std::string, 7>& cols,
                                   const std::function<bool(const OutputRow&)>& select) {
  TorqueFreeErrors e;
  const std::vector<const OutputRow*> on_grid = OnGrid(rows, grid, ref.rows());
  for (std::size_t i = 0; i < ref.rows(); ++i) {
    const OutputRow* r = on_grid[i];
    if (r == nullptr || !select(*r)) continue;
    const Eigen::Quaterniond q_ref(ref(i, cols[0]), ref(i, cols[1]), ref(i, cols[2]),
                                   ref(i, cols[3]));
    const Eigen::Matrix3d R_ref = map * q_ref.normalized().toRotationMatrix() * map;
    const Eigen::Vector3d w_ref =
        map * Eigen::Vector3d(ref(i, cols[4]), ref(i, cols[5]), ref(i, cols[6]));
    const Eigen::Vector3d w((*r)[col::OMXBE], (*r)[col::OMYBE], (*r)[col::OMZBE]);
    e.attitude = std::max(e.attitude, AngleBetween(RotationIB(*r), R_ref));
    e.rate = std::max(e.rate, (w - w_ref).norm());
    ++e.rows;
  }
  return e;
}

const std::array<std::string, 7> kBrickCols = {"quat0_body_to_inertial", "quat1", "quat2", "quat3",
                                               "p_rad_s", "q_rad_s", "r_rad_s"};
const std::array<std::string, 7> kCylinderCols = {"quat0_body_to_world", "quat1", "quat2", "quat3",
                                                  "wx_body_rad_s", "wy_body_rad_s",
                                                  "wz_body_rad_s"};
const std::string kTorqueFree = "torque_free_rigid_body/";

// Tolerances against the exact solutions. The quaternion runs use DP5(4) at 1e-11 (relative
// and absolute): its global error after N ~ 1e3–1e4 steps is ~N·tol·|ω|·T ~ 1e-8 of a turn;
// 1e-7 rad on attitude and 1e-7 relative on rates leave a factor ~10 above what is seen
// (docs/validation.md) while staying 4 orders below the legacy/NESC differences examined.
constexpr double kQuatAttitudeTol = 1e-7;      // [rad]
constexpr double kQuatRateRelTol = 1e-7;       // [-] of |ω(0)|
// Legacy RK4 at DT1 = 1e-3 s on the brick (|ω| ≈ 0.65 rad/s, 30 s): the RK4 global error
// ~ (ω·DT1)⁴·ω·T ≈ 3e-12·20 rad; Euler-angle kinematics at |θ| ≤ 38° add a factor 1/cos θ.
// 1e-8 rad bounds it with margin; the measured value is in docs/validation.md.
constexpr double kLegacyBrickDt1 = 1e-3;       // [s]
constexpr double kLegacyBrickAttitudeTol = 1e-8;  // [rad]

TEST(ValidationCases, TorqueFreeBrickBothFormulations) {
  const core::models::Case c = ReadValidationCase("torque_free_brick.toml");
  const CsvTable ref(ReferencePath(kTorqueFree + "brick_torque_free_reference_nesc_case2_inertia.csv"));
  const double w0 = std::sqrt(10.0 * 10.0 + 20.0 * 20.0 + 30.0 * 30.0) * kDeg;
  const auto all = [](const OutputRow&) { return true; };
  const TorqueFreeErrors q =
      CompareTorqueFree(RunQuaternionRows(c), ref, 0.01, kHalfTurnX, kBrickCols, all);
  const TorqueFreeErrors l = CompareTorqueFree(RunLegacyRows(c, kLegacyBrickDt1), ref, 0.01,
                                               kHalfTurnX, kBrickCols, all);
  std::printf("torque-free brick, 30 s: quaternion DP5(4) attitude %.3e rad, rate %.3e rad/s "
              "(%zu rows); legacy RK4 DT1 %.0e s attitude %.3e rad, rate %.3e rad/s (%zu rows)\n",
              q.attitude, q.rate, q.rows, kLegacyBrickDt1, l.attitude, l.rate, l.rows);
  EXPECT_EQ(q.rows, ref.rows());
  EXPECT_EQ(l.rows, ref.rows());
  EXPECT_LT(q.attitude, kQuatAttitudeTol);
  EXPECT_LT(q.rate, kQuatRateRelTol * w0);
  EXPECT_LT(l.attitude, kLegacyBrickAttitudeTol);
  EXPECT_LT(l.rate, kLegacyBrickAttitudeTol * w0);
}

TEST(ValidationCases, TorqueFreeCylinderWithGravity) {
  const core::models::Case c = ReadValidationCase("torque_free_cylinder.toml");
  const CsvTable ref(ReferencePath(kTorqueFree + "axisymmetric_cylinder_free_body_reference_drake_case.csv"));
  const std::vector<OutputRow> rows = RunQuaternionRows(c);
  const TorqueFreeErrors q = CompareTorqueFree(rows, ref, 0.01, Eigen::Matrix3d::Identity(),
                                               kCylinderCols, [](const OutputRow&) { return true; });
  const TorqueFreeErrors l =
      CompareTorqueFree(RunLegacyRows(c, 1e-4), ref, 0.01, Eigen::Matrix3d::Identity(),
                        kCylinderCols, [](const OutputRow&) { return true; });
  // Translation: x, y exactly ballistic (gravity is vertical); z against the vertical motion
  // under our own g(Z) = G0 (RE/(RE+Z))², integrated here by RK4 at 1e-4 s (error ~1e-13 m),
  // and its difference to the reference's constant 9.81 m/s² reported.
  const std::vector<const OutputRow*> on_grid = OnGrid(rows, 0.01, ref.rows());
  double z = 3.0, vz = 6.1, t = 0.0, err_xy = 0.0, err_z = 0.0, gravity_effect = 0.0;
  constexpr double kH = 1e-4;
  const auto acc = [](double zz) { return -core::models::CalcGravity(zz); };
  for (std::size_t i = 0; i < ref.rows(); ++i) {
    const double t_i = ref(i, "time_s");
    while (t < t_i - 0.5 * kH) {
      const double k1z = vz, k1v = acc(z);
      const double k2z = vz + 0.5 * kH * k1v, k2v = acc(z + 0.5 * kH * k1z);
      const double k3z = vz + 0.5 * kH * k2v, k3v = acc(z + 0.5 * kH * k2z);
      const double k4z = vz + kH * k3v, k4v = acc(z + kH * k3z);
      z += kH / 6.0 * (k1z + 2 * k2z + 2 * k3z + k4z);
      vz += kH / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      t += kH;
    }
    const OutputRow& r = *on_grid.at(i);
    err_xy = std::max({err_xy, std::abs(r[col::X] - ref(i, "x_m")), std::abs(r[col::Y] - ref(i, "y_m")),
                       std::abs(r[col::XD] - ref(i, "vx_m_s")), std::abs(r[col::YD] - ref(i, "vy_m_s"))});
    err_z = std::max({err_z, std::abs(r[col::Z] - z), std::abs(r[col::ZD] - vz)});
    gravity_effect = std::max(gravity_effect, std::abs(r[col::Z] - ref(i, "z_m")));
  }
  std::printf("torque-free cylinder, 10 s: quaternion attitude %.3e rad, rate %.3e rad/s; "
              "legacy (DT1 1e-4 s) attitude %.3e rad, rate %.3e rad/s; x,y %.3e m; z vs our-g "
              "vertical %.3e m; z vs reference (g 9.81 vs G0 (RE/(RE+Z))^2) %.4f m\n",
              q.attitude, q.rate, l.attitude, l.rate, err_xy, err_z, gravity_effect);
  // Position and velocity: DP5(4) at 1e-11 relative on ~400 m, ~100 m/s.
  constexpr double kPositionTol = 1e-6;  // [m, m/s]
  // ½·Δg·t² with Δg = 9.81 − G0 = 4.58e-3 m/s², plus ½·(2 G0 |Z|max/RE)·t² for Z ≥ −426 m.
  constexpr double kGravityEffectBound = 0.5 * (9.81 - core::models::kListingGravity) * 100.0 +
                                         0.5 * (2.0 * 9.81 * 430.0 / core::models::kListingEarthRadius) * 100.0;
  EXPECT_LT(q.attitude, kQuatAttitudeTol);
  EXPECT_LT(q.rate, kQuatRateRelTol * std::sqrt(56.0));
  EXPECT_LT(err_xy, kPositionTol);
  EXPECT_LT(err_z, kPositionTol);
  EXPECT_LT(gravity_effect, kGravityEffectBound);
}

/// 1 − |sin θ| of a row (the legacy freeze-window measure).
double DistanceFromVertical(const OutputRow& r) { return 1.0 - std::abs(std::sin(r[col::THEE])); }

/// A legacy freeze window the top enters on every pass (its nose comes within ~3.5° of the
/// vertical, outside the case's 0.2° window): 1 − cos 5° = 3.8e-3.
constexpr double kTopWideEpsi = 3.8e-3;
/// Legacy attitude error bound on the top at DT1 = (1/60 s)/400 outside freeze windows:
/// measured 6e-8 rad (no window) and 3.5e-10 rad (before the first wide window); 1e-6 rad
/// leaves the factor ~16 that a halving of the margin to cos θ near vertical could cost.
constexpr double kLegacyTopAttitudeTol = 1e-6;  // [rad]

TEST(ValidationCases, TorqueFreeTopThroughVerticalBothFormulations) {
  const core::models::Case c = ReadValidationCase("torque_free_top_intermediate_axis.toml");
  const CsvTable ref(ReferencePath(kTorqueFree + "asymmetric_top_near_intermediate_axis_reference_jsbsim_case.csv"));
  const double grid = 1.0 / 60.0;
  const double w0 = std::sqrt(1.0 + 225.0 + 1.0);
  const auto all = [](const OutputRow&) { return true; };
  const std::vector<OutputRow> qrows = RunQuaternionRows(c);
  const TorqueFreeErrors q = CompareTorqueFree(qrows, ref, grid, kHalfTurnX, kBrickCols, all);
  double closest = 1.0;
  for (const OutputRow& r : qrows) closest = std::min(closest, DistanceFromVertical(r));
  std::printf("top, 10 s: quaternion DP5(4) attitude %.3e rad, rate %.3e rad/s (%zu rows); "
              "closest approach to vertical at output rows 1-|sin theta| = %.3e\n",
              q.attitude, q.rate, q.rows, closest);
  EXPECT_EQ(q.rows, ref.rows());
  EXPECT_LT(q.attitude, kQuatAttitudeTol);
  EXPECT_LT(q.rate, kQuatRateRelTol * w0);

  // The true closest approach, from a dense (1e-4 s) quaternion output.
  {
    core::models::Case dense = c;
    dense.control.dt1 = 1e-4;
    double d = 1.0, t_min = 0.0;
    for (const OutputRow& r : RunQuaternionRows(dense)) {
      if (DistanceFromVertical(r) < d) {
        d = DistanceFromVertical(r);
        t_min = r[col::T];
      }
    }
    std::printf("top: closest approach 1-|sin theta| = %.4e (%.3f deg from vertical) at t = %.4f s\n",
                d, std::acos(1.0 - d) / kDeg, t_min);
  }
  // Legacy at DT1 = grid/N: its error before the first freeze window, and overall, with the
  // case's EPSI (0.2 deg) and with a window wide enough to be entered on every pass.
  for (const double epsi : {c.control.epsi, kTopWideEpsi})
  for (const double dt1 : {grid / 100.0, grid / 400.0}) {
    core::models::Case lc = c;
    lc.control.epsi = epsi;
    legacy_euler::RunSummary s;
    const bool wide = epsi == kTopWideEpsi;
    const std::vector<OutputRow> lrows = RunLegacyRows(lc, dt1, &s, wide);
    std::printf("EPSI = %.2e (%s at t = %.4f s%s%s): ", epsi,
                s.reason == legacy_euler::EndReason::kTime ? "ended" : "FAILED", s.t_end,
                s.reason == legacy_euler::EndReason::kTime ? "" : ": ", s.error.c_str());
    const double first_window = s.windows.empty() ? 1e9 : s.windows.front().t_enter;
    const TorqueFreeErrors before = CompareTorqueFree(
        lrows, ref, grid, kHalfTurnX, kBrickCols,
        [&](const OutputRow& r) { return r[col::T] < first_window; });
    const TorqueFreeErrors overall = CompareTorqueFree(lrows, ref, grid, kHalfTurnX, kBrickCols, all);
    std::printf("top, legacy RK4 DT1 = %.3e s: %zu freeze windows, true frozen time %.3e s; "
                "before the first window (t < %.4f s): attitude %.3e rad, rate %.3e rad/s; "
                "over 10 s: attitude %.3e rad, rate %.3e rad/s (%zu rows)\n",
                dt1, s.windows.size(), s.true_frozen_time, first_window, before.attitude,
                before.rate, overall.attitude, overall.rate, overall.rows);
    // Case EPSI: the top never enters the 0.2° window (closest 0.202°), so the legacy error is
    // the Euler-angle RK4 error near the singularity (ψ̇ ~ ω/cos θ), 4th order in DT1 only
    // once ψ̇·DT1 ≪ 1. Wide window: before the first window the error is RK4's; the windows
    // then break the solution (the run fails part-way: recorded, not asserted).
    if (!wide && dt1 < grid / 200.0) {
      EXPECT_LT(overall.attitude, kLegacyTopAttitudeTol);
    }
    if (wide) {
      EXPECT_LT(before.attitude, kLegacyTopAttitudeTol);
    }
    for (std::size_t k = 0; k < std::min<std::size_t>(s.windows.size(), 4); ++k) {
      std::printf("  window %zu: %.5f .. %.5f s, %d frozen evaluations\n", k,
                  s.windows[k].true_enter, s.windows[k].true_exit, s.windows[k].frozen_evaluations);
    }
  }
}


// ---------------------------------------------------------------------------------------
// NESC check cases 1–4.
// ---------------------------------------------------------------------------------------

/// Vertical point-mass drop z̈ = −g(z) + ρ(z) ż² CdS/(2m) from rest, by RK4 at kVerticalStep,
/// sampled every 0.01 s over 30 s (3001 samples). SI. Used for the known differences: the
/// same drop under our g(Z) and under NESC's gravity; their difference is the gravity model's
/// effect, subtracted from our run before comparing with the NESC files.
constexpr double kVerticalStep = 1e-3;  // [s]: RK4 error ~1e-12 m over 30 s (smooth ODE)
struct VerticalDrop {
  std::vector<double> z, vz;  ///< [m], [m/s] (vz up)
};
VerticalDrop RunVerticalDrop(const std::function<double(double)>& gravity, double cds_over_2m,
                             double z0) {
  const auto acc = [&](double z, double vz) {
    const double rho = cds_over_2m > 0 ? core::models::CalcAtmosphere1962(z).density : 0.0;
    return -gravity(z) + rho * vz * vz * cds_over_2m;
  };
  VerticalDrop out;
  double z = z0, vz = 0.0;
  constexpr int kSub = 10;  // 0.01 s / kVerticalStep
  for (int i = 0; i <= 3000; ++i) {
    out.z.push_back(z);
    out.vz.push_back(vz);
    for (int k = 0; k < kSub; ++k) {
      const double h = kVerticalStep;
      const double k1z = vz, k1v = acc(z, vz);
      const double k2z = vz + 0.5 * h * k1v, k2v = acc(z + 0.5 * h * k1z, vz + 0.5 * h * k1v);
      const double k3z = vz + 0.5 * h * k2v, k3v = acc(z + 0.5 * h * k2z, vz + 0.5 * h * k2v);
      const double k4z = vz + h * k3v, k4v = acc(z + h * k3z, vz + h * k3v);
      z += h / 6.0 * (k1z + 2 * k2z + 2 * k3z + k4z);
      vz += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return out;
}

double OurGravity(double z) { return core::models::CalcGravity(z); }
/// NESC case 4: inverse-square gravity of the round non-rotating earth.
double NescRoundGravity(double z) {
  const double r = kRoundEarthRadius + z / kFt;
  return kNescGm / (r * r) * kFt;
}

double ExcursionOutsideRange(double ours, const std::vector<double>& sims) {
  const auto [lo, hi] = std::minmax_element(sims.begin(), sims.end());
  return std::max(*lo - ours, ours - *hi);
}

std::vector<CsvTable> LoadSims(const std::string& folder, int case_number, const std::vector<int>& ids) {
  std::vector<CsvTable> sims;
  char stem[32];
  for (int id : ids) {
    std::snprintf(stem, sizeof stem, "/Atmos_%02d_sim_%02d.csv", case_number, id);
    sims.emplace_back(ReferencePath(folder + stem));
  }
  return sims;
}
std::size_t GridIndex(double t) { return static_cast<std::size_t>(std::lround(t / 0.01)); }

struct DropComparison {
  double raw_alt = 0, corrected_alt = 0, corrected_sink = 0;  ///< worst excursions [ft], [ft/s]
  double gravity_effect = 0;  ///< [ft] max |z_ours1D − z_nesc1D|
  double pipeline = 0;        ///< [m] max |Z − z_ours1D|
  double spread = 0;          ///< [ft] max SIM altitude spread
};

DropComparison CompareDrop(const std::vector<OutputRow>& rows, const std::vector<CsvTable>& sims,
                           const VerticalDrop& ours1d, const VerticalDrop& nesc1d) {
  DropComparison d;
  d.raw_alt = d.corrected_alt = d.corrected_sink = -1e9;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    d.pipeline = std::max(d.pipeline, std::abs(rows[i][col::Z] - ours1d.z.at(i)));
  }
  for (std::size_t row = 0; row < sims[0].rows(); ++row) {
    const double t = sims[0](row, "time");
    const std::size_t i = GridIndex(t);
    std::vector<double> alt, vd;
    for (const CsvTable& s : sims) {
      alt.push_back(s(NescSimRow(s, row, t), "altitudeMsl_ft"));
      vd.push_back(s(NescSimRow(s, row, t), "feVelocity_ft_s_Z"));
    }
    const double dz = (ours1d.z[i] - nesc1d.z[i]) / kFt;
    const double dvz = (ours1d.vz[i] - nesc1d.vz[i]) / kFt;
    const double alt_ours = rows.at(i)[col::Z] / kFt;
    const double vd_ours = -rows.at(i)[col::ZD] / kFt;  // NED down = −Z up
    d.gravity_effect = std::max(d.gravity_effect, std::abs(dz));
    d.raw_alt = std::max(d.raw_alt, ExcursionOutsideRange(alt_ours, alt));
    d.corrected_alt = std::max(d.corrected_alt, ExcursionOutsideRange(alt_ours - dz, alt));
    d.corrected_sink = std::max(d.corrected_sink, ExcursionOutsideRange(vd_ours + dvz, vd));
    d.spread = std::max(d.spread, *std::max_element(alt.begin(), alt.end()) -
                                      *std::min_element(alt.begin(), alt.end()));
  }
  return d;
}

// Margins outside the SIM range once the gravity model is accounted for. Case 1 (rotating
// earth): the Coriolis feedback of the 2.1 ft/s eastward drift, Δz ≈ 2.8e-8 t⁴ ft = 0.023 ft,
// Δv ≈ 0.003 ft/s at 30 s; twice that. Case 4 (non-rotating, radial drop): no curvature or
// rotation effect; the margin is the files' printed digits (1e-4 ft of 16,231 ft at ~9
// significant digits) and our table's drag shortening h²/8·(drag displacement ≈ 630 ft)
// ≈ 0.006 ft, which is added as derived in the test; the remaining 0.01 ft is the spread of
// SIM 04–06 themselves (0.011 ft), i.e. "within the participating simulations' spread".
constexpr double kCase1AltitudeMarginFt = 0.05;
constexpr double kCase1SinkMarginFtS = 0.006;
constexpr double kCase4AltitudeMarginFt = 0.01;
constexpr double kCase4SinkMarginFtS = 0.002;
/// Our run against the vertical drop under our own g(Z): DP5(4) at 1e-11 on ~9 km.
constexpr double kPipelineTolM = 1e-5;

TEST(ValidationCases, Nesc01DroppedSphere) {
  const core::models::Case c = ReadValidationCase("nesc_case01_dropped_sphere.toml");
  const std::vector<OutputRow> rows = RunQuaternionRows(c);
  const double z0 = 30000.0 * kFt;
  const DropComparison d =
      CompareDrop(rows, LoadSims("nesc_atmos01_dropped_sphere_no_drag", 1, {1, 2, 3, 4, 5, 6}),
                  RunVerticalDrop(OurGravity, 0.0, z0), RunVerticalDrop(NescEquatorGravity, 0.0, z0));
  std::printf("NESC 1: g(30,000 ft) ours %.5f, NESC %.5f ft/s2; gravity-model effect on altitude "
              "up to %.3f ft; raw excursion outside SIM range %.3f ft; after the correction: "
              "altitude %.4f ft (SIM spread %.4f ft), sink rate %.5f ft/s; pipeline vs our-g drop "
              "%.2e m\n",
              OurGravity(z0) / kFt, NescEquatorGravity(z0) / kFt, d.gravity_effect, d.raw_alt,
              d.corrected_alt, d.spread, d.corrected_sink, d.pipeline);
  EXPECT_LT(d.pipeline, kPipelineTolM);
  EXPECT_LT(d.corrected_alt, kCase1AltitudeMarginFt);
  EXPECT_LT(d.corrected_sink, kCase1SinkMarginFtS);
  EXPECT_LT(d.raw_alt, d.gravity_effect + kCase1AltitudeMarginFt);
}

TEST(ValidationCases, Nesc04SphereWithDrag) {
  const core::models::Case c = ReadValidationCase("nesc_case04_sphere_drag.toml");
  const std::vector<OutputRow> rows = RunQuaternionRows(c);
  const double z0 = 30000.0 * kFt;
  const double cds_over_2m = 0.1 * c.forebody.ref_area / (2.0 * c.forebody.weight / core::models::kListingG0);
  const VerticalDrop ours1d = RunVerticalDrop(OurGravity, cds_over_2m, z0);
  const VerticalDrop nodrag = RunVerticalDrop(OurGravity, 0.0, z0);
  // SIM 02 is left out: it starts with vN = 0.01 ft/s and ends ≈ 18 ft above SIM 04/05/06,
  // which agree to 0.1 ft (README of nesc_atmos04).
  const std::vector<CsvTable> sims =
      LoadSims("nesc_atmos04_sphere_drag_round_nonrotating_earth", 4, {4, 5, 6});
  const DropComparison d =
      CompareDrop(rows, sims, ours1d, RunVerticalDrop(NescRoundGravity, cds_over_2m, z0));
  const double drag_displacement = std::abs(ours1d.z.back() - nodrag.z.back());
  // Linear interpolation of (CD cos α, CD sin α) at 0.5° nodes: drag short by ≤ h²/8.
  const double h = 0.5 * kDeg;
  const double table_bound = h * h / 8.0 * drag_displacement;
  // Attitude: constant body rates; the 1974 angles equal NESC's 3-2-1 angles (non-rotating).
  double worst_angle = -1e9;
  const char* kAngleCols[3] = {"eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll"};
  for (std::size_t row = 0; row < sims[0].rows(); ++row) {
    const double t = sims[0](row, "time");
    const OutputRow& r = rows.at(GridIndex(t));
    const double ours[3] = {r[col::PSIE] / kDeg, r[col::THEE] / kDeg, r[col::PHIE] / kDeg};
    for (int k = 0; k < 3; ++k) {
      std::vector<double> diff;
      for (const CsvTable& s : sims) diff.push_back(std::remainder(ours[k] - s(NescSimRow(s, row, t), kAngleCols[k]), 360.0));
      worst_angle = std::max(worst_angle, ExcursionOutsideRange(0.0, diff));
    }
  }
  std::printf("NESC 4: g(30,000 ft) ours %.5f, NESC %.5f ft/s2; gravity-model effect up to %.3f ft; "
              "raw excursion %.3f ft; corrected altitude %.4f ft (SIM 04-06 spread %.4f ft), sink "
              "%.5f ft/s; pipeline vs our-g drop %.2e m (table bound %.2e m, drag displacement "
              "%.1f ft); Euler angles outside SIM range %.2e deg; final angles %.6f %.6f %.6f deg\n",
              OurGravity(z0) / kFt, NescRoundGravity(z0) / kFt, d.gravity_effect, d.raw_alt,
              d.corrected_alt, d.spread, d.corrected_sink, d.pipeline, table_bound,
              drag_displacement / kFt, worst_angle, rows.back()[col::PSIE] / kDeg,
              rows.back()[col::THEE] / kDeg, rows.back()[col::PHIE] / kDeg);
  constexpr double kAngleMarginDeg = 1e-5;  // SIM 04 matches the closed form to 1e-8°
  EXPECT_LT(d.pipeline, kPipelineTolM + table_bound);
  EXPECT_LT(d.corrected_alt, kCase4AltitudeMarginFt + table_bound / kFt);
  EXPECT_LT(d.corrected_sink, kCase4SinkMarginFtS);
  EXPECT_LT(worst_angle, kAngleMarginDeg);
}

/// 3-2-1 angles (yaw, pitch, roll) [deg] of R (body → reference).
std::array<double, 3> Euler321Deg(const Eigen::Matrix3d& R) {
  return {std::atan2(R(1, 0), R(0, 0)) / kDeg, -std::asin(std::clamp(R(2, 0), -1.0, 1.0)) / kDeg,
          std::atan2(R(2, 1), R(2, 2)) / kDeg};
}

struct BrickComparison {
  double rate = -1e9, angle = -1e9;  ///< worst excursions outside the SIM ranges [deg/s], [deg]
};

/// Rates against `rate_sims`, Euler angles (relative to the rotating local NED) against the
/// SIMs listed in `attitude_sims` (indices into rate_sims).
BrickComparison CompareBrick(const std::vector<OutputRow>& rows, const std::vector<CsvTable>& sims,
                             const std::vector<std::size_t>& attitude_sims) {
  BrickComparison b;
  const char* kRateCols[3] = {"bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
                              "bodyAngularRateWrtEi_deg_s_Yaw"};
  const char* kAngleCols[3] = {"eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll"};
  const std::vector<const OutputRow*> on_grid = OnGrid(rows, 0.01, 3001);
  for (std::size_t row = 0; row < sims[0].rows(); ++row) {
    const double t = sims[0](row, "time");
    const OutputRow& r = *on_grid.at(GridIndex(t));
    const Eigen::Vector3d w = kHalfTurnX * Eigen::Vector3d(r[col::OMXBE], r[col::OMYBE], r[col::OMZBE]);
    for (int i = 0; i < 3; ++i) {
      std::vector<double> v;
      for (const CsvTable& s : sims) v.push_back(s(NescSimRow(s, row, t), kRateCols[i]));
      b.rate = std::max(b.rate, ExcursionOutsideRange(w(i) / kDeg, v));
    }
    // NESC-axes attitude, then relative to the local NED turning at ω_E about its north axis.
    const Eigen::Matrix3d R_NB =
        Eigen::AngleAxisd(-kEarthRate * t, Eigen::Vector3d::UnitX()).toRotationMatrix() *
        kHalfTurnX * RotationIB(r) * kHalfTurnX;
    const std::array<double, 3> euler = Euler321Deg(R_NB);
    for (std::size_t i = 0; i < 3; ++i) {
      std::vector<double> d;
      for (std::size_t k : attitude_sims) {
        const CsvTable& s = sims[k];
        d.push_back(std::remainder(euler[i] - s(NescSimRow(s, row, t), kAngleCols[i]), 360.0));
      }
      b.angle = std::max(b.angle, ExcursionOutsideRange(0.0, d));
    }
  }
  return b;
}

TEST(ValidationCases, Nesc02TumblingBrickBothFormulations) {
  const core::models::Case c = ReadValidationCase("nesc_case02_tumbling_brick.toml");
  const std::vector<CsvTable> sims =
      LoadSims("nesc_atmos02_tumbling_brick_no_damping", 2, {1, 2, 4, 5, 6});
  // SIM 02's attitude deviates up to 3.7° from the closed form (README); its rates are kept.
  const std::vector<std::size_t> attitude_sims = {0, 2, 3, 4};
  const BrickComparison q = CompareBrick(RunQuaternionRows(c), sims, attitude_sims);
  const BrickComparison l = CompareBrick(RunLegacyRows(c, kLegacyBrickDt1), sims, attitude_sims);
  std::printf("NESC 2 outside SIM range: quaternion rates %.2e deg/s, angles %.2e deg; legacy "
              "(DT1 1e-3 s) rates %.2e deg/s, angles %.2e deg\n",
              q.rate, q.angle, l.rate, l.angle);
  // SIM 02 prints ~6 significant digits (1e-4 deg/s on 30 deg/s); angles are printed to ≥ 1e-6°.
  constexpr double kRateMarginDegS = 1e-4;
  constexpr double kAngleMarginDeg = 1e-4;
  EXPECT_LT(q.rate, kRateMarginDegS);
  EXPECT_LT(q.angle, kAngleMarginDeg);
  EXPECT_LT(l.rate, kRateMarginDegS);
  EXPECT_LT(l.angle, kAngleMarginDeg);
}

TEST(ValidationCases, Nesc03TumblingBrickWithDamping) {
  const core::models::Case c = ReadValidationCase("nesc_case03_tumbling_brick_damping.toml");
  const std::vector<CsvTable> sims =
      LoadSims("nesc_atmos03_tumbling_brick_with_damping", 3, {1, 2, 4, 5, 6});
  const std::vector<std::size_t> attitude_sims = {0, 1, 2, 3, 4};
  const std::vector<OutputRow> rows = RunQuaternionRows(c);
  const BrickComparison q = CompareBrick(rows, sims, attitude_sims);
  // Known difference: the damping moment is ∝ ρ V; our flat-earth drop under g(Z) falls
  // faster than NESC's (see case 1), so ρV differs by ε(t). Its effect is measured by a run
  // with the damping derivatives scaled by 1 + ε_max (first order in ε).
  const double z0 = 30000.0 * kFt;
  const VerticalDrop ours1d = RunVerticalDrop(OurGravity, 0.0, z0);
  const VerticalDrop nesc1d = RunVerticalDrop(NescEquatorGravity, 0.0, z0);
  double eps = 0.0;
  for (std::size_t i = 100; i < ours1d.z.size(); ++i) {
    const double rv_ours = core::models::CalcAtmosphere1962(ours1d.z[i]).density * std::abs(ours1d.vz[i]);
    const double rv_nesc = core::models::CalcAtmosphere1962(nesc1d.z[i]).density * std::abs(nesc1d.vz[i]);
    eps = std::max(eps, std::abs(rv_ours / rv_nesc - 1.0));
  }
  core::models::Case scaled = c;
  scaled.forebody_aero->cllp *= 1.0 + eps;
  scaled.forebody_aero->clmq *= 1.0 + eps;
  scaled.forebody_aero->clnr *= 1.0 + eps;
  const std::vector<OutputRow> srows = RunQuaternionRows(scaled);
  double sens_angle = 0.0, sens_rate = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    sens_angle = std::max(sens_angle, AngleBetween(RotationIB(rows[i]), RotationIB(srows[i])) / kDeg);
    sens_rate = std::max(sens_rate, std::abs(rows[i][col::OMXBE] - srows[i][col::OMXBE]) / kDeg);
    sens_rate = std::max(sens_rate, std::abs(rows[i][col::OMYBE] - srows[i][col::OMYBE]) / kDeg);
    sens_rate = std::max(sens_rate, std::abs(rows[i][col::OMZBE] - srows[i][col::OMZBE]) / kDeg);
  }
  const BrickComparison l = CompareBrick(RunLegacyRows(c, kLegacyBrickDt1), sims, attitude_sims);
  std::printf("NESC 3 outside SIM range: quaternion rates %.2e deg/s, angles %.2e deg; legacy "
              "rates %.2e deg/s, angles %.2e deg; rho*V difference eps = %.2e, its effect: "
              "attitude %.2e deg, rates %.2e deg/s; final (OMXBE..) %.3e %.3e %.3e deg/s\n",
              q.rate, q.angle, l.rate, l.angle, eps, sens_angle, sens_rate,
              rows.back()[col::OMXBE] / kDeg, rows.back()[col::OMYBE] / kDeg,
              rows.back()[col::OMZBE] / kDeg);
  // Margin: twice the measured effect of the ρV difference, plus the printed digits (1e-4).
  const double angle_margin = 2.0 * sens_angle + 1e-4;
  const double rate_margin = 2.0 * sens_rate + 1e-4;
  EXPECT_LT(q.rate, rate_margin);
  EXPECT_LT(q.angle, angle_margin);
  EXPECT_LT(l.rate, rate_margin);
  EXPECT_LT(l.angle, angle_margin);
}

}  // namespace
}  // namespace drogue
