// The 1974 input listing (core/io/input_echo.h) of the sample deck against the report's own
// printed listing (data/sample/printed_input_echo.txt: seed lines 3861–3888 verbatim, OCR
// errors included): every value of the two scalar blocks and of the load–strain arrays, to
// half a unit of its last printed digit.
//
// What this checks: the deck reader, the unit round trip, the listing's value order and
// printed decimals, and the derived AP (confluence distance), WTP and FREQP (the automatic
// step estimate). It is partly circular: the sample deck was reconstructed from this very
// listing, and WT = 163,300 lb was chosen so that FREQP gives the printed 7.234
// (docs/legacy-reconstruction.md). Printed values the deck deliberately departs from are
// pinned by (row, label) with the evidence; a pin that stops deviating fails as stale.

#include "core/io/input_echo.h"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"

using drogue::core::models::Case;
using drogue::core::models::Table3;

namespace drogue::core::io {
namespace {

using Words = std::vector<std::string>;

Words Split(const std::string& line) {
  std::istringstream in(line);
  Words out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::vector<std::string> Lines(std::istream& in) {
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Half a unit of the last printed digit.
double HalfUnit(const std::string& text) {
  const auto dot = text.find('.');
  const std::size_t decimals = dot == std::string::npos ? 0 : text.size() - dot - 1;
  return 0.5 * std::pow(10.0, -static_cast<double>(decimals));
}

// The printed value rows, in order: block 1 (3 rows), block 2 (4 rows) and the four
// load–strain arrays (their leading "PS(18)"-style label dropped).
std::vector<Words> PrintedValueRows() {
  std::ifstream in(std::string(DROGUE_DATA_DIR) + "/sample/printed_input_echo.txt");
  const std::vector<std::string> lines = Lines(in);
  constexpr int kBlock1 = 7, kBlock2 = 15, kArrays = 22;  // 0-based first value lines
  std::vector<Words> rows;
  for (int i = 0; i < 3; ++i) rows.push_back(Split(lines.at(kBlock1 + i)));
  for (int i = 0; i < 4; ++i) rows.push_back(Split(lines.at(kBlock2 + i)));
  for (int i = 0; i < 4; ++i) {
    Words w = Split(lines.at(kArrays + i));
    w.erase(w.begin());
    rows.push_back(w);
  }
  return rows;
}

// Our listing's (labels, values) rows in the same order.
struct EchoRow {
  Words labels, values;
};
std::vector<EchoRow> EchoRows(const std::string& echo) {
  std::istringstream in(echo);
  const std::vector<std::string> lines = Lines(in);
  std::vector<EchoRow> rows;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    const Words first = Split(lines[i]);
    if (first.empty()) continue;
    const bool label_row = first[0] == "IXB" || first[0] == "IYB" || first[0] == "IZB" ||
                           first[0] == "A" || first[0] == "B" || first[0] == "C" || first[0] == "TR0";
    if (label_row) {
      rows.push_back({first, Split(lines[i + 1])});
      ++i;
    } else if (first[0] == "PS(8)" || first[0] == "EPL(8)" || first[0] == "PT(8)" || first[0] == "EPT(8)") {
      Words values(first.begin() + 1, first.end());
      Words labels;
      for (std::size_t k = 0; k < values.size(); ++k) labels.push_back(first[0] + "#" + std::to_string(k + 1));
      rows.push_back({labels, values});
    }
  }
  return rows;
}

// Where the sample deck departs from its printed listing, on evidence from other printed
// values (docs/legacy-reconstruction.md): (label, printed text, the deck's value).
struct KnownDeviation {
  const char* label;
  const char* evidence;
};
const KnownDeviation kKnownDeviations[] = {
    {"EPSI", "printed .0000084 (OCR); the nomenclature's 0.0000061 = 0.2 deg is used"},
    {"D", "printed 12.1e7 (OCR); S = pi D^2/4 with the printed S = 116.26 gives 12.167"},
    {"WEIGHT", "printed 143300.00 (OCR); 163,300 reproduces the printed FREQP and FZ"},
    {"KAM", "printed 6.2 (OCR of '6.'); AAM lists six Mach numbers"},
    {"CCRIT", "printed .000; the nomenclature's 0.06 is used (flagged, under review)"},
};

TEST(InputEchoTest, SampleListingMatchesThePrintedOne) {
  const Case c = ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck");
  std::ostringstream out;
  WriteInputEcho(out, c);
  const std::vector<EchoRow> ours = EchoRows(out.str());
  const std::vector<Words> printed = PrintedValueRows();
  ASSERT_EQ(ours.size(), printed.size());

  std::set<std::string> deviating;
  int compared = 0;
  for (std::size_t r = 0; r < ours.size(); ++r) {
    ASSERT_EQ(ours[r].values.size(), printed[r].size()) << "row " << r + 1;
    ASSERT_EQ(ours[r].labels.size(), printed[r].size()) << "row " << r + 1;
    for (std::size_t k = 0; k < printed[r].size(); ++k) {
      const std::string& label = ours[r].labels[k];
      const double want = std::stod(printed[r][k]);
      const double got = std::stod(ours[r].values[k]);
      if (std::abs(got - want) > HalfUnit(printed[r][k]) * (1 + 1e-9)) {
        deviating.insert(label);
        continue;
      }
      ++compared;
      // Same printed decimals as the listing (text, not only value), except a bare "1." flag.
      EXPECT_EQ(ours[r].values[k], printed[r][k]) << label;
    }
  }
  std::set<std::string> pinned;
  for (const KnownDeviation& d : kKnownDeviations) pinned.insert(d.label);
  EXPECT_EQ(deviating, pinned) << "a value outside the pins deviates, or a pin is stale";
  // 11 + 11 + 10 + 4·12 − 4 (block 2's last row has 8) + 32 array values, less the pins.
  EXPECT_EQ(compared, 108 - static_cast<int>(pinned.size()));
}

TEST(InputEchoTest, FortranFixedPrintsAsFEditing) {
  EXPECT_EQ(FortranFixed(0.01, 10, 4), "     .0100");
  EXPECT_EQ(FortranFixed(-2.0, 10, 3), "    -2.000");
  EXPECT_EQ(FortranFixed(-0.5, 5, 1), "  -.5");
  EXPECT_EQ(FortranFixed(1.0, 4, 0), "  1.");
  EXPECT_EQ(FortranFixed(0.0, 6, 2), "   .00");
  EXPECT_EQ(FortranFixed(171149.0, 10, 1), "  171149.0");
}

// The tables (OPPRIN = 1) list each coefficient row of the case, one line per roll angle and
// Mach number; with OPPRIN = 0 none are printed.
TEST(InputEchoTest, TablesFollowOpprin) {
  Case c = ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck");
  ASSERT_TRUE(c.print_tables);
  std::ostringstream with;
  WriteInputEcho(with, c);
  const std::string text = with.str();
  const auto count = [&](const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
  };
  const std::size_t mach = c.forebody_aero->ca.mach.size();
  EXPECT_EQ(count(text, "CA (AXIAL COEF."), mach);
  EXPECT_EQ(count(text, "CLM (PITCH MOM."), mach);
  // CA, CN, CLM, and CY, CLL, CLN unless OPSYM = 1 (the sample has OPSYM = 0).
  ASSERT_FALSE(c.forebody_aero->symmetric);
  EXPECT_EQ(count(text, "MACH NO.="), 6 * mach);
  EXPECT_EQ(count(text, "CLN (YAW MOM."), mach);
  EXPECT_EQ(count(text, "AXIAL COEFF. ARRAY (CCAP(8,8))"), 1u);
  // The first CA row (Mach 0, roll 0) is the table's, to its 3 printed decimals.
  const auto at = text.find("MACH NO.=");
  std::istringstream rows(text.substr(text.find('\n', text.find('\n', at) + 1)));
  std::string line;
  while (std::getline(rows, line) && Split(line).empty()) {
  }
  const Words first = Split(line);
  const Table3& ca = c.forebody_aero->ca;
  ASSERT_GE(first.size(), ca.alpha.size());
  for (std::size_t j = 0; j < ca.alpha.size(); ++j) {
    EXPECT_NEAR(std::stod(first[j]), ca.at(0, j, 0), 5e-4) << "alpha " << j;
  }
  c.print_tables = false;
  std::ostringstream without;
  WriteInputEcho(without, c);
  EXPECT_EQ(without.str().find("MACH NO.="), std::string::npos);
  EXPECT_NE(without.str().find("EPT(8)"), std::string::npos);
}

}  // namespace
}  // namespace drogue::core::io
