// Tests the drogue program end to end on bad use (issue 9): outputs that cannot be written
// or would overwrite the case, non-finite options, parse errors, a directory as the case.
// Each test runs the built program (DROGUE_EXE) and checks its exit code and message.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/tools/cli_runner.h"
#include "tools/drogue/exit_codes.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

const std::string kSampleDeck = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";
const std::string kSampleToml = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml";
const std::string kFreeTumble =
    std::string(DROGUE_DATA_DIR) + "/cases/free_tumble_through_vertical.toml";

using Result = test::CliResult;
using test::Drogue;
using test::Mentions;
using test::ReadText;

fs::path TempDir(const std::string& name) { return test::CliTempDir("drogue_cli_hardening_test", name); }

// ---- outputs (issue 9, item 1) ---------------------------------------------------------

TEST(CliOutputs, DeviceAsCsvOutputIsRefusedNamingIt) {
  // Was: exit 0, nothing written, /dev/full.units created (as root).
  fs::remove("/dev/full.units");
  const Result r = Drogue("run '" + kSampleDeck + "' -o /dev/full");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "/dev/full")) << r.output;
  EXPECT_FALSE(fs::exists("/dev/full.units"));
}

TEST(CliOutputs, DeviceAsReportIsRefusedNamingIt) {
  const Result r = Drogue("run '" + kSampleDeck + "' --report /dev/full");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "--report /dev/full")) << r.output;
}

TEST(CliOutputs, ReportWriteFailureExitsNonZeroNamingThePath) {
  // A file-size limit of 4 KiB makes the report's writes fail part-way (EFBIG, SIGXFSZ
  // ignored) on an ordinary file: the run stops, the path is named, the exit code says so.
  const fs::path report = TempDir("efbig") / "report.txt";
  const Result r = Drogue("run '" + kSampleDeck + "' --report '" + report.string() + "'",
                          "trap '' XFSZ; ulimit -f 4;");
  EXPECT_EQ(r.code, kExitOutput) << r.output;
  EXPECT_TRUE(Mentions(r, report.string() + ": write failed")) << r.output;
  EXPECT_GT(fs::file_size(report), 0u);  // what was written before the failure is kept
}

TEST(CliOutputs, CsvWriteFailureExitsNonZeroNamingThePath) {
  // The checked trajectory CSV writer (branch `output`) under the same file-size limit.
  const fs::path csv = TempDir("efbig_csv") / "out.csv";
  const Result r = Drogue("run '" + kSampleDeck + "' -o '" + csv.string() + "'",
                          "trap '' XFSZ; ulimit -f 16;");
  EXPECT_NE(r.code, kExitOk) << r.output;
  EXPECT_TRUE(Mentions(r, csv.string())) << r.output;
}

TEST(CliOutputs, RunNeverOverwritesItsCase) {
  const fs::path dir = TempDir("overwrite");
  const fs::path deck = dir / "case.deck";
  fs::copy_file(kSampleDeck, deck);
  const std::string before = ReadText(deck);
  for (const char* option : {"-o", "--report"}) {
    const Result r = Drogue("run '" + deck.string() + "' " + option + " '" + deck.string() + "'");
    EXPECT_EQ(r.code, kExitInput) << option << ": " << r.output;
    EXPECT_TRUE(Mentions(r, "is the input")) << r.output;
  }
  // Through a hard link too: the same file by another name.
  fs::create_hard_link(deck, dir / "link.csv");
  const Result r = Drogue("run '" + deck.string() + "' -o '" + (dir / "link.csv").string() + "'");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_EQ(ReadText(deck), before);
}

TEST(CliOutputs, ConvertNeverOverwritesItsInput) {
  const fs::path dir = TempDir("convert");
  const fs::path deck = dir / "case.deck";
  fs::copy_file(kSampleDeck, deck);
  const std::string before = ReadText(deck);
  const Result r = Drogue("convert '" + deck.string() + "' -o '" + deck.string() + "'");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "is the input")) << r.output;
  EXPECT_EQ(ReadText(deck), before);
}

TEST(CliOutputs, CompareAndStudyNeverOverwriteTheirCase) {
  const fs::path dir = TempDir("compare");
  const fs::path toml = dir / "case.toml";
  fs::copy_file(kFreeTumble, toml);
  const std::string before = ReadText(toml);
  fs::create_symlink(toml, dir / "report.txt");
  const Result c = Drogue("compare '" + toml.string() + "' -o '" + dir.string() + "' --no-plots -q");
  EXPECT_EQ(c.code, kExitInput) << c.output;
  EXPECT_TRUE(Mentions(c, "is the input")) << c.output;
  fs::remove(dir / "report.txt");
  fs::create_symlink(toml, dir / "freeze_study.csv");
  const Result s = Drogue("study freeze '" + toml.string() + "' -o '" + dir.string() + "' --no-plots");
  EXPECT_EQ(s.code, kExitInput) << s.output;
  EXPECT_TRUE(Mentions(s, "is the input")) << s.output;
  EXPECT_EQ(ReadText(toml), before);
}

