// Issue 22 item 3: the apparent mass of a sequence canopy (core/multibody/canopy_apparent_mass.h)
// run through the sequence engine. A canopy flying along +X, no gravity, constant density:
//   - at constant CdS (before line stretch) its apparent mass is constant and
//     (m + m_a) dv/dt = −½ρv²S has the closed form 1/v = 1/v0 + ρ S t/(2(m + m_a));
//   - while it inflates, the momentum of canopy + air, (m + m_a(t))·v, changes by the drag's
//     impulse alone: P(t) − P(0) = −∫½ρv²CdS dt (the −ṁ_a·u term is the air entrained);
//   - a step of CdS (fill constant 0) keeps (m + m_a)·v across it;
//   - a rigid canopy's c.g. moves as the point canopy (isotropic M_a adds no moment).
// Every expected value is computed here from the relation of docs/inflation.md
// (m_a = k_a·ρ·(π/6)·(0.638·D0)³·(CdS/CdS_full)^(3/2)), not read from the engine.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/sequence/sequence_runner.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::sequence::Action;
using drogue::core::models::AtmosphereModel;
using drogue::core::multibody::CanopyInflation;
using drogue::core::multibody::CanopyStage;
using drogue::core::models::Environment;
using drogue::core::sequence::Event;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::NodeInitialState;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;
using drogue::core::models::WindData;
using drogue::core::models::WindModel;

