#include "core/models/tether_spring.h"

#include <cmath>
#include <sstream>
#include <string>

#include "core/models/error.h"

namespace drogue::core::models {
namespace {

[[noreturn]] void ThrowInput(const std::string& field, double value, const std::string& why) {
  std::ostringstream s;
  s << "tether: " << field << " = " << value << ": " << why;
  throw InputError(s.str());
}

std::string Element(const char* name, std::size_t i) {
  return std::string(name) + "(" + std::to_string(i + 1) + ")";  // 1-based, as the report
}

void ValidateTable(const char* load_name, const std::vector<double>& load,
                   const char* strain_name, const std::vector<double>& strain) {
  if (load.size() < 2) ThrowInput(std::string(load_name) + " size", static_cast<double>(load.size()), "need at least 2 points");
  if (strain.size() != load.size()) {
    ThrowInput(std::string(strain_name) + " size", static_cast<double>(strain.size()),
               std::string("must equal the size of ") + load_name);
  }
  if (load[0] != 0) ThrowInput(Element(load_name, 0), load[0], "the table must start at zero load");
  if (strain[0] != 0) ThrowInput(Element(strain_name, 0), strain[0], "the table must start at zero strain");
  for (std::size_t i = 1; i < load.size(); ++i) {
    if (!(load[i] > load[i - 1]) || !std::isfinite(load[i])) {
      ThrowInput(Element(load_name, i), load[i], "loads must be strictly increasing (non-monotonic load-strain table)");
    }
    if (!(strain[i] > strain[i - 1]) || !std::isfinite(strain[i])) {
      ThrowInput(Element(strain_name, i), strain[i], "strains must be strictly increasing (non-monotonic load-strain table)");
    }
  }
}

}  // namespace

void ValidateQuasilinearTetherParams(const QuasilinearTetherParams& p) {
  ValidateTable("PS", p.line_load, "EPL", p.line_strain);
  ValidateTable("PT", p.tether_load, "EPT", p.tether_strain);
  if (p.suspension_line_count < 1) ThrowInput("NS", p.suspension_line_count, "must be >= 1");
  if (p.tether_line_count < 1) ThrowInput("NT", p.tether_line_count, "must be >= 1");
  if (!(p.line_length > 0)) ThrowInput("LS", p.line_length, "must be positive");
  if (!(p.tether_rest_length > 0)) ThrowInput("LTO", p.tether_rest_length, "must be positive");
  if (!(p.damping_ratio >= 0) || !std::isfinite(p.damping_ratio)) {
    ThrowInput("CCRIT", p.damping_ratio, "must be >= 0");
  }
}

void ValidateLinearTetherParams(const LinearTetherParams& p) {
  if (!(p.stiffness >= 0) || !std::isfinite(p.stiffness)) ThrowInput("stiffness", p.stiffness, "must be >= 0");
  if (!(p.damping >= 0) || !std::isfinite(p.damping)) ThrowInput("damping", p.damping, "must be >= 0");
  if (!(p.rest_length > 0)) ThrowInput("rest_length", p.rest_length, "must be positive");
}

namespace tether_internal {

void ThrowCone(double csigp) {
  std::ostringstream s;
  s << "tether: CSIGP = " << csigp << ": the suspension-line cone cosine must lie in (0, 1]";
  throw RunError(s.str());
}

void ThrowMass(double mass) {
  std::ostringstream s;
  s << "tether: MPL = " << mass << " kg: the apparent decelerator mass must be positive";
  throw RunError(s.str());
}

void ThrowOverrun(double dlt, double dlx_end, double px_end) {
  std::ostringstream s;
  s << "tether: elongation DLT = LT - LTO = " << dlt
    << " m is past the effective load-strain table's last point DLX = " << dlx_end
    << " m (load PX = " << px_end
    << " N, the lines' or tether's last tabulated load); extend PS/EPL and PT/EPT or choose "
       "TableOverrun::kExtrapolate";
  // TENS is interpolated in PX over DLX, increasing: past DLX's end it is past PX's.
  throw RunError(s.str(), px_end);
}

}  // namespace tether_internal
}  // namespace drogue::core::models
