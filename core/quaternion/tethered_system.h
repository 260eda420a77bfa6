#pragma once
/// @file
/// The quaternion Newton–Euler formulation of the forebody + decelerator pair joined by a
/// tension-only tether, and its single-body mode (forebody alone). Every function on the path
/// to ẋ is templated on the scalar T (double or ceres::Jet); model constants stay double.
///
/// Flattened state of the pair (26 numbers, TetheredStateIndex):
///
///   [ 0.. 2] p_IBcm_I  forebody c.g. position, inertial               [m]
///   [ 3.. 5] v_IBcm_I  forebody c.g. velocity, inertial               [m/s]
///   [ 6.. 9] q_IB      forebody attitude, body→inertial, Q0 Q1 Q2 Q3  [-]
///   [10..12] w_IB_B    forebody angular velocity, forebody axes       [rad/s]
///   [13..15] p_IPo_I   decelerator c.g. position, inertial            [m]
///   [16..18] v_IPo_I   decelerator c.g. velocity, inertial            [m/s]
///   [19..22] q_IP      decelerator attitude, body→inertial, QP0..QP3  [-]
///   [23..25] w_IP_P    decelerator angular velocity, decelerator axes [rad/s]
///
/// Single-body mode (SingleBodySystem) uses the first 13 elements only.
/// Configuration size 26 (or 13), tangent size 24 (or 12): each quaternion has 4 components
/// but 3 degrees of freedom. Jacobians from this file are in raw quaternion components.

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "core/models/scalar_part.h"
#include "core/quaternion/coupled_added_mass.h"
#include "core/quaternion/rigid_body_dynamics.h"

namespace drogue::core {

/// Element order of the 26-element state of the tethered pair.
struct TetheredStateIndex {
  static constexpr int kForebody = 0;      ///< offset of the forebody's 13 elements
  static constexpr int kDecelerator = 13;  ///< offset of the decelerator's 13 elements
  static constexpr int kSize = 26;
  // Absolute indices, for readers of flattened rows.
  static constexpr int kPx = kForebody + RigidBodyStateIndex::kPx;
  static constexpr int kVx = kForebody + RigidBodyStateIndex::kVx;
  static constexpr int kQ0 = kForebody + RigidBodyStateIndex::kQ0;
  static constexpr int kWx = kForebody + RigidBodyStateIndex::kWx;
  static constexpr int kPpx = kDecelerator + RigidBodyStateIndex::kPx;
  static constexpr int kVpx = kDecelerator + RigidBodyStateIndex::kVx;
  static constexpr int kQp0 = kDecelerator + RigidBodyStateIndex::kQ0;
  static constexpr int kWpx = kDecelerator + RigidBodyStateIndex::kWx;
};

template <typename T>
using TetheredState = Eigen::Matrix<T, TetheredStateIndex::kSize, 1>;
using TetheredStated = TetheredState<double>;
using RigidBodyStated = RigidBodyState<double>;

// ---------------------------------------------------------------------------------------
// Tension laws. A law is any type with
//   double rest_length() const;                                  // L0 > 0 [m]
//   template <typename T> T CalcTension(const T& L, const T& L_dot) const;  // L > L0 [N]
//   template <typename T> T CalcStrainEnergy(const T& L) const;  // for conservation checks
// The system only calls CalcTension while L > L0 and clamps its result at 0 (tension only).
// core/models/tether_spring.h (the 1974 quasilinear spring) plugs in through the same interface.
// ---------------------------------------------------------------------------------------

/// Linear spring-damper T = k (L − L0) + c L̇ (the benchmark's tether).
struct LinearTetherLaw {
  double stiffness{0.0};    ///< [N/m] k
  double damping{0.0};      ///< [N s/m] c
  double rest_length{1.0};  ///< [m] L0 (> 0: slack for L ≤ L0)

