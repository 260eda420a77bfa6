// The report's sample run ("54-FT. DROGUE DEPLOYMENT", NASA-CR-120261 pp. 107 ff.): every
// value printed at T = 0.42 … 0.47 s against the legacy port, with the tolerances.
//
// What this test is: a consistency check, not an independent validation. The inputs were
// partly reconstructed from the very output it compares against, where the OCR of the input
// is damaged: WT = 163,300 lb from the printed FZ and FREQP, the missing CCA entry at Mach 0.6
// from the printed CA and CLM, CCRIT from the printed TPD − TENS (docs/legacy-reconstruction.md
// §2, §5, §6). Agreement on those variables is partly by construction; the rest (trajectory,
// attitude, tether, decelerator, inflation) is a check of the port.
//
// Reference: data/sample/printed_output_t0.42-0.47.csv, the printed block transcribed from
// the seed's OCR (lines 4212–4265) verbatim, OCR errors included. A printed value is corrected
// here only on evidence from other printed values (kOcrCorrections, each with its evidence;
// the pitch-rate ones are checked below by the trapezoid rule on the printed rows). Values the
// port does not reproduce within tolerance are pinned by (T, variable) with their measured
// bound (kKnownDeviations); a pin whose value comes back within tolerance fails as stale.

#include <cmath>
#include <fstream>
#include <map>
#include <set>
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
    {0.44, "THEPDE", -1.234,
     "neighbours −1.173, −1.294; the printed THPDDE integrated from either gives −1.2337"},
    {0.46, "TPDRB", 153331.0, "TPDRB ≤ TPD = 153608; PULAN = 87 deg gives 1.534e5"},
    {0.47, "TPDRB", 157755.0, "TPD = 160081 with PULAN = 86 deg: TPDRB ≈ 1.577e5"},
    {0.47, "IXPB", 2211.5, "IXPB/SP = 1.54067 in every other row"},
    {0.47, "THPDDE", -18.043,
     "8→6 misread: THEPDE(0.47) − THEPDE(0.46) = −0.171 deg/s needs a mean θ̈p of −17.1 deg/s² "
     "over the step (trapezoid: −18.1 ± 0.15 at 0.47 s); printed −16.043 misses by 0.010 deg/s"},
};

// Printed values the port does not reproduce within the targets today, each at its
// (T, variable) with the relative difference measured now, rounded up (a regression guard),
// and the evidence; docs/legacy-reconstruction.md §2.
struct KnownDeviation {
  double t;
  const char* name;
  double bound_rel;  ///< measured relative difference at this row, rounded up
  const char* why;
};
const std::vector<KnownDeviation> kKnownDeviations = {
    // Decelerator accelerations: small residuals of the tether force (1.2e5 lbf) and the drag
    // on 27 slug, 0.3 % of either; XPDD at 0.43 s is near its zero crossing.
    {0.43, "XPDD", 0.20, "residual of tether and drag; near XPDD's zero crossing"},
    {0.44, "XPDD", 0.051, "residual of tether (1.2e5 lbf) and drag on 27 slug"},
    {0.45, "XPDD", 0.035, "residual of tether (1.2e5 lbf) and drag on 27 slug"},
    {0.47, "XPDD", 0.037, "residual of tether (1.2e5 lbf) and drag on 27 slug"},
    {0.43, "ZPDD", 0.09, "residual of tether (1.2e5 lbf) and drag on 27 slug"},
    // Decelerator pitch acceleration from a small torque balance (QTHEP ≈ 2.5e3 ft·lbf): open.
    {0.43, "THPDDE", 0.038, "small torque balance (QTHEP 2538 ft·lbf); open"},
    {0.44, "THPDDE", 0.041, "small torque balance (QTHEP 2710 ft·lbf); open"},
    {0.45, "THPDDE", 0.038, "small torque balance (QTHEP 2890 ft·lbf); open"},
    {0.46, "XP", 0.0096, "printed as an integer (99.); X is 0.2 ft low already at 0.42 s"},
    {0.47, "CA", 0.068, ".014 printed with 3 decimals on a steep Mach slope (the V offset)"},
};

// The printed value at row `p` (time t), with the OCR correction if there is one.
double PrintedValue(const std::map<std::string, std::string>& p, double t,
                    const std::string& name) {
  for (const auto& c : kOcrCorrections) {
    if (std::abs(c.t - t) < 1e-9 && name == c.name) return c.value;
  }
  return std::stod(p.at(name));
}

// The printed decelerator pitch rate and acceleration obey the trapezoid rule between
// consecutive rows, ΔTHEPDE = DT·(THPDDE₀ + THPDDE₁)/2, to the rounding of THEPDE (two values
// of ±0.0005 deg/s) plus the rule's own error (≤ 4e-4 deg/s over 0.46–0.47 s on the port's
// trajectory, whose θ̈p curves most there): 1.5e-3 deg/s.
constexpr double kTrapezoidTol = 1.5e-3;  // [deg/s]

