#pragma once
/// @file
/// What a divergence of the 1974 run from the quaternion reference is: for each quantity
/// that diverges (core/compare/divergence.h), one of
/// - a freeze window's: the difference first exceeds its threshold inside a freeze window of
///   the legacy run, from its entry to the first compared row at or after its exit (rows are
///   discrete: a window's effect is first seen at that row); or it exceeds later, does not
///   shrink with the step, and another quantity's divergence started in an earlier window
///   (the state error the window left propagates: a wrong attitude becomes a wrong force,
///   then a wrong velocity and position);
/// - the legacy's step error: rerun at half its step DT1, the legacy's maximum difference
///   shrinks by at least kStepErrorShrink (RK4's error shrinks by 2⁴ = 16 where the solution
///   is smooth; across the drag-area history's kinks and latches — the overinflation at
///   T = 0.61 s on the sample — it converges at first order: measured on the sample, the
///   tension difference shrinks x 4.3 from DT1 = 0.01 to 0.005 s, then x 2.03 and x 2.09;
///   the formulations' own difference does not shrink at all);
/// - the formulation's: what remains (it does not shrink with the legacy's step and neither
///   starts in a window nor follows one that caused a divergence);
/// - unattributed: outside every window when the half-step rerun failed part-way (a truncated
///   rerun's maximum is over a shorter run: its "shrink" means nothing).
/// The rerun at half the step is done only when a quantity diverges outside every window.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "core/compare/divergence.h"

namespace drogue::core::compare {

/// What a quantity's divergence is attributed to.
enum class DivergenceCause { kLegacyStep, kFreezeWindow, kFormulation, kUnattributed };

/// "legacy step error", "freeze window", "formulation", "unattributed".
std::string_view CauseName(DivergenceCause cause);
/// "legacy_step", "freeze_window", "formulation", "unattributed" (JSON, CSV).
std::string_view CauseKey(DivergenceCause cause);

/// Shrink of the legacy's maximum difference at half its step at or above which the
/// divergence is its step error. With a step error S of order p ≥ 1 and a remainder F,
/// M(h) = F + S and M(h/2) = F + S/2ᵖ; at the slowest order, p = 1 (what RK4 shows across a
/// kink or latch of the drag area), M(h)/M(h/2) ≥ 1.5 ⟺ S ≥ 2F: the step error is at least
/// twice the rest (at higher orders the condition is weaker still). A step error alone gives
/// ≥ 2, a formulation difference ≈ 1.
inline constexpr double kStepErrorShrink = 1.5;

/// The attribution of one diverging quantity.
struct QuantityAttribution {
  DivergenceCause cause = DivergenceCause::kFormulation;
  double max = 0;  ///< [SI] the legacy's maximum difference at its step
  /// [SI] at half the step, and max / half_step_max; empty when not rerun (a window's).
  std::optional<double> half_step_max, shrink;
  /// The window it started in, or the earlier window whose divergence it follows (0-based).
  std::optional<std::size_t> window;
  bool follows_window = false;  ///< it started after `window`, as that window's consequence
  /// [s] with kUnattributed: where the half-step rerun failed.
  std::optional<double> half_step_failed_at;
};

/// The attribution of every diverging quantity of a comparison.
struct Attribution {
  double legacy_dt1 = 0;  ///< [s]
  /// Indexed as Quantity; empty for a quantity that agrees or does not apply.
  std::array<std::optional<QuantityAttribution>, kQuantityCount> quantities;
  /// The count of diverging quantities with this cause.
  int Count(DivergenceCause cause) const;
};

/// The window of `d` in which time t falls, [t_enter, t_after] (0-based), if any.
std::optional<std::size_t> WindowContaining(const Divergence& d, double t);

/// Whether a half-step rerun is needed: some quantity diverges outside every window.
bool NeedsHalfStepRun(const Divergence& d);

/// Attributes the divergences of `d` (the legacy at DT1 = legacy_dt1); `half_step` is the
/// divergence of the legacy rerun at DT1/2 against the same reference (null when not run:
/// then every divergence outside a window is the formulation's). `half_step_failed_at` [s]:
/// the rerun failed part-way there (half_step null): those divergences are unattributed.
Attribution AttributeDivergence(const Divergence& d, double legacy_dt1,
                                const Divergence* half_step,
                                std::optional<double> half_step_failed_at = std::nullopt);

}  // namespace drogue::core::compare