  double unstretched_length() const { return rest_length; }
  template <typename T>
  T CalcTension(const T& length, const T& length_rate) const {
    return stiffness * (length - rest_length) + damping * length_rate;
  }
  /// Strain energy ½ k (L − L0)² for L > L0, else 0 (damping stores none). [J]
  template <typename T>
  T CalcStrainEnergy(const T& length) const {
    if (ScalarPart(length) <= rest_length) return T(0.0);
    const T e = length - rest_length;
    return 0.5 * stiffness * e * e;
  }
};

// ---------------------------------------------------------------------------------------
// External loads (aerodynamics later, from core/models/aero_loads.h). A loads type has
//   template <typename T>
//   void CalcLoads(double t, const RigidBodyKinematics<T>& forebody,
//                  const RigidBodyKinematics<T>* decelerator,  // nullptr in single-body mode
//                  BodyLoad<T>* forebody_load, BodyLoad<T>* decelerator_load) const;
// Each BodyLoad is a force at a body point (from O for the forebody — aero acts at O —, from
// the c.g. Po for the decelerator) plus a free couple, body axes. Gravity is applied by the
// system itself and must not be added here (except as a correction, as the NESC tests do).
// ---------------------------------------------------------------------------------------

/// No loads beyond gravity (vacuum).
struct NoExternalLoads {
  template <typename T>
  void CalcLoads(double, const RigidBodyKinematics<T>&, const RigidBodyKinematics<T>*,
                 BodyLoad<T>*, BodyLoad<T>*) const {}
};

// ---------------------------------------------------------------------------------------
// Apparent (added) mass of the decelerator: diag(MPL, MPS, MPS) and apparent inertias
// diag(IA, IT, IT), in decelerator axes about Po, and their time rates (inflation). A model
// type has `static constexpr bool kIsZero` and
//   template <typename T> ApparentMass<T> Calc(double t) const;
// ---------------------------------------------------------------------------------------

/// Apparent mass and inertia of the decelerator at one instant, decelerator axes.
template <typename T>
struct ApparentMass {
  T axial_mass{0.0};            ///< [kg] (1974: MPAL)
  T transverse_mass{0.0};       ///< [kg] (1974: MPAS)
  T axial_inertia{0.0};         ///< [kg m²] added to IXPB
  T transverse_inertia{0.0};    ///< [kg m²] added to IYPB
  /// In a wind (moving_air): the fluid's momentum moves with the air, so Kirchhoff's
  /// equations take the velocity of Po relative to it, v_air_P (P axes), and the air's own
  /// acceleration along the path, wind_rate_P = R_PI dw/dt [m/s²] (zero in a steady wind).
  bool moving_air = false;
  Vector3<T> v_air_P = Vector3<T>::Zero();
  Vector3<T> wind_rate_P = Vector3<T>::Zero();
  T axial_mass_rate{0.0};       ///< [kg/s]
  T transverse_mass_rate{0.0};  ///< [kg/s]
  T axial_inertia_rate{0.0};    ///< [kg m²/s]
  T transverse_inertia_rate{0.0};  ///< [kg m²/s]
  /// [kg m] MPAS·d, the lateral added mass times its distance d ahead of Po along X_pb: the
  /// v–ω coupling block of the mass matrix, P_B += c·(ω × e_x), H_B += c·(e_x × v_B). Read
  /// only when `coupled` (otherwise the matrix is diagonal, as the listing's).
  T lateral_moment{0.0};
  T lateral_moment_rate{0.0};  ///< [kg m/s] its time rate
  bool coupled = false;  ///< whether the coupling block is present
};

/// Plain mass: no apparent mass (the Kirchhoff terms vanish and are skipped at compile time).
struct NoApparentMass {
  static constexpr bool kIsZero = true;
  template <typename T>
  ApparentMass<T> Calc(double) const {
    return {};
  }
};

/// Constant apparent mass (a fully inflated canopy); for tests of the Kirchhoff terms.
struct ConstantApparentMass {
  static constexpr bool kIsZero = false;
  double axial_mass{0.0}, transverse_mass{0.0}, axial_inertia{0.0}, transverse_inertia{0.0};
  template <typename T>
  ApparentMass<T> Calc(double) const {
    ApparentMass<T> a;
    a.axial_mass = T(axial_mass);
    a.transverse_mass = T(transverse_mass);
    a.axial_inertia = T(axial_inertia);
    a.transverse_inertia = T(transverse_inertia);
    return a;
  }
};

// ---------------------------------------------------------------------------------------
// State-dependent models (additive extension). A tension law or apparent-mass model whose
// values depend on more than (L, L̇) or t — the 1974 tether's CSIGP and MPL follow the
// inflation and the air density at the forebody's altitude — may instead provide
//   template <typename T> T CalcTension(double t, const RigidBodyKinematics<T>& forebody,
//                                       const RigidBodyKinematics<T>& decelerator,
//                                       const T& L, const T& L_dot) const;
//   template <typename T> ApparentMass<T> Calc(double t, const RigidBodyKinematics<T>& forebody,
//                                              const RigidBodyKinematics<T>& decelerator) const;
// and the system calls these (detected at compile time) in place of the plain forms.
// ---------------------------------------------------------------------------------------

template <class Law, class T, class = void>
struct HasStateDependentTension : std::false_type {};
template <class Law, class T>
struct HasStateDependentTension<
    Law, T,
    std::void_t<decltype(std::declval<const Law&>().CalcTension(
        0.0, std::declval<const RigidBodyKinematics<T>&>(),
        std::declval<const RigidBodyKinematics<T>&>(), std::declval<const T&>(),
        std::declval<const T&>()))>> : std::true_type {};

template <class Model, class T, class = void>
struct HasStateDependentApparentMass : std::false_type {};
template <class Model, class T>
struct HasStateDependentApparentMass<
    Model, T,
    std::void_t<decltype(std::declval<const Model&>().template Calc<T>(
        0.0, std::declval<const RigidBodyKinematics<T>&>(),
        std::declval<const RigidBodyKinematics<T>&>()))>> : std::true_type {};

// ---------------------------------------------------------------------------------------
// Per-evaluation environment (additive extension). When the state-dependent models share
// work — the case models all need the air at the forebody, the drag-area history and the
// decelerator's mass properties — the Loads type may provide
//   template <typename T> Env CalcEnvironment(double t, const RigidBodyKinematics<T>& forebody,
//                                             const RigidBodyKinematics<T>& decelerator) const;
// The system then computes it once per CalcDerivative and hands it (const Env&, as a last
// argument) to whichever of these overloads exist, in place of the forms above:
//   law.CalcTension(t, forebody, decelerator, L, L_dot, env)
//   loads.CalcLoads(t, forebody, &decelerator, forebody_load, decelerator_load, env)
//   added_mass.Calc<T>(t, forebody, decelerator, env)
// Each overload must give exactly what its plain form gives: the environment is a cache.
// ---------------------------------------------------------------------------------------

/// The environment of loads types without CalcEnvironment.
struct NoEnvironment {};

template <class Loads, class T, class = void>
struct HasEnvironment : std::false_type {};
template <class Loads, class T>
struct HasEnvironment<
    Loads, T,
    std::void_t<decltype(std::declval<const Loads&>().CalcEnvironment(
        0.0, std::declval<const RigidBodyKinematics<T>&>(),
        std::declval<const RigidBodyKinematics<T>&>()))>> : std::true_type {};

template <class Law, class T, class Env, class = void>
struct HasEnvironmentTension : std::false_type {};
template <class Law, class T, class Env>
struct HasEnvironmentTension<
    Law, T, Env,
    std::void_t<decltype(std::declval<const Law&>().CalcTension(
        0.0, std::declval<const RigidBodyKinematics<T>&>(),
        std::declval<const RigidBodyKinematics<T>&>(), std::declval<const T&>(),
        std::declval<const T&>(), std::declval<const Env&>()))>> : std::true_type {};

template <class Loads, class T, class Env, class = void>
struct HasEnvironmentLoads : std::false_type {};
template <class Loads, class T, class Env>
struct HasEnvironmentLoads<
    Loads, T, Env,
    std::void_t<decltype(std::declval<const Loads&>().CalcLoads(
        0.0, std::declval<const RigidBodyKinematics<T>&>(),
        std::declval<const RigidBodyKinematics<T>*>(), std::declval<BodyLoad<T>*>(),
        std::declval<BodyLoad<T>*>(), std::declval<const Env&>()))>> : std::true_type {};

template <class Model, class T, class Env, class = void>
struct HasEnvironmentApparentMass : std::false_type {};
template <class Model, class T, class Env>
struct HasEnvironmentApparentMass<
    Model, T, Env,
    std::void_t<decltype(std::declval<const Model&>().template Calc<T>(
        0.0, std::declval<const RigidBodyKinematics<T>&>(),
        std::declval<const RigidBodyKinematics<T>&>(), std::declval<const Env&>()))>>
    : std::true_type {};

/// A decelerator given directly (core/models/case_bodies.h): a full inertia tensor and the
/// tether's attachment anywhere in its axes. It has no apparent mass.
struct GeneralDeceleratorParameters {
  Eigen::Matrix3d I_Po_P{Eigen::Matrix3d::Identity()};  ///< [kg m²] about its c.g. Po
  Eigen::Vector3d p_PoPc_P{Eigen::Vector3d::Zero()};    ///< [m] tether attachment from Po
};

/// Axisymmetric decelerator: body axes at its c.g. Po, X_pb toward the confluence point Pc.
struct DeceleratorParameters {
  double mass{1.0};                ///< [kg] (1974: XMP)
  double axial_inertia{1.0};       ///< [kg m²] about X_pb (1974: IXPB)
  double transverse_inertia{1.0};  ///< [kg m²] about Y_pb = Z_pb (1974: IYPB)
  double confluence_distance{0.0}; ///< [m] Po to Pc along X_pb (1974: AP)
  /// Engaged: the decelerator is this general rigid body instead (axial_inertia,
  /// transverse_inertia and confluence_distance unused; the AddedMass model is not called),
  /// moving by the general Euler equations.
  std::optional<GeneralDeceleratorParameters> general;
};

/// Everything constant about the pair.
struct TetheredSystemParameters {
  RigidBodyParameters forebody;                      ///< p_BoBcm_B = (XBAR, YBAR, ZBAR)
  Eigen::Vector3d p_BoBt_B{Eigen::Vector3d::Zero()}; ///< [m] tether attachment (A, B, C) from O
  DeceleratorParameters decelerator;
  Eigen::Vector3d g_I{0.0, 0.0, -9.80665};           ///< [m/s²] uniform gravity, inertial
};

/// Tether geometry and tension at one state (diagnostics and event functions).
template <typename T>
struct TetherState {
  Vector3<T> p_BtPc_I;   ///< [m] from attachment Bt to confluence point Pc, inertial
  T length_squared;      ///< [m²]
  T length;              ///< [m] (0 when slack: not computed there)
  T length_rate;         ///< [m/s] (0 when slack)
  T tension;             ///< [N] ≥ 0
  bool slack;            ///< L ≤ L0 or the law gave T ≤ 0
};

/// The tension-only evaluation of a link between two points, shared by TetheredSystem and
/// core/multibody (whose pair is bit-identical to TetheredSystem's through it): from the
/// vector `p_BtPc_I` [m] between the link's two points and its rest length `rest` [m], the
/// slack test on L² (no square root of a length that can be zero; rest > 0), then L, L̇ from
/// the points' relative velocity `v_BtPc_I()` (called only while L > L0) and the tension
/// `tension_of(L, L̇)` (likewise), which is clamped: T ≤ 0 leaves the link slack.
template <typename T, class RelativeVelocity, class Tension>
TetherState<T> CalcTensionOnlyLink(const Vector3<T>& p_BtPc_I, double rest,
                                   RelativeVelocity&& v_BtPc_I, Tension&& tension_of) {
  using std::sqrt;
  TetherState<T> s;
  s.p_BtPc_I = p_BtPc_I;
  s.length_squared = s.p_BtPc_I.squaredNorm();
  s.length = T(0.0);
  s.length_rate = T(0.0);
  s.tension = T(0.0);
  s.slack = ScalarPart(s.length_squared) <= rest * rest;
  if (s.slack) return s;
  s.length = sqrt(s.length_squared);
  const Vector3<T> v = v_BtPc_I();
  s.length_rate = s.p_BtPc_I.dot(v) / s.length;
  const T tension = tension_of(s.length, s.length_rate);
  if (ScalarPart(tension) <= 0.0) {  // tension only: a damper cannot push
    s.slack = true;
    return s;
  }
  s.tension = tension;
  return s;
}

/// Forebody + decelerator on a tether. `TensionLaw`, `Loads`, `AddedMass` are the pluggable
/// models described above; the class holds only immutable parameters (the derivative is a
/// pure function of t and x), so one instance may be shared by integrators and threads.
template <class TensionLaw = LinearTetherLaw, class Loads = NoExternalLoads,
          class AddedMass = NoApparentMass>
class TetheredSystem {
 public:
  using State = TetheredStated;
  static constexpr int kSize = TetheredStateIndex::kSize;

