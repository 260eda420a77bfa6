// Tests the drogue program on hostile files (issue 24): FIFOs and devices as inputs, inputs
// beyond the size caps, text from a file in messages, outputs that would overwrite an input
// or another output, and bytes that are not UTF-8 in a units file or a file name. Each test
// runs the built program (DROGUE_EXE) and checks its exit code, its message and the files.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/cli_runner.h"
#include "tools/drogue/exit_codes.h"

namespace drogue::tools {
namespace {

namespace fs = std::filesystem;

using test::CliResult;
using test::Drogue;
using test::Mentions;
using test::ReadText;

const std::string kSampleDeck = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";
const std::string kSampleToml = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml";

/// A reader that blocks or reads without bound is stopped: the test then fails on its exit
/// code (124 from timeout, or 1 for memory) instead of hanging CTest or the machine. 20 s is
/// far above the < 1 s each refusal takes; 1 GiB of address space far above what they need
/// (not under ASan, whose shadow memory alone reserves terabytes of address space).
#ifdef DROGUE_TEST_UNDER_ASAN
const std::string kBounded = "timeout 20";
#else
const std::string kBounded = "ulimit -v 1048576; timeout 20";
#endif

fs::path TempDir(const std::string& name) { return test::CliTempDir("drogue_file_hardening_test", name); }

std::string Quoted(const fs::path& p) { return "'" + p.string() + "'"; }

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// A two-row run CSV with the columns `drogue view` needs and its units file (`tens_unit`
/// for TENS, `length_unit` for the positions).
fs::path WriteRun(const fs::path& path, const std::string& tens_unit = "lbf",
                  const std::string& length_unit = "ft") {
  WriteFile(path, "T,X,Y,Z,XP,YP,ZP,TENS,SP,THEE,PSIE,PHIE,PSIPE,THEPE,FROZEN\n"
                  "0,0,0,100,-30,0,110,0,0,-90,0,0,0,-90,0\n"
                  "0.1,1,0,99,-29,0,109,12,3,-89,0,0,0,-89,1\n");
  std::string units = "column,unit\nT,s\nTENS," + tens_unit + "\nSP,ft2\nFROZEN,\n";
  for (const char* n : {"X", "Y", "Z", "XP", "YP", "ZP"}) units += std::string(n) + "," + length_unit + "\n";
  for (const char* n : {"THEE", "PSIE", "PHIE", "PSIPE", "THEPE"}) units += std::string(n) + ",deg\n";
  WriteFile(path.string() + ".units", units);
  return path;
}

/// A stand-in for tools/viewer/ (the template, three.js, viewer.js), so `drogue view` writes
/// its page where the node modules are not installed; the page holds the data alone.
std::string FakeViewer(const fs::path& dir) {
  fs::create_directories(dir / "node_modules/three/build");
  WriteFile(dir / "template.html",
            "<data>@@DROGUE_DATA@@</data><three>@@DROGUE_THREE_JS@@</three><js>@@DROGUE_VIEWER_JS@@</js>");
  WriteFile(dir / "viewer.js", "function startViewer() {}");
  WriteFile(dir / "node_modules/three/build/three.module.min.js", "export const s = 1;");
  return "DROGUE_VIEWER_DIR=" + Quoted(dir) + " ";
}

// ---- FIFOs and devices as inputs -------------------------------------------------------

TEST(FileInputs, FifoAsTheCaseIsRefusedWithoutBlocking) {
  // Was: open() waited for a writer forever (drogue run case.toml with case.toml a FIFO).
  const fs::path dir = TempDir("fifo_case");
  for (const char* name : {"case.toml", "case.deck"}) {
    const fs::path fifo = dir / name;
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const CliResult r = Drogue("run " + Quoted(fifo), kBounded);
    EXPECT_EQ(r.code, kExitInput) << name << ": " << r.output;
    EXPECT_TRUE(Mentions(r, fifo.string() + ": is a FIFO, not a regular file")) << r.output;
  }
}

TEST(FileInputs, FifoAsTheSweepSpecOrTheExactReferenceIsRefused) {
  const fs::path dir = TempDir("fifo_spec");
  const fs::path fifo = dir / "spec.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  CliResult r = Drogue("sweep " + Quoted(fifo) + " -o " + Quoted(dir / "out"), kBounded);
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, fifo.string() + ": is a FIFO")) << r.output;
  r = Drogue("compare '" + kSampleDeck + "' --exact " + Quoted(fifo) + " -q --no-plots -o " +
                 Quoted(dir / "cmp"),
             kBounded);
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "--exact " + fifo.string() + ": is a FIFO")) << r.output;
}

