#include "core/compare/attribution.h"

#include <algorithm>

namespace drogue::core::compare {

std::string_view CauseName(DivergenceCause cause) {
  switch (cause) {
    case DivergenceCause::kLegacyStep: return "legacy step error";
    case DivergenceCause::kFreezeWindow: return "freeze window";
    case DivergenceCause::kFormulation: return "formulation";
    case DivergenceCause::kUnattributed: return "unattributed";
  }
  return "";
}

std::string_view CauseKey(DivergenceCause cause) {
  switch (cause) {
    case DivergenceCause::kLegacyStep: return "legacy_step";
    case DivergenceCause::kFreezeWindow: return "freeze_window";
    case DivergenceCause::kFormulation: return "formulation";
    case DivergenceCause::kUnattributed: return "unattributed";
  }
  return "";
}

int Attribution::Count(DivergenceCause cause) const {
  int n = 0;
  for (const std::optional<QuantityAttribution>& q : quantities) n += q && q->cause == cause;
  return n;
}

std::optional<std::size_t> WindowContaining(const Divergence& d, double t) {
  for (std::size_t k = 0; k < d.windows.size(); ++k) {
    const WindowReport& w = d.windows[k];
    if (t >= w.window.t_enter && t <= std::max(w.window.t_exit, w.t_after)) return k;
  }
  return std::nullopt;
}

bool NeedsHalfStepRun(const Divergence& d) {
  for (const QuantityStats& s : d.stats) {
    if (s.applicable && !s.agrees() && !WindowContaining(d, *s.t_exceed)) return true;
  }
  return false;
}

Attribution AttributeDivergence(const Divergence& d, double legacy_dt1,
                                const Divergence* half_step,
                                std::optional<double> half_step_failed_at) {
  Attribution a;
  a.legacy_dt1 = legacy_dt1;
  // The earliest window in which some quantity first diverged.
  std::optional<std::size_t> first_window;
  for (const QuantityStats& s : d.stats) {
    if (!s.applicable || s.agrees()) continue;
    const std::optional<std::size_t> w = WindowContaining(d, *s.t_exceed);
    if (w && (!first_window || *w < *first_window)) first_window = w;
  }
  for (std::size_t i = 0; i < kQuantityCount; ++i) {
    const QuantityStats& s = d.stats[i];
    if (!s.applicable || s.agrees()) continue;
    QuantityAttribution q;
    q.max = s.max;
    q.window = WindowContaining(d, *s.t_exceed);
    if (q.window) {
      q.cause = DivergenceCause::kFreezeWindow;
    } else if (half_step_failed_at) {
      q.cause = DivergenceCause::kUnattributed;
      q.half_step_failed_at = half_step_failed_at;
    } else if (half_step != nullptr && half_step->stats[i].applicable) {
      q.half_step_max = half_step->stats[i].max;
      q.shrink = s.max / *q.half_step_max;  // +inf when the half step agrees exactly
      q.cause = *q.shrink >= kStepErrorShrink ? DivergenceCause::kLegacyStep
                                              : DivergenceCause::kFormulation;
    }
    if (q.cause == DivergenceCause::kFormulation && first_window &&
        *s.t_exceed > d.windows[*first_window].window.t_enter) {
      q.cause = DivergenceCause::kFreezeWindow;
      q.window = first_window;
      q.follows_window = true;
    }
    a.quantities[i] = q;
  }
  return a;
}

}  // namespace drogue::core::compare