  TetheredSystem(const TetheredSystemParameters& parameters, const TensionLaw& law,
                 const Loads& loads = Loads{}, const AddedMass& added_mass = AddedMass{})
      : parameters_(parameters), forebody_(parameters.forebody), law_(law), loads_(loads),
        added_mass_(added_mass),
        p_BcmBt_B_(parameters.p_BoBt_B - parameters.forebody.p_BoBcm_B),
        p_PoPc_P_(parameters.decelerator.general
                      ? parameters.decelerator.general->p_PoPc_P
                      : Eigen::Vector3d(parameters.decelerator.confluence_distance, 0.0, 0.0)),
        general_decelerator_(GeneralDeceleratorModel(parameters.decelerator)) {}

  const TetheredSystemParameters& parameters() const { return parameters_; }
  const RigidBodyModel& forebody() const { return forebody_; }
  const TensionLaw& tension_law() const { return law_; }
  /// [m] tether attachment from the forebody c.g., forebody axes.
  const Eigen::Vector3d& p_BcmBt_B() const { return p_BcmBt_B_; }
  /// [m] confluence point from the decelerator c.g., decelerator axes.
  const Eigen::Vector3d& p_PoPc_P() const { return p_PoPc_P_; }

  /// Tether geometry, rate and tension at time t [s] from the two bodies' kinematics (t is
  /// always given: a law that depends on it, as the case's tether through the inflation,
  /// reads it).
  template <typename T>
  TetherState<T> CalcTether(double t, const RigidBodyKinematics<T>& fb,
                            const RigidBodyKinematics<T>& dc) const {
    return CalcTether(t, fb, dc, NoEnvironment{});
  }

