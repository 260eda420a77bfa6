/// Energy accounting of the multibody system: along a solution the work of the external
/// non-gravity (aerodynamic) loads equals the change of kinetic + gravity potential + elastic
/// energy plus what the links dissipate. Both works are integrated exactly with the state (two
/// quadrature states appended in a test wrapper, their rates from CalcPowers), so the check
/// measures the equations of motion, not a quadrature of sampled powers.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/multibody/multibody_system.h"
#include "core/numerics/integrators.h"
#include "tests/core/multibody/chain_model.h"

using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::multibody::DragAreaOpening;
using drogue::core::models::GravityData;
using drogue::core::numerics::IntegrationStats;
using drogue::core::multibody::Model;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeAero;
using drogue::core::multibody::PowerBreakdown;
using drogue::core::models::WindModel;

namespace drogue::core::multibody {
namespace {

/// The system with the aerodynamic work W and the dissipated energy D as two more states.
struct WithWork {
  const MultibodySystem& system;
  int n;
  void operator()(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const {
    const Eigen::VectorXd xs = x.head(n);
    Eigen::VectorXd d;
    system(t, xs, d);
    const PowerBreakdown p = system.CalcPowers(t, xs);
    xdot.resize(n + 2);
    xdot.head(n) = d;
    xdot(n) = p.aerodynamic_W;
    xdot(n + 1) = p.dissipation_W;
  }
  void Project(Eigen::VectorXd* x) const {
    Eigen::VectorXd xs = x->head(n);
    system.Project(&xs);
    x->head(n) = xs;
  }
};

double Energy(const MultibodySystem& s, const Eigen::VectorXd& x) {
  return s.CalcKineticEnergy(x) + s.CalcGravityPotential(x) + s.CalcElasticEnergy(x);
}

constexpr double kRelativeTolerance = 1e-10;  // DP5(4) rtol = atol
constexpr double kDuration = 1.0;  // [s] the canopy opens, the links go slack and taut
/// |ΔE − (W − D)| relative to the energy exchanged (|W| + |D|), worst over 200 rows: the
/// integration error, which falls with the tolerance (measured 5.0e-7 at rtol 1e-9, 4.2e-8 at
/// 1e-10) — the balance itself is exact. A fixed-step RK4 converges only slowly here: a damped
/// link's tension jumps when it goes taut, and the steps do not end there.
constexpr double kBalanceRelTol = 2e-7;

TEST(MultibodyEnergy, WorkOfAirEqualsEnergyChangePlusDissipation) {
  test::ChainCase c = test::MakeChain(5, 9.80665, 10.0);
  Model& m = c.model;
  m.gravity.law = GravityData::Law::kInverseSquare;  // the potential's non-constant law
  m.environment.wind.model = WindModel::kSteady;
  m.environment.wind.velocity = {6.0, -3.0, 0.0};
  m.nodes[0].aero.kind = NodeAero::Kind::kDragArea;  // the booster's drag
  m.nodes[0].aero.drag_area = DragAreaOpening{0.8, 0.8, 0.0, 0.0};
  m.nodes[2].aero.kind = NodeAero::Kind::kDragArea;  // the canopy opens
  m.nodes[2].aero.drag_area = DragAreaOpening{0.5, 12.0, 0.3, 0.6};
  for (Node& n : m.nodes) {
    if (n.kind != Node::Kind::kPointMass) continue;
    n.aero.kind = NodeAero::Kind::kRiserCrossflow;  // the riser's cross-flow drag
    n.aero.crossflow_area_m2 = 0.05;
  }
  // Tangent links of each bead: the segments on either side (ExpandRiser's order).
  for (int i = 0; i < 5; ++i) {
    m.nodes[static_cast<std::size_t>(3 + i)].aero.tangent_links[0] = i;
    m.nodes[static_cast<std::size_t>(3 + i)].aero.tangent_links[1] = i + 1;
  }
  const MultibodySystem system(m);
  const int n = system.state_size();
  const WithWork wrapped{system, n};
  Eigen::VectorXd x(n + 2);
  x.head(n) = system.PackState(c.initial);
  x(n) = x(n + 1) = 0.0;
  const double e0 = Energy(system, x.head(n));
  // DP5(4) at a tight tolerance: its error control shortens the steps over the links'
  // slack↔taut switches (a damped link's tension jumps there), which would otherwise
  // dominate a fixed-step balance.
  DormandPrinceOptions options;
  options.rtol = kRelativeTolerance;
  options.atol = options.rtol;
  DormandPrince54<WithWork, Eigen::VectorXd> integrator(wrapped, options);
  std::vector<double> outputs;
  for (int i = 1; i <= 200; ++i) outputs.push_back(kDuration * i / 200.0);
  double worst = 0.0;
  const IntegrationStats stats =
      integrator.Integrate(0.0, &x, kDuration, outputs, [&](double, const Eigen::VectorXd& y) {
        const double residual = Energy(system, y.head(n)) - e0 - (y(n) - y(n + 1));
        worst = std::max(worst, std::abs(residual) / (std::abs(y(n)) + std::abs(y(n + 1))));
      });
  std::printf("DP5(4) %ld steps (%ld rejected); worst |dE - (W - D)| / (|W| + |D|) = %.3e\n",
              stats.accepted_steps, stats.rejected_steps, worst);
  const double w = x(n), d = x(n + 1);
  EXPECT_LT(w, 0.0);  // drag takes energy out
  EXPECT_GT(d, 0.0);  // so do the dampers
  EXPECT_GT(std::abs(d), 1e-3 * std::abs(w));  // both terms matter
  EXPECT_LT(worst, kBalanceRelTol) << "W = " << w << " J, D = " << d << " J";
  RecordProperty("energy_residual_rel", std::to_string(worst));
  RecordProperty("aero_work_J", std::to_string(w));
  RecordProperty("dissipated_J", std::to_string(d));
}

}  // namespace
}  // namespace drogue::core::multibody
