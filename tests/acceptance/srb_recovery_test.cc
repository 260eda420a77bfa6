// Issue 22 item 7 (data part): the SRB example, data/sequences/srb_recovery.toml, checked
// against the closed forms its steady phases obey. Each expected value is computed here from
// the run's own state (speeds, altitudes) and the case's data (drag areas, masses), with the
// case's atmosphere and gravity at that altitude; none is copied from a run.
//  - Steady loads: a canopy descending steadily carries its drag ½ρ|u|²·CdS (and that of
//    what it tows) less its weight (along the line, ~vertical) in its lines; the main riser carries the three canopies'
//    drag less the weight of everything between it and them. Quasi-steady only: the
//    canopies still decelerate as the air thickens (dv/dt ≈ ½v²/H with H ≈ 30,000 ft: under
//    0.2 % of g at 80 ft/s, ~2 % at 300 ft/s), hence 2 %.
//  - Splashdown speed: W = ½ρv²ΣCdS, v = √(2W/(ρΣCdS)), W the weight of everything still in
//    the run and ΣCdS the three mains' full drag area; the booster's own drag (its tables,
//    S = 116 ft² falling nose up) is left out: under 1 % of ΣCdS = 24,000 ft².
//  - Every deployment conserves the run's mass (the packs were part of the booster).
//  - The drogue's opening load (its snatch at the end of the reefed fill), the same canopy
//    through the same 1974 law as the sample problem's, against the sample's at the same
//    dynamic pressure: docs/multibody.md "The SRB example", and the test below.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/io/toml_case.h"
#include "core/io/toml_sequence.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/models/environment.h"
#include "core/models/gravity.h"
#include "core/models/units.h"
#include "core/multibody/multibody_system.h"
#include "core/sequence/phase_state.h"
#include "core/sequence/sequence_runner.h"

using drogue::core::models::CalcGravity;
using drogue::core::models::Case;
using drogue::core::output::ColumnIndex;
using drogue::core::models::Environment;
using drogue::core::models::GravityData;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::RunQuaternion;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

namespace mb = multibody;

constexpr double kSquareFoot = units::kMetrePerFoot * units::kMetrePerFoot;
constexpr double kDrogueCcap0 = 0.55;                    ///< CCAP at α = 0 (the case, the sample)
constexpr double kDrogueSpr1 = 1879.1;                   ///< [ft²] SPR1 (the case, the sample)
constexpr double kDrogueFullCdS = kDrogueCcap0 * 2290.203 * kSquareFoot;  ///< [m²] 0.55·SPR2
constexpr double kMainFullCdS = 8000.0 * kSquareFoot;    ///< [m²] each (the case)
constexpr double kPilotCdS = 57.0 * kSquareFoot;         ///< [m²] (the case)
constexpr double kSteadyTolerance = 0.02;                ///< [-] the issue's 2 %

/// What the test keeps of one row: every node's state and mass, every link's tension.
struct Snapshot {
  double t = 0.0;
  std::map<std::string, mb::NodeInitialState> nodes;
  std::map<std::string, double> mass_kg;
  std::map<std::string, double> tension_N;
  std::map<std::string, double> length_m;
  // The row's air and gravity, copied: its system is gone once the run has ended (a pointer
  // to it, read after the run, was a use after free).
  Environment environment;
  GravityData gravity;
};

Snapshot Take(const sequence::SequenceRow& row) {
  Snapshot s;
  s.t = row.t_s;
  const mb::Model& m = row.system->model();
  s.environment = m.environment;
  s.gravity = m.gravity;
  const std::vector<mb::NodeInitialState> states = row.system->UnpackState(*row.x);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    s.nodes[m.nodes[i].name] = states[i];
    s.mass_kg[m.nodes[i].name] = m.nodes[i].mass_kg;
  }
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    s.tension_N[m.links[i].name] = row.links[i].tension_N;
    s.length_m[m.links[i].name] = row.links[i].length_m;
  }
  return s;
}

double TotalMass(const Snapshot& s) {
  double m = 0.0;
  for (const auto& [name, mass] : s.mass_kg) m += mass;
  return m;
}

struct SrbRun {
  sequence::SequenceCase c;
  sequence::SequenceResult result;
  std::map<std::string, Snapshot> before, after;  ///< by event: its two rows
  Snapshot last_grid, end;
};

