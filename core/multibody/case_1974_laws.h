#pragma once
/// @file
/// The 1974 pair's models as laws the multibody engine composes (Model::case_1974 in
/// core/multibody/multibody_model.h): the immutable QuaternionModel of a Case (built by
/// MakeQuaternionModel, core/quaternion/quaternion_model.h), the per-evaluation environment
/// (air, g and density at O — the listing's one DENS(Z) call —, the drag-area history, the
/// decelerator's mass properties), and the three laws that read it: CaseLoads (the forebody
/// tables at O with the weight moved to O, the decelerator tables, damping law, mass-flux
/// load and weight), CaseTetherLaw (the quasilinear lines + tether in series, or the case's
/// constant spring) and CaseApparentMass (MPAL, MPAS, the apparent inertias, their rates and
/// the coupling, as the AddedMassTerms and ApparentMassRates options say).
///
/// Model and run state (docs/conventions.md §4): a `const QuaternionModel&` holds nothing a
/// run changes; the laws read the run's inflation latch and write its clamping log through
/// the pointers they carry (QuaternionRunState), so a MultibodySystem built with them belongs
/// to that run.

#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "core/models/added_mass.h"
#include "core/models/added_mass_terms.h"
#include "core/models/added_mass_rates.h"
#include "core/models/aero_loads.h"
#include "core/models/aero_table.h"
#include "core/models/atmosphere.h"
#include "core/models/decelerator_damping.h"
#include "core/models/environment.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/models/gravity.h"
#include "core/models/parachute_inflation.h"
#include "core/models/scalar_part.h"
#include "core/models/tether_spring.h"
#include "core/models/rigid_body_dynamics.h"
#include "core/multibody/kirchhoff_decelerator.h"

namespace drogue::core::multibody {

/// Half-width of the central time difference for İXPB, İYPB (kKirchhoff) [s]: the mass
/// properties are smooth in t within an inflation phase on a scale of TFI ~ 0.1–1 s, so the
/// truncation error (∝ δ²) is ~1e-12 relative while the rounding error (∝ ε/δ) is ~1e-10.
constexpr double kInertiaRateTimeStep = 1e-6;

// ---------------------------------------------------------------------------------------
// The immutable model of a Case (Pinocchio's model): built once, shared by runs and threads.
// ---------------------------------------------------------------------------------------

/// A decelerator given directly (core/models/case_bodies.h): a general rigid body, no
/// apparent mass, no inflation; the air and gravity at its own c.g.
struct DirectDeceleratorModel {
  double mass = 0;                     ///< [kg]
  Eigen::Matrix3d I_Po_P;              ///< [kg m²] about its c.g., its axes
  Eigen::Vector3d p_PoPc_P;            ///< [m] tether attachment from its c.g.
  double drag_area = 0;                ///< [m²] constant CdS (0: no aerodynamic load)
};

/// Everything a quaternion run reads and never changes, built from a Case and the model
/// options (MakeQuaternionModel).
struct QuaternionModel {
  double forebody_mass = 0;          ///< [kg] M = WT/G0
  Eigen::Vector3d p_BoBcm_B;         ///< [m]
  Eigen::Vector3d p_BoBt_B;          ///< [m]
  Eigen::Matrix3d I_Bcm_B;           ///< [kg m²] about the c.g.
  std::optional<models::ForebodyAeroTables> f_tables;
  models::ForebodyAeroParams f_params;
  models::Environment environment;           ///< the atmosphere and the wind

  bool has_decelerator = false;
  models::InflationParams inflation;
  models::DeceleratorMassModel mass_model;
  std::optional<models::DeceleratorAeroTables> p_tables;
  models::DeceleratorAeroParams p_params;
  std::optional<models::QuasilinearTetherParams> tether_q;
  std::optional<models::LinearTetherParams> tether_lin;
  double ixpb0 = 0, iypb0 = 0;       ///< [kg m²] IXPB, IYPB at T0: the rigid part's inertia
  models::ApparentMassRates mass_rates = models::ApparentMassRates::kLegacyMassFlux;
  models::DeceleratorDamping decelerator_damping = models::DeceleratorDamping::kRollInvariant;
  models::AddedMassTerms added_mass_terms;  ///< the listing's forms unless switched
  /// Engaged for a decelerator given directly: then inflation, mass_model (but its
  /// real_mass), p_tables and tether_q are unused.
  std::optional<DirectDeceleratorModel> direct_decelerator;
  models::GravityData gravity;  ///< the case's gravity law (both bodies)

