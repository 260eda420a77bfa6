// Tests tools/drogue/compare_command.h: `drogue compare` on the free tumble through vertical
// (its windows are those of the legacy FROZEN column), one reported error recomputed from the
// two trajectory CSVs it writes, the sample case before its first passage of vertical (no
// window, agreement), and bad use (unconvertible case, uncreatable output directory, no
// plotting backend).
#include "tools/drogue/compare_command.h"

#include "tests/tools/compare_test_util.h"

#include "core/compare/divergence.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/models/units.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/core/multibody/quat_test_util.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;
using core::test::CsvTable;
using nlohmann::json;

const std::string kFreeTumble =
    std::string(DROGUE_DATA_DIR) + "/cases/free_tumble_through_vertical.toml";
const std::string kSample = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml";

/// The sample's first passage of θ = 90° is at T ≈ 1.75 s; before it, no window.
constexpr double kSampleBeforeVertical = 1.5;  // [s]

fs::path TempDir(const std::string& name) { return test::TempDir("drogue_compare_test", name); }
using test::Compare;
using test::ReadJson;
using test::ReadText;

/// Spans of consecutive FROZEN = 1 rows: (first frozen row T, first row after T).
std::vector<std::pair<double, double>> FrozenSpans(const CsvTable& legacy) {
  std::vector<std::pair<double, double>> spans;
  bool in = false;
  for (std::size_t k = 0; k < legacy.rows(); ++k) {
    const bool frozen = legacy(k, "FROZEN") == 1.0;
    if (frozen && !in) spans.emplace_back(legacy(k, "T"), std::nan(""));
    if (!frozen && in) spans.back().second = legacy(k, "T");
    in = frozen;
  }
  return spans;
}

// Times in the CSVs and JSON are printed to 10 and 17 significant digits: equal to this.
constexpr double kPrintedTime = 1e-9;  // [s]

TEST(CompareCommand, FreeTumbleFindsEveryFrozenWindow) {
  const fs::path dir = TempDir("free_tumble");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Compare({kFreeTumble, "-o", dir.string(), "--no-plots"}), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  for (const char* f : {"legacy.csv", "quaternion.csv", "differences.csv", "report.txt",
                        "report.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const std::vector<std::pair<double, double>> spans = FrozenSpans(CsvTable((dir / "legacy.csv").string()));
  const json j = ReadJson(dir / "report.json");
  ASSERT_EQ(spans.size(), 1u) << "the tumble passes vertical once, at T = 1 s";
  ASSERT_EQ(j["freeze_windows"].size(), spans.size()) << out;
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const json& w = j["freeze_windows"][i];
    EXPECT_NEAR(w["frozen_row_enter_s"].get<double>(), spans[i].first, kPrintedTime);
    EXPECT_NEAR(w["frozen_row_exit_s"].get<double>(), spans[i].second, kPrintedTime);
    // The SUBR-resolution window holds the flagged rows, and TNINY over-counts its duration.
    EXPECT_LE(w["t_enter_s"].get<double>(), spans[i].first + kPrintedTime);
    EXPECT_GT(w["t_exit_s"].get<double>(), spans[i].first);
    EXPECT_LE(w["t_exit_s"].get<double>(), spans[i].second + kPrintedTime);
    EXPECT_GT(w["tniny_s"].get<double>(), w["true_duration_s"].get<double>());
    EXPECT_NEAR(w["true_enter_s"].get<double>() + w["true_exit_s"].get<double>(), 2.0, 1e-3)
        << "centred on the passage at T = 1 s";
  }
  EXPECT_TRUE(j["unmatched_frozen_spans_s"].empty());
  // Planar and torque-free: the held accelerations are the true ones, so the runs agree.
  EXPECT_EQ(j["verdict"], "agree") << out;
  EXPECT_NE(out.find("OVERALL: AGREE"), std::string::npos) << out;
}

TEST(CompareCommand, ReportedErrorsAreReproducibleFromTheCsvs) {
  const fs::path dir = TempDir("sample_reproduce");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Compare({kSample, "-o", dir.string(), "--no-plots", "--t-end",
                     std::to_string(kSampleBeforeVertical)}),
            0);
  ::testing::internal::GetCapturedStdout();
  const CsvTable legacy((dir / "legacy.csv").string());
  const CsvTable reference((dir / "quaternion.csv").string());
  // Recompute the attitude and position differences at every common time.
  constexpr double kDeg = core::models::units::kPi / 180.0;
  double max_attitude = 0, max_position = 0;
  std::size_t common = 0, j = 0;
  for (std::size_t k = 0; k < legacy.rows(); ++k) {
    const double t = legacy(k, "T");
    while (j < reference.rows() && reference(j, "T") < t - kPrintedTime) ++j;
    if (j == reference.rows() || std::abs(reference(j, "T") - t) > kPrintedTime) continue;
    ++common;
    const Eigen::Matrix3d C = core::models::RotationBIFrom1974(
        {legacy(k, "PSIE") * kDeg, legacy(k, "THEE") * kDeg, legacy(k, "PHIE") * kDeg});
    const Eigen::Quaterniond q_legacy(C.transpose());
    const Eigen::Quaterniond q_ref(reference(j, "Q0"), reference(j, "Q1"), reference(j, "Q2"),
                                   reference(j, "Q3"));
    max_attitude = std::max(
        max_attitude, core::test::AttitudeErrorAngle(q_legacy, q_ref.normalized()) / kDeg);
    const Eigen::Vector3d dp(legacy(k, "X") - reference(j, "X"), legacy(k, "Y") - reference(j, "Y"),
                             legacy(k, "Z") - reference(j, "Z"));
    max_position = std::max(max_position, dp.norm());
  }
  const json rep = ReadJson(dir / "report.json");
  EXPECT_EQ(rep["compared_rows"].get<std::size_t>(), common);
  const json& q = rep["quantities"];
  ASSERT_EQ(q[0]["key"], "attitude");
  ASSERT_EQ(q[3]["key"], "position");
  // The CSVs print 10 significant digits: angles of ~90 deg to ~1e-8 deg, Z of ~2e4 ft to
  // ~1e-5 ft; the recomputed maxima match the reported ones to those roundings.
  constexpr double kAttitudeRounding = 1e-6;  // [deg]
  constexpr double kPositionRounding = 1e-4;  // [ft]
  EXPECT_NEAR(max_attitude, q[0]["max"].get<double>(), kAttitudeRounding);
  EXPECT_NEAR(max_position, q[3]["max"].get<double>(), kPositionRounding);
  EXPECT_GT(q[0]["max"].get<double>(), 100 * kAttitudeRounding) << "not trivially zero";
}

