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
/// - of a canopy on the 1974 law (canopy.law = "1974"), its items under their case-file names:
///   bodies.NAME.CCAP0 > 0, TR0–TR3 [time] ≥ 0, SPR0–SPR3 [area] ≥ 0, PCT01–PCT03 ≥ 0,
///   POROS > 0, initial_drag_area [area] ≥ 0 and, with OPAM, AMAX1, AMAX2, AMAY1, AMAY2
///   [mass], DSX1, DSX2, DSY1, DSY2, LS, DP [length], WTC, WTL [force] > 0. A sample's items
///   of one canopy are set together, then its stages rebuilt with the case reader's checks
///   (multibody::BuildStages1974): a value the reader would refuse fails the sample with the
///   reader's reason. The full-open CdS follows CCAP0 × the last stage's SPR (the file's
///   drag_area must equal it; here it is derived). The other law's keys (drag_area,
///   fill_constant …, reefingK.*) are refused on such a canopy, its items on any other body;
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

#include <optional>
#include <string>
#include <vector>

#include "core/models/units.h"
#include "core/multibody/canopy_1974_schedule.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::sweep {

/// One sequence key resolved against the base case.
class SequenceOverlayTarget {
 public:
  /// Resolves `key` against `base` (whose file is in `units`); throws InputError "KEY: …"
  /// naming what the base lacks ("the base case has no link \"x\"", "… event \"e\" has an
  /// altitude trigger: no delay") or a key that is not of a sequence case.
  static SequenceOverlayTarget Resolve(const std::string& key,
                                       const sequence::SequenceCase& base,
                                       models::units::UnitSystem units);

  const std::string& key() const { return key_; }

  /// Sets the value (case units) in `c`, a copy of the base. Throws InputError "KEY = VALUE:
  /// …" when the value fails the field's sign check or exceeds io::kMaxCaseMagnitude.
  void Apply(sequence::SequenceCase& c, double value) const;

  /// The base case's own value in case units.
  double BaseValue(const sequence::SequenceCase& base) const;

  /// Whether this target is applied in the first pass (rest lengths: see the file comment).
  bool first_pass() const { return field_ == Field::kRestLength; }

  /// Sets the value like Apply but leaves a 1974 canopy's stages to RebuildCanopy1974
  /// (ApplySequenceTargets sets every key of a sample before it rebuilds, so that TR1 and TR2
  /// drawn together are checked as a pair, not one at a time).
  void Set(sequence::SequenceCase& c, double value) const;
  /// Whether the target sets a 1974 canopy's item (or its initial_drag_area): its stages
  /// follow, rebuilt by RebuildCanopy1974.
  bool sets_canopy_1974() const { return canopy_1974_; }
  /// The 1974 item the target sets ("SPR1", "initial_drag_area" …; empty for another key).
  const std::string& item_1974() const { return item_1974_; }
  /// Whether `other` names the same body as this target.
  bool same_body(const SequenceOverlayTarget& other) const {
    return item_ == other.item_ && event_ == other.event_ && index_ == other.index_;
  }
  /// Rebuilds the stages of the 1974 canopy the target's body carries in `c` from its items
  /// (multibody::BuildStages1974, the reader's checks); the refusal, if any.
  std::optional<multibody::Canopy1974Refusal> RebuildCanopy1974(sequence::SequenceCase& c) const;

 private:
  enum class Field {
    kMass, kDragArea, kStiffness, kDamping, kRestLength, kMassPerLength,
    kTriggerValue, kDelay, kSetDragArea, kFillTime,
    kDiameter, kInitialDragArea, kStageDragArea, kFillConstant, kOpeningExponent,
    kOverinflation, kOverinflationTime, kCutterTime, kApparentMass, kItem1974,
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
  /// The 1974 item's value (SI; WTC and WTL as masses) in the canopy's law_1974.
  template <typename C> auto& Item1974In(C& c) const;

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
  bool canopy_1974_ = false;  ///< the body is a 1974-law canopy whose stages the key moves
  std::string item_1974_;     ///< the 1974 item (kItem1974; "initial_drag_area" on such a canopy)
};

/// Resolves every key; the errors name the key.
std::vector<SequenceOverlayTarget> ResolveSequenceTargets(const std::vector<std::string>& keys,
                                                          const sequence::SequenceCase& base,
                                                          models::units::UnitSystem units);

/// `base` with every target set to its value (values[p] for targets[p]; NaN: left at the
/// base), rest lengths first. Throws InputError "KEY = VALUE: …" when a value is rejected.
sequence::SequenceCase ApplySequenceTargets(const sequence::SequenceCase& base,
                                             const std::vector<SequenceOverlayTarget>& targets,
                                             const std::vector<double>& values);

}  // namespace drogue::core::sweep