namespace drogue::core::multibody {
namespace {

using seqtest::kRho;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMass = 20.0;          ///< [kg] canopy
constexpr double kDiameter = 10.0;      ///< [m] D0
constexpr double kFullDragArea = 40.0;  ///< [m²] CdS_full
constexpr double kCoefficient = 0.8;    ///< k_a
constexpr double kSpeed = 60.0;         ///< [m/s] v0
/// DP5(4) tolerances of these runs: the balances below hold to the integration's accuracy.
constexpr double kRtol = 1e-11;
/// The momentum balance's tolerance, relative to the initial momentum (see its test).
constexpr double kBalanceTolerance = 1e-10;

/// [kg] m_a at drag area s [m²]: the test's own statement of the relation.
double AirMass(double s) {
  const double d_p = 0.638 * kDiameter;
  return kCoefficient * kRho * kPi / 6.0 * d_p * d_p * d_p * std::pow(s / kFullDragArea, 1.5);
}

// A point (or rigid) canopy at kSpeed along +X; its one stage opens over t_f = n·D0/v0.
SequenceCase CanopyCase(double initial_m2, double fill_constant, double exponent,
                        double overinflation, double fraction, bool stretch, bool rigid) {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.gravity.g = 0.0;
  Node n = rigid ? seqtest::RigidBody("canopy", kMass) : seqtest::PointMass("canopy", kMass);
  n.aero.kind = NodeAero::Kind::kDragArea;
  n.aero.drag_area = {initial_m2, initial_m2, 0.0, 0.0};
  n.aero.canopy.diameter_m = kDiameter;
  n.aero.canopy.apparent_mass_coefficient = kCoefficient;
  CanopyStage full;
  full.drag_area_m2 = kFullDragArea;
  full.fill_constant = fill_constant;
  full.exponent = exponent;
  full.overinflation = overinflation;
  full.overinflation_fraction = fraction;
  n.aero.canopy.stages = {full};
  c.initial.nodes = {n};
  NodeInitialState s = seqtest::At({0.0, 0.0, 1000.0}, {kSpeed, 0.0, 0.0});
  s.w_IB_B = {0.3, 0.0, 0.0};  // a rigid canopy spins about a principal axis
  c.initial_state = {s};
  if (stretch) {
    Event e = seqtest::TimeEvent("line_stretch", 0.0);
    Action a;
    a.kind = Action::Kind::kStartInflation;
    a.name = "canopy";
    e.actions = {a};
    c.events = {e};
  }
  return c;
}

struct Row {
  double t, x, vx, vy, vz, wx, s;
  SequenceRow::Kind kind;
  double z;
};

std::vector<Row> RunCanopy(const SequenceCase& c) {
  SequenceOptions o;
  o.rtol = kRtol;
  o.atol = 1e-11;
  std::vector<Row> rows;
  const SequenceResult r = RunSequence(c, o, [&](const SequenceRow& row) {
    const Eigen::VectorXd& x = *row.x;
    const bool rigid = row.system->model().nodes[0].kind == Node::Kind::kRigidBody;
    rows.push_back({row.t_s, x[0], x[3], x[4], x[5], rigid ? x[10] : 0.0,
                    row.system->model().nodes[0].aero.drag_area.At(row.t_s), row.kind, x[2]});
  });
  EXPECT_EQ(r.end, SequenceEnd::kEndTime) << r.error;

  return rows;
}

TEST(CanopyApparentMass, ConstantApparentMassDecelerationIsTheClosedForm) {
  constexpr double kInitial = 10.0;  // CdS before line stretch: m_a = AirMass(10) ≈ 16 kg
  SequenceCase c = CanopyCase(kInitial, 8.0, 1.0, 1.0, 1.0, /*stretch=*/false, false);
  c.t_end_s = 2.0;
  c.output_interval_s = 0.25;
  const double m_total = kMass + AirMass(kInitial);
  ASSERT_GT(AirMass(kInitial), 0.5 * kMass);  // the term is not negligible
  for (const Row& r : RunCanopy(c)) {
    const double v = 1.0 / (1.0 / kSpeed + kRho * kInitial * r.t / (2.0 * m_total));
    // DP5(4) at rtol 1e-11 on a smooth motion: 1e-9 relative.
    EXPECT_NEAR(r.vx / v, 1.0, 1e-9) << "t = " << r.t;
  }
}

// Composite Simpson over rows i0 … i1 (an even count of equal intervals).
double Simpson(const std::vector<Row>& rows, std::size_t i0, std::size_t i1, double (*f)(const Row&)) {
  const double h = (rows[i1].t - rows[i0].t) / static_cast<double>(i1 - i0);
  double sum = f(rows[i0]) + f(rows[i1]);
  for (std::size_t i = i0 + 1; i < i1; ++i) sum += ((i - i0) % 2 == 1 ? 4.0 : 2.0) * f(rows[i]);
  return sum * h / 3.0;
}

double Drag(const Row& r) { return 0.5 * kRho * r.vx * r.vx * r.s; }
double Momentum(const Row& r) { return (kMass + AirMass(r.s)) * r.vx; }

TEST(CanopyApparentMass, CanopyAndAirMomentumChangesByTheDragImpulseAlone) {
  // Fill constant 8: t_f = 8·10/60 = 4/3 s; exponent 2, overinflation 1.3 at 0.6 t_f; rows
  // every t_f/6000, so that the peak (row 3600) and the fill's end (row 6000) are rows and
  // Simpson integrates each smooth piece (error ~ h⁴: < 1e-12 of the impulse).
  constexpr double kFill = 8.0 * kDiameter / kSpeed;
  constexpr int kRows = 6000;
  SequenceCase c = CanopyCase(0.0, 8.0, 2.0, 1.3, 0.6, /*stretch=*/true, false);
  c.output_interval_s = kFill / kRows;
  c.t_end_s = 1.5 * kFill;
  std::vector<Row> rows;
  for (const Row& r : RunCanopy(c)) {
    if (r.kind == SequenceRow::Kind::kGrid) rows.push_back(r);
  }
  // The event's two rows at t = 0 are the grid's first (one kept); the grid then every row.
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kRows * 3 / 2 + 1));
  ASSERT_NEAR(rows[3600].t, 0.6 * kFill, 1e-12);
  ASSERT_NEAR(rows[6000].t, kFill, 1e-12);
  ASSERT_NEAR(rows[3600].s, 1.3 * kFullDragArea, 1e-9);
  const double impulse = Simpson(rows, 0, 3600, Drag) + Simpson(rows, 3600, 6000, Drag) +
                         Simpson(rows, 6000, rows.size() - 1, Drag);
  const double p0 = Momentum(rows.front());
  const double p1 = Momentum(rows.back());
  // The air carried at the end is a large share: the ṁ_a term matters.
  ASSERT_GT(AirMass(rows.back().s), 2.0 * kMass);
  // DP5(4) at rtol 1e-11 and Simpson: measured 5.6e-12 of the initial momentum; 1e-10
  // leaves a margin of 18 and still fails a step across a kink of dCdS/dt (2e-10, tried).
  EXPECT_NEAR((p1 - p0 + impulse) / p0, 0.0, kBalanceTolerance)
      << "P0 " << p0 << " P1 " << p1 << " impulse " << impulse;
  // Every row on the way too (the impulse so far, by Simpson up to even rows inside pieces).
  for (std::size_t i : {std::size_t{1200}, std::size_t{3600}, std::size_t{4800}}) {
    const double part = i <= 3600 ? Simpson(rows, 0, i, Drag)
                                  : Simpson(rows, 0, 3600, Drag) + Simpson(rows, 3600, i, Drag);
    EXPECT_NEAR((Momentum(rows[i]) - p0 + part) / p0, 0.0, kBalanceTolerance) << "row " << i;
  }
}

