#pragma once
/// @file
/// The 1976 U.S. Standard Atmosphere (NOAA/NASA/USAF, NOAA-S/T 76-1562) from −5 km to 86 km
/// geometric altitude: its seven layers of linear temperature in geopotential altitude H,
/// hydrostatic pressure, the ideal-gas density and the speed of sound of a perfect gas.
/// The temperature is the molecular-scale temperature T_M, from which the standard computes
/// p, ρ and a; its kinetic temperature is lower above 80 km by up to 0.08 K (M/M0 = 0.999579
/// at 86 km). (Above 86 km the standard's temperature is given in geometric altitude with a changing
/// molecular weight; no drogue case flies there.)
///
/// Constants as the standard: r0 = 6,356,766 m, g0' = 9.80665 m/s², R* = 8314.32 J/(kmol·K),
/// M0 = 28.9644 kg/kmol, γ = 1.4, p0 = 101,325 Pa, T0 = 288.15 K. The base pressures follow
/// from p0 and the layers (computed once, as the standard defines them).

#include <array>
#include <cmath>

#include "core/models/atmosphere.h"
#include "core/models/scalar_part.h"

namespace drogue::core::models {
namespace atmosphere_1976 {

inline constexpr int kLayerCount = 7;
/// [m] geopotential altitude of the layer bases (H_b; the top of the last is 84,852 m).
inline constexpr std::array<double, kLayerCount> kBaseAltitude = {
    0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
/// [K/m] the temperature gradients L_b.
inline constexpr std::array<double, kLayerCount> kGradient = {
    -0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002};
inline constexpr double kSeaLevelTemperature = 288.15;  ///< [K] T0
inline constexpr double kSeaLevelPressure = 101325.0;   ///< [Pa] p0
inline constexpr double kEarthRadius = 6356766.0;       ///< [m] r0 of H = r0·Z/(r0 + Z)
inline constexpr double kGravity = 9.80665;             ///< [m/s²] g0'
inline constexpr double kGasConstant = 8314.32;         ///< [J/(kmol·K)] R*
inline constexpr double kMolecularWeight = 28.9644;     ///< [kg/kmol] M0
inline constexpr double kHeatRatio = 1.4;               ///< [-] γ
/// [J/(kg·K)] R*/M0 = 287.0531…
inline constexpr double kSpecificGasConstant = kGasConstant / kMolecularWeight;
/// [K/m] g0'·M0/R*, the hydrostatic constant of the standard.
inline constexpr double kHydrostatic = kGravity * kMolecularWeight / kGasConstant;

/// Geometric altitudes served [m]: −5 km (the standard's lowest) to 86 km.
inline constexpr double kMinAltitude = -5000.0;
inline constexpr double kMaxAltitude = 86000.0;

/// One layer's base: H_b [m], T_b [K], p_b [Pa], L_b [K/m].
struct Layer {
  double base_altitude, base_temperature, base_pressure, gradient;
};

/// The seven layers with their base temperatures and pressures (built once).
const std::array<Layer, kLayerCount>& Layers();

/// Throws RunError naming the altitude when it is NaN or outside [kMinAltitude, kMaxAltitude].
void CheckAltitude(double altitude);

/// The layer of geopotential altitude H [m] (the last whose base is ≤ H; layer 0 below 0).
int FindLayer(double geopotential_altitude);

}  // namespace atmosphere_1976

/// The 1976 U.S. Standard Atmosphere at geometric altitude `altitude` [m]. Throws RunError for
/// NaN or outside −5 km … 86 km. The layer is chosen from the scalar part; within a layer the
/// result is smooth, so Jets carry exact derivatives.
template <typename T>
AtmosphereSample<T> CalcAtmosphere1976(const T& altitude) {
  using std::exp;
  using std::pow;
  using std::sqrt;
  namespace a76 = atmosphere_1976;
  a76::CheckAltitude(ScalarPart(altitude));
  const T h = a76::kEarthRadius * altitude / (a76::kEarthRadius + altitude);
  const int layer = a76::FindLayer(ScalarPart(h));
  const a76::Layer& l = a76::Layers()[static_cast<std::size_t>(layer)];
  const T dh = h - l.base_altitude;
  const T temperature = l.base_temperature + l.gradient * dh;
  // The branch is on the layer's constant gradient, not on the state.
  const T pressure =
      l.gradient == 0.0
          ? T(l.base_pressure * exp(-a76::kHydrostatic * dh / l.base_temperature))
          : T(l.base_pressure *
              pow(temperature / l.base_temperature, -a76::kHydrostatic / l.gradient));
  const T density = pressure / (a76::kSpecificGasConstant * temperature);
  const T speed_of_sound = sqrt(a76::kHeatRatio * a76::kSpecificGasConstant * temperature);
  return AtmosphereSample<T>{temperature, pressure, density, speed_of_sound, h, layer};
}

}  // namespace drogue::core::models