  // The case's schedule and initial state (items mm, bb…), read by RunQuaternion.
  double t0 = 0;            ///< [s] start time (1974: T0)
  double t_final = 0;       ///< [s] end time (1974: TTT)
  double min_altitude = 0;  ///< [m] the run stops at an output row with Z < HHH (1974: HHH)
  double step = 0;          ///< [s] RK4 step (1974: DT1; automatic when OPDT = 1), > 0
  double output_steps = 1;  ///< [-] steps per output row, DTP rounded, ≥ 1
  Eigen::VectorXd initial_state;  ///< 26 or 13 elements at T0 (MakeInitialState)
  /// [rad] the case's initial 1974 angles (PSIE, THEE, PHIE; PSIPE, THEPE): the branch the
  /// first output row's angles are nearest (EulerBranch::kContinuous).
  models::EulerAngles1974 initial_euler;
  models::DeceleratorAngles1974 initial_decelerator_angles;
};

/// Altitude, air and gravity at O, and O's velocity.
template <typename T>
struct ForebodyAir {
  models::Vector3<T> v_IBo_I;  ///< [m/s]
  /// [m/s] O's velocity relative to the air, v_IBo_I − w(Z) (= v_IBo_I without a wind).
  models::Vector3<T> v_air_Bo_I;
  T altitude;          ///< [m] Z of O
  models::AtmosphereSample<T> atm;
  T g;                 ///< [m/s²]
};

template <typename T>
ForebodyAir<T> CalcForebodyAir(const QuaternionModel& m, const models::RigidBodyKinematics<T>& fb) {
  ForebodyAir<T> out;
  const models::Vector3<T> p_BcmBo_B = (-m.p_BoBcm_B).template cast<T>();
  out.v_IBo_I = fb.PointVelocity(p_BcmBo_B);
  out.altitude = fb.PointPosition(p_BcmBo_B).z();
  out.v_air_Bo_I = m.environment.AirRelative(out.v_IBo_I, out.altitude);
  out.atm = m.environment.Atmosphere(out.altitude);
  out.g = models::CalcGravity(m.gravity, out.altitude);
  return out;
}

/// The velocity of the decelerator's Po relative to the air, decelerator axes (the 1974
/// XPBD, YPBD, ZPBD): with a wind at Po's altitude; without one exactly R_PI v_IPo_I.
template <typename T>
models::Vector3<T> DeceleratorAirVelocity(const QuaternionModel& m, const models::RigidBodyKinematics<T>& dc) {
  const models::DeceleratorKinematics<T> P = models::AsDecelerator(dc);
  if (!m.environment.has_wind()) return P.v_IPo_P();
  return P.R_IP.transpose() * m.environment.AirRelative(P.v_IPo_I, P.p_IPo_I.z());
}

/// The forebody's mass properties and the scale of its aerodynamic loads at P, as the model
/// build leaves them (QuaternionModel's forebody_mass, I_Bcm_B; f_params' S, on which the
/// tables' force and moment are both linear). A key the build maps onto them (WT, IXB …
/// IYZB, S) is differentiated by seeding them with the build's derivative
/// (core/sweep/sensitivity.cc).
template <typename P>
struct ForebodyMassDispersion {
  P mass{0.0};                  ///< [kg] M = WT/G0
  models::Matrix3<P> I_Bcm_B;           ///< [kg m²] about the c.g.
  /// Its inverse: the value the RigidBodyModel's (the plain run's digits), the derivative
  /// −I⁻¹ (dI/dp) I⁻¹.
  models::Matrix3<P> I_Bcm_B_inverse;
  P aero_scale{1.0};            ///< [-] on the tables' force and moment: S / S of the model
};

/// The dispersible quantities the right-hand side reads, at scalar P (a sensitivity run's
/// Jets): the automatic inflation's TR, SPR, PCT0, POROS and latched XPBDI, factors on
/// the forebody and decelerator tables, and the forebody's mass properties. One block, so
/// that a key is differentiated by seeding it (core/sweep/sensitivity.cc), not by a branch
/// of its own.
template <typename P>
struct CaseDispersion {
  models::InflationValues<P> inflation;
  models::ForebodyTableScales<P> forebody_table_scale;
  models::DeceleratorTableScales<P> decelerator_table_scale;
  ForebodyMassDispersion<P> forebody;
};

/// Parameters of the full-physics right-hand side for which ∂ẋ/∂p can be taken: they arrive
/// as the scalar P (double, or a ceres::Jet seeded on them). CaseParametersOf(model) gives
/// the case's values, which reproduce the plain run exactly; so does a disengaged
/// `dispersion` (the model's own values, read as doubles: the plain run's path).
template <typename P>
struct CaseParameters {
  P tether_stiffness_scale{1.0};  ///< [-] multiplies the spring part TENS (and so KS)
  P tether_damping_ratio{0.0};    ///< [-] c/c_cr of the quasilinear law (1974: CCRIT)
  std::optional<CaseDispersion<P>> dispersion;
};
inline constexpr int kCaseParameterCount = 2;  ///< number of scalar fields of CaseParameters

/// Everything the decelerator models need at one instant.
template <typename T>
struct DeceleratorEnvironment {
  ForebodyAir<T> air;
  models::Vector3<T> v_P;  ///< [m/s] air-relative velocity of Po, decelerator axes (XPBD, YPBD, ZPBD)
  models::InflationOutput<T> inflation;
  /// DMD and QMAXPB include MPAL·ρ̇/ρ when AddedMassTerms::density_rate is on.
  models::DeceleratorMassProperties<T> mass;
  /// [kg/m³/s] dρ/dt of the density at O (AddedMassTerms::density_rate; else 0)
  T density_rate{};
  /// A direct decelerator only: the density and gravity at its own c.g. (the 1974 one reads
  /// the forebody's, as the listing's single DENS(Z) call).
  T own_density{};  ///< [kg/m³]
  T own_g{};        ///< [m/s²]
  /// A sensitivity run's dispersed values (CaseParameters::dispersion), or null: read by the
  /// laws that take this environment within the same evaluation.
  const CaseDispersion<T>* dispersion = nullptr;
};

/// The environment at time t [s], with the run's inflation latch `inflation` and, in a
/// sensitivity run, its dispersed values `dispersion` (null: the model's own).
template <typename T>
DeceleratorEnvironment<T> CalcDeceleratorEnvironment(
    const QuaternionModel& m, const models::InflationState& inflation, double t,
    const models::RigidBodyKinematics<T>& fb, const models::RigidBodyKinematics<T>& dc,
    const CaseDispersion<T>* dispersion = nullptr) {
  DeceleratorEnvironment<T> e;
  e.dispersion = dispersion;
  e.air = CalcForebodyAir(m, fb);
  e.v_P = DeceleratorAirVelocity(m, dc);
  if (m.direct_decelerator) {
    const T z_P = dc.p_IBcm_I.z();
    e.own_g = models::CalcGravity(m.gravity, z_P);
    if (m.direct_decelerator->drag_area > 0) e.own_density = m.environment.Atmosphere(z_P).density;
    return e;
  }
  e.inflation = models::EvaluateInflation<T>(m.inflation, inflation, T(t), e.v_P.x(),
                                     dispersion != nullptr ? &dispersion->inflation : nullptr);
  // Density at the forebody's altitude, as the listing (one DENS(Z) call per evaluation).
  e.mass = models::CalcDeceleratorMassProperties(m.mass_model, e.inflation.area,
                                         e.inflation.area_rate, e.air.atm.density,
                                         e.inflation.inflow_velocity);
  e.density_rate = T(0.0);
  if (m.added_mass_terms.density_rate) {
    // ρ̇ = dρ/dZ·Ż at O, where the density is taken; DMD = dMPAL/dt then has MPAL·ρ̇/ρ too.
    e.density_rate = models::CalcDensityRate1962(e.air.altitude, T(e.air.v_IBo_I.z()));
    e.mass.dmd += e.mass.mpal * e.density_rate / e.air.atm.density;
    e.mass.qmaxpb = e.mass.dmd * e.inflation.inflow_velocity;
  }
  return e;
}

/// The tether law: quasilinear with CSIGP and MPL of the current evaluation, or constant;
/// its stiffness scale and damping ratio are the P-valued CaseParameters. Reads the run's
/// inflation latch.
template <typename P = double>
struct CaseTetherLaw {
  const QuaternionModel* model = nullptr;
  const models::InflationState* inflation = nullptr;  ///< the run's latch (QuaternionRunState)
  CaseParameters<P> parameters;

