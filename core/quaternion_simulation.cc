#include "core/quaternion_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/added_mass.h"
#include "core/aero_loads.h"
#include "core/aero_table.h"
#include "core/atmosphere.h"
#include "core/automatic_step.h"
#include "core/case_models.h"
#include "core/error.h"
#include "core/integrators.h"
#include "core/output_columns.h"
#include "core/parachute_inflation.h"
#include "core/rigid_body_dynamics.h"
#include "core/tether_spring.h"
#include "core/tethered_system.h"

namespace drogue::core {

Eigen::Matrix3d RotationBIFrom1974(const EulerAngles1974& a) {
  const double spsi = std::sin(a.psi), cpsi = std::cos(a.psi);
  const double sthe = std::sin(a.theta), cthe = std::cos(a.theta);
  const double sphi = std::sin(a.phi), cphi = std::cos(a.phi);
  Eigen::Matrix3d c;
  c << cpsi * cthe, -spsi * cthe, sthe,
      -cpsi * sthe * sphi + spsi * cphi, spsi * sthe * sphi + cpsi * cphi, cthe * sphi,
      -cpsi * sthe * cphi - spsi * sphi, spsi * sthe * cphi - cpsi * sphi, cthe * cphi;
  return c;
}

EulerAngles1974 ExtractEulerAngles1974(const Eigen::Matrix3d& c) {
  EulerAngles1974 a;
  a.theta = std::asin(std::clamp(c(0, 2), -1.0, 1.0));
  if (std::hypot(c(0, 0), c(0, 1)) < kGimbalLockCosine) {
    a.phi = 0.0;
    a.psi = std::atan2(c(1, 0), c(1, 1));
  } else {
    a.psi = std::atan2(-c(0, 1), c(0, 0));
    a.phi = std::atan2(c(1, 2), c(2, 2));
  }
  return a;
}

Eigen::Vector3d EulerRatesFromBodyRates1974(const EulerAngles1974& a,
                                            const Eigen::Vector3d& w) {
  const double sthe = std::sin(a.theta), cthe = std::cos(a.theta);
  const double sphi = std::sin(a.phi), cphi = std::cos(a.phi);
  const double thed = -w.y() * cphi + w.z() * sphi;
  if (std::abs(cthe) < kGimbalLockCosine) return Eigen::Vector3d(-w.x() * sthe, thed, 0.0);
  const double psid = -(w.y() * sphi + w.z() * cphi) / cthe;
  return Eigen::Vector3d(psid, thed, w.x() + psid * sthe);
}

namespace {

/// Half-width of the central time difference for İXPB, İYPB (kKirchhoff) [s]: the mass
/// properties are smooth in t within an inflation phase on a scale of TFI ~ 0.1–1 s, so the
/// truncation error (∝ δ²) is ~1e-12 relative while the rounding error (∝ ε/δ) is ~1e-10.
constexpr double kInertiaRateTimeStep = 1e-6;
/// Window handed to LatchInflationState when a DP5(4) segment ends exactly on TOTRk [s]:
/// any positive width works there since t == TOTRk; tiny so no other boundary is caught.
constexpr double kLatchAtBoundaryWindow = 1e-9;

Eigen::Vector3d ToVector(const std::array<double, 3>& a) {
  return Eigen::Vector3d(a[0], a[1], a[2]);
}

// ---------------------------------------------------------------------------------------
// The immutable model of one run (Pinocchio's model), plus pointers to the two things the
// run mutates between steps: the latched inflation state and the clamping log.
// ---------------------------------------------------------------------------------------

struct QuaternionModel {
  double forebody_mass = 0;          ///< [kg] M = WT/G0
  Eigen::Vector3d p_BoBcm_B;         ///< [m]
  Eigen::Vector3d p_BoBt_B;          ///< [m]
  Eigen::Matrix3d I_Bcm_B;           ///< [kg m²] about the c.g.
  std::optional<ForebodyAeroTables> f_tables;
  ForebodyAeroParams f_params;

  bool has_decelerator = false;
  InflationParams inflation;
  DeceleratorMassModel mass_model;
  std::optional<DeceleratorAeroTables> p_tables;
  DeceleratorAeroParams p_params;
  std::optional<QuasilinearTetherParams> tether_q;
  std::optional<LinearTetherParams> tether_lin;
  double ixpb0 = 0, iypb0 = 0;       ///< [kg m²] IXPB, IYPB at T0: the rigid part's inertia
  ApparentMassRates mass_rates = ApparentMassRates::kLegacyMassFlux;

