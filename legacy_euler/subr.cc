#include "legacy_euler/subr.h"

#include <cmath>
#include <sstream>

#include "core/models/added_mass.h"
#include "core/models/aero_loads.h"
#include "core/models/aero_table.h"
#include "core/models/atmosphere.h"
#include "core/models/case_models.h"
#include "core/models/error.h"
#include "core/models/gravity.h"
#include "core/output/load_columns.h"
#include "core/models/parachute_inflation.h"
#include "core/models/tether_spring.h"

namespace drogue::legacy_euler {
using core::output::col::FROZEN;

LegacyAccelerations EvaluateSubr(const LegacyModel& m, double t, const LegacyState& y,
                                 double& dt, LegacyRunState& run) {
  namespace col = core::output::col;
  core::output::OutputRow& r = run.record;
  const EulerSines s = SinesOf1974(y.q[q::kPsi], y.q[q::kTheta], y.q[q::kPhi], m.trig);
  const EulerSinesP sp = SinesOfP1974(y.q[q::kPsiP], y.q[q::kThetaP], m.trig);
  const Matrix3 cc = CalcC(s);
  const Matrix3 ccp = CalcCp(sp);
  const double z = y.q[q::kZ];

  // Gravity and the atmosphere at the forebody's altitude (DENS(Z), used for both).
  const double g = core::models::CalcGravity(m.gravity, z);
  const core::models::AtmosphereSample<double> atm = m.environment.Atmosphere(z);
  const Vector3 v_I(y.qd[q::kX], y.qd[q::kY], y.qd[q::kZ]);
  const Vector3 vp_I(y.qd[q::kXp], y.qd[q::kYp], y.qd[q::kZp]);
  // The aerodynamic loads read the velocities relative to the air (v − w(Z) at O and at Po;
  // v itself without a wind). Their generalized forces below are the same projections of
  // the same loads, so the wind enters the Lagrange equations consistently.
  const Vector3 v_air_I = m.environment.AirRelative(v_I, z);
  const Vector3 vp_air_I = m.environment.AirRelative(vp_I, y.q[q::kZp]);
  const Vector3 rates(y.qd[q::kPsi], y.qd[q::kTheta], y.qd[q::kPhi]);
  const Vector3 w_B = CalcE(s) * rates;  // OMXB, OMYB, OMZB

  // The freeze window and TNINY (listing: IF((1-ABS(STHE)).LT.EPSI) TNINY = TNINY + DT).
  run.frozen = (1.0 - std::abs(s.sthe)) < m.control.epsi;
  if (run.frozen) run.tniny += dt;

  // Forebody aerodynamics at O and the forebody's load columns (XBD, YBD, ZBD = [C] v_I).
  core::output::ForebodyLoadInput fin;
  fin.params = &m.f_params;
  fin.tables = m.f_tables ? &*m.f_tables : nullptr;
  fin.atm = atm;
  fin.g = g;
  fin.mass = m.fmass.m;
  fin.v_IBo_I = v_air_I;
  fin.w_IB_B = w_B;
  fin.R_BI = cc;
  fin.sines = s;
  fin.clamp = &run.clamp;
  const core::output::ForebodyLoadBreakdown floads = core::output::WriteForebodyLoadColumns(fin, r);
  const Vector3& f_I = floads.f_I;
  const Vector3& t_aero_B = floads.t_aero_B;

  Vector3 f_tether_I = Vector3::Zero();
  LegacyAccelerations acc{};
  if (m.has_decelerator) {
    // Decelerator kinematics and the drag-area history.
    const Vector3 vp_P = ccp * vp_air_I;  // XPBD, YPBD, ZPBD (air-relative)
    core::models::LatchInflationState(m.inflation, t, dt, vp_P.x(), &run.inflation);
    if (core::models::InflationStepControl(m.inflation, t, dt, run.inflation_prev).halve) dt /= 2.0;
    const core::models::InflationOutput<double> infl =
        core::models::EvaluateInflation<double>(m.inflation, run.inflation, t, vp_P.x());
    run.inflation_prev = infl;

    // Added mass and apparent inertias.
    const core::models::DeceleratorMassProperties<double> mp = core::models::CalcDeceleratorMassProperties(
        m.mass_model, infl.area, infl.area_rate, atm.density, infl.inflow_velocity);

    // Decelerator aerodynamics at its c.g. and its load columns.
    const Vector3 w_P = DeceleratorBodyRates(sp, y.qd[q::kPsiP], y.qd[q::kThetaP]);
    core::output::DeceleratorLoadInput pin;
    pin.params = &m.p_params;
    pin.tables = m.p_tables ? &*m.p_tables : nullptr;
    pin.atm = atm;
    pin.g = g;
    pin.mass = m.mass_model.real_mass;
    pin.speed = vp_air_I.norm();
    pin.v_P = vp_P;
    pin.w_IP_P = w_P;  // the listing's law reads θ̇p = −ω_P,y (exact in its kinematics)
    pin.R_PI = ccp;
    pin.inflation = infl;
    pin.mass_properties = mp;
    pin.flux_load = mp.qmaxpb;
    pin.clamp = &run.clamp;
    const core::output::DeceleratorLoadBreakdown ploads = core::output::WriteDeceleratorLoadColumns(pin, r);
    const Vector3& fp_I = ploads.f_I;

    // Tether geometry (eq. 20–33): Ā, B̄, C̄ from the forebody point to the confluence point.
    const double ap = m.mass_model.confluence_distance;
    const Vector3& r_t = m.p_BoBt_B;
    const Vector3 p1 = Vector3(y.q[q::kX], y.q[q::kY], y.q[q::kZ]) + cc.transpose() * r_t;
    const Vector3 v1 = v_I + cc.transpose() * w_B.cross(r_t);
    const Vector3 r_c(ap, 0.0, 0.0);
    const Vector3 p2 = Vector3(y.q[q::kXp], y.q[q::kYp], y.q[q::kZp]) + ccp.transpose() * r_c;
    const Vector3 v2 = vp_I + ccp.transpose() * w_P.cross(r_c);
    const Vector3 abar = p2 - p1;
    const double lt = abar.norm();
    if (!(lt > 0)) throw core::models::RunError("tether length LT = 0 at T = " + std::to_string(t));
    const double ltd = abar.dot(v2 - v1) / lt;
    core::models::TetherLoad<double> load;
    if (m.tether_q) {
      load = core::models::CalcQuasilinearTetherLoad(*m.tether_q, mp.csigp, lt, ltd, mp.mpl);
    } else {
      load = core::models::CalcLinearTetherLoad(*m.tether_lin, lt, ltd);
    }
    run.ks = core::models::ReportedStiffness(load, run.ks);  // KS holds while slack, as the listing
    if (m.options.tension_only_tether && load.total <= 0.0) {
      load.tension = 0.0;  // reported as the quaternion pair does: slack
      load.total = 0.0;
    }
    f_tether_I = load.total * abar / lt;  // on the forebody, toward the confluence point
    core::output::TetherColumnsInput tin;
    tin.length = lt;
    tin.unstretched_length = m.tether_rest_length;
    tin.tension = load.tension;
    tin.total = load.total;
    tin.stiffness = run.ks;
    tin.f_tether_I = f_tether_I;
    tin.R_BI = cc;
    core::output::WriteTetherColumns(tin, r);

    // The decelerator equations (FF(1..5)).
    DeceleratorMass dm;
    dm.mp = m.mass_model.real_mass;
    dm.mpl = mp.mpl;
    dm.mps = mp.mps;
    dm.ixpb = mp.ixpb;
    dm.iypb = mp.iypb;
    dm.added_mass = m.added_mass;
    DeceleratorLoads dl;
    dl.f_I = fp_I;
    dl.q_psi_p = ploads.q_psi_p;
    dl.q_theta_p = ploads.q_theta_p;
    dl.f_tether_I = -f_tether_I;
    dl.ap = ap;
    // In a wind the added mass's kinetic energy is ½ (v − w)ᵀ M_a (v − w): the equations
    // take the air-relative velocity (v itself in still air), and the air's acceleration
    // along the path adds M_a dw/dt (zero in a steady wind).
    if (m.environment.has_wind() && m.added_mass) {
      const Vector3 diag(mp.mpl - dm.mp, mp.mps - dm.mp, mp.mps - dm.mp);
      dl.f_I += ccp.transpose() * diag.asDiagonal() * ccp *
                m.environment.WindRate(y.q[q::kZp], y.qd[q::kZp]);
    }
    const DeceleratorAccelerations pa = SolveDecelerator(
        sp, Eigen::Vector2d(y.qd[q::kPsiP], y.qd[q::kThetaP]), vp_air_I, dm, dl);
    r[col::PSPDDE] = pa.psi_p_dd;
    r[col::THPDDE] = pa.theta_p_dd;
    r[col::XPDD] = pa.a_IPo_I.x();
    r[col::YPDD] = pa.a_IPo_I.y();
    r[col::ZPDD] = pa.a_IPo_I.z();
    acc[q::kPsiP] = pa.psi_p_dd;
    acc[q::kThetaP] = pa.theta_p_dd;
    acc[q::kXp] = pa.a_IPo_I.x();
    acc[q::kYp] = pa.a_IPo_I.y();
    acc[q::kZp] = pa.a_IPo_I.z();
  }

  // The forebody equations, or the held accelerations inside the freeze window: OPOS = 0
  // holds only the Euler accelerations (the listing jumps to label 43, past PIVERT, and still
  // computes EE(4..6)); OPOS = 1 holds all six (it jumps to label 41).
  ForebodyLoads fl;
  fl.f_I = f_I;
  fl.tau_aero_B = t_aero_B;
  fl.f_tether_I = f_tether_I;
  fl.p_BoBt_B = m.p_BoBt_B;
  fl.g = g;
  ForebodyAccelerations& held = run.held;
  if (!run.frozen) {
    held = SolveForebody(s, cc, rates, m.fmass, fl);
  } else if (!m.fmass.general) {
    held.a_IBo_I = (f_I + f_tether_I) / m.fmass.m;
  }
  acc[q::kPsi] = held.euler_dd.x();
  acc[q::kTheta] = held.euler_dd.y();
  acc[q::kPhi] = held.euler_dd.z();
  acc[q::kX] = held.a_IBo_I.x();
  acc[q::kY] = held.a_IBo_I.y();
  acc[q::kZ] = held.a_IBo_I.z();
  r[col::OMXBE] = w_B.x();
  r[col::OMYBE] = w_B.y();
  r[col::OMZBE] = w_B.z();
  r[FROZEN] = run.frozen ? 1.0 : 0.0;
  return acc;
}

void FillRow(const LegacyRunState& run, double t, const LegacyState& y, core::output::OutputRow& row) {
  namespace col = core::output::col;
  row = run.record;
  row[col::T] = t;
  row[col::X] = y.q[q::kX];
  row[col::Y] = y.q[q::kY];
  row[col::Z] = y.q[q::kZ];
  row[col::XD] = y.qd[q::kX];
  row[col::YD] = y.qd[q::kY];
  row[col::ZD] = y.qd[q::kZ];
  row[col::XP] = y.q[q::kXp];
  row[col::YP] = y.q[q::kYp];
  row[col::ZP] = y.q[q::kZp];
  row[col::XPD] = y.qd[q::kXp];
  row[col::YPD] = y.qd[q::kYp];
  row[col::ZPD] = y.qd[q::kZp];
  row[col::PSIE] = y.q[q::kPsi];
  row[col::THEE] = y.q[q::kTheta];
  row[col::PHIE] = y.q[q::kPhi];
  row[col::PSIDE] = y.qd[q::kPsi];
  row[col::THEDE] = y.qd[q::kTheta];
  row[col::PHIDE] = y.qd[q::kPhi];
  row[col::PSIPE] = y.q[q::kPsiP];
  row[col::THEPE] = y.q[q::kThetaP];
  row[col::PSIPDE] = y.qd[q::kPsiP];
  row[col::THEPDE] = y.qd[q::kThetaP];
  const ForebodyAccelerations& h = run.held;
  row[col::PSIDDE] = h.euler_dd.x();
  row[col::THEDDE] = h.euler_dd.y();
  row[col::PHIDDE] = h.euler_dd.z();
  row[col::XDD] = h.a_IBo_I.x();
  row[col::YDD] = h.a_IBo_I.y();
  row[col::ZDD] = h.a_IBo_I.z();
  row[col::TNINY] = run.tniny;
  // The listing's π (3.14159265) in GAM.
  core::output::CalcPathAngles(Vector3(y.qd[q::kX], y.qd[q::kY], y.qd[q::kZ]), core::output::kListingPathAnglePi,
                       &row[col::GAME], &row[col::CHIE]);
  double chip = 0;
  core::output::CalcPathAngles(Vector3(y.qd[q::kXp], y.qd[q::kYp], y.qd[q::kZp]),
                       core::output::kListingPathAnglePi, &row[col::GAMPE], &chip);
  for (auto i : {col::Q0, col::Q1, col::Q2, col::Q3, col::QP0, col::QP1, col::QP2, col::QP3}) {
    row[i] = std::nan("");
  }
}

std::vector<std::string> ClampingReport(const LegacyRunState& run) {
  std::vector<std::string> lines;
  if (run.clamp.empty()) return lines;
  std::istringstream in(run.clamp.Summary());
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

}  // namespace drogue::legacy_euler