  /// As above, with the per-evaluation environment `env` of the loads type (see
  /// HasEnvironment; NoEnvironment when there is none).
  template <typename T, class Env>
  TetherState<T> CalcTether(double t, const RigidBodyKinematics<T>& fb,
                            const RigidBodyKinematics<T>& dc, const Env& env) const {
    const Vector3<T> p_BcmBt_B = p_BcmBt_B_.template cast<T>();
    const Vector3<T> p_PoPc_P = p_PoPc_P_.template cast<T>();
    return CalcTensionOnlyLink<T>(
        dc.PointPosition(p_PoPc_P) - fb.PointPosition(p_BcmBt_B), law_.unstretched_length(),
        [&] { return Vector3<T>(dc.PointVelocity(p_PoPc_P) - fb.PointVelocity(p_BcmBt_B)); },
        [&](const T& length, const T& length_rate) -> T {
          if constexpr (HasEnvironmentTension<TensionLaw, T, Env>::value) {
            return law_.CalcTension(t, fb, dc, length, length_rate, env);
          } else if constexpr (HasStateDependentTension<TensionLaw, T>::value) {
            static_cast<void>(env);
            return law_.CalcTension(t, fb, dc, length, length_rate);
          } else {
            static_cast<void>(env);
            return law_.CalcTension(length, length_rate);
          }
        });
  }

