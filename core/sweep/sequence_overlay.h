#pragma once
/// @file
/// Where a sweep parameter's value goes in a recovery-sequence case (issue 14): the keys
/// "<table>.<NAME>.<field>" of io::ParseSequenceKey, resolved against the base
/// multibody::SequenceCase and applied to a copy of it. Values are in the case file's units
/// (`units`), converted to SI here.
///
/// What each key sets (an item is found among the initial model's and every event's
/// additions, by its name):
/// - bodies.NAME.mass [mass] > 0: the node's mass;
/// - bodies.NAME.drag_area [area] ≥ 0: the drag area the body starts with (constant until an
///   event's set_drag_area changes it; events.NAME.drag_area disperses those); of a canopy
///   with a [canopy] table (inflation stages, core/multibody/canopy_inflation.h): its
///   full-open CdS;
/// - a canopy's bodies.NAME.diameter [length] > 0 (D₀), bodies.NAME.initial_drag_area [area]
///   ≥ 0 (before line stretch), bodies.NAME.apparent_mass_coefficient ≥ 0 (k_a of the air it
///   carries, core/multibody/canopy_apparent_mass.h), and of its full-open stage bodies.NAME.fill_constant ≥ 0,
///   bodies.NAME.opening_exponent > 0, bodies.NAME.overinflation ≥ 1,
///   bodies.NAME.overinflation_time in (0, 1); of its reefed stage K (from 1, in the order of
///   canopy.reefing) the same four and bodies.NAME.reefingK.drag_area [area] ≥ 0 and
///   bodies.NAME.reefingK.cutter_time [time] ≥ 0 (from line stretch);
/// - links.NAME.stiffness [force/length] > 0: k, a linear law's own (the case file's
///   `stiffness`), or a load–strain table's first-segment slope k = load₁ / (strain₁ · L0),
///   the whole table scaled with it so that it keeps its shape;
/// - links.NAME.rest_length [length] > 0: L0. A linear law keeps its k (T = k·(L − L0), as
///   the case file says); a table keeps its load–strain law (the line's material), so its k
///   changes as 1/L0. Rest lengths are applied before the stiffnesses of the same sample, so
///   a table's drawn stiffness is k at the sample's own rest length whatever the spec order;
/// - links.NAME.damping [force·time/length] ≥ 0: c;
/// - risers.NAME.mass_per_length [mass/length] ≥ 0 (beads > 0 need > 0), and the riser's
///   stiffness, rest_length, damping as for a link: of the whole riser before the run
///   expands it (SequenceCase::initial_risers, or an add_riser action), so its beads and
///   segments follow;
/// - events.NAME.value: the trigger's time [time], altitude [length] or dynamic pressure
///   [pressure] (> 0), by the trigger's kind; events.NAME.delay [time] ≥ 0 of an `after`
///   trigger;
/// - events.NAME.drag_area [area] ≥ 0, events.NAME.fill_time [time] ≥ 0: of the event's one
///   set_drag_area action (a disreef stage).
/// Relations between items (a drag area within a riser's beads, an event before t_end) are
/// the sequence validation's (RunSequence checks before any row).

#include <string>
#include <vector>

#include "core/models/units.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::sweep {

/// One sequence key resolved against the base case.
class SequenceOverlayTarget {
 public:
  /// Resolves `key` against `base` (whose file is in `units`); throws InputError "KEY: …"
  /// naming what the base lacks ("the base case has no link \"x\"", "… event \"e\" has an
  /// altitude trigger: no delay") or a key that is not of a sequence case.
  static SequenceOverlayTarget Resolve(const std::string& key,
                                       const multibody::SequenceCase& base,
                                       units::UnitSystem units);

  const std::string& key() const { return key_; }

  /// Sets the value (case units) in `c`, a copy of the base. Throws InputError "KEY = VALUE:
  /// …" when the value fails the field's sign check or exceeds io::kMaxCaseMagnitude.
  void Apply(multibody::SequenceCase& c, double value) const;

  /// The base case's own value in case units.
  double BaseValue(const multibody::SequenceCase& base) const;

  /// Whether this target is applied in the first pass (rest lengths: see the file comment).
  bool first_pass() const { return field_ == Field::kRestLength; }

 private:
  enum class Field {
    kMass, kDragArea, kStiffness, kDamping, kRestLength, kMassPerLength,
    kTriggerValue, kDelay, kSetDragArea, kFillTime,
    kDiameter, kInitialDragArea, kStageDragArea, kFillConstant, kOpeningExponent,
    kOverinflation, kOverinflationTime, kCutterTime, kApparentMass,
  };
  enum class Item {
    kInitialNode, kAddedNode, kInitialLink, kAddedLink, kInitialRiser, kAddedRiser, kEvent
  };
  /// The node, law, event or action the target names in `c` (SequenceCase, const or not).
  template <typename C> auto& NodeIn(C& c) const;
  template <typename C> auto& RiserIn(C& c) const;
  template <typename C> auto& LawIn(C& c) const;
  template <typename C> auto& EventIn(C& c) const { return c.events[event_]; }
  template <typename C> auto& ActionIn(C& c) const { return c.events[event_].actions[index_]; }
  template <typename C> auto& StageIn(C& c) const { return NodeIn(c).aero.canopy.stages[stage_]; }

  std::string key_;
  Field field_ = Field::kMass;
  Item item_ = Item::kInitialNode;
  std::size_t event_ = 0;   ///< the event holding the action (kAdded*, kEvent)
  std::size_t index_ = 0;   ///< initial node / link / riser index, or the action's in the event
  std::size_t stage_ = 0;   ///< a canopy's stage (kStageDragArea … kCutterTime)
  double to_si_ = 1;        ///< SI = to_si_ × case units
  double force_to_si_ = 1;  ///< SI force = force_to_si_ × case units (the scaled loads' check)
  bool positive_ = false;   ///< the sign check: > 0 (else ≥ 0; a time or altitude: any)
  bool signed_ = false;     ///< any sign (a trigger's time or altitude)
};

/// Resolves every key; the errors name the key.
std::vector<SequenceOverlayTarget> ResolveSequenceTargets(const std::vector<std::string>& keys,
                                                          const multibody::SequenceCase& base,
                                                          units::UnitSystem units);

/// `base` with every target set to its value (values[p] for targets[p]; NaN: left at the
/// base), rest lengths first. Throws InputError "KEY = VALUE: …" when a value is rejected.
multibody::SequenceCase ApplySequenceTargets(const multibody::SequenceCase& base,
                                             const std::vector<SequenceOverlayTarget>& targets,
                                             const std::vector<double>& values);

}  // namespace drogue::core::sweep
