// Tests the output path of tools/drogue/run_command.h: a run that fails part-way keeps every
// row before the failure in its CSV (legacy: the torque-free top ends with INCONSISTENT
// EQUATIONS; quaternion: a sink that throws), a write error exits 3 naming the file, and a
// run without output files (rows not assembled) prints the same summary as one with them.
#include "tools/drogue/run_command.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/io/output_paths.h"
#include "core/io/read_case.h"
#include "core/io/trajectory_csv.h"
#include "core/models/error.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

const std::string kTopCase =
    std::string(DROGUE_DATA_DIR) + "/validation/torque_free_top_intermediate_axis.toml";
const std::string kSampleDeck = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";

std::string Temp(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_run_command_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::vector<std::string> ReadLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line + '\n');
  return lines;
}

std::string CsvLine(const core::output::OutputRow& si, core::models::units::UnitSystem system) {
  char buf[core::io::kMaxCsvLineChars];
  return std::string(buf, core::io::FormatCsvLine(core::io::ToCaseUnits(si, system), buf));
}

int RunCli(std::vector<std::string> args, std::string* out = nullptr, std::string* err = nullptr) {
  CLI::App app;
  RunOptions options;
  RegisterRunCommand(app, options);
  args.insert(args.begin(), "run");
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  const int rc = RunRunCommand(options);
  const std::string o = ::testing::internal::GetCapturedStdout();
  const std::string e = ::testing::internal::GetCapturedStderr();
  if (out != nullptr) *out = o;
  if (err != nullptr) *err = e;
  return rc;
}

TEST(RunCommand, FailedLegacyRunKeepsEveryRowBeforeTheFailure) {
  const core::models::Case c = core::io::ReadCases(kTopCase).at(0);
  std::vector<core::output::OutputRow> rows;
  const legacy_euler::RunSummary s = legacy_euler::RunLegacy(
      c, legacy_euler::LegacyOptions{}, [&](const core::output::OutputRow& r) { rows.push_back(r); });
  ASSERT_EQ(s.reason, legacy_euler::EndReason::kError);
  ASSERT_NE(s.error.find("INCONSISTENT EQUATIONS"), std::string::npos) << s.error;
  ASSERT_GT(rows.size(), 1u);

  const std::string path = Temp("top_legacy.csv");
  EXPECT_EQ(RunCli({kTopCase, "--model", "legacy", "-o", path}), 3);
  const std::vector<std::string> lines = ReadLines(path);
  ASSERT_EQ(lines.size(), rows.size() + 1);  // the header and every row before the failure
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(lines[i + 1], CsvLine(rows[i], c.units)) << "row " << i;
  }
}

TEST(RunCommand, RowsBeforeAThrowingSinkAreKept) {
  const core::models::Case c = core::io::ReadCases(kSampleDeck).at(0);
  const std::string path = Temp("sample_throwing_sink.csv");
  constexpr std::size_t kRowsBeforeFailure = 7;
  std::vector<core::output::OutputRow> rows;
  core::quaternion::RunSummary s;
  {
    core::io::TrajectoryCsvWriter csv(path, c.units);
    s = core::quaternion::RunQuaternion(c, core::quaternion::QuaternionOptions{}, [&](const core::output::OutputRow& r) {
      if (rows.size() == kRowsBeforeFailure) throw core::models::RunError("sink refuses the row");
      csv.Write(r);
      rows.push_back(r);
    });
    csv.Close();
  }
  EXPECT_EQ(s.reason, core::quaternion::EndReason::kError);
  EXPECT_EQ(s.error, "sink refuses the row");
  const std::vector<std::string> lines = ReadLines(path);
  ASSERT_EQ(lines.size(), kRowsBeforeFailure + 1);
  EXPECT_EQ(lines.back(), CsvLine(rows.back(), c.units));
}

TEST(RunCommand, DeviceOutputIsRefusedNamingIt) {
  // A device is refused before the run (core/io/output_paths.h; no /dev/full.units side
  // file); a write error on a regular file is tested in tests/tools/cli_hardening_test.cc.
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  std::string err;
  EXPECT_EQ(RunCli({kSampleDeck, "--model", "quaternion", "-o", "/dev/full"}, nullptr, &err), 2);
  EXPECT_NE(err.find("-o /dev/full"), std::string::npos) << err;
}

TEST(RunCommand, SummaryIsTheSameWithoutOutputFiles) {
  // Without -o the runs get an empty sink and assemble no rows; what the summary reports
  // (rows, peak TENS and its time, end, evaluations) must not depend on it.
  const std::vector<std::vector<std::string>> modes = {
      {"--model", "legacy"},
      {"--model", "quaternion"},
      {"--model", "quaternion", "--integrator", "dopri5"},
  };
  for (const auto& mode : modes) {
    std::vector<std::string> with = {kSampleDeck, "-o", Temp("summary.csv")};
    std::vector<std::string> without = {kSampleDeck};
    with.insert(with.end(), mode.begin(), mode.end());
    without.insert(without.end(), mode.begin(), mode.end());
    std::string out_with, out_without;
    ASSERT_EQ(RunCli(with, &out_with), 0);
    ASSERT_EQ(RunCli(without, &out_without), 0);
    EXPECT_EQ(out_with, out_without) << mode.back();
    EXPECT_NE(out_with.find("peak TENS"), std::string::npos);
  }
}

