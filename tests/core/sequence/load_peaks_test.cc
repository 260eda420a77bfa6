// Peak loads on the integration (issue 22, item 5): a snatch between output rows is found
// where the solution peaks, against its closed form, in the line and in the body it pulls;
// a canopy's opening drag at Pflanz's closed-form peak; each phase's peak beside the overall
// one; a line released at its own stretch carries nothing (the damper alone at zero strain).

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/sequence/sequence_runner.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::multibody::CanopyStage;
using drogue::core::multibody::DragAreaOpening;
using drogue::core::sequence::Event;
using drogue::core::multibody::Link;
using drogue::core::sequence::LoadPeak;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;
using drogue::core::sequence::Trigger;

namespace drogue::core::multibody {
namespace {

using seqtest::At;

// A 10 kg mass leaves a 10⁹ kg anchor at v = 10 m/s (both in the same free fall, so the
// relative motion is that of a free mass); the 5 m line, k = 10⁵ N/m and c = 50 N s/m, is
// slack until t_s = (5 − 1) m / v = 0.4 s. Then x = L − L0 obeys μẍ = −(kx + cẋ), x(0) = 0,
// ẋ(0) = v, so T(τ) = v·e^(−aτ)·(c·cos ω_d τ + B·sin ω_d τ), a = ζω, B = (k − c·a)/ω_d,
// which peaks where tan(ω_d τ*) = (B·ω_d − a·c)/(a·B + c·ω_d). The snatch lasts π/ω_d = 31 ms;
// the rows are every 0.25 s, so none of them sees it.
constexpr double kMass = 10.0, kAnchor = 1e9, kSpeed = 10.0;
constexpr double kRest = 5.0, kGap = 1.0, kK = 1e5, kC = 50.0;

SequenceCase Snatch() {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("anchor", kAnchor), seqtest::PointMass("mass", kMass)};
  c.initial_state = {At({0.0, 0.0, 1000.0}, {0.0, 0.0, 0.0}),
                     At({kGap, 0.0, 1000.0}, {kSpeed, 0.0, 0.0})};
  Link line = seqtest::Spring("line", 0, 1, kRest, kK);
  line.law.damping_Ns_per_m = kC;
  c.initial.links = {line};
  c.t_end_s = 0.5;
  c.output_interval_s = 0.25;
  return c;
}

struct Exact {
  double t_s, tension_N;
};

Exact ExactSnatchPeak() {
  const double mu = kMass * kAnchor / (kMass + kAnchor);
  const double omega = std::sqrt(kK / mu);
  const double zeta = kC / (2.0 * std::sqrt(kK * mu));
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  const double a = zeta * omega;
  const double b = (kK - kC * a) / wd;
  const double tau = std::atan2(b * wd - a * kC, a * b + kC * wd) / wd;
  const double t_stretch = (kRest - kGap) / kSpeed;
  return {t_stretch + tau,
          kSpeed * std::exp(-a * tau) * (kC * std::cos(wd * tau) + b * std::sin(wd * tau))};
}

/// DP5(4) at rtol 1e-10: the solution itself, not the peak finder, limits the peak's
/// accuracy. Measured relative errors of the peak: −2.3e-6, 1.1e-7, −1.2e-8, −8.3e-9, −6.0e-9
/// at rtol 1e-8 … 1e-12 (the default 1e-8's error is the integration's: it falls with rtol).
SequenceOptions Options() {
  SequenceOptions o;
  o.rtol = 1e-10;
  return o;
}

/// Relative error of the peak at rtol 1e-10: measured 1.2e-8; 1e-7 leaves room, and is
/// far below the step-end samples' error without the refinement (~1e-5 … 1e-3: steps of
/// ~1 ms on ω = 100 rad/s, ½(ω·h/2)²).
constexpr double kPeakRelativeTolerance = 1e-7;
/// [s] The peak's time: a flat maximum fixes it only to √(2·1e-7)/ω ≈ 4.5e-6 s at the value
/// tolerance (measured 1.2e-10 s); 5e-6 s.
constexpr double kPeakTimeTolerance = 5e-6;

TEST(LoadPeaks, ASnatchBetweenRowsIsFoundAtItsClosedFormPeak) {
  double row_peak = 0.0;
  const SequenceResult r = RunSequence(Snatch(), Options(), [&](const SequenceRow& row) {
    row_peak = std::max(row_peak, row.links[0].tension_N);
  });
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  const Exact exact = ExactSnatchPeak();
  EXPECT_LT(row_peak, 0.01 * exact.tension_N);  // the grid misses it (rows 0, 0.25, 0.5 s)
  ASSERT_EQ(r.peaks.links, std::vector<std::string>{"line"});
  const LoadPeak& p = r.peaks.overall[0];
  ASSERT_TRUE(p.seen);
  EXPECT_NEAR(p.tension_N, exact.tension_N, kPeakRelativeTolerance * exact.tension_N);
  EXPECT_NEAR(p.t_s, exact.t_s, kPeakTimeTolerance);
  ASSERT_EQ(r.peaks.phases.size(), 1u);
  EXPECT_EQ(r.peaks.phases[0].name, "start");
  EXPECT_EQ(r.peaks.phases[0].links[0].tension_N, p.tension_N);
}

// The bodies' loads (SequencePeaks::bodies): the mass has no aerodynamics, so its body load
// (every external load but its weight) is the line's tension, found at the same closed-form
// peak between rows; its aerodynamic force is 0.
TEST(LoadPeaks, TheSnatchedBodysLoadIsTheLinesTensionAtItsPeak) {
  const SequenceResult r = RunSequence(Snatch(), Options(), [](const SequenceRow&) {});
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.peaks.bodies, (std::vector<std::string>{"anchor", "mass"}));
  const Exact exact = ExactSnatchPeak();
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_NEAR(r.peaks.overall_body_load[b].tension_N, exact.tension_N,
                kPeakRelativeTolerance * exact.tension_N) << r.peaks.bodies[b];
    EXPECT_NEAR(r.peaks.overall_body_load[b].t_s, exact.t_s, kPeakTimeTolerance);
    EXPECT_EQ(r.peaks.overall_aero[b].tension_N, 0.0);
    EXPECT_TRUE(r.peaks.overall_aero[b].seen);
    EXPECT_EQ(r.peaks.phases[0].body_load[b].tension_N, r.peaks.overall_body_load[b].tension_N);
  }
}