  /// ẋ = f(t, x) for any scalar T.
  template <typename T>
  void CalcDerivative(double t, const TetheredState<T>& x, TetheredState<T>* xdot) const {
    using Idx = TetheredStateIndex;
    const RigidBodyKinematics<T> fb = UnpackRigidBody<T>(x, Idx::kForebody);
    const RigidBodyKinematics<T> dc = UnpackRigidBody<T>(x, Idx::kDecelerator);
    if constexpr (HasEnvironment<Loads, T>::value) {
      CalcDerivativeIn(t, fb, dc, loads_.CalcEnvironment(t, fb, dc), xdot);
    } else {
      CalcDerivativeIn(t, fb, dc, NoEnvironment{}, xdot);
    }
  }

  /// Double-precision right-hand side in the form the integrators call.
  void operator()(double t, const State& x, State& xdot) const { CalcDerivative(t, x, &xdot); }

  /// Projection after an integration step: renormalize both quaternions.
  void Project(State* x) const {
    NormalizeQuaternionAt(x, TetheredStateIndex::kForebody);
    NormalizeQuaternionAt(x, TetheredStateIndex::kDecelerator);
  }

  /// Tether diagnostics at time t [s] and a double state.
  TetherState<double> CalcTether(double t, const State& x) const {
    return CalcTether(t, UnpackRigidBody<double>(x, TetheredStateIndex::kForebody),
                      UnpackRigidBody<double>(x, TetheredStateIndex::kDecelerator));
  }

  /// Event function for slack↔taut at time t [s]: L² − L0² [m²] (changes sign when the tether
  /// goes taut or slack by length; the damper clamp is a second, rarer kink not located here).
  double CalcTetherStretchFunction(double t, const State& x) const {
    const double rest = law_.unstretched_length();
    return CalcTether(t, x).length_squared - rest * rest;
  }