  const InflationState* inflation_state = nullptr;  ///< owned by the run
  ClampLog* clamp = nullptr;                        ///< owned by the run
};

/// Altitude, air and gravity at O, and O's velocity.
template <typename T>
struct ForebodyAir {
  Vector3<T> v_IBo_I;  ///< [m/s]
  T altitude;          ///< [m] Z of O
  AtmosphereSample<T> atm;
  T g;                 ///< [m/s²]
};

template <typename T>
ForebodyAir<T> CalcForebodyAir(const QuaternionModel& m, const RigidBodyKinematics<T>& fb) {
  ForebodyAir<T> out;
  const Vector3<T> p_BcmBo_B = (-m.p_BoBcm_B).template cast<T>();
  out.v_IBo_I = fb.PointVelocity(p_BcmBo_B);
  out.altitude = fb.PointPosition(p_BcmBo_B).z();
  out.atm = CalcAtmosphere1962(out.altitude);
  out.g = CalcGravity(out.altitude);
  return out;
}

/// Everything the decelerator models need at one instant.
template <typename T>
struct DeceleratorEnvironment {
  ForebodyAir<T> air;
  Vector3<T> v_P;  ///< [m/s] air-relative velocity of Po, decelerator axes (XPBD, YPBD, ZPBD)
  InflationOutput<T> inflation;
  DeceleratorMassProperties<T> mass;
};

template <typename T>
DeceleratorEnvironment<T> CalcDeceleratorEnvironment(const QuaternionModel& m, double t,
                                                     const RigidBodyKinematics<T>& fb,
                                                     const RigidBodyKinematics<T>& dc) {
  DeceleratorEnvironment<T> e;
  e.air = CalcForebodyAir(m, fb);
  e.v_P = dc.R_IB.transpose() * dc.v_IBcm_I;
  e.inflation = EvaluateInflation<T>(m.inflation, *m.inflation_state, T(t), e.v_P.x());
  // Density at the forebody's altitude, as the listing (one DENS(Z) call per evaluation).
  e.mass = CalcDeceleratorMassProperties(m.mass_model, e.inflation.area,
                                         e.inflation.area_rate, e.air.atm.density,
                                         e.inflation.inflow_velocity);
  return e;
}

/// The tether law: quasilinear with CSIGP and MPL of the current evaluation, or constant.
struct CaseTetherLaw {
  const QuaternionModel* model = nullptr;

  double unstretched_length() const {
    return model->tether_q ? model->tether_q->tether_rest_length
                           : model->tether_lin->rest_length;
  }
  template <typename T>
  TetherLoad<T> CalcLoad(double t, const RigidBodyKinematics<T>& fb,
                         const RigidBodyKinematics<T>& dc, const T& length,
                         const T& length_rate) const {
    if (model->tether_lin) return CalcLinearTetherLoad(*model->tether_lin, length, length_rate);
    const DeceleratorEnvironment<T> e = CalcDeceleratorEnvironment(*model, t, fb, dc);
    return CalcQuasilinearTetherLoad(*model->tether_q, e.mass.csigp, length, length_rate,
                                     e.mass.mpl);
  }
  template <typename T>
  T CalcTension(double t, const RigidBodyKinematics<T>& fb, const RigidBodyKinematics<T>& dc,
                const T& length, const T& length_rate) const {
    return CalcLoad(t, fb, dc, length, length_rate).total;  // TPD = TENS + DAMP
  }
};

/// Apparent masses and inertias from CalcDeceleratorMassProperties: MPAL, MPAS, and the part
/// of IXPB, IYPB beyond their value at T0 (which is the rigid decelerator's inertia).
struct CaseApparentMass {
  static constexpr bool kIsZero = false;
  const QuaternionModel* model = nullptr;

  template <typename T>
  ApparentMass<T> Calc(double t, const RigidBodyKinematics<T>& fb,
                       const RigidBodyKinematics<T>& dc) const {
    const QuaternionModel& m = *model;
    const DeceleratorEnvironment<T> e = CalcDeceleratorEnvironment(m, t, fb, dc);
    ApparentMass<T> a;
    a.axial_mass = e.mass.mpal;
    a.transverse_mass = e.mass.mpas;
    a.axial_inertia = e.mass.ixpb - m.ixpb0;
    a.transverse_inertia = e.mass.iypb - m.iypb0;
    if (m.mass_rates == ApparentMassRates::kKirchhoff) {
      a.axial_mass_rate = e.mass.dmd;
      const double sp = ScalarPart(e.inflation.area);
      a.transverse_mass_rate =
          sp > 0 ? T(0.5 * m.mass_model.ay * e.mass.mpas * e.inflation.area_rate /
                     e.inflation.area)
                 : T(0.0);
      // İXPB, İYPB: central difference in time of the area-driven properties (same air).
      const double h = kInertiaRateTimeStep;
      auto at = [&](double ts) {
        const InflationOutput<T> in =
            EvaluateInflation<T>(m.inflation, *m.inflation_state, T(ts), e.v_P.x());
        return CalcDeceleratorMassProperties(m.mass_model, in.area, in.area_rate,
                                             e.air.atm.density, in.inflow_velocity);
      };
      const DeceleratorMassProperties<T> plus = at(t + h), minus = at(t - h);
      a.axial_inertia_rate = (plus.ixpb - minus.ixpb) / (2.0 * h);
      a.transverse_inertia_rate = (plus.iypb - minus.iypb) / (2.0 * h);
    }
    return a;
  }
};

/// Forebody and decelerator aerodynamic loads, plus gravity g(Z) (the systems' uniform
/// gravity is set to zero so that the listing's altitude-dependent gravity is used).
struct CaseLoads {
  const QuaternionModel* model = nullptr;