TEST(CompareCommand, SampleBeforeVerticalHasNoWindowAndAgrees) {
  const fs::path dir = TempDir("sample_agree");
  ::testing::internal::CaptureStdout();
  // The default tension threshold (1 % of peak) is exceeded by the legacy's RK4 step error
  // at DT1 = 0.01 s around the tension peak (T ≈ 0.6 s, ≈ 1.1 %): checked below; with 2 %
  // every quantity agrees.
  ASSERT_EQ(Compare({kSample, "-o", dir.string(), "--no-plots", "--t-end",
                     std::to_string(kSampleBeforeVertical), "--threshold", "tension=2"}),
            0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const json j = ReadJson(dir / "report.json");
  EXPECT_TRUE(j["freeze_windows"].empty());
  EXPECT_EQ(j["verdict"], "agree") << out;
  EXPECT_TRUE(j["reference"]["adequate"].get<bool>()) << out;
  for (const json& q : j["quantities"]) {
    EXPECT_EQ(q["verdict"], "agree") << q["key"];
    if (q["key"] == "tension") {
      EXPECT_GT(q["max"].get<double>() / q["reference_peak"].get<double>(), 0.01)
          << "the default 1 % is exceeded (legacy step error at DT1)";
    }
  }
  EXPECT_NE(out.find("no freeze window"), std::string::npos) << out;
}

TEST(CompareCommand, SampleThroughItsPrintedOutputAgreesAtDefaultThresholds) {
  // The report prints the sample at T = 0.42–0.47 s, "well away from θ = ±90°": up to 0.5 s
  // there is no window and every quantity agrees at the default thresholds and the case's DT1.
  const fs::path dir = TempDir("sample_printed");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Compare({kSample, "-o", dir.string(), "--no-plots", "--t-end", "0.5"}), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const json j = ReadJson(dir / "report.json");
  EXPECT_TRUE(j["freeze_windows"].empty());
  EXPECT_EQ(j["verdict"], "agree") << out;
}

TEST(CompareCommand, SampleAgreesAtDefaultThresholdsOnceTheLegacyStepIsHalved) {
  // The tension excess above is the legacy's step error, not a formulation difference: at
  // DT1 = 0.005 s (half the case's) every quantity agrees under the default thresholds.
  const fs::path dir = TempDir("sample_half_step");
  ::testing::internal::CaptureStdout();
  ASSERT_EQ(Compare({kSample, "-o", dir.string(), "--no-plots", "--t-end",
                     std::to_string(kSampleBeforeVertical), "--dt1", "0.005"}),
            0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  const json j = ReadJson(dir / "report.json");
  EXPECT_TRUE(j["freeze_windows"].empty());
  EXPECT_EQ(j["verdict"], "agree") << out;
}

TEST(CompareCommand, UnconvertibleCaseFailsWithExitTwo) {
  std::string text = ReadText(kFreeTumble);
  text.replace(text.find("THEE = 60.0"), 11, "THEE = 90.0");
  const fs::path dir = TempDir("vertical_start");
  fs::create_directories(dir);
  const std::string path = (dir / "vertical.toml").string();
  std::ofstream(path) << text;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Compare({path, "-o", (dir / "out").string(), "--no-plots"}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("THEE = ±90 deg: the case cannot be converted"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CompareCommand, UncreatableOutputDirectoryFailsWithExitTwo) {
  const fs::path dir = TempDir("blocked");
  fs::create_directories(dir);
  std::ofstream(dir / "a_file") << "not a directory\n";
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Compare({kFreeTumble, "-o", (dir / "a_file" / "out").string(), "--no-plots"}), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("cannot create the output directory"), std::string::npos) << err;
}

TEST(CompareCommand, NoPlottingBackendStillWritesTheReports) {
  const fs::path dir = TempDir("no_backend");
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(Compare({kFreeTumble, "-o", dir.string(), "--python", "/nonexistent/python3"}), 4);
  const std::string err = ::testing::internal::GetCapturedStderr();
  ::testing::internal::GetCapturedStdout();
  EXPECT_NE(err.find("no plotting backend"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "report.txt"));
  EXPECT_TRUE(fs::exists(dir / "report.json"));
  EXPECT_TRUE(fs::exists(dir / "differences.csv"));
}

}  // namespace
}  // namespace drogue::tools
