#pragma once
/// @file
/// The 1962 U.S. Standard Atmosphere exactly as NASA-CR-120261's subroutines DENS (English)
/// and DENSM (metric) compute it, and the program's inverse-square gravity.
///
/// DENS: geopotential altitude H = r0·Z/(r0 + Z), r0 = 20,855,531 ft; 22 layers with base
/// altitude HB, pressure PB, temperature TB, gradient A and exponent B; in a layer
/// TEMP = 1 + A·(H − HB), T = TB·TEMP and p = PB·TEMP^B, or p = PB·exp(B·(H − HB)) when A = 0.
/// The layer tables are kept digit for digit as the listing's DATA statements (after the
/// OCR reconstruction in docs/legacy-reconstruction.md, English units: ft,
/// lbf/ft², K, 1/ft) and converted once, at compile time, to SI. The conversion is exact
/// (0.3048 m/ft and 4.4482216152605 N/lbf are exact), so SI inside loses nothing and the
/// stored numbers stay checkable against the listing. Above 88.743 km (geopotential) the
/// 1962 standard's temperature is linear in *geometric* altitude; the listing replaces it by
/// the secant in geopotential altitude between the layer bases (a few 0.1 K off mid-layer at
/// 130–700 km, far above any drogue case); we keep the listing's form.

#include <array>
#include <cmath>

#include "core/models/scalar_part.h"
#include "core/models/time_dual.h"
#include "core/models/units.h"