const SrbRun& SrbCase() {
  static const SrbRun run = [] {
    SrbRun r;
    r.c = io::ReadSequenceFile(std::string(DROGUE_DATA_DIR) + "/sequences/srb_recovery.toml").sequence;
    r.result = sequence::RunSequence(r.c, {}, [&](const sequence::SequenceRow& row) {
      switch (row.kind) {
        case sequence::SequenceRow::Kind::kBeforeEvent: r.before[row.event] = Take(row); break;
        case sequence::SequenceRow::Kind::kEvent: r.after[row.event] = Take(row); break;
        case sequence::SequenceRow::Kind::kGrid: r.last_grid = Take(row); break;
        case sequence::SequenceRow::Kind::kEnd: r.end = Take(row); break;
      }
    });
    return r;
  }();
  return run;
}

double Density(const Snapshot& s, const std::string& node) {
  return s.environment.Atmosphere(s.nodes.at(node).p_IBcm_I.z()).density;
}
double Gravity(const Snapshot& s, const std::string& node) {
  return CalcGravity(s.gravity, s.nodes.at(node).p_IBcm_I.z());
}
// [N] ½ρ|u|²·CdS of `node` (still air: u = v).
double Drag(const Snapshot& s, const std::string& node, double cds_m2) {
  return 0.5 * Density(s, node) * s.nodes.at(node).v_IBcm_I.squaredNorm() * cds_m2;
}

TEST(SrbRecovery, RunsToSplashdownWithEveryEvent) {
  const SrbRun& r = SrbCase();
  ASSERT_EQ(r.result.end, sequence::SequenceEnd::kFloor) << r.result.error;
  EXPECT_EQ(r.result.events.size(), r.c.events.size());
}

TEST(SrbRecovery, EveryDeploymentConservesTheRunsMass) {
  const SrbRun& r = SrbCase();
  for (const char* e : {"drogue_deploy", "main_deploy"}) {
    ASSERT_TRUE(r.before.count(e) && r.after.count(e)) << e;
    EXPECT_NEAR(TotalMass(r.after.at(e)), TotalMass(r.before.at(e)), 1e-12 * TotalMass(r.before.at(e))) << e;
  }
  // Once every pack is out, the booster is the 1974 sample's: WT/G0 = 163,300 lbf / 32.17.
  const double sample_kg = 163300.0 / 32.17 * units::kKilogramPerSlug;
  EXPECT_NEAR(r.end.mass_kg.at("booster"), sample_kg, 1e-9 * sample_kg);
}

TEST(SrbRecovery, ThePilotPullsTheDroguePackOutOfTheBooster) {
  // At the bridle's line stretch the pack leaves the booster at the bridle's end, moving with
  // that point, and the bridle's end passes to it: the same length on either side of the
  // event (not a pack teleported to the pilot, 454 ft/s slower). The "before" row is the
  // state just before the root (within 1e-12 s), where the bridle is not yet taut, so its
  // tension there is 0 and the bag bridle's just after is its damper's c·L̇ (the
  // Kelvin–Voigt step at line stretch, docs/multibody.md): the length is what carries over.
  const SrbRun& r = SrbCase();
  const Snapshot& before = r.before.at("drogue_deploy");
  const Snapshot& after = r.after.at("drogue_deploy");
  const double l = before.length_m.at("pilot_bridle");
  EXPECT_GT(l, 0.0);
  // 1e-6 m: the two rows are 1e-12 s apart at a relative speed of ~140 m/s (1e-10 m), and
  // the lengths are of ~10 m, so rounding is ~1e-15 m; a handoff to another point would
  // move the end by the pack's offset (metres).
  EXPECT_NEAR(after.length_m.at("drogue_bag_bridle"), l, 1e-6);
  EXPECT_EQ(before.tension_N.at("pilot_bridle"), 0.0) << "not yet taut just before the root";
  const Eigen::Vector3d v_pack = after.nodes.at("drogue").v_IBcm_I;
  const Eigen::Vector3d v_pilot = after.nodes.at("pilot").v_IBcm_I;
  const Eigen::Vector3d v_booster = before.nodes.at("booster").v_IBcm_I;
  EXPECT_LT((v_pack - v_booster).norm(), 0.01 * v_booster.norm());  // ω × r: a few ft/s
  EXPECT_GT((v_pack - v_pilot).norm(), 0.2 * v_booster.norm());
}