  double unstretched_length() const {
    return model->tether_q ? model->tether_q->tether_rest_length
                           : model->tether_lin->rest_length;
  }
  template <typename T>
  models::TetherLoad<T> CalcLoad(double t, const models::RigidBodyKinematics<T>& fb,
                         const models::RigidBodyKinematics<T>& dc, const T& length,
                         const T& length_rate) const {
    if (model->tether_lin) {
      const DeceleratorEnvironment<T>* none = nullptr;  // the constant law reads no environment
      return CalcLoadOf(*model, parameters, length, length_rate, none);
    }
    const DeceleratorEnvironment<T> e = CalcDeceleratorEnvironment(
        *model, *inflation, t, fb, dc,
        parameters.dispersion ? &*parameters.dispersion : nullptr);
    return CalcLoadOf(*model, parameters, length, length_rate, &e);
  }
  /// As CalcLoad, with the evaluation's environment `e` (the same load, not recomputed).
  template <typename T>
  models::TetherLoad<T> CalcLoad(double, const models::RigidBodyKinematics<T>&, const models::RigidBodyKinematics<T>&,
                         const T& length, const T& length_rate,
                         const DeceleratorEnvironment<T>& e) const {
    return CalcLoadOf(*model, parameters, length, length_rate, &e);
  }
  template <typename T>
  T CalcTension(double t, const models::RigidBodyKinematics<T>& fb, const models::RigidBodyKinematics<T>& dc,
                const T& length, const T& length_rate) const {
    return CalcLoad(t, fb, dc, length, length_rate).total;  // TPD = TENS + DAMP
  }
  /// As CalcTension, with the evaluation's environment (CaseLoads::CalcEnvironment).
  template <typename T>
  T CalcTension(double, const models::RigidBodyKinematics<T>&, const models::RigidBodyKinematics<T>&,
                const T& length, const T& length_rate,
                const DeceleratorEnvironment<T>& e) const {
    return CalcLoadOf(*model, parameters, length, length_rate, &e).total;
  }
  /// The law of model `m` with the parameters `q`, given the environment `e` (read only by
  /// the quasilinear law; may be null for the constant one): what every member computes, for
  /// a caller holding `q` elsewhere (MultibodySystem's evaluation, which does not copy it).
  template <typename T>
  static models::TetherLoad<T> CalcLoadOf(const QuaternionModel& m, const CaseParameters<P>& q,
                                          const T& length, const T& length_rate,
                                          const DeceleratorEnvironment<T>* e) {
    const T scale(q.tether_stiffness_scale);
    if (m.tether_lin) {
      return models::CalcLinearTetherLoad(*m.tether_lin, length, length_rate, scale);
    }
    return models::CalcQuasilinearTetherLoad(*m.tether_q, e->mass.csigp, length, length_rate,
                                             e->mass.mpl, scale, T(q.tether_damping_ratio));
  }
};

/// Apparent masses and inertias from CalcDeceleratorMassProperties: MPAL, MPAS, and the part
/// of IXPB, IYPB beyond their value at T0 (which is the rigid decelerator's inertia); the
/// coupling MPAS·d and the rates as the model's AddedMassTerms and ApparentMassRates say.
/// Reads the run's inflation latch.
struct CaseApparentMass {
  const QuaternionModel* model = nullptr;
  const models::InflationState* inflation = nullptr;  ///< the run's latch (QuaternionRunState)

