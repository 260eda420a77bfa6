#include "core/models/gravity.h"

#include <cmath>
#include <sstream>

#include "core/models/error.h"

namespace drogue::core {

void ValidateGravity(const GravityData& d, const std::string& where) {
  const auto fail = [&](const std::string& what) { throw InputError(where + what); };
  switch (d.law) {
    case GravityData::Law::kInverseSquare:
      return;
    case GravityData::Law::kConstant:
      if (!(std::isfinite(d.g) && d.g > 0)) {
        std::ostringstream s;
        s << "g = " << d.g << " must be a positive magnitude (gravity acts along -Z)";
        fail(s.str());
      }
      return;
    case GravityData::Law::kTable:
      break;
  }
  if (d.altitude.size() < 2 || d.g_table.size() != d.altitude.size()) {
    fail("gravity_table needs at least 2 rows of (altitude, g)");
  }
  for (std::size_t i = 0; i < d.altitude.size(); ++i) {
    std::ostringstream s;
    if (i > 0 && !(d.altitude[i] > d.altitude[i - 1])) {
      s << "gravity_table row " << i + 1 << ": altitude " << d.altitude[i]
        << " m is not above the previous row's " << d.altitude[i - 1]
        << " m (altitudes must strictly increase)";
      fail(s.str());
    }
    if (!(d.g_table[i] > 0)) {
      s << "gravity_table row " << i + 1 << ": g = " << d.g_table[i] << " must be positive";
      fail(s.str());
    }
  }
}

namespace gravity_internal {
void ThrowOutsideTable(double altitude, const GravityData& d) {
  std::ostringstream s;
  s << "gravity table" << (d.table_file.empty() ? "" : " '" + d.table_file + "'")
    << ": altitude Z = " << altitude << " m is outside its rows [" << d.altitude.front() << ", "
    << d.altitude.back() << "] m";
  throw RunError(s.str());
}
}  // namespace gravity_internal

}  // namespace drogue::core
