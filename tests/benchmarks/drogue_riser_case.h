#pragma once
/// @file
/// A drogue-like pair on a 30 m riser, for the riser speed benchmark (issue 14, item 4):
/// the bodies of the benchmark pair (tests/benchmarks/tethered_pair_case.h, as a
/// multibody::Model by PairModel), the chute given a drag area, and
/// the 2 m tether replaced by a riser of the same material 30 m long, either massless
/// (bead_count 0: one link) or as `bead_count` lumped masses (core/multibody/riser.h).
///
/// The riser's numbers (SI):
/// - EA = 3e6 N: the pair's tether material, k·L0 = 1.5e6 N/m · 2 m (inside the 1e6–1e7 N of
///   nylon/Kevlar risers: EA ≈ breaking load / strain at break, e.g. a 300 kN riser at ~10 %).
/// - Kelvin–Voigt damping (T = EA ε + η ε̇), three levels (RiserDamping): the pair's
///   η = c·L0 = 1e4 N s/m · 2 m = 2e4 N s (over L0 = 30 m the link's c = η/L0 = 667 N s/m;
///   each of the n + 1 segments gets (n+1)·c = η/ℓ, the same material), which overdamps
///   every axial mode of the riser (mode j's decay rate ηk²/2μ, k = jπ/L0, is 365·j² s⁻¹
///   against its 331·j rad/s); a light one, 5 % of critical in the fundamental mode
///   (η = 0.1·μ·ω1/k1² = 0.1·μ·c·L0/π ≈ 906 N s), under which the snatch wave rings; none.
/// - μ = 0.3 kg/m (9 kg over 30 m; multi-ply heavy webbing is 0.1–0.5 kg/m), so the snatch
///   wave runs at √(EA/μ) = 3 162 m/s and crosses the riser in 9.5 ms.
/// - The chute's drag area 50 m² (a drogue of ~10 m diameter at CD ≈ 0.6): ½ρv²·CdS ≈ 6e5 N
///   at 3 km and 165 m/s, about the booster's weight; no riser drag, no booster aero.
/// The chute starts where the pair's does but 28 m higher (so the riser starts stretched by
/// the pair's 0.56 m), every other initial state as the pair's.

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "core/multibody/multibody_model.h"
#include "core/multibody/multibody_system.h"
#include "core/multibody/riser.h"
#include "tests/benchmarks/tethered_pair_case.h"

namespace drogue::core::bench {

constexpr double kRiserLength = 30.0;          // [m] L0
constexpr double kRiserAxialStiffness = 3e6;   // [N] EA
constexpr double kRiserViscosity = 2e4;        // [N s] η of the pair's tether
constexpr double kRiserLightDampingRatio = 0.05;  // [-] ζ of the fundamental, light level
constexpr double kRiserMassPerLength = 0.3;    // [kg/m] μ
constexpr double kChuteDragArea = 50.0;        // [m²] CdS

/// The model and initial state of the drogue-like pair.
struct DrogueRiserCase {
  multibody::Model model;
  multibody::Riser riser;
  Eigen::VectorXd x0;
};

/// The riser's Kelvin–Voigt damping level.
enum class RiserDamping { kNone = 0, kLight = 1, kPair = 2 };

/// [N s] η of a damping level.
inline double RiserViscosity(RiserDamping damping) {
  constexpr double kPi = 3.14159265358979323846;
  switch (damping) {
    case RiserDamping::kNone:
      return 0.0;
    case RiserDamping::kLight: {
      // Mode 1 of the bar between its (heavy) ends: k1 = π/L0, ω1 = c·k1, ζ1 = ηk1/(2μc).
      const double wave_speed = std::sqrt(kRiserAxialStiffness / kRiserMassPerLength);
      return 2.0 * kRiserLightDampingRatio * kRiserMassPerLength * wave_speed * kRiserLength /
             kPi;
    }
    case RiserDamping::kPair:
      return kRiserViscosity;
  }
  return 0.0;
}

/// The case with `bead_count` beads (0: the massless link) and the riser damping `damping`.
inline DrogueRiserCase MakeDrogueRiserCase(int bead_count, RiserDamping damping) {
  namespace mb = multibody;
  DrogueRiserCase c;
  const bench::PairParameters pair = TetheredPairParameters();
  c.model = PairModel(pair, TetheredPairTether());
  c.model.nodes[1].aero.kind = mb::NodeAero::Kind::kDragArea;
  c.model.nodes[1].aero.drag_area = mb::DragAreaOpening{kChuteDragArea, kChuteDragArea, 0.0, 0.0};
  const double pair_rest_length = c.model.links[0].law.rest_length_m;
  c.riser.name = "riser";
  c.riser.a = c.model.links[0].a;
  c.riser.b = c.model.links[0].b;
  c.riser.law.form = mb::LinkLaw::Form::kLinear;
  c.riser.law.rest_length_m = kRiserLength;
  c.riser.law.stiffness_N_per_m = kRiserAxialStiffness / kRiserLength;
  c.riser.law.damping_Ns_per_m = RiserViscosity(damping) / kRiserLength;
  c.riser.mass_per_length_kg_per_m = kRiserMassPerLength;
  c.riser.bead_count = bead_count;
  c.model.links.clear();
  const mb::ExpandedRiser expanded = mb::ExpandRiser(c.riser, &c.model);

  // The pair's initial state, the chute raised by the riser's extra length.
  using Idx = bench::PairStateIndex;
  const bench::PairState x = TetheredPairInitialState();
  std::vector<mb::NodeInitialState> states(2);
  states[0].p_IBcm_I = x.segment<3>(Idx::kPx);
  states[0].v_IBcm_I = x.segment<3>(Idx::kVx);
  states[0].q_IB = Eigen::Quaterniond(x(Idx::kQ0), x(Idx::kQ0 + 1), x(Idx::kQ0 + 2),
                                      x(Idx::kQ0 + 3));
  states[0].w_IB_B = x.segment<3>(Idx::kWx);
  states[1].p_IBcm_I = x.segment<3>(Idx::kPpx) +
                       Eigen::Vector3d(0.0, 0.0, kRiserLength - pair_rest_length);
  states[1].v_IBcm_I = x.segment<3>(Idx::kVpx);
  states[1].q_IB = Eigen::Quaterniond(x(Idx::kQp0), x(Idx::kQp0 + 1), x(Idx::kQp0 + 2),
                                      x(Idx::kQp0 + 3));
  states[1].w_IB_B = x.segment<3>(Idx::kWpx);
  mb::PlaceRiserBeads(c.model, c.riser, expanded, &states);
  c.x0 = mb::MultibodySystem(c.model).PackState(states);
  return c;
}

}  // namespace drogue::core::bench