namespace drogue::core::models {

/// One layer of the 1962 atmosphere, SI.
struct AtmosphereLayer1962 {
  double base_altitude;     ///< [m] geopotential altitude of the layer base (1974: HB)
  double base_temperature;  ///< [K] (1974: TB)
  double base_pressure;     ///< [Pa] (1974: PB)
  double gradient;          ///< [1/m] (1/TB)·dT/dH (1974: A); 0 for an isothermal layer
  /// [-] pressure exponent of TEMP (1974: B) when gradient ≠ 0; [1/m] coefficient of
  /// (H − HB) in the exponential when gradient = 0.
  double exponent;
};

/// The atmosphere at one altitude (1974 DENS outputs P, RHO, CS and the temperature T).
template <typename T>
struct AtmosphereSample {
  T temperature;            ///< [K] (1974: T)
  T pressure;               ///< [Pa] (1974: P)
  T density;                ///< [kg/m³] (1974: RHO)
  T speed_of_sound;         ///< [m/s] (1974: CS, VS in SUBR)
  T geopotential_altitude;  ///< [m] (1974: H)
  int layer;                ///< 0-based layer index (the listing's I − 1)
};

namespace atmosphere_1962 {

inline constexpr int kLayerCount = 22;

/// The listing's DATA HB [ft], geopotential (reconstructed, see docs).
inline constexpr std::array<double, kLayerCount> kHbFt = {
    0.,        36089.239, 65616.798, 104986.88, 154199.48, 170603.67, 200131.23, 259186.35,
    291153.40, 323002.75, 354753.59, 386406.39, 480781.04, 512046.16, 543215.48, 605268.46,
    728243.91, 939894.75, 1234619.4, 1520799.4, 1798726.4, 2068776.6};
/// DATA PB [lbf/ft²].
inline constexpr std::array<double, kLayerCount> kPbPsf = {
    2116.217,       472.67922,       114.34505,      18.128852,     2.3162994,
    1.2322512,      .38032173,       .021672818,     .0034331482,   .00062812953,
    .00015359986,   .000052666807,   .000010571582,  .0000077157071, .0000058324672,
    .0000035196139, .00000145371,    .39343987E-6,   .84176667E-7,  .22884174E-7,
    .72058936E-8,   .24891264E-8};
/// DATA TB [K].
inline constexpr std::array<double, kLayerCount> kTbK = {
    288.15,  216.65,  216.65,  228.65,  270.65,  270.65,  252.65,  180.65,
    180.65,  210.65,  260.65,  360.65,  960.65,  1110.65, 1210.65, 1350.65,
    1550.65, 1830.65, 2160.65, 2420.65, 2590.65, 2700.65};
/// DATA A [1/ft].
inline constexpr std::array<double, kLayerCount> kAPerFt = {
    -.68755856E-5, 0.,           .14068775E-5, .37325169E-5, 0.,           -.22523554E-5,
    -.48256481E-5, 0.,           .52141408E-5, .74757236E-5, .12120769E-4, .17628281E-4,
    .49941997E-5,  .28886537E-5, .18635746E-5, .12041172E-5, .85314774E-6, .6116347E-6,
    .42048419E-6,  .25268899E-6, .1572315E-6,  0.};
/// DATA B [-] (A ≠ 0) or [1/ft] (A = 0).
inline constexpr std::array<double, kLayerCount> kB = {
    5.255886,   -.48063102E-4, -34.163232, -12.201179, -.38473567E-4, 17.081627,
    8.540804,   -.57641135E-4, -11.055224, -6.6127901, -3.2961763,    -1.6390858,
    -2.1704464, -3.2456979,    -4.6156949, -6.4033868, -7.8733159,    -9.3039039,
    -11.4627,   -17.025198,    -25.562133, 0.};

/// r0 of the geopotential conversion, 20,855,531 ft (DENS), in metres.
inline constexpr double kGeopotentialRadius = 20855531.0 * units::kMetrePerFoot;
/// DENS: RHO = .3236414E-3·P/T with P [lbf/ft²], T [K], RHO [slug/ft³]; here in SI,
/// RHO [kg/m³] = c·P [Pa]/T, i.e. 1/c = 287.053 J/(kg·K).
inline constexpr double kDensityFactor =
    .3236414E-3 * (units::kKilogramPerSlug / (units::kMetrePerFoot * units::kMetrePerFoot *
                                             units::kMetrePerFoot)) /
    (units::kNewtonPerPoundForce / (units::kMetrePerFoot * units::kMetrePerFoot));
/// DENS: CS = 65.770322·sqrt(T) ft/s; in m/s (DENSM prints 20.04679).
inline constexpr double kSoundSpeedFactor = 65.770322 * units::kMetrePerFoot;

/// The tables in SI (converted once, at compile time).
constexpr std::array<AtmosphereLayer1962, kLayerCount> MakeLayers() {
  constexpr double ft = units::kMetrePerFoot;
  constexpr double psf = units::kNewtonPerPoundForce / (ft * ft);
  std::array<AtmosphereLayer1962, kLayerCount> layers{};
  for (int i = 0; i < kLayerCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool isothermal = kAPerFt[k] == 0.0;
    layers[k] = AtmosphereLayer1962{kHbFt[k] * ft, kTbK[k], kPbPsf[k] * psf, kAPerFt[k] / ft,
                                    isothermal ? kB[k] / ft : kB[k]};
  }
  return layers;
}
inline constexpr std::array<AtmosphereLayer1962, kLayerCount> kLayers = MakeLayers();

/// Lowest and highest geometric altitude served [m]: the 1962 standard's range, −5 km to
/// 700 km. (The listing itself extrapolates layer 1 below 0 and layer 22 above 700 km.)
inline constexpr double kMinAltitude = -5000.0;
inline constexpr double kMaxAltitude = 700000.0;

/// Throws RunError naming the altitude when it is NaN or outside [kMinAltitude, kMaxAltitude].
void CheckAltitude(double altitude);

/// Layer index for geopotential altitude H [m], as DENS's search: I from 2 while H ≥ HB(I).
int FindLayer(double geopotential_altitude);

/// T, p, ρ, a within `layer` at geopotential altitude H [m] (no range check; for tests of
/// continuity at the layer bases and for CalcAtmosphere).
template <typename T>
AtmosphereSample<T> EvaluateLayer(int layer, const T& geopotential_altitude) {
  using std::exp;
  using std::pow;
  using std::sqrt;
  const AtmosphereLayer1962& l = kLayers[static_cast<std::size_t>(layer)];
  const T dh = geopotential_altitude - l.base_altitude;
  const T temp_ratio = 1.0 + l.gradient * dh;  // 1974: TEMP = 1. + A(I)*DH
  const T temperature = l.base_temperature * temp_ratio;
  // The listing branches on the constant A(I), not on the state: no scalar-part test needed.
  const T pressure_ratio =
      l.gradient == 0.0 ? T(exp(l.exponent * dh)) : T(pow(temp_ratio, l.exponent));
  const T pressure = l.base_pressure * pressure_ratio;
  return AtmosphereSample<T>{temperature, pressure, kDensityFactor * pressure / temperature,
                             kSoundSpeedFactor * sqrt(temperature), geopotential_altitude,
                             layer};
}

}  // namespace atmosphere_1962

/// The 1962 U.S. Standard Atmosphere at geometric altitude `altitude` [m] above sea level
/// (1974: DENS(Z, P, RHO, CS) / DENSM). Throws RunError for NaN or for altitudes outside
/// −5 km … 700 km. The layer is chosen from the scalar part; within a layer the result is
/// smooth, so Jets carry exact derivatives.
template <typename T>
AtmosphereSample<T> CalcAtmosphere1962(const T& altitude) {
  namespace a62 = atmosphere_1962;
  a62::CheckAltitude(ScalarPart(altitude));
  const T h = a62::kGeopotentialRadius * altitude / (a62::kGeopotentialRadius + altitude);
  return a62::EvaluateLayer(a62::FindLayer(ScalarPart(h)), h);
}

/// dρ/dt [kg/m³/s] of the 1962 atmosphere at geometric altitude `altitude` [m] climbing at
/// `altitude_rate` [m/s]: dρ/dZ·Ż, exact (the chain rule through TimeDual; the layer is
/// chosen as CalcAtmosphere1962 chooses it).
template <typename T>
T CalcDensityRate1962(const T& altitude, const T& altitude_rate) {
  return CalcAtmosphere1962(TimeDual<T>(altitude, altitude_rate)).density.d;
}

/// G0 of the listing, 32.17 ft/s² (metric deck: 9.805416 m/s²) [m/s²].
inline constexpr double kListingGravity = 32.17 * units::kMetrePerFoot;
/// RE of the listing's gravity, 20,926,435 ft (metric deck: 6,378,377 m) [m]. Note that it
/// is not the atmosphere's r0 (20,855,531 ft): the program used two radii.
inline constexpr double kListingEarthRadius = 20926435.0 * units::kMetrePerFoot;

/// Gravitational acceleration magnitude [m/s²] at geometric altitude `altitude` [m]:
/// g = G0·(RE/(RE + Z))² (1974 SUBR: G = G0*(RE/(Z+RE))**2).
template <typename T>
T CalcGravity(const T& altitude) {
  const T ratio = kListingEarthRadius / (kListingEarthRadius + altitude);
  return kListingGravity * ratio * ratio;
}

}  // namespace drogue::core::models
