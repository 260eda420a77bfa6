#pragma once
/// @file
/// Decelerator drag-area history SP(t) and its rate SPD, as subroutine SUBR of NASA-CR-120261
/// computes it (listing lines 1170–2140): either a linear table (OPSP = 0) or the automatic
/// reefed-stage inflation (OPSP = 1) with quadratic growth, an overinflation ramp up and down,
/// then constant area until the next stage starts.
///
/// The model is split Pinocchio-style into immutable parameters (InflationParams) and a small
/// mutable state (InflationState) that the simulation owns and carries. The state holds the
/// one thing the listing latches at run time: the decelerator axial velocity XPBD at the start
/// of each reefed stage (XPBDI), from which that stage's fill time TFI follows. Evaluation is a
/// pure function of (params, state, t, XPBD).
///
/// The reconstruction of the damaged OCR (the fill-time constant, the TOIF and TOI lines, the
/// step-halving block) is in docs/legacy-reconstruction.md.

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/models/error.h"
#include "core/models/scalar_part.h"

namespace drogue::core::models {

/// Which drag-area model a case uses (1974: OPSP).
enum class InflationMode {
  kTable,      ///< linear interpolation in TTIP/SSP (OPSP = 0)
  kAutomatic,  ///< reefed stages with quadratic growth (OPSP = 1)
};

/// The part of a stage the evaluation time falls in (for output and step control).
enum class InflationPhase {
  kTable,             ///< table mode
  kBeforeInflation,   ///< T0 ≤ t ≤ TOTR0: SP = SPR0, nothing grows yet
  kGrowth,            ///< TINT < t ≤ TINF: SP = SPRL + ΔS (t − TINT)² / TFI²
  kOverinflationUp,   ///< TINF < t ≤ TOI: SP rises linearly above SPRU
  kOverinflationDown, ///< TOI < t ≤ TOIR: SP falls linearly back to SPRU
  kConstant,          ///< TOIR < t ≤ TRU: SP = SPRU
};

/// Number of reefing boundaries TOTR0 … TOTR3 (three stages between them).
inline constexpr int kReefingBoundaryCount = 4;

/// Fill-time constant K in TFI = K·√(SPRU − SPRL)·POROS / XPBDI [-]. Reconstructed from the
/// sample problem's printed TFI = 0.53811 s (XPBDI = 552.30 ft/s, ΔS = 1871.10 ft², POROS = 0.1):
/// K = 0.53811·552.30 / (√1871.10·0.1) = 68.707 ± 0.0013. The OCR's "45.01284" gives 0.3525 s.
/// The form is dimensionally consistent (K is dimensionless), so it holds in SI unchanged.
inline constexpr double kLegacyFillTimeConstant = 68.707;

/// Immutable parameters of the drag-area history. Areas are the decelerator's aerodynamic
/// reference (drag) area SP, which multiplies CAP, CNP, CMP.
struct InflationParams {
  InflationMode mode = InflationMode::kAutomatic;  ///< (1974: OPSP)

  // --- table mode (OPSP = 0) ---
  std::vector<double> table_time;  ///< [s] strictly increasing nodes, 2–16 of them (1974: TTIP)
  std::vector<double> table_area;  ///< [m²] area at the nodes (1974: SSP)