  template <typename T>
  void CalcLoads(double t, const RigidBodyKinematics<T>& fb, const RigidBodyKinematics<T>* dc,
                 BodyLoad<T>* fb_load, BodyLoad<T>* dc_load) const {
    using std::sqrt;
    const QuaternionModel& m = *model;
    const ForebodyAir<T> air = CalcForebodyAir(m, fb);
    const Matrix3<T> R_BI = fb.R_IB.transpose();
    // Aerodynamics at O: the force acts at O (p_BoQ_B = 0), its torque about O is a couple.
    fb_load->p_BoQ_B.setZero();
    fb_load->f_B.setZero();
    fb_load->tau_B.setZero();
    if (m.f_tables) {
      const Vector3<T> v_B = R_BI * air.v_IBo_I;
      const T v2 = air.v_IBo_I.squaredNorm();
      const T v = ScalarPart(v2) > 0 ? T(sqrt(v2)) : T(0.0);
      const T q = 0.5 * air.atm.density * v2;
      const ForebodyAeroLoads<T> aero = CalcForebodyAeroLoads<T>(
          m.f_params, *m.f_tables, v_B, fb.w_IB_B, q, T(v / air.atm.speed_of_sound), m.clamp);
      fb_load->f_B = aero.f_Bo_B;
      fb_load->tau_B = aero.t_Bo_B;
    }
    // Weight at the c.g., moved to O: force plus the couple p_BoBcm × W.
    const Vector3<T> w_B = R_BI * Vector3<T>(T(0.0), T(0.0), -m.forebody_mass * air.g);
    fb_load->f_B += w_B;
    fb_load->tau_B += m.p_BoBcm_B.template cast<T>().cross(w_B);

    if (dc == nullptr) return;
    const DeceleratorEnvironment<T> e = CalcDeceleratorEnvironment(m, t, fb, *dc);
    const bool legacy_flux = m.mass_rates == ApparentMassRates::kLegacyMassFlux;
    const T flux_load = legacy_flux ? e.mass.qmaxpb : T(0.0);
    dc_load->p_BoQ_B.setZero();
    dc_load->f_B = Vector3<T>(-flux_load, T(0.0), T(0.0));
    dc_load->tau_B.setZero();
    if (m.p_tables) {
      const T vp2 = e.v_P.squaredNorm();
      const T vp = ScalarPart(vp2) > 0 ? T(sqrt(vp2)) : T(0.0);
      const T qp = 0.5 * e.air.atm.density * vp2;
      // θ̇p of the 1974 damping term: in its kinematics ω_P,y = −θ̇p.
      const T pitch_rate = -dc->w_IB_B.y();
      const DeceleratorAeroLoads<T> aero = CalcDeceleratorAeroLoads<T>(
          m.p_params, *m.p_tables, e.v_P, pitch_rate, qp, T(vp / e.air.atm.speed_of_sound),
          e.inflation.area, flux_load, m.clamp);
      dc_load->f_B = aero.f_Po_P;
      dc_load->tau_B = aero.t_Po_P;
    }
    const Matrix3<T> R_PI = dc->R_IB.transpose();
    dc_load->f_B +=
        R_PI * Vector3<T>(T(0.0), T(0.0), -m.mass_model.real_mass * e.air.g);
  }
};

using PairSystem = TetheredSystem<CaseTetherLaw, CaseLoads, CaseApparentMass>;
using AloneSystem = SingleBodySystem<CaseLoads>;

// ---------------------------------------------------------------------------------------
// Building the model and the initial state.
// ---------------------------------------------------------------------------------------

QuaternionModel BuildModel(const Case& c, const QuaternionOptions& o) {
  QuaternionModel m;
  const ForebodyData& fb = c.forebody;
  m.forebody_mass = fb.weight / kListingG0;
  if (!(m.forebody_mass > 0)) {
    throw InputError("item z: WT = " + std::to_string(fb.weight) + " must be positive");
  }
  m.p_BoBcm_B = ToVector(fb.p_BoBcm_B);
  m.p_BoBt_B = ToVector(fb.p_BoBt_B);
  // I_O (about the body axes at O, 1974 sign of the products) → I_cm by the parallel-axis
  // theorem: I_O = I_cm + M (|r|² 1 − r rᵀ).
  const Eigen::Matrix3d I_O =
      InertiaTensorFrom1974(fb.ixb, fb.iyb, fb.izb, fb.ixyb, fb.ixzb, fb.iyzb);
  const Eigen::Vector3d& r = m.p_BoBcm_B;
  m.I_Bcm_B = I_O - m.forebody_mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() -
                                       r * r.transpose());
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.I_Bcm_B).eigenvalues().minCoeff() <= 0) {
    throw InputError("items z/aa: the inertia about the c.g. (IXB … about O less M·offset²) is "
                     "not positive definite");
  }
  if (c.forebody_aero) {
    m.f_tables = MakeForebodyAeroTables(*c.forebody_aero);
    m.f_params = MakeForebodyAeroParams(*c.forebody_aero, fb.ref_area, fb.ref_length);
  }
  m.mass_rates = o.mass_rates;
  if (c.decelerator) {
    m.has_decelerator = true;
    m.inflation = MakeInflationParams(c);
    m.mass_model = MakeDeceleratorMassModel(MakeDeceleratorMassParams(c));
    if (c.decelerator->aero) {
      m.p_tables = MakeDeceleratorAeroTables(*c.decelerator->aero);
      m.p_params.reference_length = c.decelerator->body.dp;
      m.p_params.cg_to_confluence = m.mass_model.confluence_distance;
    }
    if (c.decelerator->tether.constant) {
      m.tether_lin = MakeLinearTetherParams(c);
    } else {
      m.tether_q = MakeQuasilinearTetherParams(c);
    }
  }
  return m;
}

