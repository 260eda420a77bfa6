#include "core/models/units.h"

namespace drogue::core::models::units {
namespace {

struct UnitRow {
  double english_to_si;
  std::string_view english;
  std::string_view metric;
};

UnitRow Row(Dimension dimension) {
  constexpr double ft = kMetrePerFoot;
  constexpr double lbf = kNewtonPerPoundForce;
  constexpr double slug = kKilogramPerSlug;
  switch (dimension) {
    case Dimension::kNone: return {1.0, "", ""};
    case Dimension::kLength: return {ft, "ft", "m"};
    case Dimension::kArea: return {ft * ft, "ft2", "m2"};
    case Dimension::kVelocity: return {ft, "ft/s", "m/s"};
    case Dimension::kAcceleration: return {ft, "ft/s2", "m/s2"};
    case Dimension::kMass: return {slug, "slug", "kg"};
    case Dimension::kMassRate: return {slug, "slug/s", "kg/s"};
    case Dimension::kForce: return {lbf, "lbf", "N"};
    case Dimension::kTorque: return {lbf * ft, "ft*lbf", "m*N"};
    case Dimension::kInertia: return {slug * ft * ft, "slug*ft2", "kg*m2"};
    case Dimension::kPressure: return {lbf / (ft * ft), "lbf/ft2", "N/m2"};
    case Dimension::kDensity: return {slug / (ft * ft * ft), "slug/ft3", "kg/m3"};
    case Dimension::kStiffness: return {lbf / ft, "lbf/ft", "N/m"};
    case Dimension::kDamping: return {lbf / ft, "lbf*s/ft", "N*s/m"};
    case Dimension::kAreaRate: return {ft * ft, "ft2/s", "m2/s"};
    case Dimension::kAngle: return {kRadianPerDegree, "deg", "deg"};
    case Dimension::kAngularRate: return {kRadianPerDegree, "deg/s", "deg/s"};
    case Dimension::kAngularAccel: return {kRadianPerDegree, "deg/s2", "deg/s2"};
    case Dimension::kTime: return {1.0, "s", "s"};
    case Dimension::kFrequency: return {1.0, "1/s", "1/s"};
  }
  return {1.0, "", ""};
}

}  // namespace

double ToSiFactor(Dimension dimension, UnitSystem system) {
  const UnitRow row = Row(dimension);
  if (system == UnitSystem::kEnglish) return row.english_to_si;
  // Metric boundary: SI already, except that angles are degrees at every boundary.
  switch (dimension) {
    case Dimension::kAngle:
    case Dimension::kAngularRate:
    case Dimension::kAngularAccel: return kRadianPerDegree;
    default: return 1.0;
  }
}

std::string_view UnitSymbol(Dimension dimension, UnitSystem system) {
  const UnitRow row = Row(dimension);
  return system == UnitSystem::kEnglish ? row.english : row.metric;
}

}  // namespace drogue::core::models::units