TEST(SrbRecovery, DrogueRiserCarriesTheDroguesDragBeforeTheMains) {
  // Just before the mains (the drogue fully open for ~9 s): the riser's segment at the
  // drogue carries its drag and that of the pilot it tows on the bag bridle (57 ft²: 4.6 %),
  // less their weight (28.6 slug: 0.5 %).
  const Snapshot& s = SrbCase().before.at("main_deploy");
  double weight = 0.0;
  for (const char* n : {"drogue", "pilot"}) weight += s.mass_kg.at(n) * Gravity(s, n);
  const double expected =
      Drag(s, "drogue", kDrogueFullCdS) + Drag(s, "pilot", kPilotCdS) - weight;
  EXPECT_NEAR(s.tension_N.at("drogue_riser/seg7"), expected, kSteadyTolerance * expected);
}

TEST(SrbRecovery, MainLoadsAreTheCanopiesDragAtSplashdown) {
  const Snapshot& s = SrbCase().end;
  double drag_sum = 0.0;
  for (const char* main : {"main1", "main2", "main3"}) {
    const double drag = Drag(s, main, kMainFullCdS);
    drag_sum += drag;
    const double expected = drag - s.mass_kg.at(main) * Gravity(s, main);
    EXPECT_NEAR(s.tension_N.at(std::string(main) + "_lines"), expected, kSteadyTolerance * expected) << main;
  }
  // The riser's segment at the booster: the drag less the canopies', the confluence's and the
  // riser's beads' weight.
  double hanging = 0.0;
  for (const auto& [name, mass] : s.mass_kg) {
    if (name != "booster") hanging += mass * Gravity(s, name);
  }
  const double expected = drag_sum - hanging;
  EXPECT_NEAR(s.tension_N.at("main_riser/seg1"), expected, kSteadyTolerance * expected);
}

TEST(SrbRecovery, SplashdownSpeedIsTheTerminalSpeedUnderTheMains) {
  const Snapshot& s = SrbCase().end;
  double weight = 0.0;
  for (const auto& [name, mass] : s.mass_kg) weight += mass * Gravity(s, name);
  const double rho = Density(s, "booster");
  const double terminal = std::sqrt(2.0 * weight / (rho * 3.0 * kMainFullCdS));
  EXPECT_NEAR(s.nodes.at("booster").v_IBcm_I.norm(), terminal, kSteadyTolerance * terminal);
}

// The drogue's opening load against the 1974 sample problem's. The example's drogue is the
// sample's 54-ft drogue through the same 1974 law and data (SPR0–SPR2, TR1, PCT01, POROS, the
// TFI rule, CCAP(0) = 0.55, MPAL), towed by the same booster: its opening load scales with the
// dynamic pressure (Pflanz: F = X·q·CdS, X fixed by the opening history and a ballistic
// parameter that is large for both — a 5000-slug booster behind a 27-slug canopy). The
// similarity is taken at the peak: X = F_peak/(q(t_peak)·CCAP0·SPR1), q the drogue's own
// ½ρ|u|² there (the 1974 DYPRP), for
//  - the sample's quaternion run (RunQuaternion of data/sample/sample_54ft_drogue.toml to
//    1 s): its tether load TPD peaks at the end of the reefed fill and overinflation
//    (0.58 s);
//  - the sample's printed run (data/sample/printed_output_t0.42-0.47.csv): its rows end at
//    0.47 s, before that peak, so its largest TPD/DYPRP is a lower bound of the sample's X;
//  - this example: the drogue riser's segment at the drogue, its peak in the phase the line
//    stretch begins (the reefed opening), q from a row within 0.5 ms of the peak.
// Tolerance 5 % about the quaternion run's X: the example's riser is 100 ft of Kelvin–Voigt
// segments with 5 slug of beads (the sample's: massless quasilinear lines in series with a
// 6.5-ft tether), and its drogue reaches line stretch 190 ft/s slower than the booster (the
// sample's at the booster's speed); the peak's dynamic part (above q·CdS at the overinflated
// SP) is ~17 % of it, and 5 % allows a third of that to differ. q at the row: the drogue's
// speed changes by < 1 ft/s per ms there (0.4 % of q).
struct OpeningLoad {
  double x = 0.0;     ///< [-] F_peak/(q·CCAP0·SPR1)
  double t_s = 0.0;   ///< [s] the peak's time
};