  /// Mechanical energy at time t [s]: kinetic + gravity potential + tether strain energy [J]
  /// (plain-mass decelerator; apparent-mass kinetic energy not included).
  double CalcTotalEnergy(double t, const State& x) const {
    using Idx = TetheredStateIndex;
    const auto fb = UnpackRigidBody<double>(x, Idx::kForebody);
    const auto dc = UnpackRigidBody<double>(x, Idx::kDecelerator);
    const auto& d = parameters_.decelerator;
    const Eigen::Matrix3d I_P = DeceleratorInertia();
    const double m = parameters_.forebody.mass;
    double e = 0.5 * m * fb.v_IBcm_I.squaredNorm() +
               0.5 * fb.w_IB_B.dot(forebody_.I_Bcm_B() * fb.w_IB_B) -
               m * parameters_.g_I.dot(fb.p_IBcm_I);
    const DeceleratorKinematics<double> P = AsDecelerator(dc);
    e += 0.5 * d.mass * P.v_IPo_I.squaredNorm() +
         0.5 * P.w_IP_P.dot(I_P * P.w_IP_P) - d.mass * parameters_.g_I.dot(P.p_IPo_I);
    const TetherState<double> tether = CalcTether(t, fb, dc);
    if (tether.length_squared > 0.0) {
      e += law_.CalcStrainEnergy(std::sqrt(tether.length_squared));
    }
    return e;
  }

  /// Linear momentum of the pair, inertial [kg m/s].
  Eigen::Vector3d CalcLinearMomentum(const State& x) const {
    using Idx = TetheredStateIndex;
    return parameters_.forebody.mass * x.segment<3>(Idx::kVx) +
           parameters_.decelerator.mass * x.segment<3>(Idx::kVpx);
  }

  /// Angular momentum of the pair about the inertial origin, inertial [kg m²/s].
  Eigen::Vector3d CalcAngularMomentum(const State& x) const {
    using Idx = TetheredStateIndex;
    const auto fb = UnpackRigidBody<double>(x, Idx::kForebody);
    const auto dc = UnpackRigidBody<double>(x, Idx::kDecelerator);
    const auto& d = parameters_.decelerator;
    const Eigen::Matrix3d I_P = DeceleratorInertia();
    const DeceleratorKinematics<double> P = AsDecelerator(dc);
    return parameters_.forebody.mass * fb.p_IBcm_I.cross(fb.v_IBcm_I) +
           fb.R_IB * (forebody_.I_Bcm_B() * fb.w_IB_B) +
           d.mass * P.p_IPo_I.cross(P.v_IPo_I) + P.R_IP * (I_P * P.w_IP_P);
  }

 private:
  // ẋ from the two bodies' kinematics and the per-evaluation environment `env`.
  template <typename T, class Env>
  void CalcDerivativeIn(double t, const RigidBodyKinematics<T>& fb,
                        const RigidBodyKinematics<T>& dc, const Env& env,
                        TetheredState<T>* xdot) const {
    using Idx = TetheredStateIndex;
    const TetherState<T> tether = CalcTether(t, fb, dc, env);

    BodyLoad<T> fb_load, dc_load;
    if constexpr (HasEnvironmentLoads<Loads, T, Env>::value) {
      loads_.CalcLoads(t, fb, &dc, &fb_load, &dc_load, env);
    } else {
      loads_.CalcLoads(t, fb, &dc, &fb_load, &dc_load);
    }

    // Forebody: gravity at the c.g., tether at Bt, external load at its point.
    ForceTorqueAboutCm<T> fb_total;
    const Matrix3<T> R_BI = fb.R_IB.transpose();
    fb_total.f_B = R_BI * (parameters_.forebody.mass * parameters_.g_I).template cast<T>();
    fb_total.Add(fb_load, parameters_.forebody.p_BoBcm_B);

    // Decelerator: gravity at Po, tether at Pc, external load.
    ForceTorqueAboutCm<T> dc_total;
    const Matrix3<T> R_PI = AsDecelerator(dc).R_IP.transpose();
    dc_total.f_B = R_PI * (parameters_.decelerator.mass * parameters_.g_I).template cast<T>();
    dc_total.Add(dc_load, Eigen::Vector3d::Zero());

    if (!tether.slack) {
      // Force on Pc points from Pc toward Bt: −T u, u = p_BtPc/L; on Bt, +T u.
      const Vector3<T> f_Bt_I = (tether.tension / tether.length) * tether.p_BtPc_I;
      fb_total.AddForceAt(Vector3<T>(R_BI * f_Bt_I), p_BcmBt_B_.template cast<T>());
      // For the 1974 decelerator Pc lies on X_pb, so this force has no moment about X_pb
      // (the frictionless swivel); a general one's attachment may lie anywhere.
      dc_total.AddForceAt(Vector3<T>(-(R_PI * f_Bt_I)), p_PoPc_P_.template cast<T>());
    }

    WriteRigidBodyDerivative(forebody_, fb, fb_total, xdot, Idx::kForebody);
    WriteDeceleratorDerivative(t, fb, dc, dc_total, env, xdot);
  }