  template <typename T>
  ApparentMass<T> Calc(double t, const models::RigidBodyKinematics<T>& fb,
                       const models::RigidBodyKinematics<T>& dc) const {
    return Calc<T>(t, fb, dc, CalcDeceleratorEnvironment(*model, *inflation, t, fb, dc));
  }
  /// As above, with the evaluation's environment (CaseLoads::CalcEnvironment).
  template <typename T>
  ApparentMass<T> Calc(double t, const models::RigidBodyKinematics<T>&, const models::RigidBodyKinematics<T>& dc,
                       const DeceleratorEnvironment<T>& e) const {
    const QuaternionModel& m = *model;
    ApparentMass<T> a;
    if (m.direct_decelerator) return a;  // none (and not called: a general decelerator)
    if (m.environment.has_wind()) {
      const models::DeceleratorKinematics<T> P = models::AsDecelerator(dc);
      a.moving_air = true;
      a.v_air_P = e.v_P;
      a.wind_rate_P = P.R_IP.transpose() * m.environment.WindRate(P.p_IPo_I.z(), P.v_IPo_I.z());
    }
    a.axial_mass = e.mass.mpal;
    a.transverse_mass = e.mass.mpas;
    a.axial_inertia = e.mass.ixpb - m.ixpb0;
    a.transverse_inertia = e.mass.iypb - m.iypb0;
    const models::AddedMassTerms& terms = m.added_mass_terms;
    if (terms.coupling) {
      a.coupled = true;
      a.lateral_moment = e.mass.mpas * e.mass.canopy_arm;
    }
    if (m.mass_rates == models::ApparentMassRates::kKirchhoff) {
      a.axial_mass_rate = e.mass.dmd;
      const double sp = models::ScalarPart(e.inflation.area);
      a.transverse_mass_rate =
          sp > 0 ? T(0.5 * m.mass_model.ay * e.mass.mpas * e.inflation.area_rate /
                     e.inflation.area)
                 : T(0.0);
      if (terms.density_rate) {
        a.transverse_mass_rate += e.mass.mpas * e.density_rate / e.air.atm.density;
      }
      if (terms.exact_inertia_rates) {
        // ∂/∂SP·SPD (+ ∂/∂ρ·ρ̇): the chain rule, exact (core/models/added_mass_rates.h).
        const models::DeceleratorMassRates<T> r =
            models::CalcDeceleratorMassRates(m.mass_model, e.inflation.area, e.inflation.area_rate,
                                     e.air.atm.density, e.density_rate);
        a.axial_inertia_rate = r.ixpb;
        a.transverse_inertia_rate = r.iypb;
        a.lateral_moment_rate = r.lateral_moment;
        return a;
      }
      // İXPB, İYPB: central difference in time of the area-driven properties (same air).
      const double h = kInertiaRateTimeStep;
      auto at = [&](double ts) {
        const models::InflationOutput<T> in = models::EvaluateInflation<T>(
            m.inflation, *inflation, T(ts), e.v_P.x(),
            e.dispersion != nullptr ? &e.dispersion->inflation : nullptr);
        return models::CalcDeceleratorMassProperties(m.mass_model, in.area, in.area_rate,
                                             e.air.atm.density, in.inflow_velocity);
      };
      // Stay inside t's reefing stage: across a stage boundary the area history has a kink
      // (and the next stage's XPBDI is not latched yet), so take the one-sided difference.
      double t_hi = t + h, t_lo = t - h;
      if (m.inflation.mode == models::InflationMode::kAutomatic) {
        const int stage = models::inflation_internal::FindStage(m.inflation, t);
        if (models::inflation_internal::FindStage(m.inflation, t_hi) != stage) t_hi = t;
        if (models::inflation_internal::FindStage(m.inflation, t_lo) != stage) t_lo = t;
      }
      const models::DeceleratorMassProperties<T> plus = at(t_hi), minus = at(t_lo);
      a.axial_inertia_rate = (plus.ixpb - minus.ixpb) / (t_hi - t_lo);
      a.transverse_inertia_rate = (plus.iypb - minus.iypb) / (t_hi - t_lo);
      if (terms.coupling) {
        a.lateral_moment_rate = (plus.mpas * plus.canopy_arm - minus.mpas * minus.canopy_arm) /
                                (t_hi - t_lo);
      }
      if (terms.density_rate) {
        // The density's part, which the time difference (same air) does not see.
        const models::DeceleratorMassRates<T> r = models::CalcDeceleratorMassRates(
            m.mass_model, e.inflation.area, T(0.0), e.air.atm.density, e.density_rate);
        a.axial_inertia_rate += r.ixpb;
        a.transverse_inertia_rate += r.iypb;
        a.lateral_moment_rate += r.lateral_moment;
      }
    }
    return a;
  }
};

/// Forebody and decelerator aerodynamic loads, plus gravity g(Z) (the systems' uniform
/// gravity is set to zero so that the listing's altitude-dependent gravity is used). It also
/// provides the pair's per-evaluation environment: the air at O, the drag-area history and
/// the mass properties, computed once per derivative (MultibodySystem, Model::case_1974)
/// and shared with CaseTetherLaw and CaseApparentMass. Reads the run's inflation latch and records
/// table-edge clamping in the run's log.
struct CaseLoads {
  const QuaternionModel* model = nullptr;
  const models::InflationState* inflation = nullptr;  ///< the run's latch (QuaternionRunState)
  models::ClampLog* clamp = nullptr;                  ///< the run's log (QuaternionRunState)

