// Tests core/compare/exact_reference.h through `drogue compare --exact`: the NESC tumbling
// brick (as is: no freeze window) and the near-intermediate-axis top (with --epsi 1e-4 so that
// its passes near vertical open windows) against their exact torque-free solutions
// (validation/torque_free_rigid_body); the quaternion formulation within its integration bound
// everywhere, the legacy error reported per window, its growth vs exact consistent with its
// growth vs the quaternion reference; and bad --exact files (exit 2 naming file and column).
#include "core/compare/exact_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/models/units.h"
#include "tests/core/multibody/quat_test_util.h"
#include "tools/drogue/compare_command.h"

#include "tests/tools/compare_test_util.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;
using core::test::ReferencePath;
using nlohmann::json;

const std::string kBrickCase =
    std::string(DROGUE_DATA_DIR) + "/validation/nesc_case02_tumbling_brick.toml";
const std::string kTopCase =
    std::string(DROGUE_DATA_DIR) + "/validation/torque_free_top_intermediate_axis.toml";
const std::string kBrickExact = ReferencePath(
    "torque_free_rigid_body/brick_torque_free_reference_nesc_case2_inertia.csv");
const std::string kTopExact = ReferencePath(
    "torque_free_rigid_body/asymmetric_top_near_intermediate_axis_reference_jsbsim_case.csv");

constexpr double kDeg = core::models::units::kPi / 180.0;

/// The quaternion reference (DP5(4) at compare's default 1e-10) against the exact solution:
/// its global error after ~1e4 steps is ~1e-9 rad (docs/validation.md: 1.5e-9 rad on the top
/// at 1e-11); 1e-7 rad and 1e-7 rad/s per rad/s of |ω(0)| leave a factor ≳ 10.
constexpr double kQuaternionAttitudeBound = 1e-7;  // [rad]
constexpr double kQuaternionRateBoundPerRate = 1e-7;  // [-] of |ω(0)|

/// A window the top's pass at T = 1.625 s enters (closest 1 − |sin θ| = 1.7e-4 there; 1.15°
/// from vertical); the case's 6.1e-6 = 0.2° is never entered (closest approach 6.199e-6).
constexpr double kTopEpsi = 2e-4;
/// The top runs at (1/60 s)/100 (its RK4 step error at the case's 1/60 s is O(1) rad), up to
/// 2 s: one window; past it the legacy error is O(1) rad and the next wider passes fail it.
constexpr double kTopDt1 = 1.0 / 6000.0;  // [s]
constexpr double kTopTEnd = 2.0;          // [s]

