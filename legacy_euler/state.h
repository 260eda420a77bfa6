#pragma once
/// @file
/// The legacy state: the 11 generalized coordinates of the 1974 program and their rates,
/// in the listing's COMMON order (PSI, THE, PHI, X, Y, Z, PSIP, THEP, XP, YP, ZP).

#include <array>
#include <cstddef>

namespace drogue::legacy_euler {

/// Indices of the generalized coordinates q; the rates q̇ use the same indices.
namespace q {
enum : std::size_t {
  kPsi,     ///< [rad] ψ (PSI)
  kTheta,   ///< [rad] θ (THE)
  kPhi,     ///< [rad] φ (PHI)
  kX,       ///< [m] X of O (X)
  kY,       ///< [m] (Y)
  kZ,       ///< [m] altitude of O (Z)
  kPsiP,    ///< [rad] ψp (PSIP)
  kThetaP,  ///< [rad] θp (THEP)
  kXp,      ///< [m] decelerator c.g. (XP)
  kYp,      ///< [m] (YP)
  kZp,      ///< [m] (ZP)
  kCount
};
}  // namespace q

/// Coordinates and rates.
struct LegacyState {
  std::array<double, q::kCount> q{};   ///< coordinates
  std::array<double, q::kCount> qd{};  ///< their time derivatives
};

/// Second derivatives (the listing's EE(1..6) and FF(1..5) rearranged in q order).
using LegacyAccelerations = std::array<double, q::kCount>;

}  // namespace drogue::legacy_euler