  // Decelerator in Kirchhoff form, decelerator axes, about Po (fluid at rest; v_B is then the
  // air-relative velocity). With M = m + diag(MPL, MPS, MPS), J = diag(IXPB, IYPB, IYPB) + J_a:
  //   M v̇_B = F_B − ω × (M v_B) − Ṁ v_B,
  //   J ω̇   = τ_B − ω × (J ω) − v_B × (M v_B) − J̇ ω,
  // and the inertial c.g. acceleration is R_IP (v̇_B + ω × v_B). Gravity acts on the physical
  // mass only. With no apparent mass these are the Newton–Euler equations (skipped terms).
  // With the coupling block (ApparentMass::coupled) P_B and H_B gain their c terms and the
  // 6×6 system is solved (CalcCoupledDeceleratorAccelerations).
  template <typename T, class Env>
  void WriteDeceleratorDerivative(double t, const RigidBodyKinematics<T>& fb,
                                  const RigidBodyKinematics<T>& dc,
                                  const ForceTorqueAboutCm<T>& total, const Env& env,
                                  TetheredState<T>* xdot) const {
    using Idx = TetheredStateIndex;
    using RIdx = RigidBodyStateIndex;
    constexpr int o = Idx::kDecelerator;
    if (parameters_.decelerator.general) {  // a general rigid body: Newton–Euler, full tensor
      WriteRigidBodyDerivative(general_decelerator_, dc, total, xdot, o);
      return;
    }
    static_cast<void>(fb);  // read only by state-dependent apparent-mass models
    static_cast<void>(env);
    const auto& d = parameters_.decelerator;
    TetheredState<T>& out = *xdot;
    const DeceleratorKinematics<T> P = AsDecelerator(dc);
    out.template segment<3>(o + RIdx::kPx) = P.v_IPo_I;
    out.template segment<4>(o + RIdx::kQ0) = CalcQuaternionRate(P.q_IP, P.w_IP_P);
    const Vector3<T>& w = P.w_IP_P;
    if constexpr (AddedMass::kIsZero) {
      out.template segment<3>(o + RIdx::kVx) = (P.R_IP * total.f_B) / d.mass;
      const Eigen::Vector3d J(d.axial_inertia, d.transverse_inertia, d.transverse_inertia);
      out.template segment<3>(o + RIdx::kWx) =
          CalcPrincipalAngularAcceleration(J, w, total.tau_Bcm_B);
    } else {
      ApparentMass<T> a;
      if constexpr (HasEnvironmentApparentMass<AddedMass, T, Env>::value) {
        a = added_mass_.template Calc<T>(t, fb, dc, env);
      } else if constexpr (HasStateDependentApparentMass<AddedMass, T>::value) {
        a = added_mass_.template Calc<T>(t, fb, dc);
      } else {
        a = added_mass_.template Calc<T>(t);
      }
      // v_B: the Kirchhoff equations' velocity, relative to the fluid (v_IPo_P in still air).
      const Vector3<T> v_B = a.moving_air ? a.v_air_P : P.v_IPo_P();
      const Vector3<T> M(d.mass + a.axial_mass, d.mass + a.transverse_mass,
                         d.mass + a.transverse_mass);
      const Vector3<T> M_dot(a.axial_mass_rate, a.transverse_mass_rate, a.transverse_mass_rate);
      const Vector3<T> J(d.axial_inertia + a.axial_inertia,
                         d.transverse_inertia + a.transverse_inertia,
                         d.transverse_inertia + a.transverse_inertia);
      const Vector3<T> J_dot(a.axial_inertia_rate, a.transverse_inertia_rate,
                             a.transverse_inertia_rate);
      if (a.coupled) {
        const DeceleratorAccelerations<T> acc =
            CalcCoupledDeceleratorAccelerations(M, M_dot, J, J_dot, a.lateral_moment,
                                                a.lateral_moment_rate, v_B, w, total);
        out.template segment<3>(o + RIdx::kVx) = P.R_IP * (acc.vdot_B + w.cross(v_B));
        out.template segment<3>(o + RIdx::kWx) = acc.wdot;
        return;
      }
      const Vector3<T> P_B = M.cwiseProduct(v_B);  // fluid + body momentum
      const Vector3<T> H_B = J.cwiseProduct(w);
      const Vector3<T> wdot =
          (total.tau_Bcm_B - w.cross(H_B) - v_B.cross(P_B) - J_dot.cwiseProduct(w))
              .cwiseQuotient(J);
      out.template segment<3>(o + RIdx::kWx) = wdot;
      if (!a.moving_air) {
        const Vector3<T> vdot_B =
            (total.f_B - w.cross(P_B) - M_dot.cwiseProduct(v_B)).cwiseQuotient(M);
        out.template segment<3>(o + RIdx::kVx) = P.R_IP * (vdot_B + w.cross(v_B));
      } else {
        // Momentum m v + M_a (v − w): with u = v − w in P axes, M u̇ = f − ω × (M u) − Ṁ u
        // − m ẇ_P, and the body's acceleration is R_IP (u̇ + ω × u) + ẇ.
        const Vector3<T> udot_B =
            (total.f_B - w.cross(P_B) - M_dot.cwiseProduct(v_B) - d.mass * a.wind_rate_P)
                .cwiseQuotient(M);
        out.template segment<3>(o + RIdx::kVx) =
            P.R_IP * (udot_B + w.cross(v_B) + a.wind_rate_P);
      }
    }
  }

