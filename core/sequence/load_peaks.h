#pragma once
/// @file
/// The peak loads of a sequence run found on the integration itself (issue 22, item 5), not
/// at output rows: every link's (and so every riser segment's) tension is sampled at each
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

namespace drogue::core::multibody {

/// The largest tension of one link over an interval, and when.
struct LoadPeak {
  double tension_N = 0.0;  ///< [N]
  double t_s = 0.0;        ///< [s] its time (the first, on a plateau)
  bool seen = false;       ///< the link existed in the interval
};

/// The peaks of one phase.
struct PhasePeaks {
  std::string name;             ///< "start", or the event(s) that began it ("a+b")
  double t_begin_s = 0.0;       ///< [s]
  std::vector<LoadPeak> links;  ///< per SequencePeaks::links
};

/// Every link's peak, overall and per phase.
struct SequencePeaks {
  std::vector<std::string> links;  ///< every link of the run (ListSequenceNames' order)
  std::vector<LoadPeak> overall;   ///< per link
  std::vector<PhasePeaks> phases;  ///< in time order
};

/// Accumulates a run's peaks as the runner integrates.
class PeakTracker {
 public:
  /// `links`: the names every phase's links are looked up in.
  explicit PeakTracker(std::vector<std::string> links);

  /// The phase from t on (its model: SetSystem). `event`: the event that began it; one
  /// fired at the instant another began the present phase joins that phase's name.
  void BeginPhase(const std::string& event, double t);
  /// The system whose links the next observations evaluate (it must outlive them).
  void SetSystem(const MultibodySystem& system);
  /// The links at one state (a row): their tensions as computed there (one per model link).
  void ObserveLinks(double t, const std::vector<LinkState>& links);
  /// One accepted step [t0, t1]; state_at(t) is the (projected) dense output there.
  void ObserveStep(double t0, double t1,
                   const std::function<Eigen::VectorXd(double)>& state_at);

  const SequencePeaks& peaks() const { return peaks_; }

 private:
  void Update(int link, double tension_N, double t);

  SequencePeaks peaks_;
  const MultibodySystem* system_ = nullptr;
  std::vector<int> name_of_;  ///< per model link of system_: its index in peaks_.links, or −1
  bool phase_began_by_event_ = false;
  std::vector<double> end_tensions_;  ///< [N] per model link at the last step's end
  double end_t_ = 0.0;                ///< [s] that end
};

}  // namespace drogue::core::multibody
