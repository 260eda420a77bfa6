#pragma once
/// @file
/// The gravity law of a case, shared by both formulations: the listing's inverse-square law
/// g = G0·(RE/(RE + Z))² (the 1974 program's, the default), a constant g, or a table
/// altitude → g linearly interpolated. Gravity acts along −Z of the inertial frame; this
/// gives its magnitude. Templated on the scalar so that Jets carry exact derivatives.

#include <string>
#include <vector>

#include "core/models/atmosphere.h"
#include "core/models/scalar_part.h"

namespace drogue::core::models {

/// The gravity choice of a case (TOML [environment] gravity, g, gravity_table), SI.
struct GravityData {
  enum class Law {
    kInverseSquare,  ///< the listing's G0·(RE/(RE + Z))² (1974 SUBR), the default
    kConstant,       ///< g everywhere
    kTable,          ///< altitude → g, linear between nodes, an error outside them
  };
  Law law = Law::kInverseSquare;
  double g = 0;                 ///< [m/s²] kConstant: the magnitude (> 0)
  std::vector<double> altitude; ///< [m] kTable: strictly increasing nodes (at least 2)
  std::vector<double> g_table;  ///< [m/s²] kTable: g at the nodes (> 0)
  std::string table_file;       ///< kTable: the CSV file as the case names it (writers)
};

/// Throws InputError unless `d` is a usable law (g > 0; a table of ≥ 2 strictly increasing
/// altitudes with positive g, as many g as altitudes); `where` prefixes the message.
void ValidateGravity(const GravityData& d, const std::string& where);

namespace gravity_internal {
/// Throws RunError: altitude [m] outside the table's [first, last] nodes.
[[noreturn]] void ThrowOutsideTable(double altitude, const GravityData& d);
}  // namespace gravity_internal

/// The gravity magnitude [m/s²] at geometric altitude `altitude` [m] under the law `d`
/// (ValidateGravity'd). The inverse-square law is CalcGravity itself (bit-identical to the
/// 1974 path); a table lookup outside its nodes throws RunError.
template <typename T>
T CalcGravity(const GravityData& d, const T& altitude) {
  switch (d.law) {
    case GravityData::Law::kInverseSquare:
      return CalcGravity(altitude);
    case GravityData::Law::kConstant:
      return T(d.g);
    case GravityData::Law::kTable:
      break;
  }
  const double z = ScalarPart(altitude);
  const std::vector<double>& h = d.altitude;
  if (!(z >= h.front() && z <= h.back())) gravity_internal::ThrowOutsideTable(z, d);
  std::size_t i = 1;
  while (i + 1 < h.size() && z > h[i]) ++i;
  const double slope = (d.g_table[i] - d.g_table[i - 1]) / (h[i] - h[i - 1]);
  return d.g_table[i - 1] + slope * (altitude - h[i - 1]);
}

/// [J/kg] The gravity potential per unit mass at altitude `altitude` [m], Φ(Z) = ∫ g dZ
/// from Z = 0 (kConstant: g·Z; kInverseSquare: G0·RE·Z/(RE + Z)) or from the table's first
/// node (kTable: exact for the linear segments; RunError outside the nodes), so that
/// m·Φ(Z) + ½mv² is conserved under gravity alone (the energy checks of core/multibody).
double CalcGravityPotential(const GravityData& d, double altitude);

}  // namespace drogue::core::models
