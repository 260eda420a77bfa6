#pragma once
/// @file
/// A recovery sequence (issue 14): an initial tree of bodies and links, and events that add,
/// release or change them during one run — line stretch of a pilot extracting the drogue,
/// disreef stages, drogue release, deployment of a main cluster on a confluence. Each event
/// has a trigger (time, altitude, dynamic pressure, a link reaching its rest length, or
/// another event plus a delay), located exactly by the adaptive integrator (DP5(4) event
/// location on the dense output); the run is a chain of phases, each an immutable
/// multibody::Model, and the event times go to the run summary and the CSV.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/multibody/multibody_model.h"

namespace drogue::core::sequence {

/// When an event fires. Located as the first root after the previous phase began (or at the
/// time itself for kTime / kAfterEvent, which are scheduled stop times).
struct Trigger {
  enum class Kind {
    kTime,             ///< t = time_s
    kAltitude,         ///< node's c.g. altitude falls through value (Z, m)
    kDynamicPressure,  ///< node's ½ρ|u|² crosses value [Pa] (direction +1 rising, −1 falling)
    kLinkStretch,      ///< link's length reaches its rest length (line stretch), rising
    kAfterEvent,       ///< delay_s after the event named `event` fired
  };
  Kind kind = Kind::kTime;
  double value = 0.0;     ///< [s] kTime; [m] kAltitude; [Pa] kDynamicPressure
  int direction = -1;     ///< kDynamicPressure: +1 rising through value, −1 falling
  std::string node;       ///< kAltitude, kDynamicPressure
  std::string link;       ///< kLinkStretch
  std::string event;      ///< kAfterEvent
  double delay_s = 0.0;   ///< kAfterEvent, ≥ 0
};

/// What an event does, applied in order at the event time.
struct Action {
  enum class Kind {
    kAddNode,        ///< `node` appears, placed at the attachment `at` of an existing node
                     ///< plus `offset_I` [m], moving with that point of the host (ω × r
                     ///< included), attitude `q_IB` (or the host's when
                     ///< `attitude_from_host`), host's ω; `carried`: a pack whose mass
                     ///< (and inertia) leave the host there
    kAddLink,        ///< `link` (ends by node name, resolved when added)
    kAddRiser,       ///< `riser` expanded into beads placed along the chord between its ends
    kRemoveLink,     ///< the link named `name` is released; a riser with beads is cut at
                     ///< the end away from `kept_by` (default its end b keeps it), its
                     ///< beads and other segments staying with that side
    kRemoveNode,     ///< the node `name` and every link to it leave the run
    kSetDragArea,    ///< node `name`'s CdS ramps from its present value to `drag_area_m2`
                     ///< over `fill_s` (disreef; a fill_s = 0 step)
    kStartInflation,  ///< canopy `name`'s line stretch: its first stage begins, its reefing
                      ///< cutter timers start (core/multibody/canopy_inflation.h)
  };
  Kind kind = Kind::kSetDragArea;
  std::string name;
  multibody::Node node;
  std::string at_node;                 ///< kAddNode: the host
  /// [m] host point from its c.g. as the case gives the host (before any pack left it:
  /// PhaseState::p_BrefBcm_B); so are the host points of link and riser ends.
  Eigen::Vector3d at_point_B{Eigen::Vector3d::Zero()};
  Eigen::Vector3d offset_I{Eigen::Vector3d::Zero()};    ///< [m]
  bool attitude_from_host = true;
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};
  /// kAddLink / kAddRiser: ends given by node names (resolved to indices when applied).
  std::string end_a_node, end_b_node;
  multibody::Link link;    ///< kAddLink (link.a.node / link.b.node ignored: the names above)
  multibody::Riser riser;  ///< kAddRiser (likewise)
  /// kAddNode: the node is a pack the host carried at the point it appears at: its mass (a
  /// point mass's, or a rigid body's with its inertia about its c.g.) leaves the host, whose
  /// mass, c.g. and inertia change by the parallel-axis theorem; total mass, momentum and
  /// angular momentum are unchanged. False: the node is new mass (the run's mass grows).
  bool carried = false;
  /// kAddRiser: the body that carried the riser stowed (empty: none, the beads are new
  /// mass): each bead's mass leaves it at the bead's point, moving with that point.
  std::string carried_by;
  /// kRemoveLink of a riser with beads: the end node that keeps it (empty: end b's).
  std::string kept_by;
  double drag_area_m2 = 0.0;  ///< kSetDragArea
  double fill_s = 0.0;        ///< kSetDragArea, ≥ 0
};

/// A named event: trigger and actions. Each event fires at most once.
struct Event {
  std::string name;
  Trigger trigger;
  std::vector<Action> actions;
};

/// A whole sequence case.
struct SequenceCase {
  std::string title;
  multibody::Model initial;                             ///< the first phase (risers already expanded)
  std::vector<multibody::NodeInitialState> initial_state;  ///< one per initial node
  /// Risers of the first phase not yet expanded (ends: node indices of `initial`): the run
  /// expands them (ExpandRiser, beads on the chord) after `initial`'s nodes and links, and
  /// knows them as risers, so that kRemoveLink of the riser's name releases all of it. A
  /// riser expanded by the reader into `initial` is a set of plain links and nodes.
  std::vector<multibody::Riser> initial_risers;
  std::vector<Event> events;
  double t0_s = 0.0;
  double t_end_s = 0.0;          ///< > t0
  double output_interval_s = 0.01;  ///< rows every this [s], plus a row at each event
  double floor_altitude_m = -1e30;  ///< the run ends when the first node's c.g. falls to it
  /// What initial.case_1974 (the 1974 pair's laws of law_1974 bodies and links) points at,
  /// owned here and shared by the copies of the case; null without them.
  std::shared_ptr<const multibody::QuaternionModel> case_1974_model;
};

/// One fired event, as the run summary and the CSV report it.
struct EventRecord {
  std::string name;
  double time_s = 0.0;  ///< located time
  std::string trigger;  ///< e.g. "altitude of booster fell to 3000 m"
};

}  // namespace drogue::core::sequence