  template <typename T>
  DeceleratorEnvironment<T> CalcEnvironment(double t, const models::RigidBodyKinematics<T>& fb,
                                            const models::RigidBodyKinematics<T>& dc,
                                            const CaseDispersion<T>* dispersion = nullptr) const {
    return CalcDeceleratorEnvironment(*model, *inflation, t, fb, dc, dispersion);
  }

  template <typename T>
  void CalcLoads(double t, const models::RigidBodyKinematics<T>& fb, const models::RigidBodyKinematics<T>* dc,
                 models::BodyLoad<T>* fb_load, models::BodyLoad<T>* dc_load) const {
    if (dc == nullptr) {  // the forebody alone: its air only
      const DeceleratorEnvironment<T>* none = nullptr;
      CalcLoadsWith(CalcForebodyAir(*model, fb), fb, dc, none, fb_load, dc_load);
      return;
    }
    const DeceleratorEnvironment<T> e =
        CalcDeceleratorEnvironment(*model, *inflation, t, fb, *dc);
    CalcLoadsWith(e.air, fb, dc, &e, fb_load, dc_load);
  }
  /// As above, with the evaluation's environment `e` (of CalcEnvironment; dc is not null).
  template <typename T>
  void CalcLoads(double, const models::RigidBodyKinematics<T>& fb, const models::RigidBodyKinematics<T>* dc,
                 models::BodyLoad<T>* fb_load, models::BodyLoad<T>* dc_load,
                 const DeceleratorEnvironment<T>& e) const {
    CalcLoadsWith(e.air, fb, dc, &e, fb_load, dc_load);
  }

