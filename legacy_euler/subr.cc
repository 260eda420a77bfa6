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

/// Everything SUBR computed at its last call, as the output block prints it (SI).
struct Subr::Impl {
  const core::Case& c;
  LegacyOptions options;
  Trig74 trig;
  double dt1 = 0;
  ForebodyMass fmass;
  std::optional<core::ForebodyAeroTables> f_tables;
  core::ForebodyAeroParams f_params;
  // Decelerator models (present when the case has a decelerator).
  bool has_p = false;
  core::InflationParams infl_params;
  core::InflationState infl_state;
  core::InflationOutput<double> infl_prev;
  core::DeceleratorMassModel mass_model;
  std::optional<core::DeceleratorAeroTables> p_tables;
  core::DeceleratorAeroParams p_params;
  std::optional<core::QuasilinearTetherParams> tether_q;
  std::optional<core::LinearTetherParams> tether_lin;
  core::ClampLog clamp;

  // Carried between calls, as the listing's COMMON does.
  ForebodyAccelerations held{};  // EE(1..6): kept while frozen
  double ks = 0;                 // KS: kept while the tether is slack
  double tniny = 0;              // TNINY
  bool frozen = false;

  // The record of the last call.
  core::OutputRow rec{};

  Impl(const core::Case& cs, const LegacyOptions& o) : c(cs), options(o) {
    trig.single_precision = o.single_precision_trig;
    const core::ForebodyData& fb = c.forebody;
    fmass.m = fb.weight / core::kListingG0;  // M = WT/GO
    fmass.inertia_O << fb.ixb, -fb.ixyb, -fb.ixzb, -fb.ixyb, fb.iyb, -fb.iyzb, -fb.ixzb,
        -fb.iyzb, fb.izb;
    fmass.p_BoBcm_B = Vector3(fb.p_BoBcm_B[0], fb.p_BoBcm_B[1], fb.p_BoBcm_B[2]);
    fmass.general = fb.general;
    if (!(fmass.m > 0)) {
      throw core::InputError("item z: WT = " + std::to_string(fb.weight) + " must be positive");
    }
    if (c.forebody_aero) {
      f_tables = core::MakeForebodyAeroTables(*c.forebody_aero);
      f_params = core::MakeForebodyAeroParams(*c.forebody_aero, fb.ref_area, fb.ref_length);
    }
    dt1 = core::CaseStep(c);
    if (c.decelerator) {
      has_p = true;
      infl_params = core::MakeInflationParams(c);
      mass_model = core::MakeDeceleratorMassModel(core::MakeDeceleratorMassParams(c));
      if (c.decelerator->aero) {
        p_tables = core::MakeDeceleratorAeroTables(*c.decelerator->aero);
        p_params.reference_length = c.decelerator->body.dp;
        p_params.cg_to_confluence = mass_model.confluence_distance;
      }
      if (c.decelerator->tether.constant) {
        tether_lin = core::MakeLinearTetherParams(c);
      } else {
        tether_q = core::MakeQuasilinearTetherParams(c);
      }
    }
    if (o.dt1_override) dt1 = *o.dt1_override;
    if (!(dt1 > 0)) {
      throw core::InputError("item mm: DT1 = " + std::to_string(dt1) + " must be positive");
    }
  }

  LegacyAccelerations Evaluate(double t, const LegacyState& y, double& dt);
};

