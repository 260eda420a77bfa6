#include "core/models/automatic_step.h"

#include <cmath>
#include <sstream>
#include <string>

#include "core/models/error.h"
#include "core/models/units.h"

namespace drogue::core::models {
namespace {

void RequirePositive(const char* field, double value) {
  if (!(value > 0) || !std::isfinite(value)) {
    std::ostringstream s;
    s << "automatic step (OPDT = 1): " << field << " = " << value << " must be positive";
    throw InputError(s.str());
  }
}

}  // namespace

double TruncateToOneSignificantDigit(double dtt) {
  RequirePositive("DTT", dtt);
  double yy = dtt;
  double scale = 1.0;
  while (std::floor(yy) < 1.0) {  // listing: NN = YY (integer part); IF (NN.GE.1) GO TO 62
    yy *= 10.0;
    scale *= 10.0;
  }
  return std::floor(yy) / scale;  // DT1 = NN/10.**I
}

AutomaticStep CalcAutomaticStep(const AutomaticStepParams& p) {
  RequirePositive("LS", p.line_length);
  RequirePositive("WTP", p.decelerator_weight);
  RequirePositive("WT", p.forebody_weight);
  RequirePositive("GLOAD", p.limit_load_factor);
  RequirePositive("FSULT", p.ultimate_safety_factor);
  RequirePositive("AERATO", p.line_ae_ratio);
  // English-unit empirical formula: LS in feet (the weights enter as a ratio).
  const double ls_ft = p.line_length / units::kMetrePerFoot;
  const double ratio = ls_ft * p.decelerator_weight /
                       (p.limit_load_factor * p.forebody_weight * p.ultimate_safety_factor *
                        p.line_ae_ratio);
  AutomaticStep step;
  step.dtt = kListingPeriodConstant * std::sqrt(ratio);
  step.frequency = 1.0 / (12.0 * step.dtt);
  step.dt1 = TruncateToOneSignificantDigit(step.dtt);
  return step;
}

}  // namespace drogue::core::models