double RunStep(const Case& c) {
  const double dt1 = CaseStep(c);
  if (!(dt1 > 0)) throw InputError("item mm: DT1 = " + std::to_string(dt1) + " must be positive");
  return dt1;
}

void WriteBody(const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Matrix3d& R_IB,
               const Eigen::Vector3d& w_B, int offset, Eigen::VectorXd* x) {
  using Idx = RigidBodyStateIndex;
  x->segment<3>(offset + Idx::kPx) = p;
  x->segment<3>(offset + Idx::kVx) = v;
  Eigen::Quaterniond q(R_IB);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;  // scalar part ≥ 0 (either sign is the same attitude)
  (*x)(offset + Idx::kQ0) = q.w();
  (*x)(offset + Idx::kQ0 + 1) = q.x();
  (*x)(offset + Idx::kQ0 + 2) = q.y();
  (*x)(offset + Idx::kQ0 + 3) = q.z();
  x->segment<3>(offset + Idx::kWx) = w_B;
}

/// Initial state (26 or 13 elements) from the case's 1974 initial conditions; the
/// decelerator is placed as legacy_euler::InitialLegacyState places it.
Eigen::VectorXd MakeInitialState(const Case& c, const QuaternionModel& m) {
  const core::InitialState& ic = c.initial;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m.has_decelerator ? 26 : 13);
  const Eigen::Matrix3d C = RotationBIFrom1974({ic.psi, ic.theta, ic.phi});
  const Eigen::Matrix3d R_IB = C.transpose();
  const Eigen::Vector3d w_B = ToVector(ic.w_IB_B);
  const Eigen::Vector3d p_IBo_I = ToVector(ic.p_IBo_I);
  // XD = V·CGAM·CCHI, YD = V·CGAM·SCHI, ZD = V·SGAM: the velocity of O.
  const Eigen::Vector3d v_IBo_I(ic.v * std::cos(ic.gam) * std::cos(ic.chi),
                                ic.v * std::cos(ic.gam) * std::sin(ic.chi),
                                ic.v * std::sin(ic.gam));
  const Eigen::Vector3d p_IBcm_I = p_IBo_I + R_IB * m.p_BoBcm_B;
  const Eigen::Vector3d v_IBcm_I = v_IBo_I + R_IB * w_B.cross(m.p_BoBcm_B);
  WriteBody(p_IBcm_I, v_IBcm_I, R_IB, w_B, 0, &x);
  if (m.has_decelerator) {
    const double spp = std::sin(ic.psi_p), cpp = std::cos(ic.psi_p);
    const double stp = std::sin(ic.theta_p), ctp = std::cos(ic.theta_p);
    Eigen::Matrix3d Cp;  // [Cp] of eq. (6): R_PI
    Cp << cpp * ctp, -spp * ctp, stp, spp, cpp, 0.0, -cpp * stp, spp * stp, ctp;
    const Eigen::Vector3d p_IBt_I = p_IBo_I + R_IB * m.p_BoBt_B;
    const double reach = c.decelerator->tether.lto + c.decelerator->tether.dlto +
                         m.mass_model.confluence_distance;
    const Eigen::Vector3d p_IPo_I = p_IBt_I - reach * Cp.row(0).transpose();
    const Eigen::Vector3d v_IPo_I(ic.vp * std::cos(ic.gam_p) * std::cos(ic.chi_p),
                                  ic.vp * std::cos(ic.gam_p) * std::sin(ic.chi_p),
                                  ic.vp * std::sin(ic.gam_p));
    // ω_P = (−ψ̇p sθp, −θ̇p, −ψ̇p cθp) (eq. 15–17; no roll of its own at the start).
    const Eigen::Vector3d w_P(-ic.psi_p_dot * stp, -ic.theta_p_dot, -ic.psi_p_dot * ctp);
    WriteBody(p_IPo_I, v_IPo_I, Cp.transpose(), w_P, TetheredStateIndex::kDecelerator, &x);
  }
  return x;
}

// ---------------------------------------------------------------------------------------
// Output rows.
// ---------------------------------------------------------------------------------------

/// CHIE = ATAN2(YD, XD); GAM = ATAN2(ZD, √(XD² + YD²)), π − GAM when XD < 0 (the listing).
void PathAngles(const Eigen::Vector3d& v, double* gam, double* chi) {
  *chi = std::atan2(v.y(), v.x());
  *gam = std::atan2(v.z(), std::hypot(v.x(), v.y()));
  if (v.x() < 0) *gam = units::kPi - *gam;
}

/// Ė u of the 1974 kinematics (the part of ω̇_B not from the Euler accelerations).
Eigen::Vector3d EdotTimesRates(const EulerAngles1974& a, const Eigen::Vector3d& u) {
  const double sthe = std::sin(a.theta), cthe = std::cos(a.theta);
  const double sphi = std::sin(a.phi), cphi = std::cos(a.phi);
  const double psid = u.x(), thed = u.y(), phid = u.z();
  return Eigen::Vector3d(-psid * cthe * thed,
                         psid * sthe * thed * sphi - psid * cthe * cphi * phid + thed * sphi * phid,
                         psid * sthe * thed * cphi + psid * cthe * sphi * phid + thed * cphi * phid);
}