 private:
  // A direct decelerator: its weight and the drag −½ρ·CdS·|v|·v at its c.g. (v: the
  // air-relative velocity of Po, decelerator axes), ρ and g at its own altitude.
  template <typename T>
  void CalcDirectDeceleratorLoad(const DeceleratorEnvironment<T>& e,
                                 const models::RigidBodyKinematics<T>& dc, models::BodyLoad<T>* load) const {
    using std::sqrt;
    const DirectDeceleratorModel& d = *model->direct_decelerator;
    load->p_BoQ_B.setZero();
    load->tau_B.setZero();
    load->f_B = dc.R_IB.transpose() * models::Vector3<T>(T(0.0), T(0.0), -d.mass * e.own_g);
    if (d.drag_area > 0) {
      const T v2 = e.v_P.squaredNorm();
      const T speed = models::ScalarPart(v2) > 0 ? T(sqrt(v2)) : T(0.0);
      load->f_B -= (0.5 * d.drag_area) * e.own_density * speed * e.v_P;
    }
  }

  // The loads given the air at O and, with a decelerator, its environment.
  template <typename T>
  void CalcLoadsWith(const ForebodyAir<T>& air, const models::RigidBodyKinematics<T>& fb,
                     const models::RigidBodyKinematics<T>* dc, const DeceleratorEnvironment<T>* env,
                     models::BodyLoad<T>* fb_load, models::BodyLoad<T>* dc_load) const {
    using std::sqrt;
    const QuaternionModel& m = *model;
    const CaseDispersion<T>* dispersed = env != nullptr ? env->dispersion : nullptr;
    const models::Matrix3<T> R_BI = fb.R_IB.transpose();
    // Aerodynamics at O: the force acts at O (p_BoQ_B = 0), its torque about O is a couple.
    fb_load->p_BoQ_B.setZero();
    fb_load->f_B.setZero();
    fb_load->tau_B.setZero();
    if (m.f_tables) {
      const models::ForebodyAeroLoads<T> aero =
          models::CalcForebodyAeroLoadsInAir<T>(m.f_params, *m.f_tables, R_BI, air.v_air_Bo_I,
                                        fb.w_IB_B, air.atm.density, air.atm.speed_of_sound,
                                        clamp,
                                        dispersed != nullptr ? &dispersed->forebody_table_scale
                                                             : nullptr);
      fb_load->f_B = aero.f_Bo_B;
      fb_load->tau_B = aero.t_Bo_B;
      if (dispersed != nullptr) {  // ×1 in value: the plain run's digits
        fb_load->f_B *= dispersed->forebody.aero_scale;
        fb_load->tau_B *= dispersed->forebody.aero_scale;
      }
    }
    // Weight at the c.g., moved to O: force plus the couple p_BoBcm × W.
    const T mass = dispersed != nullptr ? dispersed->forebody.mass : T(m.forebody_mass);
    const models::Vector3<T> w_B = R_BI * models::Vector3<T>(T(0.0), T(0.0), -mass * air.g);
    fb_load->f_B += w_B;
    fb_load->tau_B += m.p_BoBcm_B.template cast<T>().cross(w_B);

    if (dc == nullptr) return;
    const DeceleratorEnvironment<T>& e = *env;
    if (m.direct_decelerator) {
      CalcDirectDeceleratorLoad(e, *dc, dc_load);
      return;
    }
    const bool legacy_flux = m.mass_rates == models::ApparentMassRates::kLegacyMassFlux;
    const T flux_load = legacy_flux ? e.mass.qmaxpb : T(0.0);
    dc_load->p_BoQ_B.setZero();
    dc_load->f_B = models::Vector3<T>(-flux_load, T(0.0), T(0.0));
    dc_load->tau_B.setZero();
    if (m.p_tables) {
      const T vp2 = e.v_P.squaredNorm();
      const T vp = models::ScalarPart(vp2) > 0 ? T(sqrt(vp2)) : T(0.0);
      const T qp = 0.5 * e.air.atm.density * vp2;
      const models::DeceleratorAeroLoads<T> aero = models::CalcDampedDeceleratorAeroLoads<T>(
          m.decelerator_damping, m.p_params, *m.p_tables, e.v_P, dc->w_IB_B, qp,
          T(vp / e.air.atm.speed_of_sound), e.inflation.area, flux_load, clamp,
          e.dispersion != nullptr ? &e.dispersion->decelerator_table_scale : nullptr);
      dc_load->f_B = aero.f_Po_P;
      dc_load->tau_B = aero.t_Po_P;
    }
    const models::Matrix3<T> R_PI = dc->R_IB.transpose();
    dc_load->f_B +=
        R_PI * models::Vector3<T>(T(0.0), T(0.0), -m.mass_model.real_mass * e.air.g);
  }
};

}  // namespace drogue::core::multibody
