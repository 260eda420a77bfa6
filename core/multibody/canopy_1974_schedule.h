#pragma once
/// @file
/// A canopy's stages from its 1974 items (canopy.law = "1974", issue 22 item 3): the one
/// check and derivation the case reader (core/io/toml_sequence.cc) and a sweep that sets an
/// item (core/sweep/sequence_overlay.cc) both apply, so a swept value the reader would refuse
/// is refused with the reader's reason.

#include <optional>
#include <string>

#include "core/multibody/canopy_inflation.h"

namespace drogue::core::multibody {

/// Why the 1974 items are refused: the item to blame ("law" for the schedule as a whole, as
/// the pair's ValidateInflationParams words it; "TRk", "initial_drag_area", "OPAM") and the
/// reason, worded to follow "ITEM = VALUE: ".
struct Canopy1974Refusal {
  std::string item;
  std::string why;
};

/// Rebuilds `canopy`'s stages (and law_1974's derived line-stretch CdS and porosity) from
/// law_1974's items — drag_coefficient (CCAP0), schedule (TR0–3, SPR0–3, PCT01–03, POROS) and,
/// with OPAM, mass_model->params — and the bag's CdS `initial_m2` before line stretch: SPR0
/// until TR0 (when TR0 > 0), then each stage k whose interval (TR(k−1), TRk] is not empty;
/// the mass model is derived again from its params. Returns the first refusal (the canopy is
/// then left part-built), nullopt when the items hold. The items' own signs are the caller's
/// (the reader's Quantity checks, the sweep's).
std::optional<Canopy1974Refusal> BuildStages1974(CanopyInflation* canopy, double initial_m2);

}  // namespace drogue::core::multibody
