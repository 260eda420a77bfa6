#pragma once
/// @file
/// Bodies given directly in a TOML case (beside the 1974 parametrization of items z–gg):
/// mass, inertia tensor about the c.g., c.g. and tether attachment in body axes, and the
/// body's own initial state. SI units and radians (readers convert at the boundary).

#include <array>
#include <optional>

namespace drogue::core::models {

/// A body's own initial state (TOML [forebody.initial] / [decelerator.initial]).
struct BodyInitialData {
  std::array<double, 3> p_IBcm_I{};  ///< [m] c.g. position, inertial
  /// [-] attitude body→inertial as a unit quaternion (w, x, y, z), normalized by the reader.
  std::array<double, 4> q_IB{1.0, 0.0, 0.0, 0.0};
  /// [rad] the 1974 Euler angles (ψ, θ, φ) when the case gave `euler` instead of a
  /// quaternion (q_IB is then their rotation); kept so that a writer gives them back.
  std::optional<std::array<double, 3>> euler;
  std::array<double, 3> v_IBcm_I{};  ///< [m/s] c.g. velocity, inertial
  std::array<double, 3> w_IB_B{};    ///< [rad/s] body rates, body axes
};

/// One body given directly.
struct DirectBodyData {
  double mass = 0;  ///< [kg] (> 0)
  /// [kg m²] inertia tensor about the c.g., body axes, row-major (symmetric positive
  /// definite; the ordinary tensor: off-diagonal entries are −∫xy dm, not the 1974 products).
  std::array<std::array<double, 3>, 3> I_Bcm_B{};
  /// [m] c.g. from the body's reference point, body axes (the forebody's reference point is
  /// O, where its aerodynamics act; the decelerator's is its c.g.: always zero there).
  std::array<double, 3> p_BoBcm_B{};
  /// [m] tether attachment from the reference point, body axes (the decelerator's is its
  /// confluence point Pc, anywhere: off the X axis too).
  std::array<double, 3> p_BoBt_B{};
  BodyInitialData initial;
};

/// The directly given bodies of a case; absent ones follow the 1974 items.
struct DirectBodies {
  std::optional<DirectBodyData> forebody;
  /// Needs Case::decelerator engaged (for its tether, which must be the constant law); the
  /// decelerator's 1974 data (body, inflation, aero) are then unused.
  std::optional<DirectBodyData> decelerator;
  /// [m²] the direct decelerator's constant drag area CdS (drag −½ρ·CdS·|v_air|·v_air at its
  /// c.g.); absent: no aerodynamic load.
  std::optional<double> decelerator_drag_area;
};

}  // namespace drogue::core::models
