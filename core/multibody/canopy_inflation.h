#pragma once
/// @file
/// How a canopy's drag area opens in time (issue 22 item 3): the parametrization recovery
/// analysts use today (CPAS/DSS style; docs/inflation.md gives the shapes, their sources and
/// limits). A canopy is a schedule of stages — reefed stages, each ended by its reefing cutter
/// a given time after line stretch, then the full-open stage — and each stage opens by the
/// power law with optional overinflation (DragAreaOpening) over its fill time t_f = n·D₀/v,
/// n the stage's fill constant, D₀ the canopy's nominal diameter, v its air-relative speed
/// when the stage begins. The model holds the opening in progress; the sequence runner begins
/// each stage at its start time (core/sequence/drag_area_steps.h), where it knows v.

#include <limits>
#include <optional>
#include <vector>

#include "core/models/added_mass.h"
#include "core/models/parachute_inflation.h"

namespace drogue::core::multibody {

/// The opening of one stage: CdS from `from_m2` (the canopy's CdS when the stage begins, at
/// `start_s`) to `to_m2` (the stage's steady CdS) over the fill time `fill_s`. With
/// τ = t − start_s, k = overinflation and t_p = overinflation_fraction·fill_s:
///   k = 1:  CdS = from + (to − from)·(τ/fill)^exponent          0 ≤ τ ≤ fill
///   k > 1:  CdS = from + (k·to − from)·(τ/t_p)^exponent         0 ≤ τ ≤ t_p (the peak k·to)
///           CdS = k·to + (to − k·to)·(τ − t_p)/(fill − t_p)     t_p ≤ τ ≤ fill (back to to)
/// and `from_m2` before (and at) start_s, `to_m2` after start_s + fill_s. fill_s = 0 is a
/// step at start_s (which the runner must end a phase on). exponent = 1 and k = 1 is the
/// linear ramp of a set_drag_area action.
struct DragAreaOpening {
  double from_m2 = 0.0;   ///< [m²] CdS before and at start_s
  double to_m2 = 0.0;     ///< [m²] CdS from start_s + fill_s on (the stage's steady CdS)
  double start_s = 0.0;   ///< [s]
  double fill_s = 0.0;    ///< [s] t_f ≥ 0
  double exponent = 1.0;  ///< the opening-profile exponent, > 0
  double overinflation = 1.0;           ///< k ≥ 1: peak CdS = k·to_m2 (1: none)
  double overinflation_fraction = 1.0;  ///< t_p/t_f, in (0, 1) when k > 1 (unused at k = 1)
  /// The 1974 program's overinflation PCT0 (SUBR labels 195, 197; core/models/
  /// parachute_inflation.h), with exponent 2 and k = 1: after the fill CdS keeps the growth's
  /// final slope 2·(to − from)/fill up to to + PCT0·(to − from), reached PCT0·fill/2 later,
  /// and comes back to `to` at the same slope. 0: none.
  double overinflation_1974 = 0.0;