TEST(CanopyApparentMass, StepInflationKeepsCanopyAndAirMomentum) {
  // Fill constant 0: CdS steps 5 → 40 m² at line stretch (t = 0.5 s); m_a 5.6 → 125 kg.
  SequenceCase c = CanopyCase(5.0, 0.0, 1.0, 1.0, 1.0, /*stretch=*/true, false);
  c.events[0].trigger.value = 0.5;
  c.t_end_s = 1.0;
  c.output_interval_s = 0.1;
  const std::vector<Row> rows = RunCanopy(c);
  const Row* before = nullptr;
  const Row* after = nullptr;
  for (const Row& r : rows) {
    if (r.kind == SequenceRow::Kind::kBeforeEvent) before = &r;
    if (r.kind == SequenceRow::Kind::kEvent) after = &r;
  }
  ASSERT_TRUE(before != nullptr && after != nullptr);
  EXPECT_EQ(before->s, 5.0);
  EXPECT_EQ(after->s, kFullDragArea);
  const double p_before = (kMass + AirMass(before->s)) * before->vx;
  const double p_after = (kMass + AirMass(after->s)) * after->vx;
  EXPECT_NEAR(p_after / p_before, 1.0, 1e-14);
  EXPECT_LT(after->vx, 0.5 * before->vx);  // the air entrained at once slows it hard
}

TEST(CanopyApparentMass, RigidCanopyMovesAsThePointCanopy) {
  constexpr double kFill = 8.0 * kDiameter / kSpeed;
  SequenceCase point = CanopyCase(0.0, 8.0, 2.0, 1.3, 0.6, true, false);
  SequenceCase rigid = CanopyCase(0.0, 8.0, 2.0, 1.3, 0.6, true, true);
  for (SequenceCase* c : {&point, &rigid}) {
    c->output_interval_s = kFill / 40.0;
    c->t_end_s = 1.5 * kFill;
  }
  const std::vector<Row> a = RunCanopy(point);
  const std::vector<Row> b = RunCanopy(rigid);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Two integrations of one motion (the rigid state is larger: other step sizes): 1e-8.
    EXPECT_NEAR(b[i].vx / a[i].vx, 1.0, 1e-8) << "t = " << a[i].t;
    EXPECT_NEAR(b[i].x, a[i].x, 1e-8 * std::abs(a[i].x) + 1e-9);
    EXPECT_NEAR(b[i].vy, 0.0, 1e-12);
    EXPECT_NEAR(b[i].wx, 0.3, 1e-12);  // no moment from an isotropic apparent mass
  }
}

