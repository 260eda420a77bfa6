#pragma once
/// @file
/// Unit conversions at the input/output boundary. Everything inside core/ and legacy_euler/
/// is SI (m, kg, s, N, rad). The factors are those of NASA-CR-120261 Ch. III §6 (after NASA
/// SP-7012), made mutually consistent: the foot and the pound-force are exact, and every other
/// English unit is derived from them, which reproduces the report's printed factors to all
/// their digits (slug 14.5939029, slug·ft² 1.355817945, lbf/ft² 47.880258, slug/ft³ 515.379).

#include <string>
#include <string_view>

namespace drogue::core::models::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kMetrePerFoot = 0.3048;                 ///< exact
inline constexpr double kNewtonPerPoundForce = 4.4482216152605;  ///< exact
inline constexpr double kKilogramPerSlug = kNewtonPerPoundForce / kMetrePerFoot;
inline constexpr double kRadianPerDegree = kPi / 180.0;
/// The report's DPR (degrees per radian), 57.2957795.
inline constexpr double kDegreePerRadian = 180.0 / kPi;

/// The two unit systems of a 1974 case (OMETRC = 0 English, OMETRC = 1 metric).
enum class UnitSystem { kEnglish, kMetric };

/// Physical dimensions that appear at the boundary. Each has an English and a metric unit;
/// angles are degrees in both systems.
enum class Dimension {
  kNone,          ///< dimensionless
  kLength,        ///< ft | m
  kArea,          ///< ft² | m²
  kVelocity,      ///< ft/s | m/s
  kAcceleration,  ///< ft/s² | m/s²
  kMass,          ///< slug | kg
  kMassRate,      ///< slug/s | kg/s
  kForce,         ///< lbf | N
  kTorque,        ///< ft·lbf | m·N
  kInertia,       ///< slug·ft² | kg·m²
  kPressure,      ///< lbf/ft² | N/m²
  kDensity,       ///< slug/ft³ | kg/m³
  kStiffness,     ///< lbf/ft | N/m
  kDamping,       ///< lbf·s/ft | N·s/m
  kAreaRate,      ///< ft²/s | m²/s
  kAngle,         ///< deg (SI inside: rad)
  kAngularRate,   ///< deg/s (rad/s)
  kAngularAccel,  ///< deg/s² (rad/s²)
  kTime,          ///< s
  kFrequency,     ///< 1/s
};

/// Factor f with SI value = f × boundary value, for a dimension in a unit system.
double ToSiFactor(Dimension dimension, UnitSystem system);

/// Converts a boundary value (case units) to SI.
inline double ToSi(double value, Dimension dimension, UnitSystem system) {
  return value * ToSiFactor(dimension, system);
}
/// Converts an SI value to the boundary (case units).
inline double FromSi(double value, Dimension dimension, UnitSystem system) {
  return value / ToSiFactor(dimension, system);
}

/// The unit's symbol as written in headers and metadata ("ft", "lbf", "deg" …).
std::string_view UnitSymbol(Dimension dimension, UnitSystem system);

}  // namespace drogue::core::models::units
