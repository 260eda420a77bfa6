#include "core/sweep/divergence_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace units = drogue::core::models::units;

namespace drogue::core::sweep {

const std::array<MetricInfo, kNumDivergenceMetrics>& DivergenceMetrics() {
  using D = units::Dimension;
  // The names of div_<quantity> are built once; the string_views point into `names`.
  static const std::array<std::string, compare::kQuantityCount> names = [] {
    std::array<std::string, compare::kQuantityCount> n;
    for (std::size_t i = 0; i < n.size(); ++i) {
      n[i] = "div_" + std::string(compare::Quantities()[i].key);
    }
    return n;
  }();
  static const std::array<MetricInfo, kNumDivergenceMetrics> metrics = [] {
    std::array<MetricInfo, kNumDivergenceMetrics> m{};
    for (std::size_t i = 0; i < compare::kQuantityCount; ++i) {
      m[i] = {names[i], compare::Quantities()[i].dimension};
    }
    m[kWindowAttitudeGrowth] = {"window_attitude_growth", D::kAngle};
    m[kWindowRatesGrowth] = {"window_body_rates_growth", D::kAngularRate};
    m[kWindowAttitudeAtExit] = {"window_attitude_at_exit", D::kAngle};
    m[kWindowRatesAtExit] = {"window_body_rates_at_exit", D::kAngularRate};
    m[kDiverging] = {"diverging", D::kNone};
    m[kDivergingStep] = {"diverging_step", D::kNone};
    m[kDivergingFreeze] = {"diverging_freeze", D::kNone};
    m[kDivergingFormulation] = {"diverging_formulation", D::kNone};
    return m;
  }();
  return metrics;
}

DivergenceValues DivergenceMetricsOf(const compare::Comparison& cmp) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  DivergenceValues v;
  v.fill(kNaN);
  const compare::Divergence& d = cmp.divergence;
  int diverging = 0;
  for (std::size_t i = 0; i < compare::kQuantityCount; ++i) {
    if (!d.stats[i].applicable) continue;
    v[i] = d.stats[i].max;
    diverging += d.stats[i].agrees() ? 0 : 1;
  }
  constexpr auto kAtt = static_cast<std::size_t>(compare::Quantity::kAttitude);
  constexpr auto kRates = static_cast<std::size_t>(compare::Quantity::kBodyRates);
  for (const compare::WindowReport& w : d.windows) {
    const auto larger = [](double& slot, double x) { slot = std::isnan(slot) ? x : std::max(slot, x); };
    larger(v[kWindowAttitudeGrowth], w.errors[kAtt].growth);
    larger(v[kWindowRatesGrowth], w.errors[kRates].growth);
    larger(v[kWindowAttitudeAtExit], w.errors[kAtt].at_exit);
    larger(v[kWindowRatesAtExit], w.errors[kRates].at_exit);
  }
  v[kDiverging] = diverging;
  if (cmp.attribution) {
    using C = compare::DivergenceCause;
    v[kDivergingStep] = cmp.attribution->Count(C::kLegacyStep);
    v[kDivergingFreeze] = cmp.attribution->Count(C::kFreezeWindow);
    v[kDivergingFormulation] = cmp.attribution->Count(C::kFormulation);
  }
  return v;
}

}  // namespace drogue::core::sweep
