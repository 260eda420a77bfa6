#include "core/models/parachute_inflation.h"

#include <cmath>
#include <sstream>
#include <string>

namespace drogue::core::models {
namespace {

std::string Field(const char* name, int index) {
  std::ostringstream s;
  s << name << '[' << index << ']';
  return s.str();
}

[[noreturn]] void ThrowInput(const std::string& field, double value, const std::string& why) {
  std::ostringstream s;
  s << "inflation: " << field << " = " << value << ": " << why;
  throw InputError(s.str());
}

double Boundary(const InflationParams& p, int k) { return p.start_time + p.stage_offset[k]; }

bool StageIsEmpty(const InflationParams& p, int stage) {
  return !(Boundary(p, stage) > Boundary(p, stage - 1));
}

}  // namespace

void ValidateInflationParams(const InflationParams& p) {
  if (p.mode == InflationMode::kTable) {
    const std::size_t n = p.table_time.size();
    if (n < 2 || n > 16) ThrowInput("TTIP size", static_cast<double>(n), "need 2 to 16 nodes");
    if (p.table_area.size() != n) {
      ThrowInput("SSP size", static_cast<double>(p.table_area.size()),
                 "must equal the number of TTIP nodes");
    }
    for (std::size_t i = 0; i < n; ++i) {
      const int k = static_cast<int>(i);
      if (!std::isfinite(p.table_time[i])) ThrowInput(Field("TTIP", k), p.table_time[i], "not finite");
      if (!(p.table_area[i] >= 0)) ThrowInput(Field("SSP", k), p.table_area[i], "must be >= 0");
      if (i > 0 && !(p.table_time[i] > p.table_time[i - 1])) {
        ThrowInput(Field("TTIP", k), p.table_time[i], "nodes must be strictly increasing");
      }
    }
    return;
  }
  for (int k = 0; k < kReefingBoundaryCount; ++k) {
    if (!std::isfinite(p.stage_offset[k])) ThrowInput(Field("TR", k), p.stage_offset[k], "not finite");
    if (!(p.stage_area[k] >= 0)) ThrowInput(Field("SPR", k), p.stage_area[k], "must be >= 0");
    if (k > 0 && p.stage_offset[k] < p.stage_offset[k - 1]) {
      ThrowInput(Field("TR", k), p.stage_offset[k], "reefing times must not decrease");
    }
  }
  bool any_growth = false;
  for (int stage = 1; stage < kReefingBoundaryCount; ++stage) {
    const double pct = p.overinflation[stage - 1];
    if (!(pct >= 0)) ThrowInput(Field("PCT0", stage), pct, "must be >= 0");
    if (StageIsEmpty(p, stage)) continue;
    if (p.stage_area[stage] < p.stage_area[stage - 1]) {
      ThrowInput(Field("SPR", stage), p.stage_area[stage],
                 "a reefed stage must not end smaller than it starts (SPR of the stage before is " +
                     std::to_string(p.stage_area[stage - 1]) + ")");
    }
    if (p.stage_area[stage] > p.stage_area[stage - 1]) any_growth = true;
  }
  if (!(p.porosity >= 0)) ThrowInput("POROS", p.porosity, "must be >= 0");
  if (any_growth && !(p.porosity > 0)) {
    ThrowInput("POROS", p.porosity, "must be > 0: the fill time TFI is proportional to it");
  }
  if (!(p.fill_time_constant > 0)) {
    ThrowInput("fill_time_constant", p.fill_time_constant, "must be > 0");
  }
}

void LatchInflationState(const InflationParams& p, double t, double dt, double xpbd,
                         InflationState* state) {
  if (p.mode != InflationMode::kAutomatic) return;
  for (int k = 0; k < 3; ++k) {
    const double totr = Boundary(p, k);
    if (t <= totr && t > totr - dt) {
      state->stage_start_velocity[k] = xpbd;
      state->latched[k] = true;
    }
  }
}

InflationValues<double> InflationValuesOf(const InflationParams& p, const InflationState& state) {
  InflationValues<double> v;
  v.stage_offset = p.stage_offset;
  v.stage_area = p.stage_area;
  v.overinflation = p.overinflation;
  v.porosity = p.porosity;
  v.stage_start_velocity = state.stage_start_velocity;
  return v;
}

namespace inflation_internal {

int FindStage(const InflationParams& p, double t) {
  if (t <= Boundary(p, 0)) return 0;
  for (int stage = 1; stage < kReefingBoundaryCount; ++stage) {
    if (t <= Boundary(p, stage)) return stage;
  }
  for (int stage = kReefingBoundaryCount - 1; stage >= 1; --stage) {
    if (!StageIsEmpty(p, stage)) return stage;
  }
  return 0;
}

StageTiming CalcStageTiming(const InflationParams& p, const InflationState& state, int stage) {
  return CalcStageTimingOf(p, InflationValuesOf(p, state), state, stage);
}

void ThrowUnlatchedStage(int stage, double tint) {
  std::ostringstream m;
  m << "inflation: stage " << stage << " started at TOTR" << stage - 1 << " = " << tint
    << " s without a latched XPBDI (call LatchInflationState at every step start)";
  throw RunError(m.str());
}

void ThrowNonPositiveXpbdi(int stage, double xpbdi, double tint) {
  std::ostringstream m;
  m << "inflation: XPBDI = " << xpbdi << " m/s at the start of stage " << stage
    << " (t = " << tint << " s): the fill time needs a positive axial velocity";
  throw RunError(m.str());
}

void ThrowNegativeStageTime(int stage, double tru, double toir, double tfi) {
  std::ostringstream m;
  m << "inflation: TRU = TOTR" << stage << " = " << tru
    << " s gives negative time on reefed stage " << stage << ": its inflation and "
    << "overinflation end at TOIR = " << toir << " s (TFI = " << tfi
    << " s); lengthen the stage or reduce PCT0" << stage;
  throw RunError(m.str());
}

}  // namespace inflation_internal

InflationStepRequest InflationStepControl(const InflationParams& p, double t, double dt,
                                          const InflationOutput<double>& previous) {
  InflationStepRequest r;
  if (p.mode != InflationMode::kAutomatic || !(t > Boundary(p, 0))) return r;
  const double pcto =
      (previous.stage >= 1 && previous.stage <= 3) ? p.overinflation[previous.stage - 1] : 0.0;
  const bool in_overinflation =
      pcto != 0.0 && t >= previous.inflated_time && t < previous.overinflation_end;
  const double characteristic =
      in_overinflation ? previous.overinflation_half_time : previous.fill_time;
  r.halve = characteristic / dt <= 2.0;
  const bool inflating = t > previous.stage_start_time && t <= previous.overinflation_end;
  if (inflating && characteristic > 0) r.max_step = 0.5 * characteristic;
  return r;
}

}  // namespace drogue::core::models
