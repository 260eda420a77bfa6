#include "legacy_euler/subr.h"

#include <cmath>
#include <sstream>

#include "core/models/added_mass.h"
#include "core/models/aero_loads.h"
#include "core/models/aero_table.h"
#include "core/models/atmosphere.h"
#include "core/models/case_models.h"
#include "core/models/error.h"
#include "core/output/output_columns.h"
#include "core/models/parachute_inflation.h"
#include "core/models/tether_spring.h"

namespace drogue::legacy_euler {
using core::col::FROZEN;

LegacyAccelerations EvaluateSubr(const LegacyModel& m, double t, const LegacyState& y,
                                 double& dt, LegacyRunState& run) {
  namespace col = core::col;
  const Trig74& trig = m.trig;
  core::OutputRow& r = run.record;
  const EulerSines s{trig.sin(y.q[q::kPsi]), trig.cos(y.q[q::kPsi]),
                     trig.sin(y.q[q::kTheta]), trig.cos(y.q[q::kTheta]),
                     trig.sin(y.q[q::kPhi]), trig.cos(y.q[q::kPhi])};
  const EulerSinesP sp{trig.sin(y.q[q::kPsiP]), trig.cos(y.q[q::kPsiP]),
                       trig.sin(y.q[q::kThetaP]), trig.cos(y.q[q::kThetaP])};
  const Matrix3 cc = CalcC(s);
  const Matrix3 ccp = CalcCp(sp);
  const double z = y.q[q::kZ];

  // Gravity and the 1962 atmosphere at the forebody's altitude (DENS(Z), used for both).
  const double g = core::CalcGravity(z);
  const core::AtmosphereSample<double> atm = core::CalcAtmosphere1962(z);
  const Vector3 v_I(y.qd[q::kX], y.qd[q::kY], y.qd[q::kZ]);
  const Vector3 vp_I(y.qd[q::kXp], y.qd[q::kYp], y.qd[q::kZp]);
  const double v = v_I.norm();
  const double vp = vp_I.norm();
  r[col::V] = v;
  r[col::AM] = v / atm.speed_of_sound;
  r[col::DYPR] = 0.5 * atm.density * v * v;
  const Vector3 v_B = cc * v_I;  // XBD, YBD, ZBD
  const Vector3 rates(y.qd[q::kPsi], y.qd[q::kTheta], y.qd[q::kPhi]);
  const Vector3 w_B = CalcE(s) * rates;  // OMXB, OMYB, OMZB

  // The freeze window and TNINY (listing: IF((1-ABS(STHE)).LT.EPSI) TNINY = TNINY + DT).
  run.frozen = (1.0 - std::abs(s.sthe)) < m.control.epsi;
  if (run.frozen) run.tniny += dt;

  // Forebody aerodynamics at O.
  Vector3 f_aero_B = Vector3::Zero(), t_aero_B = Vector3::Zero();
  for (auto i : {col::CA, col::CN, col::CY, col::CLM, col::CLL, col::CLN, col::CLLP, col::CLMQ,
                 col::CLNR, col::ALPE, col::PHIIE, col::PHIAE}) {
    r[i] = 0.0;
  }
  if (m.f_tables) {
    const auto fl = core::CalcForebodyAeroLoads<double>(m.f_params, *m.f_tables, v_B, w_B,
                                                        r[col::DYPR], r[col::AM], &run.clamp);
    f_aero_B = fl.f_Bo_B;
    t_aero_B = fl.t_Bo_B;
    core::WriteForebodyAeroColumns(fl, r);
  }
  r[col::TXB] = t_aero_B.x();
  r[col::TYB] = t_aero_B.y();
  r[col::TZB] = t_aero_B.z();
  // FX = FXB·C11 + FYB·C21 + FZB·C31 …, FZ … − M·G (eq. 133–135).
  const Vector3 f_I = cc.transpose() * f_aero_B + Vector3(0.0, 0.0, -m.fmass.m * g);
  r[col::FX] = f_I.x();
  r[col::FY] = f_I.y();
  r[col::FZ] = f_I.z();
  const Vector3 q_euler = GeneralizedTorques(s, t_aero_B);
  r[col::QPSI] = q_euler.x();
  r[col::QTHE] = q_euler.y();
  r[col::QPHI] = q_euler.z();

  Vector3 f_tether_I = Vector3::Zero();
  LegacyAccelerations acc{};
  if (m.has_decelerator) {
    // Decelerator kinematics and the drag-area history.
    const Vector3 vp_P = ccp * vp_I;  // XPBD, YPBD, ZPBD
    r[col::AMP] = vp / atm.speed_of_sound;
    r[col::DYPRP] = 0.5 * atm.density * vp * vp;
    core::LatchInflationState(m.inflation, t, dt, vp_P.x(), &run.inflation);
    if (core::InflationStepControl(m.inflation, t, dt, run.inflation_prev).halve) dt /= 2.0;
    const core::InflationOutput<double> infl =
        core::EvaluateInflation<double>(m.inflation, run.inflation, t, vp_P.x());
    run.inflation_prev = infl;
    core::WriteInflationColumns(infl, r);

    // Added mass and apparent inertias.
    const core::DeceleratorMassProperties<double> mp = core::CalcDeceleratorMassProperties(
        m.mass_model, infl.area, infl.area_rate, atm.density, infl.inflow_velocity);
    core::WriteDeceleratorMassColumns(mp, r);

    // Decelerator aerodynamics at its c.g.
    Vector3 f_aero_P = Vector3(-mp.qmaxpb, 0.0, 0.0), t_aero_P = Vector3::Zero();
    for (auto i : {col::CDAP, col::CNP, col::CMP, col::ALPPE}) r[i] = 0.0;
    if (m.p_tables) {
      const auto pl = core::CalcDeceleratorAeroLoads<double>(
          m.p_params, *m.p_tables, vp_P, y.qd[q::kThetaP], r[col::DYPRP], r[col::AMP],
          infl.area, mp.qmaxpb, &run.clamp);
      f_aero_P = pl.f_Po_P;
      t_aero_P = pl.t_Po_P;
      r[col::CMP] = pl.cmp;
      r[col::CNP] = pl.cnp;
      r[col::ALPPE] = pl.alpha;
      r[col::CDAP] = pl.cap * infl.area;  // CDAP = CAP·SP
    }
    r[col::TYPB] = t_aero_P.y();
    r[col::TZPB] = t_aero_P.z();
    const Vector3 fp_I =
        ccp.transpose() * f_aero_P + Vector3(0.0, 0.0, -m.mass_model.real_mass * g);
    r[col::FXP] = fp_I.x();
    r[col::FYP] = fp_I.y();
    r[col::FZP] = fp_I.z();
    r[col::QPSIP] = -t_aero_P.z() * ccp(2, 2);  // eq. (151)
    r[col::QTHEP] = -t_aero_P.y();              // eq. (152)

    // Tether geometry (eq. 20–33): Ā, B̄, C̄ from the forebody point to the confluence point.
    const double ap = m.mass_model.confluence_distance;
    const Vector3& r_t = m.p_BoBt_B;
    const Vector3 p1 = Vector3(y.q[q::kX], y.q[q::kY], y.q[q::kZ]) + cc.transpose() * r_t;
    const Vector3 v1 = v_I + cc.transpose() * w_B.cross(r_t);
    const Vector3 w_P(-y.qd[q::kPsiP] * sp.sthep, -y.qd[q::kThetaP],
                      -y.qd[q::kPsiP] * sp.cthep);
    const Vector3 r_c(ap, 0.0, 0.0);
    const Vector3 p2 = Vector3(y.q[q::kXp], y.q[q::kYp], y.q[q::kZp]) + ccp.transpose() * r_c;
    const Vector3 v2 = vp_I + ccp.transpose() * w_P.cross(r_c);
    const Vector3 abar = p2 - p1;
    const double lt = abar.norm();
    if (!(lt > 0)) throw core::RunError("tether length LT = 0 at T = " + std::to_string(t));
    const double ltd = abar.dot(v2 - v1) / lt;
    r[col::LT] = lt;
    core::TetherLoad<double> load;
    if (m.tether_q) {
      load = core::CalcQuasilinearTetherLoad(*m.tether_q, mp.csigp, lt, ltd, mp.mpl);
    } else {
      load = core::CalcLinearTetherLoad(*m.tether_lin, lt, ltd);
    }
    run.ks = core::ReportedStiffness(load, run.ks);  // KS holds while slack, as the listing
    if (m.options.tension_only_tether && load.total <= 0.0) {
      load.tension = 0.0;  // reported as the quaternion pair does: slack
      load.total = 0.0;
    }
    r[col::TENS] = load.tension;
    r[col::TPD] = load.total;
    r[col::KS] = run.ks;
    f_tether_I = load.total * abar / lt;  // on the forebody, toward the confluence point
    const Vector3 tpd_B = cc * f_tether_I;
    r[col::TPDXB] = tpd_B.x();
    r[col::TPDRB] = std::hypot(tpd_B.y(), tpd_B.z());
    // PULAN: the angle between tether and forebody centerline (180 when slack, as listed).
    r[col::PULAN] = lt < m.tether_rest_length ? core::units::kPi : std::atan2(r[col::TPDRB], r[col::TPDXB]);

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
    dl.q_psi_p = r[col::QPSIP];
    dl.q_theta_p = r[col::QTHEP];
    dl.f_tether_I = -f_tether_I;
    dl.ap = ap;
    const DeceleratorAccelerations pa = SolveDecelerator(
        sp, Eigen::Vector2d(y.qd[q::kPsiP], y.qd[q::kThetaP]), vp_I, dm, dl);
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

void FillRow(const LegacyRunState& run, double t, const LegacyState& y, core::OutputRow& row) {
  namespace col = core::col;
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
  // CHIE = ATAN2(YD, XD); GAM = ATAN2(ZD, √(XD² + YD²)), π − GAM when XD < 0 (listing).
  auto path = [](double xd, double yd, double zd, double& gam, double& chi) {
    chi = std::atan2(yd, xd);
    gam = std::atan2(zd, std::hypot(xd, yd));
    if (xd < 0) gam = 3.14159265 - gam;
  };
  path(y.qd[q::kX], y.qd[q::kY], y.qd[q::kZ], row[col::GAME], row[col::CHIE]);
  double chip = 0;
  path(y.qd[q::kXp], y.qd[q::kYp], y.qd[q::kZp], row[col::GAMPE], chip);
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