// `--added-mass-terms density-rate`: falling through the 1962 atmosphere at constant CdS,
// m_a = k_a·ρ(Z)·V grows with ρ, and with the ρ̇ term the momentum of canopy + air changes by
// the drag's and the weight's impulses alone; the listing form (ṁ_a at constant density)
// misses that balance by the air it gains (the term is seen to matter).
TEST(CanopyApparentMass, DensityRateKeepsTheBalanceThroughTheAtmosphere) {
  constexpr double kS = 10.0, kT = 4.0;
  constexpr int kRows = 4000;
  const auto residual = [&](bool density_rate) {
    SequenceCase c = CanopyCase(kS, 8.0, 1.0, 1.0, 1.0, /*stretch=*/false, false);
    c.initial.environment.atmosphere.model = AtmosphereModel::k1962;
    c.initial.gravity.g = seqtest::kG;
    c.initial.nodes[0].aero.canopy.apparent_mass_density_rate = density_rate;
    c.initial_state[0] = seqtest::At({0.0, 0.0, 9000.0}, {0.0, 0.0, -250.0});
    c.t_end_s = kT;
    c.output_interval_s = kT / kRows;
    const Environment env = c.initial.environment;
    std::vector<double> z, vz;
    SequenceOptions o;
    o.rtol = kRtol;
    o.atol = 1e-11;
    RunSequence(c, o, [&](const SequenceRow& row) {
      z.push_back((*row.x)[2]);
      vz.push_back((*row.x)[5]);
    });
    const auto air = [&](std::size_t i) {
      return kCoefficient * env.Atmosphere(z[i]).density * kPi / 6.0 * std::pow(0.638 * kDiameter, 3) *
             std::pow(kS / kFullDragArea, 1.5);
    };
    // The vertical force: drag −½ρ|v|v·S (up while falling) and the weight.
    double impulse = 0.0;
    const double h = kT / kRows;
    for (std::size_t i = 0; i < z.size(); ++i) {
      const double f = -0.5 * env.Atmosphere(z[i]).density * std::abs(vz[i]) * vz[i] * kS - kMass * seqtest::kG;
      impulse += (i == 0 || i + 1 == z.size() ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * f * h / 3.0;
    }
    const double p0 = (kMass + air(0)) * vz.front();
    const double p1 = (kMass + air(z.size() - 1)) * vz.back();
    EXPECT_EQ(z.size(), static_cast<std::size_t>(kRows + 1));
    return (p1 - p0 - impulse) / std::abs(p0);
  };
  // Measured 3.2e-8 of P0: Simpson over 4000 rows is second order only where dρ/dZ of the
  // 1962 model (22 layers) has a kink inside the fall; 1e-6 leaves a margin of 30. The
  // listing form misses the balance by 3.5e-4 (the air gained as ρ grows): > 1e-4.
  EXPECT_NEAR(residual(true), 0.0, 1e-6);
  EXPECT_GT(std::abs(residual(false)), 1e-4);
}

// In a shear wind w(Z) the air carried moves with the air: d/dt[m·v + m_a·(v − w(Z))] = F,
// which the m_a·ẇ term keeps (ẇ = dw/dZ·Ż). A canopy at constant CdS falls through a shear
// of 0.5 1/s in X; the momentum of canopy + air changes by the drag impulse alone, in X and Z.
TEST(CanopyApparentMass, ShearWindKeepsCanopyAndAirMomentumRelativeToTheAir) {
  constexpr double kS = 10.0, kT = 3.0, kGradient = 0.5;
  constexpr int kRows = 3000;
  SequenceCase c = CanopyCase(kS, 8.0, 1.0, 1.0, 1.0, /*stretch=*/false, false);
  WindData& w = c.initial.environment.wind;
  w.model = WindModel::kShear;
  w.velocity = {10.0, 0.0, 0.0};
  w.altitude = 1000.0;
  w.gradient = {kGradient, 0.0, 0.0};
  c.initial_state[0] = seqtest::At({0.0, 0.0, 1000.0}, {10.0, 0.0, -80.0});  // still relative to the air in X
  c.t_end_s = kT;
  c.output_interval_s = kT / kRows;
  const std::vector<Row> rows = RunCanopy(c);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(kRows + 1));
  const double m_a = AirMass(kS);
  const auto wind_x = [&](const Row& r) { return 10.0 + kGradient * (r.z - 1000.0); };
  double impulse[2] = {0.0, 0.0};  // X, Z
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double ux = r.vx - wind_x(r), uz = r.vz;
    const double q = -0.5 * kRho * std::hypot(ux, uz) * kS;
    const double weight = (i == 0 || i + 1 == rows.size() ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * (kT / kRows) / 3.0;
    impulse[0] += weight * q * ux;
    impulse[1] += weight * q * uz;
  }
  const Row& a = rows.front();
  const Row& b = rows.back();
  const double px0 = kMass * a.vx + m_a * (a.vx - wind_x(a)), px1 = kMass * b.vx + m_a * (b.vx - wind_x(b));
  const double pz0 = (kMass + m_a) * a.vz, pz1 = (kMass + m_a) * b.vz;
  ASSERT_GT(std::abs(px1 - px0), 0.02 * std::abs(pz0));  // the shear drives it sideways
  // Measured 6e-11 (X) and 4e-9 (Z) of |P_z(0)|: Simpson on 3000 rows of the first 0.1 s's
  // steep deceleration (740 m/s² at the start) limits Z; 1e-7. The m_a·ẇ term's sign
  // flipped fails it (tried); the X change checked is 5.8 % of |P_z(0)|.
  EXPECT_NEAR((px1 - px0 - impulse[0]) / std::abs(pz0), 0.0, 1e-7);
  EXPECT_NEAR((pz1 - pz0 - impulse[1]) / std::abs(pz0), 0.0, 1e-7);
}

