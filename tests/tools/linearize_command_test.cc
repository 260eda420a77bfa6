// Tests tools/drogue/linearize_command.h: `drogue linearize` prints the tether mode beside the
// 1974 FREQP and writes the Jacobian CSV; bad use exits 2 naming the option and value.

#include "tools/drogue/linearize_command.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

const std::string kSample = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";

TEST(LinearizeCommandTest, SampleModesAndJacobianCsv) {
  const fs::path csv = fs::path(::testing::TempDir()) / "drogue_linearize_J.csv";
  fs::remove(csv);
  LinearizeOptions o;
  o.case_path = kSample;
  o.at = 1.0;
  o.csv_path = csv.string();
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(RunLinearizeCommand(o), 0);
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_NE(out.find("FREQP"), std::string::npos) << out;
  // The tangent-space Jacobian of the tethered pair is 24 × 24: 24 data lines (a header may
  // precede them).
  std::ifstream in(csv);
  ASSERT_TRUE(in.good());
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_GE(lines, 24);
  EXPECT_LE(lines, 25);
}

TEST(LinearizeCommandTest, TimeOutsideTheRunIsAnErrorNamingTheOption) {
  LinearizeOptions o;
  o.case_path = kSample;
  o.at = 7.0;  // TTT = 5 s
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunLinearizeCommand(o), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("--at 7"), std::string::npos) << err;
}

TEST(LinearizeCommandTest, UnreadableCaseExitsTwo) {
  LinearizeOptions o;
  o.case_path = "/nonexistent/case.toml";
  o.at = 1.0;
  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunLinearizeCommand(o), 2);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("/nonexistent/case.toml"), std::string::npos) << err;
}

}  // namespace
}  // namespace drogue::tools
