#pragma once
/// @file
/// The peak loads of a sequence run found on the integration itself (issue 22, item 5), not
/// at output rows: every link's (and so every riser segment's) tension and every body's
/// aerodynamic force and body load (SequencePeaks) is sampled at each
/// accepted step's start, middle and end on the DP5(4) dense output, and where the best
/// sample reaches the phase's peak so far and the parabola through the samples has its
/// maximum within the step (±¼ step) the maximum is refined on the dense output around it
/// (Brent's method, boost::math::tools::brent_find_minima); the rows (events' two rows
/// included) are observed too. A peak is kept overall and per phase, a phase being named after the event(s) that
/// began it ("start" for the first; events fired at one instant joined by '+').
///
/// Limits: within one step the load is taken as having at most one maximum near the best of
/// the three samples (a step that the error control makes resolve the motion does); the
/// refinement is as exact as the dense output (4th order, the integration's tolerance) and
/// brackets the time to ~1e-8 of the step.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/multibody/multibody_system.h"

namespace drogue::core::sequence {

/// The largest load of one link (its tension) or body (a force magnitude) over an interval,
/// and when.
struct LoadPeak {
  double tension_N = 0.0;  ///< [N] the load (a link's tension; a body's |force|)
  double t_s = 0.0;        ///< [s] its time (the first, on a plateau)
  bool seen = false;       ///< the link existed in the interval
};

/// The peaks of one phase.
struct PhasePeaks {
  std::string name;             ///< "start", or the event(s) that began it ("a+b")
  double t_begin_s = 0.0;       ///< [s]
  std::vector<LoadPeak> links;  ///< per SequencePeaks::links
  std::vector<LoadPeak> aero;       ///< per SequencePeaks::bodies: |aerodynamic force|
  std::vector<LoadPeak> body_load;  ///< per SequencePeaks::bodies: |body load|
};

/// Every link's and every body's peak, overall and per phase. A body's loads
/// (MultibodySystem::CalcNodeLoads): its aerodynamic force |F_aero| (drag, riser cross-flow,
/// the forebody tables' force; not the carried air's inertia) and its body load |F − W|, the
/// resultant of every external load but its weight (aerodynamics + links: what it carries,
/// m·|a − g| for a body without apparent mass).
struct SequencePeaks {
  std::vector<std::string> links;  ///< every link of the run (ListSequenceNames' order)
  std::vector<LoadPeak> overall;   ///< per link
  /// every body of the run (ListSequenceNames' nodes but the riser beads "R/bead<i>")
  std::vector<std::string> bodies;
  std::vector<LoadPeak> overall_aero;       ///< per body
  std::vector<LoadPeak> overall_body_load;  ///< per body
  std::vector<PhasePeaks> phases;  ///< in time order
};

/// Accumulates a run's peaks as the runner integrates.
class PeakTracker {
 public:
  /// `links`, `bodies`: the names every phase's links and nodes are looked up in.
  PeakTracker(std::vector<std::string> links, std::vector<std::string> bodies);

  /// The phase from t on (its model: SetSystem). `event`: the event that began it; one
  /// fired at the instant another began the present phase joins that phase's name.
  void BeginPhase(const std::string& event, double t);
  /// The system whose links the next observations evaluate (it must outlive them).
  void SetSystem(const multibody::MultibodySystem& system);
  /// The links at one state (a row): their tensions as computed there (one per model link),
  /// and the bodies' loads at x.
  void ObserveLinks(double t, const std::vector<multibody::LinkState>& links, const Eigen::VectorXd& x);
  /// One accepted step [t0, t1]; state_at(t) is the (projected) dense output there.
  void ObserveStep(double t0, double t1,
                   const std::function<Eigen::VectorXd(double)>& state_at);

  const SequencePeaks& peaks() const { return peaks_; }

 private:
  // The channels: model link l is channel l, model node i's aerodynamic force channel
  // L + 2i and its body load L + 2i + 1 (L links).
  void Update(int channel, double load_N, double t);
  // Every channel's load at (t, x).
  void Sample(double t, const Eigen::VectorXd& x, std::vector<double>* loads) const;
  // Channel c's load at (t, x).
  double SampleOne(int channel, double t, const Eigen::VectorXd& x) const;

  SequencePeaks peaks_;
  const multibody::MultibodySystem* system_ = nullptr;
  /// Per channel of system_: its index in peaks_.links (links) or peaks_.bodies, or −1.
  std::vector<int> name_of_;
  int link_count_ = 0;  ///< links of system_
  bool phase_began_by_event_ = false;
  std::vector<double> end_loads_;  ///< [N] per channel at the last step's end
  double end_t_ = 0.0;             ///< [s] that end
  mutable std::vector<multibody::NodeLoads> node_loads_;  ///< scratch of Sample
};

}  // namespace drogue::core::sequence