LegacyAccelerations Subr::Impl::Evaluate(double t, const LegacyState& y, double& dt) {
  namespace col = core::col;
  core::OutputRow& r = rec;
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
  frozen = (1.0 - std::abs(s.sthe)) < c.control.epsi;
  if (frozen) tniny += dt;

  // Forebody aerodynamics at O.
  Vector3 f_aero_B = Vector3::Zero(), t_aero_B = Vector3::Zero();
  for (auto i : {col::CA, col::CN, col::CY, col::CLM, col::CLL, col::CLN, col::CLLP, col::CLMQ,
                 col::CLNR, col::ALPE, col::PHIIE, col::PHIAE}) {
    r[i] = 0.0;
  }
  if (f_tables) {
    const auto fl = core::CalcForebodyAeroLoads<double>(f_params, *f_tables, v_B, w_B,
                                                        r[col::DYPR], r[col::AM], &clamp);
    f_aero_B = fl.f_Bo_B;
    t_aero_B = fl.t_Bo_B;
    core::WriteForebodyAeroColumns(fl, r);
  }
  r[col::TXB] = t_aero_B.x();
  r[col::TYB] = t_aero_B.y();
  r[col::TZB] = t_aero_B.z();
  // FX = FXB·C11 + FYB·C21 + FZB·C31 …, FZ … − M·G (eq. 133–135).
  const Vector3 f_I = cc.transpose() * f_aero_B + Vector3(0.0, 0.0, -fmass.m * g);
  r[col::FX] = f_I.x();
  r[col::FY] = f_I.y();
  r[col::FZ] = f_I.z();
  const Vector3 q_euler = GeneralizedTorques(s, t_aero_B);
  r[col::QPSI] = q_euler.x();
  r[col::QTHE] = q_euler.y();
  r[col::QPHI] = q_euler.z();

  Vector3 f_tether_I = Vector3::Zero();
  LegacyAccelerations acc{};
  if (has_p) {
    // Decelerator kinematics and the drag-area history.
    const Vector3 vp_P = ccp * vp_I;  // XPBD, YPBD, ZPBD
    r[col::AMP] = vp / atm.speed_of_sound;
    r[col::DYPRP] = 0.5 * atm.density * vp * vp;
    core::LatchInflationState(infl_params, t, dt, vp_P.x(), &infl_state);
    if (core::InflationStepControl(infl_params, t, dt, infl_prev).halve) dt /= 2.0;
    const core::InflationOutput<double> infl =
        core::EvaluateInflation<double>(infl_params, infl_state, t, vp_P.x());
    infl_prev = infl;
    core::WriteInflationColumns(infl, r);

    // Added mass and apparent inertias.
    const core::DeceleratorMassProperties<double> mp = core::CalcDeceleratorMassProperties(
        mass_model, infl.area, infl.area_rate, atm.density, infl.inflow_velocity);
    core::WriteDeceleratorMassColumns(mp, r);

    // Decelerator aerodynamics at its c.g.
    Vector3 f_aero_P = Vector3(-mp.qmaxpb, 0.0, 0.0), t_aero_P = Vector3::Zero();
    for (auto i : {col::CDAP, col::CNP, col::CMP, col::ALPPE}) r[i] = 0.0;
    if (p_tables) {
      const auto pl = core::CalcDeceleratorAeroLoads<double>(
          p_params, *p_tables, vp_P, y.qd[q::kThetaP], r[col::DYPRP], r[col::AMP], infl.area,
          mp.qmaxpb, &clamp);
      f_aero_P = pl.f_Po_P;
      t_aero_P = pl.t_Po_P;
      r[col::CMP] = pl.cmp;
      r[col::CNP] = pl.cnp;
      r[col::ALPPE] = pl.alpha;
      r[col::CDAP] = pl.cap * infl.area;  // CDAP = CAP·SP
    }
    r[col::TYPB] = t_aero_P.y();
    r[col::TZPB] = t_aero_P.z();
    const Vector3 fp_I = ccp.transpose() * f_aero_P + Vector3(0.0, 0.0, -mass_model.real_mass * g);
    r[col::FXP] = fp_I.x();
    r[col::FYP] = fp_I.y();
    r[col::FZP] = fp_I.z();
    r[col::QPSIP] = -t_aero_P.z() * ccp(2, 2);  // eq. (151)
    r[col::QTHEP] = -t_aero_P.y();              // eq. (152)

    // Tether geometry (eq. 20–33): Ā, B̄, C̄ from the forebody point to the confluence point.
    const double ap = mass_model.confluence_distance;
    const auto& a = c.forebody.p_BoBt_B;
    const Vector3 r_t(a[0], a[1], a[2]);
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
    if (tether_q) {
      load = core::CalcQuasilinearTetherLoad(*tether_q, mp.csigp, lt, ltd, mp.mpl);
    } else {
      load = core::CalcLinearTetherLoad(*tether_lin, lt, ltd);
    }
    ks = core::ReportedStiffness(load, ks);  // KS holds while slack, as the listing
    if (options.tension_only_tether && load.total <= 0.0) {
      load.tension = 0.0;  // reported as the quaternion pair does: slack
      load.total = 0.0;
    }
    r[col::TENS] = load.tension;
    r[col::TPD] = load.total;
    r[col::KS] = ks;
    f_tether_I = load.total * abar / lt;  // on the forebody, toward the confluence point
    const Vector3 tpd_B = cc * f_tether_I;
    r[col::TPDXB] = tpd_B.x();
    r[col::TPDRB] = std::hypot(tpd_B.y(), tpd_B.z());
    // PULAN: the angle between tether and forebody centerline (180 when slack, as listed).
    r[col::PULAN] = lt < c.decelerator->tether.lto ? core::units::kPi : std::atan2(r[col::TPDRB], r[col::TPDXB]);

    // The decelerator equations (FF(1..5)).
    DeceleratorMass dm;
    dm.mp = mass_model.real_mass;
    dm.mpl = mp.mpl;
    dm.mps = mp.mps;
    dm.ixpb = mp.ixpb;
    dm.iypb = mp.iypb;
    dm.added_mass = c.decelerator->body.added_mass;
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
  const auto& a = c.forebody.p_BoBt_B;
  fl.p_BoBt_B = Vector3(a[0], a[1], a[2]);
  fl.g = g;
  if (!frozen) {
    held = SolveForebody(s, cc, rates, fmass, fl);
  } else if (!fmass.general) {
    held.a_IBo_I = (f_I + f_tether_I) / fmass.m;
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
  r[FROZEN] = frozen ? 1.0 : 0.0;
  return acc;
}

Subr::Subr(const core::Case& c, const LegacyOptions& options)
    : impl_(std::make_unique<Impl>(c, options)) {}
Subr::~Subr() = default;

LegacyAccelerations Subr::Evaluate(double t, const LegacyState& state, double& dt) {
  return impl_->Evaluate(t, state, dt);
}

void Subr::FillRow(double t, const LegacyState& y, core::OutputRow& row) const {
  namespace col = core::col;
  row = impl_->rec;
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
  const ForebodyAccelerations& h = impl_->held;
  row[col::PSIDDE] = h.euler_dd.x();
  row[col::THEDDE] = h.euler_dd.y();
  row[col::PHIDDE] = h.euler_dd.z();
  row[col::XDD] = h.a_IBo_I.x();
  row[col::YDD] = h.a_IBo_I.y();
  row[col::ZDD] = h.a_IBo_I.z();
  row[col::TNINY] = impl_->tniny;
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

bool Subr::frozen() const { return impl_->frozen; }
double Subr::tniny() const { return impl_->tniny; }
double Subr::dt1() const { return impl_->dt1; }
double Subr::ap() const { return impl_->has_p ? impl_->mass_model.confluence_distance : 0.0; }
double Subr::tens() const { return impl_->rec[core::col::TENS]; }

std::vector<std::string> Subr::ClampingReport() const {
  std::vector<std::string> lines;
  if (impl_->clamp.empty()) return lines;
  std::istringstream in(impl_->clamp.Summary());
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

}  // namespace drogue::legacy_euler
