#pragma once
/// @file
/// Where a phase's drag areas are not smooth in time, and what the runner does there.
/// - A canopy stage's start (core/multibody/canopy_inflation.h: line stretch, each reefing
///   cutter) needs the canopy's air-relative speed there (t_f = n·D₀/v): the runner ends the
///   integration segment at it and rebuilds the model with the stage begun (BeginDueStages).
/// - An opening's start, overinflation peak and end (fill_s > 0) are kinks: CdS is
///   continuous, its slope jumps, so a step must end there (a DP5(4) stop time) and the steps
///   either side are smooth.
/// - A step (fill_s = 0) is a jump of CdS itself: both steps that meet there evaluate f at
///   the jump time, the one before with the old CdS (DragAreaOpening::At(start) = from) and
///   the one after must see the new, so a jump ends the integration segment and the model is
///   rebuilt with the opening settled to its new value (SettleDragAreaJumps) before the next
///   one starts.

#include <vector>

#include "core/multibody/multibody_model.h"

namespace drogue::core::sequence {

/// The times in (after_s, before_s) where a drag area opening (fill_s > 0) of `model` has a
/// kink (its start, its overinflation peak, its end), ascending, each once; not those of a
/// canopy with apparent mass (segment ends: NextDragAreaChange).
std::vector<double> DragAreaKinks(const multibody::Model& model, double after_s, double before_s);

/// The earliest time after `after_s` where a drag area of `model` jumps (fill_s = 0 and
/// from_m2 ≠ to_m2), a canopy stage begins or the opening of a canopy with apparent mass has a
/// kink; +inf if none.
double NextDragAreaChange(const multibody::Model& model, double after_s);

/// Every canopy of `model` whose next stage has begun by t_s (the last one whose start is
/// ≤ t_s: the stages between are skipped) gets that stage's opening from its CdS at t_s, its
/// fill time n·D₀/v from its air-relative speed in `states` (one per node). Returns whether
/// any changed. Throws RunError naming the canopy when a stage with a fill constant begins
/// at zero air speed (its fill time would be infinite).
bool BeginDueStages(double t_s, const std::vector<multibody::NodeInitialState>& states, multibody::Model* model);

/// Every drag area of `model` that has jumped by t_s (fill_s = 0, start_s ≤ t_s) made
/// constant at its new value, so that At(t_s) is the value after the jump. Returns whether
/// any changed.
bool SettleDragAreaJumps(double t_s, multibody::Model* model);

/// What the runner does where a phase begins or a segment ends at t_s: jumps settled, due
/// stages begun (from the settled CdS), and a stage that is itself a step settled. For a
/// canopy with apparent mass (core/multibody/canopy_apparent_mass.h) also: its opening's
/// kinks end segments rather than steps (NextDragAreaChange, not DragAreaKinks), and at one
/// the opening continues as its next piece begun there, so that dCdS/dt (in ṁ_a) is the
/// piece's own on either side; and where its CdS jumps, its velocity in `states` changes so
/// that canopy + air keep their momentum. Returns whether any drag area or state changed.
bool SettleDragAreas(double t_s, std::vector<multibody::NodeInitialState>* states, multibody::Model* model);

}  // namespace drogue::core::sequence
