#pragma once
/// @file
/// The air a case flies in, as one immutable model both formulations read: the atmosphere
/// (the 1962 standard of the 1974 listing, the 1976 standard, or a tabulated profile) and the
/// wind w(Z), the air's velocity in the inertial axes as a function of geometric altitude
/// (none, steady, a linear shear, or tabulated). Built once from the Case (MakeEnvironment);
/// the aerodynamic loads read the air-relative velocity v − w(Z) of each body's reference
/// point (docs/quaternion-formulation.md, "Wind").
///
/// Tables are linear between their rows; a lookup outside a table throws RunError naming the
/// altitude and the table, as the 1962 atmosphere does outside its range.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/models/atmosphere.h"
#include "core/models/atmosphere_1976.h"
#include "core/models/case.h"
#include "core/models/scalar_part.h"

namespace drogue::core::models {

namespace environment_internal {

/// Throws RunError: `altitude` [m] is outside the table `what` (its first and last rows).
[[noreturn]] void ThrowOutsideTable(const std::string& what, double altitude, double lowest,
                                    double highest);

/// The segment i of `nodes` (strictly increasing, ≥ 2 entries) with nodes[i] ≤ z ≤ nodes[i+1];
/// throws (ThrowOutsideTable) when z is NaN or outside.
std::size_t FindSegment(const std::vector<double>& nodes, double z, const std::string& what);

/// Linear interpolation of `values` over `nodes` in segment i at z.
template <typename T>
T Interpolate(const std::vector<double>& nodes, const std::vector<double>& values,
              std::size_t i, const T& z) {
  const T s = (z - nodes[i]) / (nodes[i + 1] - nodes[i]);
  return values[i] + s * (values[i + 1] - values[i]);
}

}  // namespace environment_internal

/// The atmosphere and the wind of a case (immutable; shared by runs and threads).
struct Environment {
  AtmosphereData atmosphere;  ///< SI; the model and, for kTable, its rows
  WindData wind;              ///< SI

  /// Whether a wind is given (kNone: every air-relative velocity is the inertial one, and
  /// the formulations do not subtract anything, so still-air rows stay bit-identical).
  bool has_wind() const { return wind.model != WindModel::kNone; }

  /// The atmosphere at geometric altitude `altitude` [m]. Throws RunError outside the
  /// model's range or the table.
  template <typename T>
  AtmosphereSample<T> Atmosphere(const T& altitude) const {
    namespace ei = environment_internal;
    switch (atmosphere.model) {
      case AtmosphereModel::k1962:
        return CalcAtmosphere1962(altitude);
      case AtmosphereModel::k1976:
        return CalcAtmosphere1976(altitude);
      case AtmosphereModel::kTable:
        break;
    }
    const AtmosphereData& a = atmosphere;
    const std::string what = "atmosphere_table " + a.table_name;
    const std::size_t i = ei::FindSegment(a.altitude, ScalarPart(altitude), what);
    return AtmosphereSample<T>{ei::Interpolate(a.altitude, a.temperature, i, altitude),
                               ei::Interpolate(a.altitude, a.pressure, i, altitude),
                               ei::Interpolate(a.altitude, a.density, i, altitude),
                               ei::Interpolate(a.altitude, a.speed_of_sound, i, altitude),
                               altitude, static_cast<int>(i)};
  }

  /// The wind w(Z) [m/s], inertial axes, at geometric altitude `altitude` [m] (zero without
  /// a wind). Throws RunError outside a wind table.
  template <typename T>
  Eigen::Matrix<T, 3, 1> Wind(const T& altitude) const {
    Eigen::Matrix<T, 3, 1> w;
    switch (wind.model) {
      case WindModel::kNone:
        w.setConstant(T(0.0));
        return w;
      case WindModel::kSteady:
        for (int k = 0; k < 3; ++k) w[k] = T(wind.velocity[static_cast<std::size_t>(k)]);
        return w;
      case WindModel::kShear:
        for (int k = 0; k < 3; ++k) {
          const auto j = static_cast<std::size_t>(k);
          w[k] = wind.velocity[j] + wind.gradient[j] * (altitude - wind.altitude);
        }
        return w;
      case WindModel::kTable:
        break;
    }
    namespace ei = environment_internal;
    const std::size_t i =
        ei::FindSegment(wind.table_altitude, ScalarPart(altitude), "wind table " + wind.table_name);
    const T s = (altitude - wind.table_altitude[i]) /
                (wind.table_altitude[i + 1] - wind.table_altitude[i]);
    for (int k = 0; k < 3; ++k) {
      const auto j = static_cast<std::size_t>(k);
      w[k] = wind.table_velocity[i][j] +
             s * (wind.table_velocity[i + 1][j] - wind.table_velocity[i][j]);
    }
    return w;
  }

  /// The rate of change of the wind along a path, dw/dt = (dw/dZ)·Ż [m/s²], at altitude
  /// `altitude` [m] climbing at `climb_rate` [m/s]: zero for a steady wind (and none), the
  /// gradient for a shear, the segment's slope for a table.
  template <typename T>
  Eigen::Matrix<T, 3, 1> WindRate(const T& altitude, const T& climb_rate) const {
    Eigen::Matrix<T, 3, 1> rate;
    rate.setConstant(T(0.0));
    if (wind.model == WindModel::kShear) {
      for (int k = 0; k < 3; ++k) rate[k] = wind.gradient[static_cast<std::size_t>(k)] * climb_rate;
    } else if (wind.model == WindModel::kTable) {
      namespace ei = environment_internal;
      const std::vector<double>& z = wind.table_altitude;
      const std::size_t i = ei::FindSegment(z, ScalarPart(altitude), "wind table " + wind.table_name);
      for (int k = 0; k < 3; ++k) {
        const auto j = static_cast<std::size_t>(k);
        rate[k] = (wind.table_velocity[i + 1][j] - wind.table_velocity[i][j]) / (z[i + 1] - z[i]) *
                  climb_rate;
      }
    }
    return rate;
  }

  /// The air-relative velocity v − w(Z) [m/s] of a point at altitude `altitude` [m] moving
  /// with `v_I` [m/s]; v_I itself (not recomputed) without a wind.
  template <typename T>
  Eigen::Matrix<T, 3, 1> AirRelative(const Eigen::Matrix<T, 3, 1>& v_I, const T& altitude) const {
    if (!has_wind()) return v_I;
    return v_I - Wind(altitude);
  }
};

/// The environment of a case (its atmosphere and wind, SI).
Environment MakeEnvironment(const Case& c);

}  // namespace drogue::core::models