  // The decelerator as a rigid body about Po (identity inertia unless it is general).
  static RigidBodyModel GeneralDeceleratorModel(const DeceleratorParameters& d) {
    RigidBodyParameters body;
    body.mass = d.mass;
    if (d.general) body.I_Bcm_B = d.general->I_Po_P;
    return RigidBodyModel(body);
  }

  // [kg m²] the plain decelerator's inertia about Po, decelerator axes.
  Eigen::Matrix3d DeceleratorInertia() const {
    const auto& d = parameters_.decelerator;
    if (d.general) return d.general->I_Po_P;
    return Eigen::Vector3d(d.axial_inertia, d.transverse_inertia, d.transverse_inertia)
        .asDiagonal();
  }

  TetheredSystemParameters parameters_;
  RigidBodyModel forebody_;
  TensionLaw law_;
  Loads loads_;
  AddedMass added_mass_;
  Eigen::Vector3d p_BcmBt_B_;
  Eigen::Vector3d p_PoPc_P_;
  RigidBodyModel general_decelerator_;
};

/// The forebody alone (free tumble before deployment; the NESC single-body check cases).
template <class Loads = NoExternalLoads>
class SingleBodySystem {
 public:
  using State = RigidBodyStated;
  static constexpr int kSize = RigidBodyStateIndex::kSize;

  SingleBodySystem(const RigidBodyParameters& body, const Eigen::Vector3d& g_I,
                   const Loads& loads = Loads{})
      : body_(body), g_I_(g_I), loads_(loads) {}

  const RigidBodyModel& body() const { return body_; }

  template <typename T>
  void CalcDerivative(double t, const RigidBodyState<T>& x, RigidBodyState<T>* xdot) const {
    const RigidBodyKinematics<T> k = UnpackRigidBody<T>(x, 0);
    BodyLoad<T> load, unused;
    loads_.CalcLoads(t, k, static_cast<const RigidBodyKinematics<T>*>(nullptr), &load, &unused);
    ForceTorqueAboutCm<T> total;
    total.f_B = k.R_IB.transpose() * (body_.mass() * g_I_).template cast<T>();
    total.Add(load, body_.p_BoBcm_B());
    WriteRigidBodyDerivative(body_, k, total, xdot, 0);
  }

  void operator()(double t, const State& x, State& xdot) const { CalcDerivative(t, x, &xdot); }
  void Project(State* x) const { NormalizeQuaternionAt(x, 0); }

  /// Rotational kinetic energy ½ ωᵀ I ω [J].
  double CalcRotationalEnergy(const State& x) const {
    const Eigen::Vector3d w = x.segment<3>(RigidBodyStateIndex::kWx);
    return 0.5 * w.dot(body_.I_Bcm_B() * w);
  }
  /// Angular momentum about the c.g., inertial axes [kg m²/s].
  Eigen::Vector3d CalcAngularMomentumAboutCm(const State& x) const {
    const auto k = UnpackRigidBody<double>(x, 0);
    return k.R_IB * (body_.I_Bcm_B() * k.w_IB_B);
  }

 private:
  RigidBodyModel body_;
  Eigen::Vector3d g_I_;
  Loads loads_;
};

}  // namespace drogue::core
