#include "legacy_euler/legacy_model.h"

#include <cmath>
#include <string>

#include "core/models/case_models.h"
#include "core/models/error.h"

namespace drogue::legacy_euler {

LegacyModel MakeLegacyModel(const core::models::Case& c, const LegacyOptions& o) {
  if (c.bodies.forebody) {
    throw core::models::InputError(
        "forebody.mass: the forebody is given directly; the legacy (1974) formulation reads it "
        "from WT, IXB … XBAR … A, B, C (items z, aa, cc): run this case with --model quaternion");
  }
  if (c.bodies.decelerator) {
    throw core::models::InputError(
        "decelerator.mass: the decelerator is given directly; the legacy (1974) formulation "
        "has a 5-degree-of-freedom decelerator (no roll, attachment on its axis, inertia from "
        "canopy data LS, DP, WTC, WTL): run this case with --model quaternion");
  }
  core::models::ValidateGravity(c.gravity, "environment: ");
  LegacyModel m;
  m.gravity = c.gravity;
  m.options = o;
  m.trig.single_precision = o.single_precision_trig;
  m.control = c.control;
  const core::models::ForebodyData& fb = c.forebody;
  m.fmass.m = fb.weight / core::models::kListingG0;  // M = WT/GO
  m.fmass.inertia_O << fb.ixb, -fb.ixyb, -fb.ixzb, -fb.ixyb, fb.iyb, -fb.iyzb, -fb.ixzb,
      -fb.iyzb, fb.izb;
  m.fmass.p_BoBcm_B = Vector3(fb.p_BoBcm_B[0], fb.p_BoBcm_B[1], fb.p_BoBcm_B[2]);
  m.fmass.general = fb.general;
  if (!(m.fmass.m > 0)) {
    throw core::models::InputError("item z: WT = " + std::to_string(fb.weight) + " must be positive");
  }
  m.p_BoBt_B = Vector3(fb.p_BoBt_B[0], fb.p_BoBt_B[1], fb.p_BoBt_B[2]);
  m.environment = core::models::MakeEnvironment(c);
  if (c.forebody_aero) {
    m.f_tables = core::models::MakeForebodyAeroTables(*c.forebody_aero);
    m.f_params = core::models::MakeForebodyAeroParams(*c.forebody_aero, fb.ref_area, fb.ref_length);
  }
  m.dt1 = core::models::CaseStep(c);
  if (c.decelerator) {
    m.has_decelerator = true;
    m.inflation = core::models::MakeInflationParams(c);
    m.mass_model = core::models::MakeDeceleratorMassModel(core::models::MakeDeceleratorMassParams(c));
    if (c.decelerator->aero) {
      m.p_tables = core::models::MakeDeceleratorAeroTables(*c.decelerator->aero);
      m.p_params.reference_length = c.decelerator->body.dp;
      m.p_params.cg_to_confluence = m.mass_model.confluence_distance;
    }
    if (c.decelerator->tether.constant) {
      m.tether_lin = core::models::MakeLinearTetherParams(c);
    } else {
      m.tether_q = core::models::MakeQuasilinearTetherParams(c);
    }
    m.tether_rest_length = c.decelerator->tether.lto;
    m.added_mass = c.decelerator->body.added_mass;
  }
  if (o.dt1_override) m.dt1 = *o.dt1_override;
  if (!(m.dt1 > 0)) {
    throw core::models::InputError("item mm: DT1 = " + std::to_string(m.dt1) + " must be positive");
  }
  m.initial = InitialLegacyState(c, m);
  return m;
}

double ConfluenceDistance(const LegacyModel& m) {
  return m.has_decelerator ? m.mass_model.confluence_distance : 0.0;
}

LegacyState InitialLegacyState(const core::models::Case& c, const LegacyModel& m) {
  const Trig74& trig = m.trig;
  const core::models::InitialState& ic = c.initial;
  LegacyState y;
  y.q[q::kPsi] = ic.psi;
  y.q[q::kTheta] = ic.theta;
  y.q[q::kPhi] = ic.phi;
  y.q[q::kX] = ic.p_IBo_I[0];
  y.q[q::kY] = ic.p_IBo_I[1];
  y.q[q::kZ] = ic.p_IBo_I[2];
  // XD = V·CGAM·CCHI, YD = V·CGAM·SCHI, ZD = V·SGAM.
  y.qd[q::kX] = ic.v * std::cos(ic.gam) * std::cos(ic.chi);
  y.qd[q::kY] = ic.v * std::cos(ic.gam) * std::sin(ic.chi);
  y.qd[q::kZ] = ic.v * std::sin(ic.gam);
  const EulerSines s{trig.sin(ic.psi), trig.cos(ic.psi), trig.sin(ic.theta),
                     trig.cos(ic.theta), trig.sin(ic.phi), trig.cos(ic.phi)};
  if (std::abs(s.cthe) < 1e-12) {
    throw core::models::InputError("item bb: THEE = ±90 deg is the Euler singularity; the 1974 "
                           "formulation cannot start there");
  }
  const Vector3 rates = EulerRatesFromBodyRates(
      s, Vector3(ic.w_IB_B[0], ic.w_IB_B[1], ic.w_IB_B[2]));
  y.qd[q::kPsi] = rates.x();
  y.qd[q::kTheta] = rates.y();
  y.qd[q::kPhi] = rates.z();
  if (c.decelerator) {
    const core::models::TetherData& tether = c.decelerator->tether;
    y.q[q::kPsiP] = ic.psi_p;
    y.q[q::kThetaP] = ic.theta_p;
    y.qd[q::kPsiP] = ic.psi_p_dot;
    y.qd[q::kThetaP] = ic.theta_p_dot;
    const EulerSinesP sp{trig.sin(ic.psi_p), trig.cos(ic.psi_p), trig.sin(ic.theta_p),
                         trig.cos(ic.theta_p)};
    const Matrix3 cc = CalcC(s);
    const Matrix3 ccp = CalcCp(sp);
    const auto& a = c.forebody.p_BoBt_B;
    const Vector3 p_IBt_I = Vector3(ic.p_IBo_I[0], ic.p_IBo_I[1], ic.p_IBo_I[2]) +
                            cc.transpose() * Vector3(a[0], a[1], a[2]);
    // XP = X + A·CC(1,1) + B·CC(2,1) + C·CC(3,1) − (LTO + DLTO + AP)·CCP(1,1), …
    const Vector3 p_IPo_I =
        p_IBt_I - (tether.lto + tether.dlto + ConfluenceDistance(m)) * ccp.row(0).transpose();
    y.q[q::kXp] = p_IPo_I.x();
    y.q[q::kYp] = p_IPo_I.y();
    y.q[q::kZp] = p_IPo_I.z();
    y.qd[q::kXp] = ic.vp * std::cos(ic.gam_p) * std::cos(ic.chi_p);
    y.qd[q::kYp] = ic.vp * std::cos(ic.gam_p) * std::sin(ic.chi_p);
    y.qd[q::kZp] = ic.vp * std::sin(ic.gam_p);
  }
  return y;
}

}  // namespace drogue::legacy_euler
