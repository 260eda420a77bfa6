// Tests core/io/toml_case.h and core/io/read_case.h: the sample TOML is the sample deck's
// Case; deck ↔ TOML round trips; TOML-only cases; broken TOML cases.
#include "core/io/toml_case.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/models/error.h"
#include "core/io/deck.h"
#include "core/io/read_case.h"
#include "core/io/toml_screen.h"
#include "tests/core/io/case_compare.h"

using drogue::core::models::Case;
using drogue::core::models::ForebodyAeroData;
using drogue::core::models::InflationData;
using drogue::core::models::InputError;
using drogue::core::models::Table3;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;
using testing::ExpectSameCase;

const std::string kSampleDir = std::string(DROGUE_DATA_DIR) + "/sample";
const std::string kSampleDeck = kSampleDir + "/sample_54ft_drogue.deck";
const std::string kSampleToml = kSampleDir + "/sample_54ft_drogue.toml";
/// English ↔ metric: one multiplication and one division by the same factor.
constexpr double kUnitRoundTripRel = 1e-14;
/// A deck field is 10 columns: sign and decimal point leave at least 8 significant digits for
/// the magnitudes of a case (SI values written in other units gain digits a deck cannot hold).
constexpr double kDeckPrecisionRel = 1e-8;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "drogue_toml_case_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// The sample TOML text with `from` replaced by `to` (which must occur).
std::string Sample(const std::string& from, const std::string& to) {
  std::string text = ReadText(kSampleToml);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void ExpectError(const std::string& toml, std::initializer_list<const char*> parts) {
  testing::ExpectInputError([&] { ParseTomlCase(toml, kSampleDir, "broken.toml"); }, parts);
}

TEST(SampleToml, IsTheSameCaseAsTheSampleDeck) {
  const Case from_toml = ReadTomlFile(kSampleToml);
  const Case from_deck = ReadDeckFile(kSampleDeck).at(0);
  ExpectSameCase(from_toml, from_deck);  // bit-identical
}

TEST(ReadCase, DispatchesOnTheExtension) {
  ExpectSameCase(ReadCase(kSampleToml), ReadCase(kSampleDeck));
  EXPECT_EQ(ReadCases(kSampleDeck).size(), 1u);
  EXPECT_THROW(ReadCase(kSampleDir + "/sample_54ft_drogue.txt"), InputError);
  EXPECT_THROW(ReadCase(kSampleDir + "/does_not_exist.toml"), InputError);
}

TEST(RoundTrip, DeckToTomlToDeckKeepsEveryNumber) {
  const std::string deck = ReadText(kSampleDeck);
  const Case original = ParseDeck(deck).at(0);
  const TomlOutput toml = WriteTomlCase(original);
  EXPECT_TRUE(toml.csv_files.empty());
  const Case back = ParseTomlCase(toml.toml, kSampleDir);
  ExpectSameCase(back, original);
  EXPECT_EQ(WriteDeck({back}), deck);
}

TEST(RoundTrip, TomlWithCsvTables) {
  const Case original = ReadTomlFile(kSampleToml);
  const std::string path = TempPath("csv_round_trip.toml");
  const std::vector<std::string> written = WriteCases({original}, path, /*tables_csv=*/true);
  EXPECT_EQ(written.size(), 7u);  // six forebody tables and the TOML
  ExpectSameCase(ReadCase(path), original);
}

TEST(RoundTrip, MetricCase) {
  Case c = ReadDeckFile(kSampleDeck).at(0);
  c.units = units::UnitSystem::kMetric;
  const Case via_toml = ParseTomlCase(WriteTomlCase(c).toml, kSampleDir);
  ExpectSameCase(via_toml, c, kUnitRoundTripRel);
  const std::string deck = WriteDeck({c});
  EXPECT_NE(deck.find("        1.\n"), std::string::npos);  // OMETRC = 1 closes item cc
  ExpectSameCase(ParseDeck(deck).at(0), c, kDeckPrecisionRel);
}

TEST(RoundTrip, StackedDeckBecomesSeveralTomlFiles) {
  Case second = ReadDeckFile(kSampleDeck).at(0);
  second.title = "SECOND";
  second.initial.v *= 1.1;
  const std::string deck_path = TempPath("stacked.deck");
  WriteCases({ReadCase(kSampleDeck), second}, deck_path);
  const std::string toml_path = TempPath("stacked.toml");
  const std::vector<std::string> written = WriteCases(ReadCases(deck_path), toml_path);
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(fs::path(written[1]).filename(), "stacked-2.toml");
  EXPECT_EQ(ReadCase(written[1]).title, "SECOND");
}

const char* kSingleBody = R"(
title = "free tumble, no aerodynamics"
units = "metric"
[forebody]
WT = 1000.0
IXB = 10.0
IYB = 20.0
IZB = 30.0
S = 1.0
D = 1.0
A = 0.0
[control]
OPDT = false
DT1 = 0.001
TO = 0.0
DTP1 = 10
TTT = 2.0
HHH = -1e9
EPSI = 0.0000061
ETA1 = 0.00061
[initial]
X = 0.0
Y = 0.0
Z = 1000.0
V = 0.0
GAME = 0.0
CHIE = 0.0
PSIE = 0.0
THEE = 0.0
PHIE = 0.0
OMXBE = 10.0
OMYBE = 0.0
OMZBE = 0.0
)";