// A stacked deck: the sample's items a–x once, then two cases (items y–nn), the second
// 0.05 s long under its own title (deck.h: "stacking of design cases").
std::string StackedSampleDeck() {
  const std::vector<std::string> lines = ReadLines(kSampleDeck);
  constexpr std::size_t kCaseCards = 13;  // items y … nn of the sample (OPSP = 1, OPDT = 1)
  std::string deck;
  for (const std::string& l : lines) deck += l;
  std::vector<std::string> second(lines.end() - kCaseCards, lines.end());
  // Item ll: GLOAD FSULT AERATO TO DTP1 TTT HHH; TTT (columns 51–60) = 0.05 s.
  std::string& ll = second[kCaseCards - 2];
  ll.replace(50, 10, "       .05");
  second.back() = "SHORT SECOND CASE\n";
  for (const std::string& l : second) deck += l;
  const std::string path = Temp("stacked_sample_" + std::to_string(::getpid()) + ".deck");
  std::ofstream(path) << deck;
  return path;
}

TEST(RunCommand, StackedDeckRunsEveryCaseWithItsOwnOutputs) {
  const std::string deck = StackedSampleDeck();
  ASSERT_EQ(core::io::ReadCases(deck).size(), 2u);
  const std::string all = Temp("stacked_all.csv");
  const std::string report = Temp("stacked_all.txt");
  std::string out;
  ASSERT_EQ(RunCli({deck, "-o", all, "--report", report}, &out), 0) << out;
  EXPECT_NE(out.find("case 1 of 2: 54-FT. DROGUE DEPLOYMENT"), std::string::npos) << out;
  EXPECT_NE(out.find("case 2 of 2: SHORT SECOND CASE"), std::string::npos) << out;
  for (const std::string n : {"1", "2"}) {
    const std::string one = Temp("stacked_case" + n + ".csv");
    ASSERT_EQ(RunCli({deck, "--case", n, "-o", one}), 0);
    EXPECT_EQ(ReadLines(core::io::NumberedOutputPath(all, std::stoul(n))), ReadLines(one)) << "case " << n;
  }
  // The header and T = 0 … 0.05 (and the row past TTT where the 1974 test T > TTT ends it).
  EXPECT_GE(ReadLines(Temp("stacked_all-2.csv")).size(), 7u);
  EXPECT_LE(ReadLines(Temp("stacked_all-2.csv")).size(), 8u);
  EXPECT_GT(ReadLines(all).size(), 400u);                     // the 5-s sample
  // Each case's report starts with its own input listing and title.
  const std::vector<std::string> second = ReadLines(Temp("stacked_all-2.txt"));
  ASSERT_GT(second.size(), 4u);
  EXPECT_NE(second[2].find("SHORT SECOND CASE"), std::string::npos) << second[2];
  std::string text;
  for (const std::string& l : second) text += l;
  EXPECT_NE(text.find("     .0500"), std::string::npos) << "the second case's TTT";
  EXPECT_NE(text.find("EPT(8)"), std::string::npos);
}

TEST(RunCommand, AFailingStackedCaseDoesNotStopTheNext) {
  // --max-rows 100 refuses the 5-s first case (501 rows) before it runs; the second runs.
  const std::string deck = StackedSampleDeck();
  const std::string csv = Temp("stacked_limit.csv");
  fs::remove(Temp("stacked_limit-2.csv"));
  std::string err;
  EXPECT_EQ(RunCli({deck, "--max-rows", "100", "-o", csv}, nullptr, &err), 2);
  EXPECT_NE(err.find("rows"), std::string::npos) << err;
  const std::string alone = Temp("stacked_limit_case2.csv");
  ASSERT_EQ(RunCli({deck, "--case", "2", "-o", alone}), 0);
  EXPECT_EQ(ReadLines(Temp("stacked_limit-2.csv")), ReadLines(alone));
}

TEST(RunCommand, NumberedOutputPathNumbersLikeConvert) {
  EXPECT_EQ(core::io::NumberedOutputPath("out/run.csv", 1), "out/run.csv");
  EXPECT_EQ(core::io::NumberedOutputPath("out/run.csv", 3), "out/run-3.csv");
  EXPECT_EQ(core::io::NumberedOutputPath("report", 2), "report-2");
  EXPECT_EQ(core::io::NumberedOutputPath("", 2), "");
}

}  // namespace
}  // namespace drogue::tools