TEST(SampleRunTest, CorrectedPitchRatesSatisfyTheTrapezoidRuleOnThePrintedRows) {
  const Table printed = ReadPrinted();
  ASSERT_EQ(printed.size(), 6u);
  for (std::size_t i = 0; i + 1 < printed.size(); ++i) {
    const double t0 = std::stod(printed[i].at("T")), t1 = std::stod(printed[i + 1].at("T"));
    // 0.45 → 0.46 s: the decelerator torque changes sign (TYPB −2890 → 3137), θ̈p jumps.
    if (PrintedValue(printed[i], t0, "QTHEP") * PrintedValue(printed[i + 1], t1, "QTHEP") < 0) {
      continue;
    }
    const double rate0 = PrintedValue(printed[i], t0, "THEPDE");
    const double rate1 = PrintedValue(printed[i + 1], t1, "THEPDE");
    const double acc0 = PrintedValue(printed[i], t0, "THPDDE");
    const double acc1 = PrintedValue(printed[i + 1], t1, "THPDDE");
    const double residual = rate1 - rate0 - 0.5 * (t1 - t0) * (acc0 + acc1);
    EXPECT_LE(std::abs(residual), kTrapezoidTol) << t0 << " → " << t1 << " s";
  }
  // Without the corrections the rule fails where they apply.
  const double acc_printed = std::stod(printed[5].at("THPDDE"));  // −16.043
  const double residual_printed =
      PrintedValue(printed[5], 0.47, "THEPDE") - PrintedValue(printed[4], 0.46, "THEPDE") -
      0.005 * (PrintedValue(printed[4], 0.46, "THPDDE") + acc_printed);
  EXPECT_GT(std::abs(residual_printed), 5 * kTrapezoidTol);
  const double rate_printed = std::stod(printed[2].at("THEPDE"));  // 31.234
  EXPECT_GT(std::abs(rate_printed - PrintedValue(printed[1], 0.43, "THEPDE")), 1.0);
}

TEST(SampleRunTest, ReproducesThePrintedBlocksAtT042To047) {
  const std::vector<core::models::Case> cases =
      core::io::ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck");
  ASSERT_EQ(cases.size(), 1u);
  std::vector<core::output::OutputRow> rows;
  const RunSummary summary = RunLegacy(cases[0], LegacyOptions{}, [&](const core::output::OutputRow& r) {
    rows.push_back(core::io::ToCaseUnits(r, cases[0].units));
  });
  ASSERT_EQ(summary.reason, EndReason::kTime) << summary.error;

  const Table printed = ReadPrinted();
  ASSERT_EQ(printed.size(), 6u);
  int compared = 0, within = 0;
  std::set<const KnownDeviation*> pins_seen;
  std::vector<std::string> outside;
  for (const auto& p : printed) {
    const double t = std::stod(p.at("T"));
    const core::output::OutputRow* ours = nullptr;
    for (const auto& r : rows) {
      if (std::abs(r[core::output::col::T] - t) < 1e-6) ours = &r;
    }
    ASSERT_NE(ours, nullptr) << "no output row at T = " << t;
    for (const auto& [name, text] : p) {
      const double expected = PrintedValue(p, t, name);
      const double actual = (*ours)[core::output::ColumnIndex(name)];
      const Tolerance tol = ClassOf(name);
      const double allowed =
          std::max({tol.rel * std::abs(expected), tol.abs_floor, PrintedHalfUnit(text)});
      const double diff = std::abs(actual - expected);
      const double rel = diff / std::max(std::abs(expected), PrintedHalfUnit(text));
      const KnownDeviation* known = nullptr;
      for (const auto& k : kKnownDeviations) {
        if (std::abs(k.t - t) < 1e-9 && name == k.name) known = &k;
      }
      if (known != nullptr) pins_seen.insert(known);
      ++compared;
      if (diff <= allowed) {
        ++within;
        EXPECT_EQ(known, nullptr) << "stale pin: " << name << " at T = " << t
                                  << " is now within tolerance (ours " << actual << ", printed "
                                  << text << "); remove it from kKnownDeviations";
        continue;
      }
      std::ostringstream o;
      o << name << '@' << t << '(' << rel << ')';
      outside.push_back(o.str());
      if (known == nullptr) {
        ADD_FAILURE() << name << " at T = " << t << ": ours " << actual << ", printed " << text
                      << " (allowed ±" << allowed << ", relative " << rel << ")";
      } else {
        EXPECT_LE(rel, known->bound_rel)
            << name << " at T = " << t << " moved beyond its recorded deviation: ours "
            << actual << ", printed " << text << " (" << known->why << ")";
      }
    }
  }
  EXPECT_EQ(pins_seen.size(), kKnownDeviations.size()) << "a pin names no printed value";
  EXPECT_EQ(compared, 6 * 98);
  std::cout << "[ sample ] " << within << " of " << compared
            << " printed values within the issue's tolerances; outside:";
  for (const auto& o : outside) std::cout << ' ' << o;
  std::cout << '\n';
}

}  // namespace
}  // namespace drogue::legacy_euler
