#include "core/multibody/canopy_inflation.h"

#include <algorithm>
#include <cmath>

namespace drogue::core::multibody {

double DragAreaOpening::At(double t) const {
  if (t <= start_s) return from_m2;
  if (overinflation_1974 > 0.0 && fill_s > 0.0 && t > start_s + fill_s) {
    return OverinflationTriangle1974().At(t);
  }
  if (!(fill_s > 0.0) || t >= start_s + fill_s) return to_m2;
  const double tau = t - start_s;
  if (!(overinflation > 1.0)) {
    return from_m2 + (to_m2 - from_m2) * std::pow(tau / fill_s, exponent);
  }
  const double t_peak = overinflation_fraction * fill_s;
  const double peak_m2 = overinflation * to_m2;
  if (tau <= t_peak) return from_m2 + (peak_m2 - from_m2) * std::pow(tau / t_peak, exponent);
  return peak_m2 + (to_m2 - peak_m2) * (tau - t_peak) / (fill_s - t_peak);
}

double DragAreaOpening::Rate(double t) const {
  if (overinflation_1974 > 0.0 && fill_s > 0.0 && t > start_s + fill_s) {
    return OverinflationTriangle1974().Rate(t);
  }
  if (t < start_s || !(fill_s > 0.0) || t > start_s + fill_s) return 0.0;
  const double tau = t - start_s;
  if (!(overinflation > 1.0)) {
    if (from_m2 == to_m2) return 0.0;
    return (to_m2 - from_m2) * exponent * std::pow(tau / fill_s, exponent - 1.0) / fill_s;
  }
  const double t_peak = overinflation_fraction * fill_s;
  const double peak_m2 = overinflation * to_m2;
  if (tau <= t_peak) {
    return (peak_m2 - from_m2) * exponent * std::pow(tau / t_peak, exponent - 1.0) / t_peak;
  }
  return (to_m2 - peak_m2) / (fill_s - t_peak);
}

std::vector<double> DragAreaOpening::Kinks() const {
  if (!(fill_s > 0.0)) return {};
  if (overinflation_1974 > 0.0) {
    const std::vector<double> after = OverinflationTriangle1974().Kinks();
    std::vector<double> kinks{start_s};
    kinks.insert(kinks.end(), after.begin(), after.end());  // its start is the fill's end
    return kinks;
  }
  if (overinflation > 1.0) {
    return {start_s, start_s + overinflation_fraction * fill_s, start_s + fill_s};
  }
  if (from_m2 == to_m2) return {};
  return {start_s, start_s + fill_s};
}

DragAreaOpening DragAreaOpening::OverinflationTriangle1974() const {
  // SUBR labels 195/197: up at SPDINF = 2·ΔS/TFI for TOIF = PCT0·TFI/2 to SPRU + PCT0·ΔS,
  // down at the same slope to SPRU at TOIR = TINF + 2·TOIF.
  DragAreaOpening o;
  o.from_m2 = to_m2;
  o.to_m2 = to_m2;
  o.start_s = start_s + fill_s;
  o.fill_s = overinflation_1974 * fill_s;
  o.exponent = 1.0;
  o.overinflation = (to_m2 + overinflation_1974 * (to_m2 - from_m2)) / to_m2;
  o.overinflation_fraction = 0.5;
  return o;
}

double CanopyInflation::StageStart(int k) const {
  double latest_cut = 0.0;
  for (int i = 0; i < k; ++i) {
    latest_cut = std::max(latest_cut, stages[static_cast<std::size_t>(i)].cutter_time_s);
  }
  return line_stretch_s + latest_cut;
}

int CanopyInflation::StageAt(double t) const {
  if (std::isnan(line_stretch_s) || t < line_stretch_s) return -1;
  int k = 0;
  while (k + 1 < static_cast<int>(stages.size()) && StageStart(k + 1) <= t) ++k;
  return k;
}

double CanopyInflation::NextStageStart() const {
  if (std::isnan(line_stretch_s) || stage + 1 >= static_cast<int>(stages.size())) {
    return std::numeric_limits<double>::infinity();
  }
  return StageStart(stage + 1);
}

double LowerDragArea1974(const CanopyInflation& canopy, int k) {
  return k > 0 ? canopy.stages[static_cast<std::size_t>(k - 1)].drag_area_m2
               : canopy.law_1974->line_stretch_drag_area_m2;
}

DragAreaOpening BeginStageOpening(const CanopyInflation& canopy, const CanopyStage& stage,
                                  double from_m2, double t_s, double speed_m_per_s) {
  DragAreaOpening o;
  o.from_m2 = from_m2;
  o.to_m2 = stage.drag_area_m2;
  o.start_s = t_s;
  if (canopy.law == CanopyInflation::Law::k1974) {
    // SUBR label 190: TFI = K·√(SPRU − SPRL)·POROS/XPBDI, in reference area SP = CdS/CCAP0.
    const Canopy1974& l = *canopy.law_1974;
    const double spdel = (o.to_m2 - o.from_m2) / l.drag_coefficient;
    if (!(spdel > 0.0)) return DragAreaOpening{from_m2, o.to_m2, t_s, 0.0};  // at once
    o.fill_s = l.fill_time_constant * std::sqrt(spdel) * l.porosity / speed_m_per_s;
    o.exponent = 2.0;  // label 191: SP = SPRL + ΔS·(t − TINT)²/TFI²
    o.overinflation_1974 = stage.overinflation_1974;
    return o;
  }
  o.fill_s = stage.fill_constant > 0.0 ? stage.fill_constant * canopy.diameter_m / speed_m_per_s : 0.0;
  o.exponent = stage.exponent;
  o.overinflation = stage.overinflation;
  o.overinflation_fraction = stage.overinflation_fraction;
  return o;
}

}  // namespace drogue::core::multibody