  /// CdS [m²] at time t [s].
  double At(double t) const;
  /// dCdS/dt [m²/s] at time t [s]: the slope of the piece that holds just after t at
  /// start_s (the opening begins there, a segment start), just before t elsewhere (a step
  /// ending at a kink sees the piece it integrated over); 0 outside the fill and for a step.
  double Rate(double t) const;
  /// Whether CdS jumps at start_s (fill_s = 0 and from ≠ to).
  bool IsJump() const { return !(fill_s > 0.0) && from_m2 != to_m2; }
  /// The times where CdS is continuous but its slope jumps (the start, the overinflation
  /// peak, the end of the fill), ascending; none for a step or a constant.
  std::vector<double> Kinks() const;
  /// The 1974 overinflation's triangle that follows the growth (overinflation_1974 > 0) as
  /// an opening of its own, begun at the end of the fill: from = to = `to`, peak
  /// to + PCT0·(to − from) halfway through PCT0·fill, exponent 1.
  DragAreaOpening OverinflationTriangle1974() const;
};

/// One stage of a canopy's schedule.
struct CanopyStage {
  double drag_area_m2 = 0.0;  ///< [m²] the stage's steady CdS
  double fill_constant = 0.0;  ///< n ≥ 0: t_f = n·D₀/v at the stage's start (0: a step)
  double exponent = 1.0;      ///< DragAreaOpening::exponent
  double overinflation = 1.0;            ///< DragAreaOpening::overinflation
  double overinflation_fraction = 1.0;   ///< DragAreaOpening::overinflation_fraction
  /// [s] from line stretch: the reefing cutter that ends this stage (the next begins at the
  /// latest cutter time so far); +inf for the last (full-open) stage.
  double cutter_time_s = std::numeric_limits<double>::infinity();
  /// The 1974 law only (CanopyInflation::Law::k1974): PCT0 of the stage, and whether the
  /// stage inflates (the 1974 ΔS = SPRU − SPRL > 0; else its CdS is reached at once).
  double overinflation_1974 = 0.0;
};

/// The 1974 program's inflation law for one canopy (NASA-CR-120261 SUBR; core/models/
/// parachute_inflation.h), in drag area: CdS = CCAP0·SP, SP its reference area. Each stage
/// grows quadratically from SPRL to SPRU over TFI = K·√(SPRU − SPRL)·POROS/XPBDI, XPBDI the
/// canopy's air-relative speed at the stage's start (the 1974 XPBD latched at TOTRk), then
/// overinflates by PCT0 (DragAreaOpening::overinflation_1974). Apparent mass: the 1974 MPAL
/// of the decelerator's mass model (OPAM), isotropic (canopy_apparent_mass.h).
struct Canopy1974 {
  double drag_coefficient = 0.0;  ///< [-] CCAP at α = 0 (CCAP0): CdS = CCAP0·SP
  /// [m²] CCAP0·SPR0, the CdS at line stretch (the first stage's SPRL; before line stretch
  /// the canopy in its bag has CanopyInflation's initial CdS, and steps to this there).
  double line_stretch_drag_area_m2 = 0.0;
  double porosity = 0.0;          ///< [-] POROS
  double fill_time_constant = models::kLegacyFillTimeConstant;  ///< [-] K of TFI (reconstructed)
  /// The items as the case gives them (SI): TR0–3, SPR0–3 (reference areas), PCT01–03, POROS.
  /// The stages, line_stretch_drag_area_m2 and porosity follow from them (BuildStages1974,
  /// canopy_1974_schedule.h), so a sweep that sets an item rebuilds those.
  models::InflationParams schedule;
  /// The decelerator's mass model (the pair's [decelerator] items) when OPAM: MPAL, DMD.
  std::optional<models::DeceleratorMassModel> mass_model;
};

/// A canopy's inflation: the law and its schedule, and where the run is in it.
struct CanopyInflation {
  /// The law of the stages' openings. kOpeningProfile: DragAreaOpening (CPAS/DSS). k1974: the
  /// 1974 program's (law_1974 holds its items; the stages' fill constants are unused).
  enum class Law { kOpeningProfile, k1974 };
  Law law = Law::kOpeningProfile;
  std::optional<Canopy1974> law_1974;  ///< engaged with Law::k1974
  double diameter_m = 0.0;  ///< [m] D₀, nominal diameter (> 0 when a fill constant is)
  /// Reefed stages in order, then the full-open stage (its cutter time +inf). Empty: the
  /// node is not a scheduled canopy (its CdS changes only by set_drag_area actions).
  std::vector<CanopyStage> stages;
  /// k_a ≥ 0, the apparent-mass coefficient of the air the canopy carries (0: none; docs/
  /// inflation.md, "Apparent mass"): m_a = k_a·ρ·(π/6)·D_p³, D_p = 0.638·D₀·√(CdS/CdS_full)
  /// (core/multibody/canopy_apparent_mass.h).
  double apparent_mass_coefficient = 0.0;
  /// ṁ_a takes the density's rate too, m_a·ρ̇/ρ (`--added-mass-terms density-rate`; the
  /// 1962 atmosphere). False: at constant density, as the 1974 listing's DMD.
  bool apparent_mass_density_rate = false;
  /// Run state carried by the phase's model: [s] line stretch (NaN: not yet) and the stage
  /// whose opening is the node's DragAreaOpening (−1: none begun).
  double line_stretch_s = std::numeric_limits<double>::quiet_NaN();
  int stage = -1;

  bool scheduled() const { return !stages.empty(); }
  bool has_apparent_mass() const {
    return scheduled() && (apparent_mass_coefficient > 0.0 || (law_1974 && law_1974->mass_model &&
                                                                law_1974->mass_model->params.added_mass));
  }
  /// [s] When stage k begins: line stretch plus the latest cutter time of the stages
  /// before it (stage 0: line stretch). A stage whose successor begins when it does is
  /// skipped (a cutter time ≤ an earlier stage's). NaN before line stretch.
  double StageStart(int k) const;
  /// The stage in progress at time t (the last whose start ≤ t), −1 before line stretch.
  int StageAt(double t) const;
  /// [s] The start of the first stage after the current one (+inf: none, or before line
  /// stretch).
  double NextStageStart() const;
};

/// [m²] The 1974 law's CCAP0·SPRL of stage k: the previous stage's CdS, CCAP0·SPR0 for the
/// first (the canopy's CdS there when the previous stage has filled: BeginDueStages checks).
double LowerDragArea1974(const CanopyInflation& canopy, int k);

/// The opening of `stage` of `canopy` beginning at t_s [s] from the present CdS `from_m2`, the
/// canopy moving at air-relative speed `speed_m_per_s`: t_f = n·D₀/v (the caller ensures
/// v > 0 when n > 0); with the 1974 law t_f = K·√((to − from)/CCAP0)·POROS/v, exponent 2 and
/// the stage's PCT0, from_m2 the 1974 SPRL in drag area (LowerDragArea1974).
DragAreaOpening BeginStageOpening(const CanopyInflation& canopy, const CanopyStage& stage,
                                  double from_m2, double t_s, double speed_m_per_s);

}  // namespace drogue::core::multibody
