// Run-level coverage of the 1974 options the sample does not exercise (NASA-CR-120261
// nomenclature, seed lines 225–237, 1113–1115): OPAM = 0, OPSP = 0, OPDT = 0 and OMETRC = 1.
// Each switches the sample (data/sample/sample_54ft_drogue.toml: OPAM = OPSP = OPDT = 1,
// English) to the other path and checks the run against an expectation found without it,
// in both formulations (legacy_euler/ and core/quaternion/ read the options through the
// shared core/models/case_models):
//
// 1. OPAM = 0 ("added mass of decelerator = 0"): the simplified equations (123)–(127) must be
//    the limit of the added-mass equations (109)–(116) as the added mass vanishes. The OPAM = 1
//    run with the four fit ordinates AMAX1, AMAX2, AMAY1, AMAY2 scaled by ε keeps the fits'
//    exponents and scales MPAL, MPAS, DMD and QMAXPB by ε; it must equal the OPAM = 0 run to
//    O(ε).
// 2. OPSP = 0 (drag area from the TTIP/SSP table): the automatic law of the sample's single
//    reefed stage is quadratic in t during growth, linear on the overinflation ramps and
//    constant after. Tabulated with n equal intervals over the growth and a node at each
//    ramp end, the table is exact except on the growth, where linear interpolation of
//    ΔS·(t/TFI)² is high by at most ΔS/(4n²). The table run must differ from the automatic one
//    by that resolution: second order, so halving the intervals divides the difference by ≈ 4.
// 3. OPDT = 0 (fixed DT1): the run with OPDT = 0 and DT1 equal to the step OPDT = 1 chose gives
//    the same rows, bit for bit; and DT1 is really read: half that step with DTP1 = 2 gives
//    rows at the same times that differ by the integration error only.
// 4. OMETRC = 1 (metric input and output): the sample written as a metric case and read back
//    gives, column by column, the English run's output times the report's conversion factor
//    of the column's dimension (report Ch. III §6, seed lines 1312–1337).

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/io/toml_case.h"
#include "core/io/trajectory_csv.h"
#include "core/models/case_models.h"
#include "core/models/parachute_inflation.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue {
namespace {

namespace c = core::output::col;
using core::models::Case;
using core::output::OutputRow;
using core::models::units::Dimension;
using core::models::units::UnitSystem;

enum class Formulation { kLegacy, kQuaternion };

std::string Name(Formulation f) { return f == Formulation::kLegacy ? "legacy" : "quaternion"; }

Case Sample() {
  return core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
}

/// sngl: the legacy formulation's single-precision trigonometry (the listing's SNGL). It
/// rounds angles to float, so two runs whose states differ by 1e-9 see sines that jump by a
/// float ulp (6e-8) where one crosses a rounding boundary and the other does not: a limit in
/// ε is checked with it off.
std::vector<OutputRow> RunRows(const Case& k, Formulation f, bool sngl = true) {
  std::vector<OutputRow> rows;
  const auto sink = [&](const OutputRow& r) { rows.push_back(r); };
  if (f == Formulation::kLegacy) {
    legacy_euler::LegacyOptions o;
    o.single_precision_trig = sngl;
    const legacy_euler::RunSummary s = legacy_euler::RunLegacy(k, o, sink);
    EXPECT_EQ(s.reason, legacy_euler::EndReason::kTime) << s.error;
  } else {
    const core::quaternion::RunSummary s =
        core::quaternion::RunQuaternion(k, core::quaternion::QuaternionOptions{}, sink);
    EXPECT_EQ(s.reason, core::quaternion::EndReason::kTime) << s.error;
  }
  return rows;
}

/// [s] Two rows are at the same output time when their T agree to this: the legacy grid is
/// DT1·DTP1 except in its ETA1 windows (steps of DT1/5), so rows are matched by time.
constexpr double kSameTime = 1e-9;

/// The pairs (row of a, row of b) at the same output time.
std::vector<std::pair<const OutputRow*, const OutputRow*>> MatchRows(const std::vector<OutputRow>& a,
                                                                     const std::vector<OutputRow>& b) {
  std::vector<std::pair<const OutputRow*, const OutputRow*>> pairs;
  std::size_t j = 0;
  for (const OutputRow& r : a) {
    while (j < b.size() && b[j][c::T] < r[c::T] - kSameTime) ++j;
    if (j < b.size() && std::abs(b[j][c::T] - r[c::T]) <= kSameTime) pairs.emplace_back(&r, &b[j]);
  }
  return pairs;
}

/// At least this share of a's rows must find a partner in b: the legacy grid after an ETA1
/// window (steps of DT1/5) can be offset from a run whose window started a step apart.
constexpr double kMinMatchedShare = 0.4;

/// Largest |a − b| over the rows at the same times, relative to the column's largest |a| (the
/// absolute difference when the column is 0 throughout).
double RelativeColumnDifference(const std::vector<OutputRow>& a, const std::vector<OutputRow>& b,
                                std::size_t column) {
  const auto pairs = MatchRows(a, b);
  EXPECT_GE(static_cast<double>(pairs.size()), kMinMatchedShare * static_cast<double>(a.size()));
  double scale = 0, diff = 0;
  for (const auto& [ra, rb] : pairs) {
    scale = std::max(scale, std::abs((*ra)[column]));
    diff = std::max(diff, std::abs((*ra)[column] - (*rb)[column]));
  }
  return scale > 0 ? diff / scale : diff;
}

/// The state and load columns every check compares: both bodies' positions, velocities,
/// accelerations and attitudes, the tether tension and the drag area.
const std::vector<std::size_t>& StateColumns() {
  static const std::vector<std::size_t> cols = {
      c::X,    c::XD,    c::XDD,  c::Z,     c::ZD,    c::ZDD,    c::V,     c::TENS,
      c::XP,   c::XPD,   c::XPDD, c::ZP,    c::ZPD,   c::ZPDD,   c::THEE,  c::THEDE,
      c::THEDDE, c::THEPE, c::THEPDE, c::THPDDE, c::SP, c::LT, c::FXP, c::FZP};
  return cols;
}

class Options1974Runs : public ::testing::TestWithParam<Formulation> {};

// ------------------------------------------------------------------------------------------
// 1. OPAM = 0.

/// Scale of the added-mass fit ordinates in the OPAM = 1 comparison run.
constexpr double kVanishingAddedMass = 1e-9;
/// The runs differ by O(ε): the sample's added mass (MPAL up to ~60 % of the decelerator's
/// apparent mass) changes the state columns by O(1) relative, so ε = 1e-9 changes them by
/// ~1e-9 (measured 2.8e-9 in both formulations, legacy SNGL off); 1e-7 leaves a factor 35.
constexpr double kOpamLimitTolerance = 1e-7;
/// With ε = 1 the added mass must change the run by more than this (it changes it by O(0.1)).
constexpr double kOpamVisible = 1e-2;

TEST_P(Options1974Runs, OpamZeroIsTheVanishingAddedMassLimit) {
  const Case sample = Sample();
  ASSERT_TRUE(sample.decelerator->body.added_mass);
  Case without = sample;
  without.decelerator->body.added_mass = false;  // OPAM = 0
  Case vanishing = sample;                       // OPAM = 1, ε·(AMAX1, AMAX2, AMAY1, AMAY2)
  core::models::DeceleratorData& d = vanishing.decelerator->body;
  d.amax1 *= kVanishingAddedMass;
  d.amax2 *= kVanishingAddedMass;
  d.amay1 *= kVanishingAddedMass;
  d.amay2 *= kVanishingAddedMass;

  const std::vector<OutputRow> r0 = RunRows(without, GetParam(), false);
  const std::vector<OutputRow> re = RunRows(vanishing, GetParam(), false);
  const std::vector<OutputRow> r1 = RunRows(sample, GetParam(), false);
  ASSERT_GT(r0.size(), 100u);

  // OPAM = 0 carries no added mass, no mass-flux load (docs/legacy-reconstruction.md: the
  // listing's DMD line before the OPAM test is not kept).
  for (const OutputRow& r : r0) {
    EXPECT_EQ(r[c::MPAL], 0.0);
    EXPECT_EQ(r[c::MPAS], 0.0);
    EXPECT_EQ(r[c::DMD], 0.0);
    EXPECT_EQ(r[c::QMAXPB], 0.0);
  }
  double worst = 0, effect = 0;
  for (std::size_t col : StateColumns()) {
    const double rel = RelativeColumnDifference(r0, re, col);
    EXPECT_LE(rel, kOpamLimitTolerance) << core::output::OutputColumns()[col].name;
    worst = std::max(worst, rel);
    effect = std::max(effect, RelativeColumnDifference(r0, r1, col));
  }
  EXPECT_GT(effect, kOpamVisible);  // the comparison could see a wrong OPAM = 0 path
  std::printf("[ opam ] %s: OPAM 0 vs ε-added mass %.2e, vs the sample's added mass %.3f\n",
              Name(GetParam()).c_str(), worst, effect);
}

// ------------------------------------------------------------------------------------------
// 2. OPSP = 0.

/// The automatic law of the sample's first stage tabulated with `growth_intervals` equal
/// intervals over the growth, then the ramp ends TOI, TOIR and the run's end (≤ 16 nodes).
Case TabulatedSample(const Case& sample, double xpbdi, int growth_intervals) {
  const core::models::InflationParams automatic = core::models::MakeInflationParams(sample);
  core::models::InflationState state;
  state.stage_start_velocity[0] = xpbdi;
  state.latched[0] = true;
  const core::models::inflation_internal::StageTiming st =
      core::models::inflation_internal::CalcStageTiming(automatic, state, 1);
  std::vector<double> nodes;
  for (int k = 0; k <= growth_intervals; ++k) nodes.push_back(st.tint + st.tfi * k / growth_intervals);
  nodes.push_back(st.toi);
  nodes.push_back(st.toir);
  nodes.push_back(std::max(sample.control.ttt, st.toir) + 1.0);
  EXPECT_LE(nodes.size(), 16u);
  EXPECT_LT(st.toir, sample.control.ttt);  // the whole law lies inside the run
  EXPECT_LT(sample.control.ttt, st.tru);   // one stage only

  Case table = sample;
  core::models::InflationData& inf = table.decelerator->inflation;
  inf.automatic = false;  // OPSP = 0
  inf.ttip.fill(0.0);
  inf.ssp.fill(0.0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    inf.ttip[i] = nodes[i];
    inf.ssp[i] = core::models::EvaluateInflation<double>(automatic, state, nodes[i], xpbdi).area;
  }
  return table;
}

/// The table's own linear interpolation, written out independently of the model.
double Interpolate(const core::models::InflationData& inf, double t) {
  std::size_t n = 1;
  while (n < inf.ttip.size() && inf.ttip[n] > inf.ttip[n - 1]) ++n;
  if (t <= inf.ttip[0]) return inf.ssp[0];
  for (std::size_t i = 1; i < n; ++i) {
    if (t <= inf.ttip[i]) {
      const double w = (t - inf.ttip[i - 1]) / (inf.ttip[i] - inf.ttip[i - 1]);
      return inf.ssp[i - 1] + w * (inf.ssp[i] - inf.ssp[i - 1]);
    }
  }
  return inf.ssp[n - 1];
}

/// Growth intervals of the finer table (13 growth nodes + TOI, TOIR, end = 16, the most a
/// deck holds) and of the coarser one.
constexpr int kFineIntervals = 12;
constexpr int kCoarseIntervals = 6;
/// The row's SP against the table's interpolation: both evaluate the same two-node formula,
/// in a different order of operations: a few ulps of SP.
constexpr double kTableReadTolerance = 1e-12;
/// The table's resolution as a relative drag area: ΔS/(4n²)/SPRU = 1.7e-3 for n = 12 (the
/// rows' SP differ by 1.6e-3 at most). The integrated columns (positions, velocities,
/// attitudes, rates, tether length) respond to it with a gain of order 1: the drag is the
/// decelerator's main load and the error has one sign over the 0.54 s of growth. Measured
/// ≤ 3.2 (legacy THEPDE); 4 is the bound. Accelerations and TENS are left out: the table's
/// SPD is piecewise constant, so the mass-flux load DMD·XPBDR jumps at each node (ZPDD
/// differs by 5e-2).
constexpr double kTableGain = 4.0;
/// A second-order difference divides by (12/6)² = 4 when the intervals halve: SP does
/// (3.98); the integrated columns' summed differences by 2.9–3.4 (the response is not yet
/// asymptotic at n = 6). First order would give 2, an ignored table 0/0.
constexpr double kMinSecondOrderRatio = 2.5;
constexpr double kMaxSecondOrderRatio = 6.0;

/// The columns a drag-area error reaches by integration (see kTableGain).
const std::vector<std::size_t>& IntegratedColumns() {
  static const std::vector<std::size_t> cols = {c::X,    c::XD,    c::Z,     c::ZD,     c::V,
                                                c::XP,   c::XPD,   c::ZP,    c::ZPD,    c::THEE,
                                                c::THEDE, c::THEPE, c::THEPDE, c::SP,  c::LT};
  return cols;
}

TEST_P(Options1974Runs, OpspZeroTableOfTheAutomaticLawGivesTheAutomaticRun) {
  const Case sample = Sample();
  ASSERT_TRUE(sample.decelerator->inflation.automatic);
  const std::vector<OutputRow> ra = RunRows(sample, GetParam());
  ASSERT_GT(ra.size(), 100u);
  const double xpbdi = ra.back()[c::XPBDI];
  ASSERT_GT(xpbdi, 0.0);

  const Case fine = TabulatedSample(sample, xpbdi, kFineIntervals);
  const Case coarse = TabulatedSample(sample, xpbdi, kCoarseIntervals);
  const std::vector<OutputRow> rf = RunRows(fine, GetParam());
  const std::vector<OutputRow> rc = RunRows(coarse, GetParam());

  // The table run reads the table: its SP is the table's interpolation at the row's time.
  for (const OutputRow& r : rf) {
    const double expected = Interpolate(fine.decelerator->inflation, r[c::T]);
    EXPECT_NEAR(r[c::SP], expected, kTableReadTolerance * expected) << "T = " << r[c::T];
  }

  const core::models::inflation_internal::StageTiming st = [&] {
    core::models::InflationState s;
    s.stage_start_velocity[0] = xpbdi;
    s.latched[0] = true;
    return core::models::inflation_internal::CalcStageTiming(core::models::MakeInflationParams(sample), s, 1);
  }();
  const double resolution = st.spdel / (4.0 * kFineIntervals * kFineIntervals) / st.spru;
  double sum_fine = 0, sum_coarse = 0, worst_fine = 0;
  for (std::size_t col : IntegratedColumns()) {
    const double df = RelativeColumnDifference(ra, rf, col);
    EXPECT_LE(df, kTableGain * resolution) << core::output::OutputColumns()[col].name;
    worst_fine = std::max(worst_fine, df);
    sum_fine += df;
    sum_coarse += RelativeColumnDifference(ra, rc, col);
  }
  // Second order in the table's interval: the difference is the table's resolution, not a
  // different law (an ignored table gives 0 / 0, a table read wrongly a ratio near 1).
  ASSERT_GT(sum_fine, 0.0);
  const double ratio = sum_coarse / sum_fine;
  EXPECT_GE(ratio, kMinSecondOrderRatio);
  EXPECT_LE(ratio, kMaxSecondOrderRatio);
  std::printf("[ opsp ] %s: resolution %.2e, n=%d worst %.2e (gain %.2f), n=%d/n=%d ratio %.2f\n",
              Name(GetParam()).c_str(), resolution, kFineIntervals, worst_fine,
              worst_fine / resolution, kCoarseIntervals, kFineIntervals, ratio);
}

// ------------------------------------------------------------------------------------------
// 3. OPDT = 0.

/// Rows of the half-step run checked to lie on the DT1/2 grid (the first 1 s; the sample's
/// first ETA1 window starts at 1.73 s).
constexpr std::size_t kGridRows = 200;

bool BitIdentical(const OutputRow& a, const OutputRow& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST_P(Options1974Runs, OpdtZeroWithTheAutomaticStepGivesTheSameRows) {
  const Case sample = Sample();
  ASSERT_TRUE(sample.control.automatic_step);
  const double dt_auto = core::models::CaseStep(sample);
  Case fixed = sample;
  fixed.control.automatic_step = false;  // OPDT = 0
  fixed.control.dt1 = dt_auto;
  Case half = fixed;
  half.control.dt1 = dt_auto / 2;

  const std::vector<OutputRow> ra = RunRows(sample, GetParam());
  const std::vector<OutputRow> rf = RunRows(fixed, GetParam());
  const std::vector<OutputRow> rh = RunRows(half, GetParam());
  ASSERT_EQ(rf.size(), ra.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_TRUE(BitIdentical(ra[i], rf[i])) << "row " << i << ", T = " << ra[i][c::T];
  }
  // DT1 is read: rows come every DT1·DTP1 = DT1/2 (before the first ETA1 window, where the
  // legacy grid refines).
  ASSERT_GT(rh.size(), kGridRows);
  for (std::size_t k = 0; k < kGridRows; ++k) {
    EXPECT_NEAR(rh[k][c::T], sample.control.t0 + static_cast<double>(k) * dt_auto / 2, kSameTime);
  }
  EXPECT_GT(RelativeColumnDifference(ra, rh, c::TENS), 0.0);
  std::printf("[ opdt ] %s: DT1 %.6g s, OPDT 0 bit-identical to OPDT 1\n", Name(GetParam()).c_str(),
              dt_auto);
}

// ------------------------------------------------------------------------------------------
// 4. OMETRC = 1.

/// The report's English → metric factors (Ch. III §6, seed 1320–1334), as printed; those the
/// table lacks follow from it (velocity and acceleration: .3048 printed; mass rate as mass;
/// area rate as area; damping lbf·s/ft = slug/s as the spring constant's digits).
/// LENGTH is printed ".30480060 *" (exact): that is the U.S. survey foot 1200/3937 to 8
/// digits, while SPEED and ACCELERATION print the international .3048; the port uses 0.3048
/// throughout, and so does this table.
double ReportFactor(Dimension d) {
  switch (d) {
    case Dimension::kLength: return 0.3048;
    case Dimension::kArea: return 0.09290304;
    case Dimension::kVelocity: return 0.3048;
    case Dimension::kAcceleration: return 0.3048;
    case Dimension::kMass: return 14.5939029;
    case Dimension::kMassRate: return 14.5939029;
    case Dimension::kForce: return 4.4482216152605;
    case Dimension::kTorque: return 1.355817948;
    case Dimension::kInertia: return 1.355817945;
    case Dimension::kPressure: return 47.880258;
    case Dimension::kDensity: return 515.379;
    case Dimension::kStiffness: return 14.59390293;
    case Dimension::kDamping: return 14.59390293;
    case Dimension::kAreaRate: return 0.09290304;
    default: return 1.0;  // dimensionless, angles (deg in both), time, frequency
  }
}
/// The report's factors are rounded: DENSITY's 515.379 is the coarsest, 3.5e-7 from
/// 14.5939029/0.3048³ = 515.37882; INERTIA's 1.355817945 is 2.4e-9 off in its last digit.
constexpr double kReportFactorRounding = 4e-7;
/// The metric case is the SI case written with shortest round-trip decimals and read back:
/// inputs within an ulp or two of the English case's SI values, a run equal to ~1e-14 (1e-10
/// leaves room for the snatch's amplification).
constexpr double kMetricRunTolerance = 1e-10;
/// Columns that are zero in the planar sample but for roundoff (OMXBE ~1e-34) are skipped.
constexpr double kRoundoffColumn = 1e-20;

TEST_P(Options1974Runs, OmetrcOneGivesTheEnglishResultsTimesTheReportFactors) {
  const Case english = Sample();
  ASSERT_EQ(english.units, UnitSystem::kEnglish);
  Case to_write = english;
  to_write.units = UnitSystem::kMetric;
  const core::io::TomlOutput out = core::io::WriteTomlCase(to_write);
  ASSERT_NE(out.toml.find("units = \"metric\""), std::string::npos);
  const Case metric = core::io::ParseTomlCase(out.toml, std::string(DROGUE_DATA_DIR) + "/sample");
  ASSERT_EQ(metric.units, UnitSystem::kMetric);
  // The metric file holds metric numbers (the sample's 19,000 ft start is 5,791.2 m).
  ASSERT_NE(out.toml.find("Z = 5791.2"), std::string::npos) << out.toml;

  // SNGL off (see RunRows): inputs an ulp apart would otherwise differ by float-rounding jumps.
  const std::vector<OutputRow> re = RunRows(english, GetParam(), false);
  const std::vector<OutputRow> rm = RunRows(metric, GetParam(), false);
  ASSERT_EQ(re.size(), rm.size());
  std::vector<OutputRow> e_out, m_out;
  for (const OutputRow& r : re) e_out.push_back(core::io::ToCaseUnits(r, UnitSystem::kEnglish));
  for (const OutputRow& r : rm) m_out.push_back(core::io::ToCaseUnits(r, UnitSystem::kMetric));

  int compared = 0;
  for (std::size_t col = 0; col < core::output::kNumLegacyColumns; ++col) {
    const double f = ReportFactor(core::output::OutputColumns()[col].dimension);
    double scale = 0;
    for (const OutputRow& r : e_out) scale = std::max(scale, std::abs(r[col]));
    if (!(scale > kRoundoffColumn)) continue;
    ++compared;
    for (std::size_t i = 0; i < e_out.size(); ++i) {
      const double expected = e_out[i][col] * f;
      EXPECT_NEAR(m_out[i][col], expected,
                  kReportFactorRounding * std::abs(expected) + kMetricRunTolerance * scale * f)
          << core::output::OutputColumns()[col].name << " at T = " << e_out[i][c::T];
    }
  }
  EXPECT_GT(compared, 60);
  std::printf("[ ometrc ] %s: %d non-zero columns, metric = English x report factor\n",
              Name(GetParam()).c_str(), compared);
}

INSTANTIATE_TEST_SUITE_P(BothFormulations, Options1974Runs,
                         ::testing::Values(Formulation::kLegacy, Formulation::kQuaternion),
                         [](const ::testing::TestParamInfo<Formulation>& param_info) {
                           return Name(param_info.param);
                         });

}  // namespace
}  // namespace drogue