TEST(TomlOnly, SingleBodyWithoutAerodynamics) {
  const Case c = ParseTomlCase(kSingleBody, ".");
  EXPECT_FALSE(c.decelerator.has_value());
  EXPECT_FALSE(c.forebody_aero.has_value());
  EXPECT_FALSE(c.forebody.general);  // OPOS derived: no offsets
  EXPECT_DOUBLE_EQ(c.forebody.weight, 1000.0);
  EXPECT_DOUBLE_EQ(c.initial.w_IB_B[0], 10.0 * units::kRadianPerDegree);
  ExpectSameCase(ParseTomlCase(WriteTomlCase(c).toml, "."), c);
  EXPECT_THROW(WriteDeck({c}), InputError);
}

TEST(TomlOnly, ConstantTetherAndNoDeceleratorAero) {
  std::string text = ReadText(kSampleToml);
  const std::size_t aero = text.find("[decelerator.aero]");
  const std::size_t tether = text.find("[tether]");
  const std::size_t inflation = text.find("[inflation]");
  text = text.substr(0, aero) + "[tether]\nLTO = 6.5\nDLTO = 0.01\nKS = 30000.0\nCS = 500.0\n\n" +
         text.substr(inflation);
  (void)tether;
  const Case c = ParseTomlCase(text, kSampleDir);
  ASSERT_TRUE(c.decelerator->tether.constant.has_value());
  EXPECT_NEAR(c.decelerator->tether.constant->stiffness,
              units::ToSi(30000.0, units::Dimension::kStiffness, units::UnitSystem::kEnglish), 1e-9);
  EXPECT_FALSE(c.decelerator->aero.has_value());
  ExpectSameCase(ParseTomlCase(WriteTomlCase(c).toml, kSampleDir), c);
  EXPECT_THROW(WriteDeck({c}), InputError);
}

TEST(TomlOnly, TabulatedInflationAndDamping) {
  // OPSP = false (TTIP/SSP) and OPDA = true (damping tables): through TOML and a deck.
  Case c = ReadDeckFile(kSampleDeck).at(0);
  Case::Decelerator& d = *c.decelerator;
  d.inflation = InflationData{};
  d.inflation.ttip = {0.0, 0.1, 0.3, 0.6};
  d.inflation.ssp = {8.0, 100.0, 900.0, 1800.0};
  ForebodyAeroData& a = *c.forebody_aero;
  a.tabulated_damping = true;
  a.cllp = a.clmq = a.clnr = 0.0;
  Table3 damping;
  damping.roll = {0.0, 2 * units::kPi};
  damping.alpha = {0.0, 1.0, 2.0};
  damping.mach = {0.0, 1.0};
  damping.values = {-1, -1, -2, -2, -3, -3, -4, -4, -5, -5, -6, -6};
  a.cllp_table = a.clmq_table = a.clnr_table = damping;
  const Case via_toml = ParseTomlCase(WriteTomlCase(c).toml, kSampleDir);
  ExpectSameCase(via_toml, c, kUnitRoundTripRel);
  ExpectSameCase(ParseDeck(WriteDeck({via_toml})).at(0), c, kDeckPrecisionRel);
}