  // --- automatic mode (OPSP = 1) ---
  double start_time = 0;  ///< [s] initial time of the run (1974: TO)
  /// [s] times after start_time of the reefing boundaries: inflation of stage 1 starts at
  /// TR0, of stage 2 at TR1, of stage 3 at TR2; stage 3 ends at TR3 (1974: TR0 … TR3).
  std::array<double, kReefingBoundaryCount> stage_offset{};
  /// [m²] drag area before inflation (SPR0) and at the end of stages 1–3 (SPR1 … SPR3).
  std::array<double, kReefingBoundaryCount> stage_area{};
  /// [-] overinflation of stages 1–3 as a fraction of the stage's area step (PCT01 … PCT03).
  std::array<double, 3> overinflation{};
  double porosity = 0;  ///< [-] canopy porosity (1974: POROS)
  double fill_time_constant = kLegacyFillTimeConstant;  ///< [-] K of TFI (reconstructed)
};

/// Throws InputError naming the field and value if the parameters are malformed: table nodes
/// not strictly increasing or of unequal length; reefing times decreasing; a non-empty stage
/// whose area shrinks; negative areas, overinflation or porosity; a non-positive porosity or
/// fill constant when a stage inflates.
void ValidateInflationParams(const InflationParams& params);

/// Mutable state of the automatic model, carried by the simulation: the axial velocity of
/// the decelerator latched at each reefing boundary (1974: XPBDI). Entry k (k = 0, 1, 2) is
/// the velocity at TOTRk and sets the fill time of stage k + 1.
struct InflationState {
  std::array<double, 3> stage_start_velocity{};  ///< [m/s] XPBDI per stage (1974: XPBDI)
  std::array<bool, 3> latched{};                 ///< whether entry k has been set
};

/// The automatic model's quantities a sensitivity run differentiates, at scalar S (double,
/// or a ceres::Jet seeded on some of them): the stage offsets TR, areas SPR, overinflations
/// PCT0, the porosity and the latched XPBDI. InflationValuesOf gives a case's own values,
/// with which the evaluation is the plain one. The stage, phase and table segment are still
/// chosen from the double InflationParams and the scalar part of t: a TR moves a stage
/// boundary (a kink of SP(t)) only through the values, not through those decisions.
template <typename S>
struct InflationValues {
  std::array<S, kReefingBoundaryCount> stage_offset{};  ///< [s] TR0 … TR3
  std::array<S, kReefingBoundaryCount> stage_area{};    ///< [m²] SPR0 … SPR3
  std::array<S, 3> overinflation{};                     ///< [-] PCT01 … PCT03
  S porosity{};                                         ///< [-] POROS
  std::array<S, 3> stage_start_velocity{};              ///< [m/s] XPBDI per stage
};

/// Latches XPBDI as the listing does: when TOTRk − dt < t ≤ TOTRk, stage k + 1's XPBDI is the
/// current axial velocity XPBD. Call it at the start of every step, with the step dt about to
/// be taken (for a fixed step exactly one step start falls in each window). The listing
/// latches at every SUBR call, sub-stages included; latching at step starts only differs by
/// which sub-stage's velocity is kept. Unlike the listing, which keeps a single XPBDI and so
/// changes the current stage's TFI during the last step before the next stage, each stage
/// keeps its own entry. No-op in table mode.
void LatchInflationState(const InflationParams& params, double t, double dt,
                         double xpbd, InflationState* state);

/// One evaluation of the drag-area history (1974 output names in brackets).
template <typename T>
struct InflationOutput {
  T area{};             ///< [m²] drag area (SP)
  T area_rate{};        ///< [m²/s] its time derivative (SPD)
  /// [m/s] velocity of the air entering the canopy, for the mass-flux load QMAXPB = DMD·XPBDR:
  /// XPBD while the area grows, 0 while it shrinks or is constant (XPBDR).
  T inflow_velocity{};
  double upper_area = 0;        ///< [m²] area at the end of the current stage (SPRU)
  double lower_area = 0;        ///< [m²] area at its start (SPRL)
  double stage_start_time = 0;  ///< [s] start of the current stage's inflation (TINT)
  double fill_time = 0;         ///< [s] stage fill time (TFI)
  double stage_start_velocity = 0;  ///< [m/s] XPBD latched at the stage start (XPBDI)
  double inflated_time = 0;     ///< [s] end of growth, TINT + TFI (TINF)
  double overinflation_half_time = 0;  ///< [s] half the overinflation duration (TOIF)
  double overinflation_end = 0;        ///< [s] end of overinflation, TINF + 2·TOIF (TOIR)
  int stage = 0;                ///< 0 before inflation, 1–3 reefed stages, −1 table mode
  InflationPhase phase = InflationPhase::kTable;
  bool beyond_table = false;    ///< table mode: t outside [TTIP(1), TTIP(n)], area held
};

namespace inflation_internal {

/// The stage (1–3) whose interval (TOTR(k−1), TOTRk] holds t, 0 when t ≤ TOTR0. Past TOTR3
/// (the report requires TR3 > TTT) the last stage with a non-empty interval continues, with
/// its area held; the listing would fall back to SPR0 there.
int FindStage(const InflationParams& params, double t);

/// Stage k's timing, at scalar S (double: it depends on params and latched state only; a
/// Jet in a sensitivity run). Throws RunError when XPBDI is missing or not positive, or when
/// the stage ends before its overinflation does (the listing's "TRU GIVES NEGATIVE TIME ON
/// REEFED STAGE" stop).
template <typename S>
struct StageTimingOf {
  S tint{}, tinf{}, tfi{}, toif{}, toi{}, toir{}, tru{};
  S spru{}, sprl{}, spdel{}, spoi{}, spdinf{}, xpbdi{};
};
using StageTiming = StageTimingOf<double>;
StageTiming CalcStageTiming(const InflationParams& params, const InflationState& state,
                            int stage);

[[noreturn]] void ThrowUnlatchedStage(int stage, double tint);
[[noreturn]] void ThrowNonPositiveXpbdi(int stage, double xpbdi, double tint);
[[noreturn]] void ThrowNegativeStageTime(int stage, double tru, double toir, double tfi);

/// CalcStageTiming with the differentiable quantities `v` (InflationValuesOf for the case's
/// own, the same arithmetic) and the latch flags of `state`.
template <typename S>
StageTimingOf<S> CalcStageTimingOf(const InflationParams& p, const InflationValues<S>& v,
                                   const InflationState& state, int stage) {
  using std::sqrt;
  StageTimingOf<S> s;
  s.tint = p.start_time + v.stage_offset[static_cast<std::size_t>(stage - 1)];
  s.tru = p.start_time + v.stage_offset[static_cast<std::size_t>(stage)];
  s.sprl = v.stage_area[static_cast<std::size_t>(stage - 1)];
  s.spru = v.stage_area[static_cast<std::size_t>(stage)];
  s.spdel = s.spru - s.sprl;
  const S pcto = v.overinflation[static_cast<std::size_t>(stage - 1)];
  s.tinf = s.toi = s.toir = s.tint;
  if (!(ScalarPart(s.spdel) > 0)) return s;  // nothing to inflate: constant SPRU at once

  if (!state.latched[static_cast<std::size_t>(stage - 1)]) {
    ThrowUnlatchedStage(stage, ScalarPart(s.tint));
  }
  s.xpbdi = v.stage_start_velocity[static_cast<std::size_t>(stage - 1)];
  if (!(ScalarPart(s.xpbdi) > 0)) {
    ThrowNonPositiveXpbdi(stage, ScalarPart(s.xpbdi), ScalarPart(s.tint));
  }
  // Listing label 190, with the fill-time constant reconstructed (see the header).
  s.tfi = p.fill_time_constant * sqrt(s.spdel) * v.porosity / s.xpbdi;
  s.tinf = s.tint + s.tfi;
  s.toif = 0.5 * pcto * s.tfi;  // the ramp at slope SPDINF reaches SPOI in TOIF
  s.toi = s.tinf + s.toif;
  s.toir = s.tinf + 2.0 * s.toif;
  s.spoi = pcto * s.spdel;
  s.spdinf = 2.0 * s.spdel / s.tfi;
  if (ScalarPart(s.tru) - ScalarPart(s.toir) < 0.0) {
    ThrowNegativeStageTime(stage, ScalarPart(s.tru), ScalarPart(s.toir), ScalarPart(s.tfi));
  }
  return s;
}

/// The automatic model's stage once its timing `s` is known (EvaluateInflation).
template <typename T, typename S>
void EvaluateStage(const StageTimingOf<S>& s, const T& t, const T& xpbd, InflationOutput<T>* o) {
  InflationOutput<T>& out = *o;
  const double ts = ScalarPart(t);
  out.upper_area = ScalarPart(s.spru);
  out.lower_area = ScalarPart(s.sprl);
  out.stage_start_time = ScalarPart(s.tint);
  out.fill_time = ScalarPart(s.tfi);
  out.stage_start_velocity = ScalarPart(s.xpbdi);
  out.inflated_time = ScalarPart(s.tinf);
  out.overinflation_half_time = ScalarPart(s.toif);
  out.overinflation_end = ScalarPart(s.toir);
  if (ts > out.stage_start_time && ts <= out.inflated_time) {
    // Label 191: quadratic growth SP = SPRL + ΔS (t − TINT)² / TFMTI² (TFMTI = TINF − TINT).
    const T tau = t - s.tint;
    const S tfmti2 = s.tfi * s.tfi;
    out.phase = InflationPhase::kGrowth;
    out.area = s.sprl + s.spdel * tau * tau / tfmti2;
    out.area_rate = 2.0 * s.spdel * tau / tfmti2;
    out.inflow_velocity = xpbd;
  } else if (ts > out.inflated_time && ts <= ScalarPart(s.toi)) {
    // Label 195: the area keeps the growth's final slope SPDINF = 2ΔS/TFMTI above SPRU.
    out.phase = InflationPhase::kOverinflationUp;
    out.area = s.spru + s.spdinf * (t - s.tinf);
    out.area_rate = T(s.spdinf);
    out.inflow_velocity = xpbd;
  } else if (ts > ScalarPart(s.toi) && ts <= out.overinflation_end) {
    // Label 197: back down at the same slope, reaching SPRU at TOIR.
    out.phase = InflationPhase::kOverinflationDown;
    out.area = s.spru + s.spoi - s.spdinf * (t - s.toi);
    out.area_rate = T(-s.spdinf);
    out.inflow_velocity = T(0.0);
  } else {
    out.phase = InflationPhase::kConstant;
    out.area = T(s.spru);
    out.area_rate = T(0.0);
    out.inflow_velocity = T(0.0);
  }
}

}  // namespace inflation_internal

/// The case's own InflationValues: its params and the run's latched XPBDI.
InflationValues<double> InflationValuesOf(const InflationParams& params,
                                          const InflationState& state);

/// Evaluates SP, SPD and XPBDR at time t for axial decelerator velocity xpbd (the velocity
/// along X_pb, 1974: XPBD). Templated so that t and xpbd may be ceres::Jet; the stage, phase
/// and table segment are chosen from the scalar part of t. With `values` (a sensitivity
/// run's), the automatic model's TR, SPR, PCT0, POROS and XPBDI are those, at T; without,
/// the params' and the latch's. Throws RunError as described for CalcStageTiming.
template <typename T>
InflationOutput<T> EvaluateInflation(const InflationParams& params,
                                     const InflationState& state, const T& t, const T& xpbd,
                                     const InflationValues<T>* values = nullptr) {
  InflationOutput<T> out;
  const double ts = ScalarPart(t);
  if (params.mode == InflationMode::kTable) {
    // Listing lines 1190–1300: the segment I with TTIP(I−1) < t ≤ TTIP(I).
    const std::vector<double>& tt = params.table_time;
    const std::vector<double>& ss = params.table_area;
    const std::size_t n = tt.size();
    out.stage = -1;
    out.phase = InflationPhase::kTable;
    if (ts < tt.front() || ts > tt.back()) {
      // Outside the table the listing reads past the arrays; we hold the end value.
      out.beyond_table = true;
      out.area = T(ts < tt.front() ? ss.front() : ss.back());
      out.area_rate = T(0.0);
      out.inflow_velocity = T(0.0);
      return out;
    }
    std::size_t i = 1;
    while (i + 1 < n && ts > tt[i]) ++i;
    const double slope = (ss[i] - ss[i - 1]) / (tt[i] - tt[i - 1]);
    out.area = ss[i - 1] + slope * (t - tt[i - 1]);
    out.area_rate = T(slope);
    out.inflow_velocity = slope < 0 ? T(0.0) : xpbd;
    return out;
  }

  const int stage = inflation_internal::FindStage(params, ts);
  out.stage = stage;
  if (stage == 0) {
    // Listing label 160: before the first stage the area is SPR0 and everything else zero.
    out.phase = InflationPhase::kBeforeInflation;
    out.area = values != nullptr ? values->stage_area[0] : T(params.stage_area[0]);
    out.area_rate = T(0.0);
    out.inflow_velocity = T(0.0);
    return out;
  }
  if (values != nullptr) {
    inflation_internal::EvaluateStage(
        inflation_internal::CalcStageTimingOf(params, *values, state, stage), t, xpbd, &out);
  } else {
    inflation_internal::EvaluateStage(inflation_internal::CalcStageTiming(params, state, stage),
                                      t, xpbd, &out);
  }
  return out;
}

/// A step-size request from the inflation model; the integrator owns DT.
struct InflationStepRequest {
  /// The listing would halve DT at this call (lines 1330–1420): after TOTR0, when the
  /// current phase's characteristic time (TOIF in the overinflation window when PCTOI ≠ 0,
  /// otherwise TFI) is at most 2·DT.
  bool halve = false;
  /// [s] the step the listing's test aims at, half that characteristic time (infinity when no
  /// limit applies); for an adaptive integrator.
  double max_step = std::numeric_limits<double>::infinity();
};

/// The listing's DT control during inflation. It tests the outputs of the *previous* SUBR
/// call (TFI, TINF, TOIF, TOIR, PCTOI) against the current t; pass that previous output. Note
/// the listing's quirk this reproduces: just after TOTR0 the previous output is the
/// pre-inflation one with TFI = 0, so DT is halved once spuriously.
InflationStepRequest InflationStepControl(const InflationParams& params, double t, double dt,
                                          const InflationOutput<double>& previous);

}  // namespace drogue::core::models