// The sample's quaternion run to 1 s: its largest TPD, with DYPRP at that row (SI rows).
OpeningLoad SampleQuaternionOpening() {
  Case c = io::ReadTomlFile(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  c.control.ttt = 1.0;
  const std::size_t tpd = ColumnIndex("TPD"), q = ColumnIndex("DYPRP"), t = ColumnIndex("T");
  OpeningLoad best;
  double peak = 0.0;
  RunQuaternion(c, {}, [&](const OutputRow& r) {
    if (r[tpd] > peak) {
      peak = r[tpd];
      best.x = r[tpd] / (r[q] * kDrogueCcap0 * kDrogueSpr1 * kSquareFoot);
      best.t_s = r[t];
    }
  });
  return best;
}

// The printed sample's rows (lbf, psf): the largest TPD/(DYPRP·CCAP0·SPR1).
double PrintedSampleLowerBound() {
  std::ifstream in(std::string(DROGUE_DATA_DIR) + "/sample/printed_output_t0.42-0.47.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  const auto col = [&](const std::string& n) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::size_t tpd = col("TPD"), q = col("DYPRP");
  double best = 0.0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::stringstream r(line); std::getline(r, line, ',');) v.push_back(std::stod(line));
    if (v.size() == names.size()) best = std::max(best, v[tpd] / (v[q] * kDrogueCcap0 * kDrogueSpr1));
  }
  return best;
}

TEST(SrbRecovery, DrogueOpeningLoadIsTheSampleProblemsAtTheSameDynamicPressure) {
  // The example to 2.5 s (past the drogue's reefed opening), rows every 0.5 ms.
  sequence::SequenceCase c =
      io::ReadSequenceFile(std::string(DROGUE_DATA_DIR) + "/sequences/srb_recovery.toml").sequence;
  c.t_end_s = 2.5;
  c.output_interval_s = 0.0005;
  std::vector<std::pair<double, double>> q_rows;  // (t, the drogue's ½ρ|u|²) per row
  const sequence::SequenceResult result = sequence::RunSequence(c, {}, [&](const sequence::SequenceRow& row) {
    const Snapshot s = Take(row);
    if (s.nodes.count("drogue") != 0) {
      q_rows.emplace_back(s.t, 0.5 * Density(s, "drogue") * s.nodes.at("drogue").v_IBcm_I.squaredNorm());
    }
  });
  ASSERT_EQ(result.end, sequence::SequenceEnd::kEndTime) << result.error;
  const sequence::SequencePeaks& p = result.peaks;
  const std::size_t seg = static_cast<std::size_t>(
      std::find(p.links.begin(), p.links.end(), "drogue_riser/seg7") - p.links.begin());
  ASSERT_LT(seg, p.links.size());
  const sequence::PhasePeaks* opening = nullptr;
  for (const sequence::PhasePeaks& ph : p.phases) {
    if (ph.name == "drogue_inflate") opening = &ph;
  }
  ASSERT_NE(opening, nullptr);
  const sequence::LoadPeak& peak = opening->links[seg];
  ASSERT_FALSE(q_rows.empty());
  std::pair<double, double> at = q_rows.front();
  for (const auto& r : q_rows) {
    if (std::abs(r.first - peak.t_s) < std::abs(at.first - peak.t_s)) at = r;
  }
  ASSERT_LE(std::abs(at.first - peak.t_s), 0.00026);
  const double q = at.second;
  const double x = peak.tension_N / (q * kDrogueCcap0 * kDrogueSpr1 * kSquareFoot);

  const OpeningLoad sample = SampleQuaternionOpening();
  const double printed = PrintedSampleLowerBound();
  EXPECT_NEAR(sample.t_s, 0.58, 0.015) << "the sample's reefed opening peak";
  EXPECT_LT(printed, sample.x) << "the printed rows end before the sample's peak";
  EXPECT_GT(x, printed);
  EXPECT_NEAR(x, sample.x, 0.05 * sample.x)
      << "example X = " << x << " (peak " << peak.tension_N / units::kNewtonPerPoundForce
      << " lbf at t = " << peak.t_s << " s, q = " << q / (units::kNewtonPerPoundForce / kSquareFoot)
      << " psf); sample quaternion X = " << sample.x << " at t = " << sample.t_s
      << " s; printed lower bound " << printed;
}

}  // namespace
}  // namespace drogue::core
