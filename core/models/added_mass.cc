#include "core/models/added_mass.h"

#include <cmath>
#include <sstream>
#include <string>

#include "core/models/error.h"

namespace drogue::core::models {
namespace {

[[noreturn]] void ThrowInput(const std::string& field, double value, const std::string& why) {
  std::ostringstream s;
  s << "decelerator mass: " << field << " = " << value << ": " << why;
  throw InputError(s.str());
}

void RequirePositive(const char* field, double value) {
  if (!(value > 0) || !std::isfinite(value)) ThrowInput(field, value, "must be positive");
}

/// Two-point power law y = b·x^a through (x1, y1), (x2, y2) (main program lines 2200–2220).
void FitPowerLaw(const char* name, double y1, double y2, double x1, double x2, double* a,
                 double* b) {
  if (x1 == x2) {
    ThrowInput(std::string(name) + " abscissae", x1, "the two diameters must differ");
  }
  *a = std::log(y1 / y2) / std::log(x1 / x2);
  *b = y1 / std::pow(x1, *a);
}

}  // namespace

void ThrowMassPropertiesError(const char* what, double value) {
  std::ostringstream s;
  s << "decelerator mass properties: " << what << " = " << value
    << " is outside the model (need SP >= 0 and a skirt radius DSP/2 < LS)";
  throw RunError(s.str());
}

double FullOpenConeLength(const DeceleratorMassParams& p) {
  return std::sqrt(p.line_length * p.line_length -
                   0.10176 * p.nominal_diameter * p.nominal_diameter);
}

double ConfluenceDistance(const DeceleratorMassParams& p) {
  const double lsclo = FullOpenConeLength(p);
  const double canopy = p.canopy_mass * (0.1595 * p.nominal_diameter + lsclo);
  const double lines = 0.5 * lsclo * p.line_mass;
  return (canopy + lines) / (p.canopy_mass + p.line_mass);
}

DeceleratorMassModel MakeDeceleratorMassModel(const DeceleratorMassParams& p) {
  RequirePositive("WTCM (canopy mass)", p.canopy_mass);
  RequirePositive("WTLM (line mass)", p.line_mass);
  RequirePositive("LS", p.line_length);
  RequirePositive("DP", p.nominal_diameter);
  RequirePositive("RHO0", p.reference_density);
  if (!(p.line_length * p.line_length > 0.10176 * p.nominal_diameter * p.nominal_diameter)) {
    ThrowInput("LS", p.line_length,
               "must exceed the open canopy's skirt radius 0.319·DP = " +
                   std::to_string(0.319 * p.nominal_diameter));
  }
  DeceleratorMassModel m;
  m.params = p;
  if (p.added_mass) {
    RequirePositive("AMAX1", p.amax1);
    RequirePositive("AMAX2", p.amax2);
    RequirePositive("DSX1", p.dsx1);
    RequirePositive("DSX2", p.dsx2);
    RequirePositive("AMAY1", p.amay1);
    RequirePositive("AMAY2", p.amay2);
    RequirePositive("DSY1", p.dsy1);
    RequirePositive("DSY2", p.dsy2);
    FitPowerLaw("DSX", p.amax1, p.amax2, p.dsx1, p.dsx2, &m.ax, &m.bx);
    FitPowerLaw("DSY", p.amay1, p.amay2, p.dsy1, p.dsy2, &m.ay, &m.by);
  }
  m.real_mass = p.canopy_mass + p.line_mass;
  m.confluence_distance = ConfluenceDistance(p);
  return m;
}

}  // namespace drogue::core::models
