// The report's sample run ("54-FT. DROGUE DEPLOYMENT", NASA-CR-120261 pp. 107 ff.): every
// value printed at T = 0.42 … 0.47 s against the legacy port, with the tolerances.
//
// Reference: data/sample/printed_output_t0.42-0.47.csv, the printed block transcribed from
// the seed's OCR (lines 4212–4265) verbatim, OCR errors included; the corrections applied
// here are each named in kOcrCorrections with their evidence (docs/legacy-reconstruction.md).

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/io/text_report.h"
#include "core/io/trajectory_csv.h"
#include "core/output/output_schema.h"
#include "legacy_euler/simulation.h"

namespace drogue::legacy_euler {
namespace {

using Table = std::vector<std::map<std::string, std::string>>;

Table ReadPrinted() {
  std::ifstream in(std::string(DROGUE_DATA_DIR) + "/sample/printed_output_t0.42-0.47.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  Table rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, std::string> row;
    std::size_t i = 0;
    for (std::string v; std::getline(ls, v, ',');) row[names.at(i++)] = v;
    rows.push_back(row);
  }
  return rows;
}

// Half a unit of the last printed digit: the printed value's own precision.
double PrintedHalfUnit(const std::string& text) {
  const auto dot = text.find('.');
  const std::size_t decimals = dot == std::string::npos ? 0 : text.size() - dot - 1;
  return 0.5 * std::pow(10.0, -static_cast<double>(decimals));
}

// The tolerance classes.
struct Tolerance {
  double rel;       ///< relative to the printed value
  double abs_floor; ///< absolute floor for small values (case units)
};
// Trajectory and attitude: 0.5 %, or 0.05 deg / 0.5 ft / 0.5 ft/s where the value is small.
constexpr Tolerance kTrajectory{0.005, 0.5};
constexpr Tolerance kAngle{0.005, 0.05};
// Inflation and parachute properties: 1 %.
constexpr Tolerance kParachute{0.01, 0.0};
// Loads, forces, accelerations, coefficients: 3 %.
constexpr Tolerance kLoads{0.03, 0.0};

Tolerance ClassOf(const std::string& name) {
  static const std::vector<std::string> parachute = {"SP", "SPD", "TFI", "MPAL", "MPAS", "IXPB",
                                                     "IYPB", "DMD", "SPRU", "SPRL", "TINT",
                                                     "XPBDI", "TNINY", "CDAP"};
  static const std::vector<std::string> angles = {
      "PSIE", "PSIDE", "THEE", "THEDE", "PHIE", "PHIDE", "PSIPE", "PSIPDE", "THEPE", "THEPDE",
      "GAME", "CHIE", "GAMPE", "ALPE", "ALPPE", "PHIIE", "PHIAE", "OMXBE", "OMYBE", "OMZBE",
      "PULAN"};
  static const std::vector<std::string> trajectory = {"T",  "X",  "Y",  "Z",   "XD",  "YD",
                                                      "ZD", "XP", "YP", "ZP",  "XPD", "YPD",
                                                      "ZPD", "V", "AM", "AMP", "LT",  "DYPR",
                                                      "DYPRP"};
  for (const auto& n : parachute) if (n == name) return kParachute;
  for (const auto& n : angles) if (n == name) return kAngle;
  for (const auto& n : trajectory) if (n == name) return kTrajectory;
  return kLoads;
}

// Printed values that are OCR misreads, with the value the evidence supports.
struct OcrCorrection {
  double t;
  const char* name;
  double value;
  const char* evidence;
};
const std::vector<OcrCorrection> kOcrCorrections = {
    {0.42, "TYB", -1145181.0, "QTHE = −TYB·cφ prints 1145181; q·S·D·CLM = 1.1452e6"},
    {0.42, "SP", 1147.86, "SP − SPRL = SPD·t/2 of the quadratic growth; IXPB/SP"},
    {0.44, "THEPDE", -1.234, "neighbours −1.173, −1.294; THEPE changes by −0.0125 deg/0.01 s"},
    {0.46, "TPDRB", 153331.0, "TPDRB ≤ TPD = 153608; PULAN = 87 deg gives 1.534e5"},
    {0.47, "TPDRB", 157755.0, "TPD = 160081 with PULAN = 86 deg: TPDRB ≈ 1.577e5"},
    {0.47, "IXPB", 2211.5, "IXPB/SP = 1.54067 in every other row"},
    {0.47, "THPDDE", -18.043, "probable 8→6 misread: TYPB grows 21 % from 0.46 s (3137 → 3796)"},
};

// Printed values the port does not reproduce within the targets today, with the
// bound measured now (a regression guard) and the evidence; docs/legacy-reconstruction.md.
struct KnownDeviation {
  const char* name;
  double bound_rel;  ///< measured worst relative difference over the six rows, rounded up
  const char* why;
};
const std::vector<KnownDeviation> kKnownDeviations = {
    {"CA", 0.08, "a small difference (.014 printed with 3 decimals) of a steep Mach slope"},
    {"XP", 0.012, "printed as an integer; 0.95 ft at 0.46 s, as X is 0.2 ft low at 0.42 s"},
    {"XPDD", 0.25, "residual of tether (1.2e5 lbf) and drag on 27 slug: 0.3 % of either"},
    {"ZPDD", 0.1, "residual of tether (1.2e5 lbf) and drag on 27 slug: 0.3 % of either"},
    {"THPDDE", 0.045, "decelerator pitch acceleration, 4 % at 0.43–0.45 s: open"},
};

TEST(SampleRunTest, ReproducesThePrintedBlocksAtT042To047) {
  const std::vector<core::Case> cases =
      core::io::ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck");
  ASSERT_EQ(cases.size(), 1u);
  std::vector<core::OutputRow> rows;
  const RunSummary summary = RunLegacy(cases[0], LegacyOptions{}, [&](const core::OutputRow& r) {
    rows.push_back(core::io::ToCaseUnits(r, cases[0].units));
  });
  ASSERT_EQ(summary.reason, EndReason::kTime) << summary.error;

  const Table printed = ReadPrinted();
  ASSERT_EQ(printed.size(), 6u);
  int compared = 0, within = 0;
  std::map<std::string, double> worst_rel;
  for (const auto& p : printed) {
    const double t = std::stod(p.at("T"));
    const core::OutputRow* ours = nullptr;
    for (const auto& r : rows) {
      if (std::abs(r[core::col::T] - t) < 1e-6) ours = &r;
    }
    ASSERT_NE(ours, nullptr) << "no output row at T = " << t;
    for (const auto& [name, text] : p) {
      double expected = std::stod(text);
      for (const auto& c : kOcrCorrections) {
        if (std::abs(c.t - t) < 1e-9 && name == c.name) expected = c.value;
      }
      const double actual = (*ours)[core::ColumnIndex(name)];
      const Tolerance tol = ClassOf(name);
      const double allowed =
          std::max({tol.rel * std::abs(expected), tol.abs_floor, PrintedHalfUnit(text)});
      const double diff = std::abs(actual - expected);
      ++compared;
      if (diff <= allowed) {
        ++within;
        continue;
      }
      const double rel = diff / std::max(std::abs(expected), PrintedHalfUnit(text));
      worst_rel[name] = std::max(worst_rel[name], rel);
      const KnownDeviation* known = nullptr;
      for (const auto& k : kKnownDeviations) {
        if (name == k.name) known = &k;
      }
      if (known == nullptr) {
        ADD_FAILURE() << name << " at T = " << t << ": ours " << actual << ", printed " << text
                      << " (allowed ±" << allowed << ")";
      } else {
        EXPECT_LE(rel, known->bound_rel)
            << name << " at T = " << t << " moved beyond its recorded deviation: ours "
            << actual << ", printed " << text << " (" << known->why << ")";
      }
    }
  }
  EXPECT_EQ(compared, 6 * 98);
  std::cout << "[ sample ] " << within << " of " << compared
            << " printed values within the issue's tolerances; outside:";
  for (const auto& [name, rel] : worst_rel) std::cout << ' ' << name << '(' << rel << ')';
  std::cout << '\n';
}

}  // namespace
}  // namespace drogue::legacy_euler