// ---- broken TOML cases: each names the key and the value --------------------------------

TEST(BrokenToml, BadNumber) {
  ExpectError(Sample("WT = 163300.0", "WT = \"abc\""), {"broken.toml", "forebody.WT", "\"abc\" is not a number", "line"});
}
TEST(BrokenToml, NaN) { ExpectError(Sample("WT = 163300.0", "WT = nan"), {"forebody.WT = nan is not a finite number"}); }
TEST(BrokenToml, NegativeWeight) { ExpectError(Sample("WT = 163300.0", "WT = -5"), {"forebody.WT = -5 must be positive"}); }
// Issue 22 item 9: the same checks as a tensor given directly ([forebody] inertia = …).
TEST(BrokenToml, InertiaItemsBreakTheTriangleInequality) {
  ExpectError(Sample("IXB = 171149.0", "IXB = 20000000.0"),
              {"forebody.IXB = 20000000", "IZB = 8539000", "the largest exceeds the sum of the others"});
}
TEST(BrokenToml, InertiaItemsNotPositiveDefinite) {
  ExpectError(Sample("IXZB = 0.0", "IXZB = 9000000.0"), {"forebody.IXZB = 9000000", "is not positive definite"});
}
TEST(BrokenToml, NegativeCanopyWeight) {
  ExpectError(Sample("WTC = 219.0", "WTC = -219.0"), {"decelerator.WTC = -219 must be positive"});
}
TEST(BrokenToml, UnknownKey) {
  ExpectError(Sample("WT = 163300.0", "WT = 163300.0\nWTT = 1.0"), {"forebody.WTT is not a known key in [forebody]"});
}
TEST(BrokenToml, UnknownSection) {
  ExpectError(Sample("[control]", "[contrl]\nX = 1\n[control]"), {"contrl is not a known key"});
}
TEST(BrokenToml, MissingRequiredKey) {
  ExpectError(Sample("V = 553.0", "#V = 553.0"), {"initial.V is missing in [initial]"});
}
TEST(BrokenToml, MissingSection) {
  std::string text = ReadText(kSampleToml);
  text = text.substr(0, text.find("[initial]"));
  ExpectError(text, {"initial is missing"});
}
TEST(BrokenToml, BadUnitName) {
  ExpectError(Sample("units = \"english\"", "units = \"imperial\""), {"units = \"imperial\" must be \"english\" or \"metric\""});
}
TEST(BrokenToml, WrongArraySize) {
  ExpectError(Sample("PS = [0.0, 1000.0,", "PS = [1000.0,"), {"tether.PS has 7 entries, expected 8"});
}
TEST(BrokenToml, NonMonotonicAxis) {
  ExpectError(Sample("AALPFE = [0.0, 30.0, 60.0, 80.0, 85.0", "AALPFE = [0.0, 30.0, 60.0, 80.0, 30.0"),
              {"forebody.aero.AALPFE not increasing at entry 5 (30 after 80)"});
}
TEST(BrokenToml, KeySwitchedOffByAnOption) {
  ExpectError(Sample("POROS = 0.1", "POROS = 0.1\nTTIP = [0.0, 1.0]"),
              {"inflation.TTIP is not used with OPSP = true"});
}
TEST(BrokenToml, OptionNotBoolean) {
  ExpectError(Sample("OPSYM = false", "OPSYM = 2"), {"forebody.aero.OPSYM = 2 must be true or false"});
}
TEST(BrokenToml, SyntaxError) {
  ExpectError(Sample("WT = 163300.0", "WT = = 1"), {"broken.toml", "TOML syntax error at line"});
}
TEST(BrokenToml, DeceleratorStateInASingleBodyCase) {
  ExpectError(std::string(kSingleBody) + "VP = 10.0\n", {"initial.VP is not used without a [decelerator]"});
}
TEST(BrokenToml, TetherWithoutDecelerator) {
  ExpectError(std::string(kSingleBody) + "[tether]\nLTO = 1.0\n", {"tether is given but the case has no [decelerator]"});
}
TEST(BrokenToml, InlineTableOfWrongShape) {
  ExpectError(Sample("  [0.55, 0.55],", "  [0.55],"), {"decelerator.aero.CCAP[1] has 1 values, expected 2"});
}
/// A copy of the sample case's folder in a fresh temporary directory (the case names its
/// tables relative to its folder, which must hold them).
std::string SampleFolderCopy(const std::string& name) {
  const fs::path dir = fs::path(TempPath(name));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(kSampleDir + "/sample_54ft_drogue_tables", dir / "sample_54ft_drogue_tables");
  return dir.string();
}

