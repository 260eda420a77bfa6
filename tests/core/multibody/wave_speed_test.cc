/// A snatch wave along a riser with its own mass travels at c = √(EA/μ): a riser of EA, μ,
/// L, one end held by a very heavy node and the other pulled at constant speed v0 from t = 0,
/// carries a tension step EA·v0/c; it reaches the held end at L/c, where the fixed end
/// reflects it and the local tension rises to twice the step. Measured: the arrival time at
/// the held end (first crossing of half that local rise, i.e. of EA·v0/c) against L/c for
/// n = 5, 10, 20, 40 beads, and the step's amplitude mid-riser and at the held end.

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/multibody/multibody_system.h"
#include "core/multibody/riser.h"
#include "core/numerics/integrators.h"

using drogue::core::multibody::ExpandRiser;
using drogue::core::multibody::ExpandedRiser;
using drogue::core::models::GravityData;
using drogue::core::multibody::LinkEnd;
using drogue::core::multibody::LinkLaw;
using drogue::core::multibody::Model;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeInitialState;
using drogue::core::multibody::PlaceRiserBeads;
using drogue::core::multibody::Riser;
using drogue::core::numerics::Rk4Step;

namespace drogue::core::multibody {
namespace {

constexpr double kEA = 2.0e5;       // [N] axial stiffness
constexpr double kMu = 0.05;        // [kg/m]
constexpr double kLength = 20.0;    // [m]
constexpr double kPullSpeed = 2.0;  // [m/s] v0
constexpr double kEndMass = 1e9;    // [kg] the ends: a held node and a driven one
const double kWaveSpeed = std::sqrt(kEA / kMu);          // [m/s] c = 2000 m/s
const double kArrival = kLength / kWaveSpeed;            // [s] L/c = 10 ms
const double kStepTension = kEA * kPullSpeed / kWaveSpeed;  // [N] EA·v0/c = 200 N

/// n = 40: a chain of lumped masses is dispersive: its front spreads over a few segments and
/// the half-height crossing lags L/c (measured 1.6 % at n = 40, 4.5 % at n = 5).
constexpr double kArrivalRelTolAt40 = 0.03;
/// Plateau means (over windows between the front and its reflection) against the analytic
/// step: the ringing behind the front averages out to within 0.7 % (measured) at n = 40.
constexpr double kAmplitudeRelTol = 0.05;

struct WaveRun {
  double arrival_s = 0.0;           ///< first time the held-end tension reaches kStepTension
  double mid_plateau_N = 0.0;       ///< mean mid-riser tension over [0.7, 1.3]·L/c
  double held_plateau_N = 0.0;      ///< mean held-end tension over [1.2, 1.8]·L/c
};

WaveRun RunWave(int beads) {
  Model m;
  Node end;
  end.kind = Node::Kind::kPointMass;
  end.mass_kg = kEndMass;
  end.name = "held";
  m.nodes.push_back(end);
  end.name = "driven";
  m.nodes.push_back(end);
  m.gravity.law = GravityData::Law::kConstant;
  m.gravity.g = 0.0;
  Riser riser;
  riser.name = "riser";
  riser.a = LinkEnd{0, Eigen::Vector3d::Zero()};
  riser.b = LinkEnd{1, Eigen::Vector3d::Zero()};
  riser.law.form = LinkLaw::Form::kLinear;
  riser.law.stiffness_N_per_m = kEA / kLength;
  riser.law.rest_length_m = kLength;
  riser.mass_per_length_kg_per_m = kMu;
  riser.bead_count = beads;
  const ExpandedRiser parts = ExpandRiser(riser, &m);
  std::vector<NodeInitialState> s(2);
  s[1].p_IBcm_I = Eigen::Vector3d(kLength, 0.0, 0.0);  // straight, at its rest length
  s[1].v_IBcm_I = Eigen::Vector3d(kPullSpeed, 0.0, 0.0);
  PlaceRiserBeads(m, riser, parts, &s);
  for (int b : parts.beads) s[static_cast<std::size_t>(b)].v_IBcm_I.setZero();  // at rest
  const MultibodySystem system(m);
  Eigen::VectorXd x = system.PackState(s);

  // A segment's transit time ℓ/c; RK4 well inside its stability limit for ω = 2c/ℓ.
  const double transit = kArrival / (beads + 1);
  const double h = transit / 20.0;
  const int held = parts.links.front();
  const int mid = parts.links[parts.links.size() / 2];
  WaveRun r;
  double previous = 0.0;
  int mid_count = 0, held_count = 0;
  for (int i = 0; static_cast<double>(i) * h < 1.8 * kArrival; ++i) {
    const double t = static_cast<double>(i) * h;
    Rk4Step(system, t, h, &x);
    const double t1 = t + h;
    const double tension = system.CalcLink(t1, x, held).tension_N;
    if (r.arrival_s == 0.0 && tension >= kStepTension) {  // linear between the two steps
      r.arrival_s = t + h * (kStepTension - previous) / (tension - previous);
    }
    previous = tension;
    if (t1 >= 0.7 * kArrival && t1 <= 1.3 * kArrival) {
      r.mid_plateau_N += system.CalcLink(t1, x, mid).tension_N;
      ++mid_count;
    }
    if (t1 >= 1.2 * kArrival) {
      r.held_plateau_N += tension;
      ++held_count;
    }
  }
  r.mid_plateau_N /= mid_count;
  r.held_plateau_N /= held_count;
  return r;
}

TEST(MultibodyWaveSpeed, ArrivalAtLOverCConvergesAsBeadsAreAdded) {
  double previous_error = 1e9;
  for (int beads : {5, 10, 20, 40}) {
    const WaveRun r = RunWave(beads);
    const double error = std::abs(r.arrival_s - kArrival) / kArrival;
    std::printf("n = %2d: arrival %.6f ms (L/c %.6f ms), error %.4f %%; plateaus %.2f N mid, "
                "%.2f N held (step %.2f N)\n",
                beads, 1e3 * r.arrival_s, 1e3 * kArrival, 100.0 * error, r.mid_plateau_N,
                r.held_plateau_N, kStepTension);
    EXPECT_LT(error, previous_error) << beads << " beads";
    previous_error = error;
    if (beads == 40) {
      EXPECT_LT(error, kArrivalRelTolAt40);
      EXPECT_NEAR(r.mid_plateau_N, kStepTension, kAmplitudeRelTol * kStepTension);
      EXPECT_NEAR(r.held_plateau_N, 2.0 * kStepTension, kAmplitudeRelTol * 2.0 * kStepTension);
    }
    RecordProperty("arrival_error_n" + std::to_string(beads), std::to_string(error));
  }
}

}  // namespace
}  // namespace drogue::core::multibody