/// Fills every column the quaternion state defines; the rest are NaN (documented "empty").
template <class System>
void FillRow(const QuaternionModel& m, const System& system, double t,
             const typename System::State& x, double* ks_reported, OutputRow* row_out) {
  using RIdx = RigidBodyStateIndex;
  OutputRow& r = *row_out;
  r.fill(std::numeric_limits<double>::quiet_NaN());
  typename System::State xdot;
  system(t, x, xdot);
  const RigidBodyKinematics<double> fb = UnpackRigidBody<double>(x, 0);
  const Eigen::Matrix3d R_BI = fb.R_IB.transpose();
  const ForebodyAir<double> air = CalcForebodyAir(m, fb);
  const Eigen::Vector3d p_BcmBo_B = -m.p_BoBcm_B;
  const Eigen::Vector3d w = fb.w_IB_B;
  const Eigen::Vector3d wdot = xdot.template segment<3>(RIdx::kWx);
  const Eigen::Vector3d a_cm = xdot.template segment<3>(RIdx::kVx);
  const Eigen::Vector3d p_O = fb.PointPosition(p_BcmBo_B);
  const Eigen::Vector3d a_O =
      a_cm + fb.R_IB * (wdot.cross(p_BcmBo_B) + w.cross(w.cross(p_BcmBo_B)));
  namespace c = col;
  r[c::T] = t;
  r[c::X] = p_O.x();
  r[c::Y] = p_O.y();
  r[c::Z] = p_O.z();
  r[c::XD] = air.v_IBo_I.x();
  r[c::YD] = air.v_IBo_I.y();
  r[c::ZD] = air.v_IBo_I.z();
  r[c::XDD] = a_O.x();
  r[c::YDD] = a_O.y();
  r[c::ZDD] = a_O.z();
  const double v = air.v_IBo_I.norm();
  r[c::V] = v;
  r[c::AM] = v / air.atm.speed_of_sound;
  r[c::DYPR] = 0.5 * air.atm.density * v * v;
  PathAngles(air.v_IBo_I, &r[c::GAME], &r[c::CHIE]);
  r[c::OMXBE] = w.x();
  r[c::OMYBE] = w.y();
  r[c::OMZBE] = w.z();

  // Euler angles, rates and accelerations of the 1974 sequence from the quaternion state.
  const EulerAngles1974 e = ExtractEulerAngles1974(R_BI);
  const Eigen::Vector3d rates = EulerRatesFromBodyRates1974(e, w);
  // ω̇ = E ü + Ė u  ⇒  ü = E⁻¹ (ω̇ − Ė u), E⁻¹ applied as the rates map.
  const Eigen::Vector3d accels = EulerRatesFromBodyRates1974(e, wdot - EdotTimesRates(e, rates));
  r[c::PSIE] = e.psi;
  r[c::THEE] = e.theta;
  r[c::PHIE] = e.phi;
  r[c::PSIDE] = rates.x();
  r[c::THEDE] = rates.y();
  r[c::PHIDE] = rates.z();
  r[c::PSIDDE] = accels.x();
  r[c::THEDDE] = accels.y();
  r[c::PHIDDE] = accels.z();

  // Forebody aerodynamics (the same call as the derivative; recomputed for its outputs).
  Eigen::Vector3d f_aero_B = Eigen::Vector3d::Zero(), t_aero_B = Eigen::Vector3d::Zero();
  for (auto i : {c::CA, c::CN, c::CY, c::CLM, c::CLL, c::CLN, c::CLLP, c::CLMQ, c::CLNR,
                 c::ALPE, c::PHIIE, c::PHIAE}) {
    r[i] = 0.0;
  }
  if (m.f_tables) {
    const auto fl = CalcForebodyAeroLoads<double>(m.f_params, *m.f_tables, R_BI * air.v_IBo_I,
                                                  w, r[c::DYPR], r[c::AM], nullptr);
    f_aero_B = fl.f_Bo_B;
    t_aero_B = fl.t_Bo_B;
    WriteForebodyAeroColumns(fl, r);
  }
  r[c::TXB] = t_aero_B.x();
  r[c::TYB] = t_aero_B.y();
  r[c::TZB] = t_aero_B.z();
  const Eigen::Vector3d f_I =
      fb.R_IB * f_aero_B + Eigen::Vector3d(0.0, 0.0, -m.forebody_mass * air.g);
  r[c::FX] = f_I.x();
  r[c::FY] = f_I.y();
  r[c::FZ] = f_I.z();
  // Generalized torques of the Euler formulation, Eᵀ τ (eq. 139–141), for comparison.
  {
    const double sthe = std::sin(e.theta), cthe = std::cos(e.theta);
    const double sphi = std::sin(e.phi), cphi = std::cos(e.phi);
    Eigen::Matrix3d E;
    E << -sthe, 0.0, 1.0, -cthe * sphi, -cphi, 0.0, -cthe * cphi, sphi, 0.0;
    const Eigen::Vector3d q = E.transpose() * t_aero_B;
    r[c::QPSI] = q.x();
    r[c::QTHE] = q.y();
    r[c::QPHI] = q.z();
  }
  r[c::TNINY] = 0.0;
  r[c::FROZEN] = 0.0;
  r[c::Q0] = fb.q_IB.w();
  r[c::Q1] = fb.q_IB.x();
  r[c::Q2] = fb.q_IB.y();
  r[c::Q3] = fb.q_IB.z();

  if constexpr (System::kSize == TetheredStateIndex::kSize) {
    using Idx = TetheredStateIndex;
    const RigidBodyKinematics<double> dc = UnpackRigidBody<double>(x, Idx::kDecelerator);
    const DeceleratorEnvironment<double> env = CalcDeceleratorEnvironment(m, t, fb, dc);
    const Eigen::Matrix3d R_PI = dc.R_IB.transpose();
    r[c::XP] = dc.p_IBcm_I.x();
    r[c::YP] = dc.p_IBcm_I.y();
    r[c::ZP] = dc.p_IBcm_I.z();
    r[c::XPD] = dc.v_IBcm_I.x();
    r[c::YPD] = dc.v_IBcm_I.y();
    r[c::ZPD] = dc.v_IBcm_I.z();
    const Eigen::Vector3d a_P = xdot.template segment<3>(Idx::kVpx);
    r[c::XPDD] = a_P.x();
    r[c::YPDD] = a_P.y();
    r[c::ZPDD] = a_P.z();
    double chip = 0;
    PathAngles(dc.v_IBcm_I, &r[c::GAMPE], &chip);
    const double vp = dc.v_IBcm_I.norm();
    r[c::AMP] = vp / env.air.atm.speed_of_sound;
    r[c::DYPRP] = 0.5 * env.air.atm.density * vp * vp;
    WriteInflationColumns(env.inflation, r);
    WriteDeceleratorMassColumns(env.mass, r);

    // Decelerator attitude from its X axis: x_P = R_IP e_x = (cψp cθp, −sψp cθp, sθp).
    const Eigen::Vector3d x_P = dc.R_IB.col(0);
    const Eigen::Vector3d x_P_dot = dc.R_IB * dc.w_IB_B.cross(Eigen::Vector3d::UnitX());
    r[c::THEPE] = std::asin(std::clamp(x_P.z(), -1.0, 1.0));
    r[c::PSIPE] = std::atan2(-x_P.y(), x_P.x());
    const double horizontal2 = x_P.x() * x_P.x() + x_P.y() * x_P.y();
    if (horizontal2 > kGimbalLockCosine * kGimbalLockCosine) {
      r[c::THEPDE] = x_P_dot.z() / std::sqrt(horizontal2);
      r[c::PSIPDE] = (x_P.y() * x_P_dot.x() - x_P.x() * x_P_dot.y()) / horizontal2;
    }

    for (auto i : {c::CDAP, c::CNP, c::CMP, c::ALPPE}) r[i] = 0.0;
    Eigen::Vector3d f_aero_P(-(m.mass_rates == ApparentMassRates::kLegacyMassFlux
                                   ? env.mass.qmaxpb
                                   : 0.0),
                             0.0, 0.0);
    Eigen::Vector3d t_aero_P = Eigen::Vector3d::Zero();
    if (m.p_tables) {
      const auto pl = CalcDeceleratorAeroLoads<double>(
          m.p_params, *m.p_tables, env.v_P, -dc.w_IB_B.y(), r[c::DYPRP], r[c::AMP],
          env.inflation.area, -f_aero_P.x(), nullptr);
      f_aero_P = pl.f_Po_P;
      t_aero_P = pl.t_Po_P;
      r[c::CMP] = pl.cmp;
      r[c::CNP] = pl.cnp;
      r[c::ALPPE] = pl.alpha;
      r[c::CDAP] = pl.cap * env.inflation.area;
    }
    r[c::TYPB] = t_aero_P.y();
    r[c::TZPB] = t_aero_P.z();
    const Eigen::Vector3d fp_I =
        dc.R_IB * f_aero_P + Eigen::Vector3d(0.0, 0.0, -m.mass_model.real_mass * env.air.g);
    r[c::FXP] = fp_I.x();
    r[c::FYP] = fp_I.y();
    r[c::FZP] = fp_I.z();
    r[c::QPSIP] = -t_aero_P.z() * R_PI(2, 2);  // eq. (151), as the legacy reports it
    r[c::QTHEP] = -t_aero_P.y();               // eq. (152)

    // Tether: the same geometry and law as the derivative.
    const TetherState<double> tether = system.CalcTether(t, fb, dc);
    const double lt = std::sqrt(tether.length_squared);
    r[c::LT] = lt;
    const Eigen::Vector3d p_PoPc_P = system.p_PoPc_P();
    const Eigen::Vector3d p_BcmBt_B = system.p_BcmBt_B();
    const Eigen::Vector3d v_BtPc_I =
        dc.PointVelocity(p_PoPc_P) - fb.PointVelocity(p_BcmBt_B);
    const double ltd = lt > 0 ? tether.p_BtPc_I.dot(v_BtPc_I) / lt : 0.0;
    const TetherLoad<double> load =
        system.tension_law().CalcLoad(t, fb, dc, lt, ltd);
    *ks_reported = ReportedStiffness(load, *ks_reported);
    r[c::KS] = *ks_reported;
    r[c::TENS] = tether.slack ? 0.0 : load.tension;
    r[c::TPD] = tether.tension;  // what acts: TENS + DAMP, clamped at 0 (tension only)
    const Eigen::Vector3d f_tether_I =
        lt > 0 ? Eigen::Vector3d(tether.tension / lt * tether.p_BtPc_I) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d tpd_B = R_BI * f_tether_I;
    r[c::TPDXB] = tpd_B.x();
    r[c::TPDRB] = std::hypot(tpd_B.y(), tpd_B.z());
    r[c::PULAN] = lt < system.tension_law().unstretched_length()
                      ? units::kPi
                      : std::atan2(r[c::TPDRB], r[c::TPDXB]);
    r[c::QP0] = dc.q_IB.w();
    r[c::QP1] = dc.q_IB.x();
    r[c::QP2] = dc.q_IB.y();
    r[c::QP3] = dc.q_IB.z();
  }
}

