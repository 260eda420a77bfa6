#include "core/models/gravity.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/models/error.h"

namespace drogue::core::models {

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

double CalcGravityPotential(const GravityData& d, double altitude) {
  switch (d.law) {
    case GravityData::Law::kInverseSquare:
      return kListingGravity * kListingEarthRadius * altitude / (kListingEarthRadius + altitude);
    case GravityData::Law::kConstant:
      return d.g * altitude;
    case GravityData::Law::kTable:
      break;
  }
  const std::vector<double>& h = d.altitude;
  if (!(altitude >= h.front() && altitude <= h.back())) {
    gravity_internal::ThrowOutsideTable(altitude, d);
  }
  double phi = 0.0;  // trapezoids: g is linear on each segment
  for (std::size_t i = 1; i < h.size(); ++i) {
    const double top = std::min(altitude, h[i]);
    if (top <= h[i - 1]) break;
    const double g_top = CalcGravity(d, top);
    phi += 0.5 * (d.g_table[i - 1] + g_top) * (top - h[i - 1]);
  }
  return phi;
}

}  // namespace drogue::core::models
