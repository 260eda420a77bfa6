/// The wave-speed figure of docs/riser.md: a snatch wave along a riser of n lumped masses
/// (core/multibody Riser + ExpandRiser) and its arrival time at the far end against the
/// continuum's L0/c, c = √(EA/μ), as n grows.
///
/// The riser of tests/benchmarks/drogue_riser_case.h (L0 = 30 m, EA = 3e6 N, μ = 0.3 kg/m,
/// undamped) lies straight at its rest length between two point masses of 1e9 kg (fixed ends
/// for the riser's loads: 2e4 N moves them by < 1e-9 m in the run), its beads at rest. At
/// t = 0 end b moves away along the riser at V = 10 m/s: in the continuum a step of tension
/// T* = √(EA·μ)·V travels to end a and doubles there on reflection, so the tension of the
/// segment at end a jumps from 0 to 2T* at t = L0/c. The arrival time of the discrete chain
/// is the located time (DP5(4) state event) its end-a segment reaches T* (half the step).
/// Gravity is uniform (it moves every mass alike). Output: a Markdown table on stdout.
/// Run: build/tests/benchmarks/riser_wave_convergence

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/multibody/multibody_system.h"
#include "core/multibody/riser.h"
#include "core/numerics/integrators.h"
#include "tests/benchmarks/drogue_riser_case.h"

using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::models::GravityData;
using drogue::core::numerics::IntegrationStats;
using drogue::core::numerics::StateEvent;

namespace drogue::core::bench {
namespace {

namespace mb = multibody;

constexpr double kEndMass = 1e9;        // [kg] each end (effectively fixed)
constexpr double kPullSpeed = 10.0;     // [m/s] V of end b
constexpr double kTolerance = 1e-11;    // DP5(4) rtol = atol (converged to the digits printed)
constexpr double kRunLimit = 3.0;       // [-] stop by this many L0/c if no arrival

struct Arrival {
  double t_s = 0.0;
  long evaluations = 0;
  bool found = false;
};

Arrival RunWave(int beads) {
  mb::Model model;
  mb::Node end;
  end.kind = mb::Node::Kind::kPointMass;
  end.mass_kg = kEndMass;
  end.name = "a";
  model.nodes.push_back(end);
  end.name = "b";
  model.nodes.push_back(end);
  model.gravity.law = GravityData::Law::kConstant;
  model.gravity.g = 9.81;
  mb::Riser riser;
  riser.name = "riser";
  riser.a = mb::LinkEnd{0, Eigen::Vector3d::Zero()};
  riser.b = mb::LinkEnd{1, Eigen::Vector3d::Zero()};
  riser.law.form = mb::LinkLaw::Form::kLinear;
  riser.law.rest_length_m = kRiserLength;
  riser.law.stiffness_N_per_m = kRiserAxialStiffness / kRiserLength;
  riser.mass_per_length_kg_per_m = kRiserMassPerLength;
  riser.bead_count = beads;
  const mb::ExpandedRiser expanded = mb::ExpandRiser(riser, &model);
  std::vector<mb::NodeInitialState> states(2);
  states[1].p_IBcm_I = Eigen::Vector3d(kRiserLength, 0.0, 0.0);
  mb::PlaceRiserBeads(model, riser, expanded, &states);  // beads at rest (end velocities 0)
  states[1].v_IBcm_I = Eigen::Vector3d(kPullSpeed, 0.0, 0.0);
  const mb::MultibodySystem system(model);
  Eigen::VectorXd x = system.PackState(states);

  const double wave_speed = std::sqrt(kRiserAxialStiffness / kRiserMassPerLength);
  const double front_tension = std::sqrt(kRiserAxialStiffness * kRiserMassPerLength) * kPullSpeed;
  const int end_a_segment = expanded.links.front();
  DormandPrinceOptions options;
  options.rtol = kTolerance;
  options.atol = kTolerance;
  DormandPrince54<mb::MultibodySystem, Eigen::VectorXd> dp(system, options);
  StateEvent<Eigen::VectorXd> arrival;
  arrival.g = [&](double t, const Eigen::VectorXd& y) {
    return system.CalcLink(t, y, end_a_segment).tension_N - front_tension;
  };
  arrival.direction = +1;
  arrival.terminal = true;
  dp.AddEvent(arrival);
  const IntegrationStats s =
      dp.Integrate(0.0, &x, kRunLimit * kRiserLength / wave_speed, {}, [](double, const Eigen::VectorXd&) {});
  Arrival a;
  a.evaluations = s.rhs_evaluations;
  a.found = s.terminated_by_event;
  a.t_s = s.t_final;
  return a;
}

}  // namespace
}  // namespace drogue::core::bench

int main() {
  using namespace drogue::core::bench;
  const double wave_speed = std::sqrt(kRiserAxialStiffness / kRiserMassPerLength);
  const double t_exact = kRiserLength / wave_speed;
  std::printf("c = sqrt(EA/mu) = %.6g m/s, L0/c = %.6g ms\n\n", wave_speed, 1e3 * t_exact);
  std::printf("| beads n | arrival [ms] | error [ms] | relative error | ratio to previous | RHS evaluations |\n");
  std::printf("| ---: | ---: | ---: | ---: | ---: | ---: |\n");
  double previous = 0.0;
  for (int n : {1, 2, 5, 10, 20, 40, 80, 160}) {
    const Arrival a = RunWave(n);
    if (!a.found) {
      std::printf("| %d | (none by %g L0/c) | | | | %ld |\n", n, kRunLimit, a.evaluations);
      continue;
    }
    const double error = a.t_s - t_exact;
    char ratio[32] = "";
    if (previous != 0.0) std::snprintf(ratio, sizeof ratio, "%.2f", previous / error);
    std::printf("| %d | %.5f | %+.5f | %+.2e | %s | %ld |\n", n, 1e3 * a.t_s, 1e3 * error,
                error / t_exact, ratio, a.evaluations);
    previous = error;
  }
  return 0;
}
