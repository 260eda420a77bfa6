// Tests core/io/toml_case.h and core/io/read_case.h: the sample TOML is the sample deck's
// Case; deck ↔ TOML round trips; TOML-only cases; broken TOML cases.
#include "core/io/toml_case.h"

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/models/error.h"
#include "core/io/deck.h"
#include "core/io/read_case.h"
#include "tests/core/io/case_compare.h"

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
  try {
    ParseTomlCase(toml, kSampleDir, "broken.toml");
    ADD_FAILURE() << "no error; expected one mentioning " << *parts.begin();
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const char* part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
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
TEST(BrokenToml, CsvWithTooFewRows) {
  const std::string csv = TempPath("short.csv");
  std::string text = ReadText(kSampleDir + "/sample_54ft_drogue_tables/CCA.csv");
  text = text.substr(0, text.rfind("# AAM"));  // drop the last row
  WriteText(csv, text);
  ExpectError(Sample("\"sample_54ft_drogue_tables/CCA.csv\"", "\"" + csv + "\""),
              {"forebody.aero.CCA", "has 11 rows of values, expected 12 (6 AAM × 2 PPHIE"});
}
TEST(BrokenToml, CsvRowOfWrongLength) {
  const std::string csv = TempPath("narrow.csv");
  std::string text = ReadText(kSampleDir + "/sample_54ft_drogue_tables/CCN.csv");
  text.replace(text.find(",3.2,"), 5, ",");
  WriteText(csv, text);
  ExpectError(Sample("\"sample_54ft_drogue_tables/CCN.csv\"", "\"" + csv + "\""),
              {"forebody.aero.CCN", "line 3 has 10 values, expected 11"});
}
TEST(BrokenToml, CsvBadCell) {
  const std::string csv = TempPath("bad_cell.csv");
  std::string text = ReadText(kSampleDir + "/sample_54ft_drogue_tables/CCLM.csv");
  text.replace(text.find(",5.1,"), 5, ",x5.1,");
  WriteText(csv, text);
  ExpectError(Sample("\"sample_54ft_drogue_tables/CCLM.csv\"", "\"" + csv + "\""),
              {"forebody.aero.CCLM", "line 3, column 2: 'x5.1' is not a finite number"});
}
TEST(BrokenToml, CsvMissingFile) {
  ExpectError(Sample("\"sample_54ft_drogue_tables/CCY.csv\"", "\"nowhere/CCY.csv\""),
              {"forebody.aero.CCY = \"nowhere/CCY.csv\": cannot open"});
}
TEST(BrokenToml, SimplifiedEquationsWithOffsets) {
  ExpectError(Sample("OPOS = true", "OPOS = false"), {"forebody.OPOS = false but XBAR = -2"});
}
TEST(BrokenToml, WrongType) {
  ExpectError(Sample("PPHIE = [0.0, 360.0]", "PPHIE = 360.0"), {"forebody.aero.PPHIE = 360 must be an array of numbers"});
}

}  // namespace
}  // namespace drogue::core::io