/// A number as the command line would carry it, all 17 digits (std::to_string keeps 6).
std::string Arg(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// Printed digits of the reports: JSON doubles are written round-trip exact, but growth is a
/// difference of two errors: rounding of each at 1e-16 relative.
constexpr double kRounding = 1e-14;  // [deg or deg/s] ≫ 1e-16 × the errors here (≤ 10)

fs::path TempDir(const std::string& name) { return test::TempDir("drogue_exact_test", name); }
using test::Compare;
using test::ReadJson;
using test::ReadText;

/// The quaternion formulation within its bound everywhere; both series reported.
void ExpectQuaternionWithinBound(const json& e, double w0) {
  EXPECT_LT(e["errors"]["quaternion_attitude"]["max"].get<double>() * kDeg, kQuaternionAttitudeBound);
  EXPECT_LT(e["errors"]["quaternion_body_rates"]["max"].get<double>() * kDeg,
            kQuaternionRateBoundPerRate * w0);
  EXPECT_GT(e["errors"]["legacy_attitude"]["max"].get<double>(), 0.0);
}

TEST(ExactReference, NescBrickBothFormulationsAgainstExact) {
  const fs::path dir = TempDir("brick");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Compare({kBrickCase, "-o", dir.string(), "--no-plots", "--exact", kBrickExact}), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  std::printf("%s", out.substr(out.find("Against the exact solution")).c_str());
  const json j = ReadJson(dir / "report.json");
  const json& e = j["exact"];
  EXPECT_TRUE(j["freeze_windows"].empty()) << "theta stays within +-38 deg";
  // Legacy rows every DT1 = 0.01 s are the file's samples: nothing interpolated.
  EXPECT_EQ(e["rows_interpolated"].get<std::size_t>(), 0u);
  EXPECT_EQ(e["rows_outside"].get<std::size_t>(), 0u);
  EXPECT_EQ(e["rows_at_samples"].get<std::size_t>(), 3001u);
  ExpectQuaternionWithinBound(e, std::sqrt(100.0 + 400.0 + 900.0) * kDeg);
  EXPECT_NE(out.find("Against the exact solution"), std::string::npos);
  // differences.csv carries the exact columns.
  const core::test::CsvTable csv((dir / "differences.csv").string());
  EXPECT_EQ(csv.rows(), j["compared_rows"].get<std::size_t>());
  double max_q = 0;
  for (std::size_t k = 0; k < csv.rows(); ++k) {
    max_q = std::max(max_q, csv(k, "exact_quaternion_attitude[deg]"));
  }
  // 10 significant digits in the CSV.
  EXPECT_NEAR(max_q, e["errors"]["quaternion_attitude"]["max"].get<double>(), 1e-9 * max_q);
}

TEST(ExactReference, TopWithWindowsLegacyGrowthMatchesGrowthVsReference) {
  const fs::path dir = TempDir("top");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Compare({kTopCase, "-o", dir.string(), "--no-plots", "--exact", kTopExact, "--epsi",
                     Arg(kTopEpsi), "--dt1", Arg(kTopDt1), "--t-end", Arg(kTopTEnd),
                     "--double-trig"}),
            0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  std::printf("%s", out.substr(out.find("Freeze windows")).c_str());
  const json j = ReadJson(dir / "report.json");
  const json& e = j["exact"];
  ASSERT_GE(j["freeze_windows"].size(), 1u) << out;
  ASSERT_EQ(e["windows"].size(), j["freeze_windows"].size());
  EXPECT_EQ(e["rows_outside"].get<std::size_t>(), 0u);
  EXPECT_GT(e["rows_interpolated"].get<std::size_t>(), 0u) << "the DT1/5 rows lie between samples";
  ExpectQuaternionWithinBound(e, std::sqrt(1.0 + 225.0 + 1.0));
  // The torque-free propagation between samples agrees from both sides to below the bound
  // it serves (so the quaternion bound above is not the interpolation's).
  EXPECT_LT(e["interpolation_attitude_estimate"].get<double>() * kDeg, 0.01 * kQuaternionAttitudeBound);

  for (std::size_t k = 0; k < e["windows"].size(); ++k) {
    const json& we = e["windows"][k];
    const json& wd = j["freeze_windows"][k];
    EXPECT_DOUBLE_EQ(we["t_before_s"].get<double>(), wd["t_before_s"].get<double>());
    // Triangle inequality: | |L−E| − |L−Q| | ≤ |Q−E| at each row, so the growths differ by
    // at most the quaternion's error vs exact at the two rows (≲ 1e-7 rad), to rounding.
    for (const auto& [exact_key, diff_key] :
         {std::pair<std::string, std::string>{"attitude", "attitude"},
          std::pair<std::string, std::string>{"body_rates", "body_rates"}}) {
      const json& l = we["legacy_" + exact_key];
      const json& q = we["quaternion_" + exact_key];
      const json& lq = wd["errors"][diff_key];
      const double bound = q["at_entry"].get<double>() + q["at_exit"].get<double>() + kRounding;
      EXPECT_NEAR(l["growth"].get<double>(), lq["growth"].get<double>(), bound)
          << "window " << k + 1 << " " << exact_key;
      EXPECT_NEAR(l["at_entry"].get<double>(), lq["at_entry"].get<double>(),
                  q["at_entry"].get<double>() + kRounding);
    }
  }
}

TEST(ExactReference, MissingFileFailsWithExitTwoNamingIt) {
  const fs::path dir = TempDir("missing");
  const std::string path = (dir / "no_such_reference.csv").string();
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Compare({kBrickCase, "-o", (dir / "out").string(), "--no-plots", "--exact", path}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_NE(err.find("cannot open"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ExactReference, WrongColumnsFailWithExitTwoNamingFileAndColumn) {
  const fs::path dir = TempDir("columns");
  fs::create_directories(dir);
  std::string text = ReadText(kBrickExact);
  text.replace(text.find("quat2"), 5, "quatB");
  const std::string path = (dir / "renamed.csv").string();
  std::ofstream(path) << text;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Compare({kBrickCase, "-o", (dir / "out").string(), "--no-plots", "--exact", path}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_NE(err.find("no column 'quat2'"), std::string::npos) << err;

  // A non-number names the row and column.
  std::string bad = ReadText(kBrickExact);
  const std::size_t row2 = bad.find('\n', bad.find('\n') + 1) + 1;  // second data row
  bad.replace(row2, 4, "x.01");
  const std::string bad_path = (dir / "bad_value.csv").string();
  std::ofstream(bad_path) << bad;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Compare({kBrickCase, "-o", (dir / "out").string(), "--no-plots", "--exact", bad_path}),
            2);
  const std::string err2 = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err2.find("data row 2, column 'time_s'"), std::string::npos) << err2;
}

TEST(ExactReference, SlerpOfTheBrickSamplesIsWithinItsStatedBound) {
  // Between samples, slerp/linear against the torque-free propagation (exact to rounding).
  const core::compare::ExactReference ref =
      core::compare::ReadExactReference(kBrickExact, core::compare::ExactFrame::kNesc);
  constexpr double kSlugFt2 = 1.35581795;  // [kg m² per slug ft²]; only ratios matter
  const Eigen::Matrix3d I_B =
      Eigen::Vector3d(0.00189422, 0.006211019, 0.007194665).asDiagonal() * kSlugFt2;
  double worst_ratio = 0;
  for (double t = 0.0037; t < 30.0; t += 0.0731) {
    const auto s = core::compare::EvaluateExact(ref, t, core::compare::ExactInterpolation::kSlerp, I_B);
    const auto p =
        core::compare::EvaluateExact(ref, t, core::compare::ExactInterpolation::kTorqueFree, I_B);
    ASSERT_TRUE(s && p);
    const double err = core::compare::RelativeRotationAngle(s->q_IB.toRotationMatrix(),
                                                            p->q_IB.toRotationMatrix());
    worst_ratio = std::max(worst_ratio, err / s->attitude_estimate);
    EXPECT_LT(p->attitude_estimate, 1e-13) << "two-sided propagation agrees to rounding";
  }
  std::printf("brick slerp error / its estimate: max %.3f\n", worst_ratio);
  EXPECT_LT(worst_ratio, 1.0) << "the stated 2 h^2/8 |w'| estimate bounds the slerp error";
  EXPECT_FALSE(core::compare::EvaluateExact(ref, 30.5, core::compare::ExactInterpolation::kSlerp, I_B));
}

}  // namespace
}  // namespace drogue::tools
