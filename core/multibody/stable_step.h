#pragma once
/// @file
/// How short an explicit integrator's step must be on a multibody::Model: an estimate of
/// the largest |λ| of its links' linearized motion (the modes of a beaded riser, a stiff
/// line on a light body), from the links' stiffness and damping and the masses they join,
/// so that a run's work can be bounded before it starts (core/sequence/sequence_work.h).
///
/// Each taut link adds a spring k (the law's largest slope: kLinear k; kTable the steepest
/// table segment, EA/L0) and a damper c between its ends. On M⁻¹K, Gershgorin's theorem
/// bounds every ω² by max over nodes of 2·Σk/m (the node's links' k, its mass), and on M⁻¹C
/// every damping rate by 2·Σc/m, and the rate is |λ| of λ² + γλ + ω² = 0 with the node's
/// two bounds (ω while γ ≤ 2ω). On a riser of n beads (m = μL0/(n+1), k_seg = (n+1)k,
/// c_seg = (n+1)c) that is the chain's highest mode, neighbouring beads in opposition:
/// ω = 2c_w/ℓ (c_w = √(EA/μ) the wave speed, ℓ = L0/(n+1) — the CFL bound) and
/// γ = 4(n+1)²c/(μL0), docs/riser.md's overdamped rate; elsewhere an estimate, ω high by at
/// most √(2·links at the node). A rigid body's end moves with the effective mass
/// 1/(1/m + r²/I_min) at its farthest attachment r (its rotation about the c.g.).
/// Aerodynamic stiffness is not counted (small beside the links').

#include <string>

#include "core/multibody/multibody_model.h"

namespace drogue::core::multibody {

/// The largest |h·λ| at which DP5(4) (core/numerics/integrators.h) is stable along any ray
/// of the left half-plane: its stability function R(z) = 1 + z·bᵀ(I − zA)⁻¹𝟙 from the
/// tableau has |R| ≤ 1 out to 3.31 on the negative real axis and at most 3.40 in any
/// direction (scanned every degree from 90° to 180°); along the imaginary axis |R| exceeds 1
/// slightly from 1.0 on and by 75 % at 3.3. No stable step is longer than 3.4/|λ|, so
/// (t_end − t0)·|λ|/3.4 estimates a run's fewest steps whatever its tolerances.
inline constexpr double kDormandPrinceStabilityRadius = 3.4;

/// The fastest link mode of a model (FindFastestLinkMode).
struct FastestLinkMode {
  double rate_per_s = 0.0;   ///< [1/s] |λ| of the mode of omega and gamma; 0 without links
  double omega_rad_s = 0.0;  ///< [rad/s] the stiffness bound √(2Σk/m) at `node`
  double gamma_per_s = 0.0;  ///< [1/s] the damping bound 2Σc/m at `node`
  int node = -1;             ///< the node where the bound is largest (−1: no link)
};

/// The Gershgorin bound of the file comment over every node of `model` (valid: masses > 0).
FastestLinkMode FindFastestLinkMode(const Model& model);

/// [1/s] |λ| of the larger root of λ² + γλ + ω² = 0 (a mode of natural frequency ω and
/// damping rate γ).
double CalcModeRate(double omega_rad_s, double gamma_per_s);

/// [N/m] A link law's largest stiffness: k (kLinear) or the steepest table slope over L0.
double LinkLawMaxStiffness(const LinkLaw& law);

}  // namespace drogue::core::multibody