// A canopy's opening drag (Pflanz's case, docs/inflation.md: no gravity, constant air, CdS
// growing as S·(t/t_f)^2 from 0, ballistic parameter A = 2m/(ρ S v0 t_f) = 0.1): its peak
// X1·½ρv0²S at τ* = (n(n+1)A/(n+2))^(1/(n+1)) t_f, inside the fill, with rows only at 0, t_f
// and 2 t_f (the row at t_f reads 0.62 X1 of it). The test computes the closed form.
TEST(LoadPeaks, ACanopysOpeningDragPeaksAtPflanzsPointBetweenRows) {
  constexpr double kN = 2.0, kA = 0.1, kS = 10.0, kD0 = 4.0, kFill = 8.0, kV0 = 50.0;
  const double t_f = kFill * kD0 / kV0;
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.gravity.g = 0.0;
  Node body = seqtest::PointMass("body", kA * seqtest::kRho * kS * kV0 * t_f / 2.0);
  body.aero.kind = NodeAero::Kind::kDragArea;
  body.aero.canopy.diameter_m = kD0;
  CanopyStage full;
  full.drag_area_m2 = kS;
  full.fill_constant = kFill;
  full.exponent = kN;
  body.aero.canopy.stages = {full};
  c.initial.nodes = {body};
  c.initial_state = {At({0.0, 0.0, 1000.0}, {kV0, 0.0, 0.0})};
  Event stretch = seqtest::TimeEvent("stretch", 0.0);
  Action inflate;
  inflate.kind = Action::Kind::kStartInflation;
  inflate.name = "body";
  stretch.actions = {inflate};
  c.events = {stretch};
  c.t_end_s = 2.0 * t_f;
  c.output_interval_s = t_f;
  const SequenceResult r = RunSequence(c, Options(), [](const SequenceRow&) {});
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  const double tau = std::pow(kN * (kN + 1.0) * kA / (kN + 2.0), 1.0 / (kN + 1.0));
  const double x1 = std::pow(tau, kN) * std::pow((kN + 2.0) / (2.0 * kN + 2.0), 2.0);
  const double peak = x1 * 0.5 * seqtest::kRho * kV0 * kV0 * kS;
  ASSERT_LT(tau, 1.0);
  const LoadPeak& aero = r.peaks.overall_aero[0];
  EXPECT_NEAR(aero.tension_N, peak, kPeakRelativeTolerance * peak);
  // The flat maximum fixes its time to √(2·1e-7)·t_f: 1e-3 t_f.
  EXPECT_NEAR(aero.t_s, tau * t_f, 1e-3 * t_f);
  EXPECT_EQ(r.peaks.overall_body_load[0].tension_N, aero.tension_N);  // no link: its load is its drag
  EXPECT_EQ(r.peaks.phases.back().name, "stretch");
}

