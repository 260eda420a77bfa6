#pragma once
/// @file
/// The quasi-static reduction of a beaded riser whose waves have died out (issue 25; the
/// model, its criteria and its limits: docs/riser.md "The quasi-static reduction").
///
/// A reduced riser is its massless link (the riser's own law on the chord between its two
/// attachment points, named after the riser) with its beads' mass carried at its two ends by
/// the lever rule: bead i of n (at the fraction s = i/(n + 1) of the chain) gives (1 − s)·m
/// to end a and s·m to end b, with the same shares of its momentum; a rigid end takes its
/// share at its attachment point (its mass, c.g. and inertia change by the parallel-axis
/// theorem) and the rest of the angular momentum (its ω), so that mass, momentum and angular
/// momentum are those of the beaded riser at the switch. Expanded again, the beads sit on the
/// chord (the massless chain's static shape: every segment at the same strain and rate, so
/// each carries the massless link's tension) moving with the velocity interpolated between
/// the ends' points, the ends give the mass back, and a rigid end's ω takes the angular
/// momentum's difference: the switch back conserves the same three.
///
/// Only risers with both ends attached, at least two beads and at least one rigid end are
/// reduced (a rigid end takes the angular momentum that two point masses cannot).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/multibody/multibody_system.h"
#include "core/sequence/phase_state.h"

namespace drogue::core::sequence {

/// When a riser is reduced and when it is expanded again (docs/riser.md). τ = L0/c is the
/// riser's wave transit time, c = √(EA/μ) with EA the smallest slope of its law (the slowest
/// wave: the longest transit time).
struct RiserReductionCriteria {
  /// Waves died out: every segment's tension within this fraction of their mean.
  double tension_spread = 0.01;
  /// A slow load: |Ṫ|·(transit_times·τ) ≤ load_change·T (T the mean tension): the load
  /// changes by at most 1 % during one transit, so the quasi-static lag (≈ Ṫ·τ/2) is at most
  /// 0.5 % of it, the peak budget of issue 25 (measured on the SRB example: far less, its
  /// risers' axial modes are overdamped; docs/riser.md).
  double load_change = 0.01;
  double transit_times = 1.0;
  /// Both held, with every link of the phase taut, at output rows spanning this many τ.
  double dwell_transit_times = 8.0;
};

/// One riser of a beaded phase that can be reduced, by index in that phase's model.
struct ReducibleRiser {
  std::string name;
  std::vector<int> beads;     ///< node indices, from end a
  std::vector<int> segments;  ///< link indices, from end a
  multibody::LinkEnd a, b;               ///< the riser's ends (first segment's a, last segment's b)
  multibody::LinkLaw law;                ///< of the whole riser (the massless link's)
  double transit_s = 0.0;     ///< [s] τ = L0/c
};

/// The risers of `phase` that can be reduced (both ends attached, ≥ 2 beads, a rigid end).
std::vector<ReducibleRiser> FindReducibleRisers(const PhaseState& phase);

/// [kg m/s] Σ m v and [kg m²/s] Σ m p × v + R_IB I ω (about the inertial origin) of a phase.
Eigen::Vector3d CalcPhaseMomentum(const PhaseState& phase);
Eigen::Vector3d CalcPhaseAngularMomentum(const PhaseState& phase);

/// A beaded phase with some of its risers reduced, and the way back.
class ReducedRisers {
 public:
  /// Reduces `risers` (FindReducibleRisers of `beaded`, all of them) of `beaded`.
  ReducedRisers(const PhaseState& beaded, std::vector<ReducibleRiser> risers);

  /// The reduced phase at the switch.
  const PhaseState& reduced() const { return reduced_; }
  /// The beaded phase the reduction began from (its model is the one expanded to).
  const PhaseState& beaded() const { return beaded_; }
  const std::vector<ReducibleRiser>& risers() const { return risers_; }

  /// The beaded phase at the reduced phase's node states `reduced_nodes` (the switch back,
  /// and the rows and peaks of a reduced phase).
  PhaseState Expand(const std::vector<multibody::NodeInitialState>& reduced_nodes) const;
  /// Expand's node states only, into *beaded_nodes (resized; its capacity reused): the rows'
  /// and peak samples' expansion, which copies no model.
  void ExpandNodes(const std::vector<multibody::NodeInitialState>& reduced_nodes,
                   std::vector<multibody::NodeInitialState>* beaded_nodes) const;

 private:
  // Of each end that carries lumped mass: the node in the beaded and the reduced model, the
  // mass, and (a rigid end) its c.g. shift d [m] in body axes (reduced c.g. = beaded + R·d).
  struct Lump {
    int beaded_node = -1, reduced_node = -1;
    double mass_kg = 0.0;
    Eigen::Vector3d d_B{Eigen::Vector3d::Zero()};
  };

  PhaseState beaded_;
  std::vector<ReducibleRiser> risers_;
  PhaseState reduced_;
  std::vector<int> reduced_of_;  // per beaded node: its reduced node, or −1 (a bead)
  std::vector<Lump> lumps_;
  int spin_node_ = -1;           // the beaded node (rigid) that takes the angular momentum
};

/// The links of `model` joined through links to any of `nodes` (its connected part): the ones
/// whose stretch or slack can load those nodes.
std::vector<int> FindJoinedLinks(const multibody::Model& model, const std::vector<int>& nodes);

/// The settled test on a beaded phase: every reducible riser's segment tensions within
/// tension_spread of their mean and of the tension of the chord between its ends (the reduced
/// riser's), that tension changing slowly (load_change), every segment taut (another link's
/// stretch or slack ends the reduced phase: FindJoinedLinks). `system` is the phase's.
bool RisersSettled(const multibody::MultibodySystem& system, const std::vector<ReducibleRiser>& risers,
                   const RiserReductionCriteria& criteria, double t, const Eigen::VectorXd& x);

/// [N/s] Ṫ of `link` at (t, x): the tension's derivative along the motion ẋ = f(t, x)
/// (a central difference over ±1e-7 s).
double CalcTensionRate(const multibody::MultibodySystem& system, int link, double t, const Eigen::VectorXd& x);

}  // namespace drogue::core::sequence