TEST(FileInputs, FifoOrDeviceAsTheViewCsvOrItsUnitsIsRefused) {
  // Was: the CSV reader blocked in open() on a FIFO, and read /dev/zero without bound (2 GB
  // in 10 s), then said "empty file".
  const fs::path dir = TempDir("fifo_view");
  const fs::path fifo = dir / "run.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  CliResult r = Drogue("view " + Quoted(fifo) + " -o " + Quoted(dir / "a.html"), kBounded);
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, fifo.string() + ": is a FIFO")) << r.output;

  r = Drogue("view /dev/zero -o " + Quoted(dir / "b.html"), kBounded);
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "/dev/zero: is a character device")) << r.output;

  const fs::path run = WriteRun(dir / "units_fifo.csv");
  fs::remove(run.string() + ".units");
  ASSERT_EQ(::mkfifo((run.string() + ".units").c_str(), 0600), 0);
  r = Drogue("view " + Quoted(run) + " -o " + Quoted(dir / "c.html"), kBounded);
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, run.string() + ".units: is a FIFO")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "a.html") || fs::exists(dir / "b.html") || fs::exists(dir / "c.html"));
}

// ---- size caps of the view's inputs -------------------------------------------------------

TEST(ViewInputs, CsvAndUnitsBeyondTheirCapsAreRefusedUnread) {
  // Sparse files: the size is refused from the file's status, before a byte is read. Was:
  // read whole (the CSV as one 300 MiB line of NULs, then "empty column name").
  const fs::path dir = TempDir("caps");
  const fs::path big = dir / "big.csv";
  WriteFile(big, "");
  fs::resize_file(big, std::uintmax_t{300} << 20);
  WriteFile(big.string() + ".units", "column,unit\n");
  CliResult r = Drogue("view " + Quoted(big) + " -o " + Quoted(dir / "a.html"), kBounded);
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, big.string() + ": the run CSV is larger than 256 MiB")) << r.output;

  const fs::path run = WriteRun(dir / "run.csv");
  fs::resize_file(run.string() + ".units", std::uintmax_t{2} << 20);
  r = Drogue("view " + Quoted(run) + " -o " + Quoted(dir / "b.html"), kBounded);
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, ".units: the units file of the run is larger than 1 MiB")) << r.output;
}

// ---- text from a file in messages ---------------------------------------------------------

TEST(ViewInputs, CsvErrorsQuoteABoundedPrintableExcerpt) {
  // Was: the field was echoed raw and whole: terminal escapes, NUL, a 10 MB line.
  const fs::path dir = TempDir("excerpt");
  const fs::path run = WriteRun(dir / "run.csv");
  std::string field = "\x1b[2J\x1b]0;owned\x07";
  field += std::string(10 << 20, 'A');
  field.push_back('\0');
  WriteFile(run, "T,X\n0," + field + "\n");
  CliResult r = Drogue("view " + Quoted(run) + " -o " + Quoted(dir / "a.html"), kBounded);
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_TRUE(Mentions(r, run.string() + ":2: column X: '\\x1B[2J")) << r.output.substr(0, 400);
  // The message: the path, the place and a 40-character excerpt; 1 000 bytes is far beyond it
  // and far below the 10 MB line.
  EXPECT_LT(r.output.size(), 1000u) << r.output.substr(0, 400);
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.output.find('\0'), std::string::npos);

  // A column name from the header is excerpted the same way.
  WriteFile(run, "T,\x1b[31mX\n0,1\n");
  r = Drogue("view " + Quoted(run) + " -o " + Quoted(dir / "b.html"), kBounded);
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "no unit for column \\x1B[31mX")) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos);
}

// ---- outputs that are an input or another output ------------------------------------------

TEST(Outputs, RunRefusesAReportOnItsCsvUnitsFile) {
  // Was: `run -o a.csv --report a.csv.units` replaced the CSV's units file by the report.
  const fs::path dir = TempDir("report_on_units");
  const fs::path csv = dir / "a.csv";
  const CliResult r = Drogue("run '" + kSampleDeck + "' -o " + Quoted(csv) + " --report " +
                             Quoted(csv.string() + ".units"));
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "--report " + csv.string() + ".units: is also the output of -o (its units file)"))
      << r.output;
  EXPECT_FALSE(fs::exists(csv)) << "an output was opened before the check";
}

TEST(Outputs, TheSameFileSpelledTwoWaysIsOneOutput) {
  // Was: only equal strings were compared, so "./a.csv" or a link to the folder passed and
  // the report and the CSV were written into one file.
  const fs::path dir = TempDir("spelled");
  fs::create_directory_symlink(dir, dir / "link");
  for (const fs::path& report : {dir / "." / "a.csv", dir / "link" / "a.csv"}) {
    const CliResult r = Drogue("run '" + kSampleDeck + "' -o " + Quoted(dir / "a.csv") +
                               " --report " + Quoted(report));
    EXPECT_EQ(r.code, kExitInput) << report << ": " << r.output;
    EXPECT_TRUE(Mentions(r, "is also the output of -o")) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "a.csv"));
}

