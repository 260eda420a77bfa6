#pragma once
/// @file
/// The tension-only evaluation of a link between two points (L² slack test, L, L̇, the law's
/// tension clamped at 0), templated on the scalar: every multibody link and the 1974 pair's
/// output rows take their tether from it, so the two agree bit for bit.

#include <cmath>

#include "core/models/scalar_part.h"
#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::multibody {

/// Tether geometry and tension at one state (diagnostics and event functions).
template <typename T>
struct TetherState {
  models::Vector3<T> p_BtPc_I;   ///< [m] from attachment Bt to confluence point Pc, inertial
  T length_squared;      ///< [m²]
  T length;              ///< [m] (0 when slack: not computed there)
  T length_rate;         ///< [m/s] (0 when slack)
  T tension;             ///< [N] ≥ 0
  bool slack;            ///< L ≤ L0 or the law gave T ≤ 0
};

/// The tension-only evaluation of a link between two points, shared by every link law of
/// core/multibody and the 1974 pair's output rows: from the
/// vector `p_BtPc_I` [m] between the link's two points and its rest length `rest` [m], the
/// slack test on L² (no square root of a length that can be zero; rest > 0), then L, L̇ from
/// the points' relative velocity `v_BtPc_I()` (called only while L > L0) and the tension
/// `tension_of(L, L̇)` (likewise), which is clamped: T ≤ 0 leaves the link slack.
template <typename T, class RelativeVelocity, class Tension>
TetherState<T> CalcTensionOnlyLink(const models::Vector3<T>& p_BtPc_I, double rest,
                                   RelativeVelocity&& v_BtPc_I, Tension&& tension_of) {
  using std::sqrt;
  TetherState<T> s;
  s.p_BtPc_I = p_BtPc_I;
  s.length_squared = s.p_BtPc_I.squaredNorm();
  s.length = T(0.0);
  s.length_rate = T(0.0);
  s.tension = T(0.0);
  s.slack = models::ScalarPart(s.length_squared) <= rest * rest;
  if (s.slack) return s;
  s.length = sqrt(s.length_squared);
  const models::Vector3<T> v = v_BtPc_I();
  s.length_rate = s.p_BtPc_I.dot(v) / s.length;
  const T tension = tension_of(s.length, s.length_rate);
  if (models::ScalarPart(tension) <= 0.0) {  // tension only: a damper cannot push
    s.slack = true;
    return s;
  }
  s.tension = tension;
  return s;
}

}  // namespace drogue::core::multibody