// ---- options and exceptions (issue 9, item 3) ------------------------------------------

TEST(CliOptions, NonFiniteTolerancesAreRefused) {
  // Was: SIGABRT (exit 134) from an uncaught DP5(4) step underflow.
  for (const char* option : {"--rtol nan", "--atol nan", "--rtol -1", "--atol inf"}) {
    const Result r = Drogue("run '" + kSampleDeck + "' --model quaternion --integrator dopri5 " + option);
    EXPECT_EQ(r.code, kExitInput) << option << ": " << r.output;
    EXPECT_TRUE(Mentions(r, "positive finite number")) << r.output;
  }
}

TEST(CliOptions, InfiniteStepIsRefused) {
  // Was: "altitude -inf" from the atmosphere.
  const Result r = Drogue("run '" + kSampleDeck + "' --dt1 inf");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "--dt1")) << r.output;
}

TEST(CliOptions, StudyRatesMustBeFinite) {
  // Was: the study ran and printed a "nan" row.
  const Result r = Drogue("study freeze '" + kFreeTumble + "' --rates 10,nan --no-plots -o '" +
                          TempDir("study").string() + "'");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "--rates")) << r.output;
}

TEST(CliOptions, ParseErrorsExitWithTheDocumentedCode) {
  // Were CLI11's own codes 104–109.
  for (const std::string& args : {std::string("run"), std::string("run x.deck --no-such-option"),
                                  std::string("run x.deck --case zero"), std::string("bogus")}) {
    const Result r = Drogue(args);
    EXPECT_EQ(r.code, kExitInput) << args << ": " << r.output;
  }
  EXPECT_EQ(Drogue("--help").code, kExitOk);
}

// ---- messages (issue 9, item 9) --------------------------------------------------------

TEST(CliMessages, DirectoryAsTheCase) {
  // Was: "deck ends at card 0".
  const fs::path dir = TempDir("dir_case") / "case.deck";
  fs::create_directories(dir);
  const Result r = Drogue("run '" + dir.string() + "'");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "is a directory")) << r.output;
}

TEST(CliMessages, HugeAltitudeIsBadInput) {
  // Was: exit 3 (a run failure in the atmosphere) for a value that is bad input.
  const fs::path dir = TempDir("huge_z");
  std::string text = ReadText(kFreeTumble);
  text.replace(text.find("Z = 19000.0"), 11, "Z = 1e308");
  std::ofstream(dir / "z.toml") << text;
  const Result r = Drogue("run '" + (dir / "z.toml").string() + "'");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "initial.Z")) << r.output;
}

// ---- work limits (issue 9, defects 2 and 4; item 2) ------------------------------------

/// The free-tumble case with its `key = …` line of [control] set to `value`, in `dir`.
fs::path FreeTumbleWith(const std::string& key, const std::string& value) {
  const fs::path dir = TempDir("limits_" + key);
  std::string text = ReadText(kFreeTumble);
  const std::size_t at = text.find("\n" + key + " = ");
  text.replace(at + 1, text.find('\n', at + 1) - at - 1, key + " = " + value);
  const fs::path path = dir / "case.toml";
  std::ofstream(path) << text;
  return path;
}

TEST(CliWorkLimits, TinyDt1IsRefusedBeforeTheRun) {
  // Was: the legacy never ended; the quaternion run wrote one row and exited 0 (UB).
  const fs::path c = FreeTumbleWith("DT1", "1e-300");
  for (const std::string model : {"legacy", "quaternion"}) {
    const fs::path out = c.parent_path() / (model + ".csv");
    const Result r = Drogue("run '" + c.string() + "' --model " + model + " -o '" +
                            out.string() + "'", "ulimit -t 20;");
    EXPECT_EQ(r.code, kExitInput) << model << ": " << r.output;
    EXPECT_TRUE(Mentions(r, "DT1 = 1e-300")) << r.output;
    EXPECT_TRUE(Mentions(r, model == "legacy" ? "--max-steps" : "--max-rows")) << r.output;
  }
}