TEST(Outputs, ViewNeverOverwritesItsInputs) {
  // Was: `view X.csv -o X.csv.units` replaced the units file by the page.
  const fs::path dir = TempDir("view_inputs");
  const fs::path run = WriteRun(dir / "X.csv");
  const std::string units = ReadText(run.string() + ".units");
  for (const std::string& out : {run.string() + ".units", run.string(), dir.string() + "/./X.csv.units"}) {
    const CliResult r = Drogue("view " + Quoted(run) + " -o " + Quoted(out));
    EXPECT_EQ(r.code, kExitInput) << out << ": " << r.output;
    EXPECT_TRUE(Mentions(r, "is the input")) << r.output;
  }
  EXPECT_EQ(ReadText(run.string() + ".units"), units);
}

TEST(Outputs, SweepNeverOverwritesItsSpec) {
  // Was: `sweep DIR/summary.txt -o DIR` ran, then wrote its summary over the spec.
  const fs::path dir = TempDir("sweep_spec");
  const fs::path spec = dir / "summary.txt";
  WriteFile(spec, "[sweep]\nbase = \"" + kSampleToml + "\"\nsamples = 2\nseed = 1\n\n[sweep.set]\n"
                  "\"control.TTT\" = 0.1\n\n[[sweep.parameters]]\nkey = \"inflation.TR0\"\n"
                  "distribution = \"uniform\"\nmin = 0.0\nmax = 0.05\n");
  const std::string before = ReadText(spec);
  const CliResult r = Drogue("sweep " + Quoted(spec) + " -o " + Quoted(dir) + " --no-plots");
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "-o " + spec.string() + ": is the input")) << r.output;
  EXPECT_EQ(ReadText(spec), before);
  EXPECT_FALSE(fs::exists(dir / "samples.csv")) << "the sweep ran before the check";
}

TEST(Outputs, LinearizeNeverOverwritesItsCase) {
  // Was: `linearize CASE -o CASE` wrote the Jacobian over the case.
  const fs::path dir = TempDir("linearize");
  const fs::path deck = dir / "case.deck";
  fs::copy_file(kSampleDeck, deck);
  const std::string before = ReadText(deck);
  const CliResult r = Drogue("linearize " + Quoted(deck) + " --at 0.1 -o " + Quoted(deck));
  EXPECT_EQ(r.code, kExitInput) << r.output;
  EXPECT_TRUE(Mentions(r, "is the input")) << r.output;
  EXPECT_EQ(ReadText(deck), before);
}

// ---- bytes that are not UTF-8 ----------------------------------------------------------------

TEST(Utf8, UnitThatIsNotUtf8IsBadInputNamingFileAndLine) {
  // Was: exit 1, "internal error: [json.exception.type_error.316] invalid UTF-8 byte".
  const fs::path dir = TempDir("unit_utf8");
  const fs::path run = WriteRun(dir / "run.csv", "lb\xff");
  const CliResult r =
      Drogue("view " + Quoted(run) + " -o " + Quoted(dir / "a.html"), FakeViewer(dir / "viewer"));
  EXPECT_EQ(r.code, kExitInput) << r.output;
  // TENS is on line 3 of the units file (WriteRun: the header, T, then TENS).
  EXPECT_TRUE(Mentions(r, run.string() + ".units:3: the unit of column TENS is 'lb\\xFF'")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "a.html"));
}

TEST(Utf8, FileNamesThatAreNotUtf8ReachTheJsonReplaced) {
  // Was: exit 1 (json type_error 316) for a CSV or a case whose name is not UTF-8: the view's
  // title and label, compare's report.json.
  const fs::path dir = TempDir("name_utf8");
  const fs::path run = WriteRun(dir / "r\xff.csv");
  CliResult r = Drogue("view " + Quoted(run) + " -o " + Quoted(dir / "a.html"), FakeViewer(dir / "viewer"));
  EXPECT_EQ(r.code, kExitOk) << r.output;
  EXPECT_NE(ReadText(dir / "a.html").find("r\xef\xbf\xbd.csv"), std::string::npos) << "no U+FFFD";

  const fs::path deck = dir / "case\xff.deck";
  fs::copy_file(kSampleDeck, deck);
  r = Drogue("compare " + Quoted(deck) + " --t-end 0.1 -q --no-plots -o " + Quoted(dir / "cmp"));
  EXPECT_EQ(r.code, kExitOk) << r.output;
  const nlohmann::json report = nlohmann::json::parse(ReadText(dir / "cmp" / "report.json"), nullptr, false);
  ASSERT_FALSE(report.is_discarded());
  EXPECT_EQ(report["case"]["path"], deck.parent_path().string() + "/case\xef\xbf\xbd.deck");
}

}  // namespace
}  // namespace drogue::tools
