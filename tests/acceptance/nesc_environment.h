#pragma once
/// @file
/// The NESC check cases' Earth (validation/nesc_common/README.md, spreadsheet rows 5–13), for
/// the acceptance tests that account for what drogue's flat, fixed Earth leaves out.

#include "core/models/units.h"

namespace drogue::test {

inline constexpr double kNescGm = 1.407644311e16;         ///< [ft³/s²]
inline constexpr double kWgs84A = 20925646.99508;         ///< [ft] WGS-84 equatorial radius
inline constexpr double kNescJ2 = 1.08262982e-3;          ///< [-]
inline constexpr double kEarthRate = 7.2921130238677e-5;  ///< [rad/s]
inline constexpr double kRoundEarthRadius = 20902255.199; ///< [ft] cases 4, 5

/// [ft/s²] J2 gravitation in the equatorial plane (radial there), at radius r [ft].
inline double NescEquatorGravitation(double r) {
  const double ratio = kWgs84A / r;
  return kNescGm / (r * r) * (1.0 + 1.5 * kNescJ2 * ratio * ratio);
}

/// [m/s²] J2 gravitation at the equator less the centrifugal term (rotating WGS-84: cases
/// 1–3 and 6–8 start on the equator and fall along its vertical), at altitude z [m].
inline double NescEquatorGravity(double z) {
  const double r = kWgs84A + z / core::models::units::kMetrePerFoot;
  return (NescEquatorGravitation(r) - kEarthRate * kEarthRate * r) * core::models::units::kMetrePerFoot;
}

}  // namespace drogue::test