TEST(LoadPeaks, EachPhaseHasItsPeakBesideTheOverallOne) {
  // Events at 0.3 s (before the snatch) and 0.45 s (after it, the line slack again): the
  // snatch is the second phase's peak and the overall one; the other phases' are 0.
  SequenceCase c = Snatch();
  c.events = {seqtest::TimeEvent("armed", 0.3), seqtest::TimeEvent("late", 0.45),
              seqtest::TimeEvent("also_late", 0.45)};
  const SequenceResult r = RunSequence(c, Options(), [](const SequenceRow&) {});
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  const Exact exact = ExactSnatchPeak();
  ASSERT_EQ(r.peaks.phases.size(), 3u);  // two events at one instant begin one phase
  EXPECT_EQ(r.peaks.phases[0].name, "start");
  EXPECT_EQ(r.peaks.phases[1].name, "armed");
  EXPECT_EQ(r.peaks.phases[2].name, "late+also_late");
  EXPECT_EQ(r.peaks.phases[1].t_begin_s, 0.3);
  EXPECT_EQ(r.peaks.phases[0].links[0].tension_N, 0.0);
  EXPECT_NEAR(r.peaks.phases[1].links[0].tension_N, exact.tension_N,
              kPeakRelativeTolerance * exact.tension_N);
  EXPECT_EQ(r.peaks.phases[2].links[0].tension_N, 0.0);
  EXPECT_EQ(r.peaks.overall[0].tension_N, r.peaks.phases[1].links[0].tension_N);
}

TEST(LoadPeaks, ALineReleasedAtItsOwnStretchCarriesNothing) {
  // As the SRB example's pilot bridle: the mass, given a drag area (so that the stretch is
  // not a root of a polynomial that false position would hit exactly), reaches the line's
  // length with the damper at c·L̇ ≈ 400 N, and the event releases the line there. Before
  // its stretch the line was slack, and at it the strain is zero: its load is 0 (the
  // kBeforeEvent row is at the root's near side), not the damper's c·L̇ alone.
  SequenceCase c = Snatch();
  c.initial.nodes[1].aero.kind = NodeAero::Kind::kDragArea;
  c.initial.nodes[1].aero.drag_area = DragAreaOpening{1.0, 1.0, 0.0, 0.0};  // [m²]
  Event stretch;
  stretch.name = "stretch";
  stretch.trigger.kind = Trigger::Kind::kLinkStretch;
  stretch.trigger.link = "line";
  Action cut;
  cut.kind = Action::Kind::kRemoveLink;
  cut.name = "line";
  stretch.actions = {cut};
  c.events = {stretch};
  double before_row = -1.0;
  const SequenceResult r = RunSequence(c, SequenceOptions{}, [&](const SequenceRow& row) {
    if (row.kind == SequenceRow::Kind::kBeforeEvent) before_row = row.links[0].tension_N;
  });
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_GT(r.events[0].time_s, (kRest - kGap) / kSpeed);  // later than without drag
  EXPECT_EQ(before_row, 0.0);
  EXPECT_EQ(r.peaks.overall[0].tension_N, 0.0);
  EXPECT_TRUE(r.peaks.overall[0].seen);
}

}  // namespace
}  // namespace drogue::core::multibody