TEST(CanopyApparentMass, CoefficientZeroIsTheCanopyWithoutAir) {
  // The default: the run of the canopy without the key, bit for bit.
  SequenceCase with = CanopyCase(0.0, 8.0, 2.0, 1.3, 0.6, true, false);
  with.output_interval_s = 0.1;
  with.t_end_s = 2.0;
  with.initial.nodes[0].aero.canopy.apparent_mass_coefficient = 0.0;
  SequenceCase without = with;
  without.initial.nodes[0].aero.canopy = CanopyInflation{};
  without.initial.nodes[0].aero.canopy.diameter_m = kDiameter;
  without.initial.nodes[0].aero.canopy.stages = with.initial.nodes[0].aero.canopy.stages;
  const std::vector<Row> a = RunCanopy(with);
  const std::vector<Row> b = RunCanopy(without);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].vx, b[i].vx);
}

TEST(CanopyApparentMass, InvalidCoefficientOrExponentIsRefused) {
  SequenceCase c = CanopyCase(0.0, 8.0, 2.0, 1.0, 1.0, true, false);
  c.t_end_s = 1.0;
  c.initial.nodes[0].aero.canopy.apparent_mass_coefficient = -0.5;
  seqtest::ExpectInputError([&] { RunSequence(c, SequenceOptions{}, [](const SequenceRow&) {}); },
                            {"\"canopy\"", "apparent_mass_coefficient", "-0.5", ">= 0"});
  c.initial.nodes[0].aero.canopy.apparent_mass_coefficient = kCoefficient;
  c.initial.nodes[0].aero.canopy.stages[0].exponent = 0.5;
  seqtest::ExpectInputError([&] { RunSequence(c, SequenceOptions{}, [](const SequenceRow&) {}); },
                            {"\"canopy\"", "exponent", "0.5", "unbounded"});
}

}  // namespace
}  // namespace drogue::core::multibody