void ExpectErrorIn(const std::string& toml, const std::string& base_dir,
                   std::initializer_list<const char*> parts, const TomlReadOptions& options = {}) {
  try {
    ParseTomlCase(toml, base_dir, "broken.toml", options);
    ADD_FAILURE() << "no error; expected one mentioning " << *parts.begin();
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const char* part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}

const std::string kCcaName = "\"sample_54ft_drogue_tables/CCA.csv\"";
const std::string kSampleTitle = "title = \"54-FT. DROGUE DEPLOYMENT\"";

TEST(BrokenToml, CsvWithTooFewRows) {
  const std::string dir = SampleFolderCopy("short");
  std::string text = ReadText(kSampleDir + "/sample_54ft_drogue_tables/CCA.csv");
  text = text.substr(0, text.rfind("# AAM"));  // drop the last row
  WriteText(dir + "/short.csv", text);
  ExpectErrorIn(Sample(kCcaName, "\"short.csv\""), dir,
                {"forebody.aero.CCA", "has 11 rows of values, expected 12 (6 AAM × 2 PPHIE"});
}
TEST(BrokenToml, CsvRowOfWrongLength) {
  const std::string dir = SampleFolderCopy("narrow");
  std::string text = ReadText(kSampleDir + "/sample_54ft_drogue_tables/CCN.csv");
  text.replace(text.find(",3.2,"), 5, ",");
  WriteText(dir + "/narrow.csv", text);
  ExpectErrorIn(Sample("\"sample_54ft_drogue_tables/CCN.csv\"", "\"narrow.csv\""), dir,
                {"forebody.aero.CCN", "line 3 has 10 values, expected 11"});
}
TEST(BrokenToml, CsvBadCell) {
  const std::string dir = SampleFolderCopy("bad_cell");
  std::string text = ReadText(kSampleDir + "/sample_54ft_drogue_tables/CCLM.csv");
  text.replace(text.find(",5.1,"), 5, ",x5.1,");
  WriteText(dir + "/bad_cell.csv", text);
  ExpectErrorIn(Sample("\"sample_54ft_drogue_tables/CCLM.csv\"", "\"bad_cell.csv\""), dir,
                {"forebody.aero.CCLM", "line 3, column 2: 'x5.1' is not a finite number"});
}
TEST(BrokenToml, CsvMissingFile) {
  ExpectError(Sample("\"sample_54ft_drogue_tables/CCY.csv\"", "\"nowhere/CCY.csv\""),
              {"forebody.aero.CCY = \"nowhere/CCY.csv\": refused: no such file"});
}
TEST(BrokenToml, HugeStiffnessIsRefusedAtReadTime) {
  // Was accepted, and the run failed with an atmosphere-range message.
  std::string text = ReadText(kSampleToml);
  text = text.substr(0, text.find("[decelerator.aero]")) +
         "[tether]\nLTO = 6.5\nDLTO = 0.01\nKS = 1e15\nCS = 500.0\n\n" + text.substr(text.find("[inflation]"));
  ExpectError(text, {"tether.KS = 1e+15 is beyond ±10000000000"});
}
TEST(BrokenToml, HugeAltitudeIsRefusedAtReadTime) {
  // Was accepted, and the run failed (exit 3, not 2) in the atmosphere.
  ExpectError(Sample("Z = 19000.0", "Z = 1e308"), {"initial.Z = 1e+308 is beyond ±10000000000"});
}

// ---- table files stay inside the case's folder (issue 9, item 5) ----------------------

TEST(TablePaths, AbsolutePathIsRefused) {
  ExpectError(Sample(kCcaName, "\"/etc/passwd\""),
              {"forebody.aero.CCA = \"/etc/passwd\": refused: an absolute path"});
}
TEST(TablePaths, PathLeavingTheFolderIsRefused) {
  const std::string dir = SampleFolderCopy("leaving");
  fs::create_directories(dir + "/sub/case");
  // One level up (a sibling folder's tables) is inside; two levels up is out.
  // (CCA is accepted: the reader goes on to CCN, which is not in sub/.)
  ExpectErrorIn(Sample(kCcaName, "\"../sample_54ft_drogue_tables/CCA.csv\""), dir + "/sub",
                {"forebody.aero.CCN", "no such file"});
  ExpectErrorIn(Sample(kCcaName, "\"../../sample_54ft_drogue_tables/CCA.csv\""), dir + "/sub/case",
                {"forebody.aero.CCA", "leaves the case's folder"});
}
TEST(TablePaths, SymbolicLinkOutOfTheFolderIsRefused) {
  const std::string dir = SampleFolderCopy("link_out");
  fs::create_symlink(fs::absolute(kSampleDir + "/sample_54ft_drogue_tables/CCA.csv"), dir + "/CCA.csv");
  ExpectErrorIn(Sample(kCcaName, "\"CCA.csv\""), dir, {"forebody.aero.CCA", "leaves the case's folder"});
}
TEST(TablePaths, DirectoryIsRefused) {
  ExpectError(Sample(kCcaName, "\"sample_54ft_drogue_tables\""),
              {"forebody.aero.CCA", "not a regular file"});
}
TEST(TablePaths, DeviceIsBoundedWhenAllowed) {
  // --allow-any-table-path: /dev/zero is read up to the size cap and refused there (it grew
  // memory without bound).
  TomlReadOptions any;
  any.allow_any_table_path = true;
  ExpectErrorIn(Sample(kCcaName, "\"/dev/zero\""), kSampleDir,
                {"forebody.aero.CCA", "larger than 16 MiB"}, any);
}
TEST(TablePaths, CaseInATopLevelFolderReachesNoOtherFolder) {
  // Issue 24. Was: the tables were confined to the folder above the case's, which for a case
  // in /tmp is the root: "../etc/passwd" was read and its first line quoted in the error.
  if (!fs::is_regular_file("/etc/passwd")) GTEST_SKIP() << "no /etc/passwd";
  ExpectErrorIn(Sample(kCcaName, "\"../etc/passwd\""), "/tmp",
                {"forebody.aero.CCA", "leaves the case's folder"});
  try {
    ParseTomlCase(Sample(kCcaName, "\"../etc/passwd\""), "/tmp", "t.toml");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("root"), std::string::npos) << "quotes the file: " << e.what();
  }
  // A case in the root folder itself has no folder to confine its tables to.
  ExpectErrorIn(Sample(kCcaName, "\"etc/passwd\""), "/", {"forebody.aero.CCA", "root folder"});
}
TEST(TablePaths, FifoIsRefusedWithoutBlockingWhenAllowed) {
  // Issue 24: --allow-any-table-path reads a device, but opening a FIFO no longer waits for
  // a writer (with none, it reads as empty and is refused as a table of no rows).
  const std::string dir = SampleFolderCopy("fifo");
  ASSERT_EQ(::mkfifo((dir + "/CCA.csv").c_str(), 0600), 0);
  TomlReadOptions any;
  any.allow_any_table_path = true;
  ExpectErrorIn(Sample(kCcaName, "\"CCA.csv\""), dir, {"forebody.aero.CCA"}, any);
  ExpectErrorIn(Sample(kCcaName, "\"CCA.csv\""), dir, {"forebody.aero.CCA", "not a regular file"});
}
TEST(TablePaths, AllowedAbsolutePathReads) {
  TomlReadOptions any;
  any.allow_any_table_path = true;
  const std::string cca = fs::absolute(kSampleDir + "/sample_54ft_drogue_tables/CCA.csv").string();
  const Case c = ParseTomlCase(Sample(kCcaName, "\"" + cca + "\""), kSampleDir, "abs.toml", any);
  ExpectSameCase(c, ReadTomlFile(kSampleToml));
}
TEST(TablePaths, ErrorQuotesOnlyAShortPrintableExcerpt) {
  const std::string dir = SampleFolderCopy("excerpt");
  WriteText(dir + "/secret.csv", "root:x:0:0:root:/root:/bin/bash" + std::string(200, 'y') + "\x01\n");
  try {
    ParseTomlCase(Sample(kCcaName, "\"secret.csv\""), dir, "t.toml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find(std::string(50, 'y')), std::string::npos) << message;
    EXPECT_EQ(message.find('\x01'), std::string::npos) << message;
    EXPECT_NE(message.find("…"), std::string::npos) << message;
  }
}

// ---- text the TOML library never sees (issue 9, item 7) --------------------------------

TEST(TomlScreen, NulAfterBracketIsRefusedWithLineAndColumn) {
  ExpectError(std::string("title = \"x\"\n[\0", 14), {"line 2, column 2: "});
}
TEST(TomlScreen, HeaderWithoutAKeyIsRefused) {
  // Found by libFuzzer (input "[+"): another toml++ 3.3.0 assertion in parse_key().
  ExpectError("[+", {"line 1, column 2: a line starting with '[' must go on with a key"});
  ExpectError("[[ \x01", {"line 1, column 4"});
}
TEST(TomlScreen, BraceThatClosesNoInlineTableIsRefused) {
  // Found by the sweep-spec fuzzer: toml++ 3.3.0 asserts in parse_value() on "[1.0, }2.0]".
  ExpectError("title = \"x\"\nw = [1.0, 0.0,}2.0]\n", {"line 2, column 15: a '}' that closes no inline table"});
  ExpectError("}", {"line 1, column 1"});
  // Found by the sequence-case fuzzer: the same assertion from an array in an inline table.
  ExpectError("[[bodies]]\na = { body = \"b\", load = [0.0, 2.0, }",
              {"line 2, column 37: a '}' that closes no inline table"});
}

TEST(TomlScreen, QuoteGluedToABareValueIsRefused) {
  // Found by the sweep-spec fuzzer: in `seed = 19"…И…` toml++ reads one bare token past the
  // quote and reaches TOML_UNREACHABLE at the "И"; the screen took it for a string.
  ExpectError("title = \"x\"\nseed = 19\"a\xd0\x98\"\n", {"line 2, column 10: a quote right after a bare value"});
  ExpectError("title = \"x\"\nk = 'a''b'\n", {"line 2, column 8"});
}

TEST(TomlScreen, BareCyrillicIsRefused) {
  ExpectError("title = \"x\"\nunits = И\n", {"line 2, column 9: a non-ASCII character outside"});
}
TEST(TomlScreen, InvalidUtf8IsRefused) {
  ExpectError("title = \"\xff\"\n", {"line 1, column 10: byte 0xFF is not valid UTF-8"});
}
TEST(TomlScreen, NonAsciiInCommentsPasses) {
  // Past the screen: a comment's "И" (and a quote before it) changes nothing.
  ExpectSameCase(ParseTomlCase(Sample(kSampleTitle, kSampleTitle + "  # И \"И '''"), kSampleDir,
                               "comment.toml"),
                 ReadTomlFile(kSampleToml));
}
TEST(TomlScreen, NonAsciiInAStringIsRefused) {
  ExpectError(Sample(kSampleTitle, "title = \"И\""),
              {"column 10: a non-ASCII character outside a comment"});
  ExpectError(Sample(kSampleTitle, "title = '''a\"\"И'''"),
              {"a non-ASCII character outside a comment"});
}
TEST(TomlScreen, QuoteAfterABareNumberAndDotIsRefused) {
  // Found by the TOML-case fuzzer: in `CLNR = -0."49Ǿ…` the screen read a string after the
  // '.', toml++ one bare token, which reached TOML_UNREACHABLE at the "Ǿ" (U+01FE).
  ExpectError("title = \"x\"\nCLNR = -0.24989251-0.\"49\xc7\xbe" "25\"\n",
              {"line 2, column 25: a non-ASCII character outside a comment"});
}
TEST(TomlScreen, NonAsciiAfterFourQuotesIsRefused) {
  // Found by the sweep-spec fuzzer: `[""""sbale…` then U+FEF5 reached TOML_UNREACHABLE.
  ExpectError("toues = [1.0`jp[\"\"\"\"sbale.dalu\"s:hsw\xef\xbb\xb5" "es\n",
              {"a non-ASCII character outside a comment"});
}

TEST(TomlScreen, DateOrTimeValueIsRefused) {
  // Found by the sequence-case fuzzer: in `e=0000-01-ch 0` and a newline, toml++ 3.3.0 takes
  // "0000-01-ch 0" for a date-time with a blank for its 'T' and asserts in parse_value()
  // (`!is_value_terminator(*cp)`); the valid date "2000-01-01 0" does the same. A case
  // holds no date or time, so none reaches toml++'s date-time parser.
  ExpectError("e=0000-01-ch 0\n\t\n", {"line 1, column 3: a date or time"});
  ExpectError("title = \"x\"\nt = 2000-01-01 0\n", {"line 2, column 5: a date or time"});
  ExpectError("title = \"x\"\nt = [1.0, 07:32:00]\n", {"line 2, column 11: a date or time"});
  // Exponents and signs are no date: these pass the screen.
  EXPECT_NO_THROW(ScreenTomlText("a = 1.5e-3\nb = -2E-10\nc = [0.0, 1e-5,-0.5]\nd = +1_000.0e+2\n"
                                 "e = { f = 6.1e-06 }\ng-h.i-2 = 3\n", "t.toml"));
}

// ---- titles convert both ways (issue 9, item 6) ----------------------------------------

TEST(Titles, ControlCharacterIsRefusedAtReadTime) {
  ExpectError(Sample(kSampleTitle, "title = \"A\\u0001B\""),
              {"title = \"A\\x01B\" has a character outside printable ASCII at position 2"});
}
TEST(Titles, QuotesAndBackslashesRoundTrip) {
  Case c = ReadTomlFile(kSampleToml);
  c.title = "A \"QUOTED\" \\ TITLE # 'X' \"\"\"";
  const Case back = ParseTomlCase(WriteTomlCase(c).toml, kSampleDir, "back.toml");
  ExpectSameCase(back, c);
  const Case via_deck = ParseDeck(WriteDeck({c})).at(0);
  EXPECT_EQ(via_deck.title, c.title);
}

TEST(BrokenToml, SimplifiedEquationsWithOffsets) {
  ExpectError(Sample("OPOS = true", "OPOS = false"), {"forebody.OPOS = false but XBAR = -2"});
}
TEST(BrokenToml, WrongType) {
  ExpectError(Sample("PPHIE = [0.0, 360.0]", "PPHIE = 360.0"), {"forebody.aero.PPHIE = 360 must be an array of numbers"});
}

}  // namespace
}  // namespace drogue::core::io