// ---------------------------------------------------------------------------------------
// Integration.
// ---------------------------------------------------------------------------------------

template <class System>
double AltitudeOfO(const QuaternionModel& m, const typename System::State& x) {
  const RigidBodyKinematics<double> fb = UnpackRigidBody<double>(x, 0);
  return fb.PointPosition(Eigen::Vector3d(-m.p_BoBcm_B)).z();
}

template <class System>
double AxialVelocity(const typename System::State& x) {
  if constexpr (System::kSize == TetheredStateIndex::kSize) {
    const RigidBodyKinematics<double> dc =
        UnpackRigidBody<double>(x, TetheredStateIndex::kDecelerator);
    return (dc.R_IB.transpose() * dc.v_IBcm_I).x();
  } else {
    static_cast<void>(x);
    return 0.0;
  }
}

/// Times after t where the drag-area history has a kink or jump (given the latched state).
std::vector<double> InflationBreakpoints(const QuaternionModel& m, const InflationState& s) {
  std::vector<double> out;
  if (!m.has_decelerator) return out;
  const InflationParams& p = m.inflation;
  if (p.mode == InflationMode::kTable) return p.table_time;
  for (int k = 0; k < kReefingBoundaryCount; ++k) out.push_back(p.start_time + p.stage_offset[k]);
  for (int stage = 1; stage <= 3; ++stage) {
    if (!s.latched[static_cast<std::size_t>(stage - 1)]) continue;
    try {
      const inflation_internal::StageTiming st = inflation_internal::CalcStageTiming(p, s, stage);
      out.push_back(st.tinf);
      out.push_back(st.toi);
      out.push_back(st.toir);
    } catch (const RunError&) {
      // An empty or ill-timed stage: it throws again where it matters, in the derivative.
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

template <class System>
QuaternionRunSummary Run(const Case& c, const QuaternionOptions& o, const QuaternionModel& m,
                         const System& system, InflationState* inflation_state,
                         const QuaternionRowSink& sink) {
  using State = typename System::State;
  QuaternionRunSummary summary;
  const double dt1 = RunStep(c);
  const double dtp = std::max(1.0, std::round(c.control.dtp));
  const double interval = dt1 * dtp;
  summary.output_interval = interval;
  const double t0 = c.control.t0;
  const double t_end = o.t_end.value_or(c.control.ttt);
  // Output index k covers t0 + k·interval ≤ t_end; the relative slack absorbs TTT written as
  // a decimal multiple of the interval (e.g. 0.5 = 50 × 0.01 with rounding).
  constexpr double kGridSlack = 1e-9;
  const long n_rows = static_cast<long>(std::floor((t_end - t0) / interval + kGridSlack));
  State x = MakeInitialState(c, m);
  double ks = 0;
  OutputRow row{};
  const auto emit = [&](double t, const State& xs) -> bool {
    FillRow(m, system, t, xs, &ks, &row);
    sink(row);
    ++summary.rows;
    if (row[col::TENS] > summary.peak_tens) {
      summary.peak_tens = row[col::TENS];
      summary.peak_tens_time = t;
    }
    return row[col::Z] < c.control.hhh;  // the listing's constraint, checked at rows
  };
  const auto latch = [&](double t, double window, const State& xs) {
    if (m.has_decelerator) {
      LatchInflationState(m.inflation, t, window, AxialVelocity<System>(xs), inflation_state);
    }
  };
  double t = t0;
  try {
    if (o.integrator == QuaternionIntegrator::kRk4) {
      summary.integrator = "RK4";
      const double h = o.dt.value_or(dt1);
      if (!(h > 0)) throw InputError("--dt: the RK4 step must be positive");
      const double ratio = interval / h;
      const long per_row = std::lround(ratio);
      // The output interval must be a whole number of steps (to rounding of decimal inputs).
      constexpr double kWholeStepsTolerance = 1e-6;
      if (per_row < 1 || std::abs(ratio - static_cast<double>(per_row)) > kWholeStepsTolerance) {
        throw InputError("--dt: DT1·DTP = " + std::to_string(interval) +
                         " s is not a whole number of RK4 steps of " + std::to_string(h) + " s");
      }
      summary.dt = interval / static_cast<double>(per_row);
      const double hh = summary.dt;
      bool stop = emit(t, x);
      for (long k = 1; k <= n_rows && !stop; ++k) {
        for (long i = 0; i < per_row; ++i) {
          const double ts = t0 + (static_cast<double>((k - 1) * per_row + i)) * hh;
          latch(ts, hh, x);  // XPBDI at step starts, as the listing
          summary.rhs_evaluations += Rk4Step(system, ts, hh, &x);
          ++summary.steps;
        }
        t = t0 + static_cast<double>(k) * interval;
        if (!x.allFinite()) {
          std::ostringstream msg;
          msg << "state became non-finite at T = " << t << " s";
          throw RunError(msg.str());
        }
        stop = emit(t, x);
        if (stop) summary.reason = QuaternionEndReason::kAltitude;
      }
    } else {
      summary.integrator = "DP5(4)";
      DormandPrinceOptions dpo;
      dpo.rtol = o.rtol;
      dpo.atol = o.atol;
      double h_guess = std::min(dt1, interval);
      const auto noop = [](double, const State&) {};
      latch(t, kLatchAtBoundaryWindow, x);
      bool stop = emit(t, x);
      for (long k = 1; k <= n_rows && !stop; ++k) {
        const double t_row = t0 + static_cast<double>(k) * interval;
        // Segments end on every inflation breakpoint inside this output interval.
        while (t < t_row) {
          double t_seg = t_row;
          for (double b : InflationBreakpoints(m, *inflation_state)) {
            if (b > t && b < t_seg) t_seg = b;
          }
          DormandPrinceOptions seg = dpo;
          seg.initial_step = std::min(h_guess, t_seg - t);
          DormandPrince54<System, State> stepper(system, seg);
          if constexpr (System::kSize == TetheredStateIndex::kSize) {
            StateEvent<State> stretch;
            stretch.g = [&](double, const State& xs) {
              using Idx = TetheredStateIndex;
              const auto fb = UnpackRigidBody<double>(xs, Idx::kForebody);
              const auto dc = UnpackRigidBody<double>(xs, Idx::kDecelerator);
              const Eigen::Vector3d p =
                  dc.PointPosition(system.p_PoPc_P()) - fb.PointPosition(system.p_BcmBt_B());
              const double l0 = system.tension_law().unstretched_length();
              return p.squaredNorm() - l0 * l0;
            };
            stepper.AddEvent(stretch);
          }
          const IntegrationStats st = stepper.Integrate(t, &x, t_seg, {}, noop);
          summary.steps += st.accepted_steps;
          summary.rejected_steps += st.rejected_steps;
          summary.rhs_evaluations += st.rhs_evaluations;
          if (st.accepted_steps > 0) {
            h_guess = (t_seg - t) / static_cast<double>(st.accepted_steps);
          }
          t = t_seg;
          latch(t, kLatchAtBoundaryWindow, x);  // XPBDI exactly at TOTRk
        }
        if (!x.allFinite()) {
          std::ostringstream msg;
          msg << "state became non-finite at T = " << t << " s";
          throw RunError(msg.str());
        }
        stop = emit(t, x);
        if (stop) summary.reason = QuaternionEndReason::kAltitude;
      }
    }
  } catch (const RunError& e) {
    summary.reason = QuaternionEndReason::kError;
    summary.error = e.what();
  }
  summary.t_end = t;
  if (m.clamp != nullptr && !m.clamp->empty()) {
    std::istringstream in(m.clamp->Summary());
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) summary.clamping.push_back(line);
    }
  }
  return summary;
}

}  // namespace