TEST(CliWorkLimits, HugeTttIsRefusedBeforeTheRun) {
  // TTT = 1e300 is beyond the case magnitude (refused by the reader); 1e10 is a number a
  // case may hold but 10^12 rows of DT1 = 0.01 s. Was: both runs went on until Z < HHH.
  const fs::path c = FreeTumbleWith("TTT", "1e10");
  for (const std::string model : {"legacy", "quaternion --integrator rk4",
                                  "quaternion --integrator dopri5"}) {
    const Result r = Drogue("run '" + c.string() + "' --model " + model, "ulimit -t 20;");
    EXPECT_EQ(r.code, kExitInput) << model << ": " << r.output;
    EXPECT_TRUE(Mentions(r, "TTT = 1e+10")) << r.output;
  }
  EXPECT_EQ(Drogue("run '" + FreeTumbleWith("TTT", "1e300").string() + "'").code, kExitInput);
}

TEST(CliWorkLimits, HugeDtp1HonoursTtt) {
  // Was: the legacy ignored TTT = 2 s and ran to T = 32.8 s, where it failed (exit 3).
  const fs::path c = FreeTumbleWith("DTP1", "1e10");
  const Result r = Drogue("run '" + c.string() + "'", "ulimit -t 20;");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Mentions(r, "end: time T > TTT at T = 2.0")) << r.output;
}

TEST(CliWorkLimits, MaxStepsLowersAndRaisesTheLimit) {
  const std::string c = "'" + kFreeTumble + "'";  // 200 steps of DT1 = 0.01 s to TTT = 2 s
  const Result low = Drogue("run " + c + " --max-steps 100");
  EXPECT_EQ(low.code, kExitInput) << low.output;
  EXPECT_TRUE(Mentions(low, "raise it with --max-steps")) << low.output;
  EXPECT_EQ(Drogue("run " + c + " --max-steps 1000").code, 0);
  EXPECT_EQ(Drogue("run " + c + " --model quaternion --max-rows 100").code, kExitInput);
  EXPECT_EQ(Drogue("run " + c + " --max-steps nan").code, kExitInput);
  EXPECT_EQ(Drogue("run " + c + " --max-steps 0").code, kExitInput);
  EXPECT_EQ(Drogue("run " + c + " --max-rows 1e300").code, kExitInput);
  const fs::path dir = TempDir("compare_limit");
  const Result cmp =
      Drogue("compare " + c + " --no-plots -q -o '" + dir.string() + "' --max-steps 100");
  EXPECT_EQ(cmp.code, kExitInput) << cmp.output;
  EXPECT_TRUE(Mentions(cmp, "--max-steps")) << cmp.output;
}

TEST(CliWorkLimits, RefusedRunLeavesNoOutputFile) {
  // Was: `run CASE -o out.csv` created an empty out.csv (and its .units file, and an empty
  // report) before the run refused the case. Nothing ran, so nothing is written, and a
  // file already at the path is left as it was.
  const fs::path c = FreeTumbleWith("TTT", "1e10");
  for (const std::string model : {"legacy", "quaternion"}) {
    const fs::path dir = c.parent_path() / model;
    fs::create_directories(dir);
    const fs::path csv = dir / "out.csv";
    const fs::path report = dir / "report.txt";
    std::ofstream(report) << "an earlier report\n";
    const Result r = Drogue("run '" + c.string() + "' --model " + model + " -o '" +
                            csv.string() + "' --report '" + report.string() + "'");
    EXPECT_EQ(r.code, kExitInput) << model << ": " << r.output;
    EXPECT_FALSE(fs::exists(csv)) << model;
    EXPECT_FALSE(fs::exists(csv.string() + ".units")) << model;
    EXPECT_EQ(ReadText(report), "an earlier report\n") << model;
  }
}

TEST(CliWorkLimits, CompareChecksTheReferenceRowsBeforeRunning) {
  // The free tumble to TTT = 2 s: 200 legacy rows; its reference grids DT1/5 and DT1/10
  // (the error estimate) 1 000 and 2 000 rows. Was: with --max-rows 1500 the legacy and
  // the first reference ran and wrote legacy.csv before the finer grid was refused.
  const fs::path dir = TempDir("compare_reference_rows");
  const Result r = Drogue("compare '" + kFreeTumble + "' --no-plots -q -o '" + dir.string() +
                          "' --max-rows 1500");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "reference rows")) << r.output;
  EXPECT_TRUE(Mentions(r, "--max-rows")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "legacy.csv"));
  EXPECT_EQ(Drogue("compare '" + kFreeTumble + "' --no-plots -q -o '" + dir.string() +
                   "' --max-rows 2001").code, kExitOk);
}

}  // namespace
}  // namespace drogue::tools