QuaternionRunSummary RunQuaternion(const Case& c, const QuaternionOptions& options,
                                   const QuaternionRowSink& sink) {
  QuaternionModel m = BuildModel(c, options);
  InflationState inflation_state;
  ClampLog clamp;
  m.inflation_state = &inflation_state;
  m.clamp = &clamp;
  if (m.has_decelerator) {
    // The rigid decelerator's inertia: IXPB, IYPB at T0 (the apparent-mass model carries
    // their change as the canopy inflates). Evaluated before any latch: at T0 the automatic
    // model is before (or at) TOTR0, where SP = SPR0.
    const InflationOutput<double> in =
        EvaluateInflation<double>(m.inflation, inflation_state, c.control.t0, 0.0);
    const DeceleratorMassProperties<double> mp = CalcDeceleratorMassProperties(
        m.mass_model, in.area, in.area_rate,
        CalcAtmosphere1962(c.initial.p_IBo_I[2]).density, 0.0);
    m.ixpb0 = mp.ixpb;
    m.iypb0 = mp.iypb;
    TetheredSystemParameters p;
    p.forebody.mass = m.forebody_mass;
    p.forebody.I_Bcm_B = m.I_Bcm_B;
    p.forebody.p_BoBcm_B = m.p_BoBcm_B;
    p.p_BoBt_B = m.p_BoBt_B;
    p.decelerator.mass = m.mass_model.real_mass;
    p.decelerator.axial_inertia = m.ixpb0;
    p.decelerator.transverse_inertia = m.iypb0;
    p.decelerator.confluence_distance = m.mass_model.confluence_distance;
    p.g_I = Eigen::Vector3d::Zero();  // gravity g(Z) comes through CaseLoads
    const PairSystem system(p, CaseTetherLaw{&m}, CaseLoads{&m}, CaseApparentMass{&m});
    return Run(c, options, m, system, &inflation_state, sink);
  }
  RigidBodyParameters body;
  body.mass = m.forebody_mass;
  body.I_Bcm_B = m.I_Bcm_B;
  body.p_BoBcm_B = m.p_BoBcm_B;
  const AloneSystem system(body, Eigen::Vector3d::Zero(), CaseLoads{&m});
  return Run(c, options, m, system, &inflation_state, sink);
}

}  // namespace drogue::core
