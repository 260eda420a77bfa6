#include "core/output/load_columns.h"

#include <cmath>

#include "core/models/units.h"
#include "core/output/output_columns.h"

using drogue::core::models::CalcDampedDeceleratorAeroLoads;
using drogue::core::models::CalcForebodyAeroLoads;
using drogue::core::models::DeceleratorAeroLoads;
using drogue::core::models::ForebodyAeroLoads;
using drogue::core::models::GeneralizedTorques;
namespace units = drogue::core::models::units;

namespace drogue::core::output {

void CalcPathAngles(const Eigen::Vector3d& v_I, double pi, double* gam, double* chi) {
  *chi = std::atan2(v_I.y(), v_I.x());
  *gam = std::atan2(v_I.z(), std::hypot(v_I.x(), v_I.y()));
  if (v_I.x() < 0) *gam = pi - *gam;
}

ForebodyLoadBreakdown WriteForebodyLoadColumns(const ForebodyLoadInput& in, OutputRow& r) {
  const double v = in.v_IBo_I.norm();
  r[col::V] = v;
  r[col::AM] = v / in.atm.speed_of_sound;
  r[col::DYPR] = 0.5 * in.atm.density * v * v;
  ForebodyLoadBreakdown out;
  out.f_aero_B.setZero();
  out.t_aero_B.setZero();
  for (auto i : {col::CA, col::CN, col::CY, col::CLM, col::CLL, col::CLN, col::CLLP, col::CLMQ,
                 col::CLNR, col::ALPE, col::PHIIE, col::PHIAE}) {
    r[i] = 0.0;
  }
  if (in.tables != nullptr) {
    const Eigen::Vector3d v_B = in.R_BI * in.v_IBo_I;
    const ForebodyAeroLoads<double> fl = CalcForebodyAeroLoads<double>(
        *in.params, *in.tables, v_B, in.w_IB_B, r[col::DYPR], r[col::AM], in.clamp);
    out.f_aero_B = fl.f_Bo_B;
    out.t_aero_B = fl.t_Bo_B;
    WriteForebodyAeroColumns(fl, r);
  }
  r[col::TXB] = out.t_aero_B.x();
  r[col::TYB] = out.t_aero_B.y();
  r[col::TZB] = out.t_aero_B.z();
  // FX = FXB·C11 + FYB·C21 + FZB·C31 …, FZ … − M·G (eq. 133–135).
  out.f_I = in.R_BI.transpose() * out.f_aero_B + Eigen::Vector3d(0.0, 0.0, -in.mass * in.g);
  r[col::FX] = out.f_I.x();
  r[col::FY] = out.f_I.y();
  r[col::FZ] = out.f_I.z();
  const Eigen::Vector3d q_euler = GeneralizedTorques(in.sines, out.t_aero_B);
  r[col::QPSI] = q_euler.x();
  r[col::QTHE] = q_euler.y();
  r[col::QPHI] = q_euler.z();
  return out;
}

DeceleratorLoadBreakdown WriteDeceleratorLoadColumns(const DeceleratorLoadInput& in,
                                                     OutputRow& r) {
  r[col::AMP] = in.speed / in.atm.speed_of_sound;
  r[col::DYPRP] = 0.5 * in.atm.density * in.speed * in.speed;
  WriteInflationColumns(in.inflation, r);
  WriteDeceleratorMassColumns(in.mass_properties, r);
  DeceleratorLoadBreakdown out;
  out.f_aero_P = Eigen::Vector3d(-in.flux_load, 0.0, 0.0);
  out.t_aero_P.setZero();
  for (auto i : {col::CDAP, col::CNP, col::CMP, col::ALPPE}) r[i] = 0.0;
  if (in.tables != nullptr) {
    const double area = in.inflation.area;
    const DeceleratorAeroLoads<double> pl = CalcDampedDeceleratorAeroLoads<double>(
        in.damping, *in.params, *in.tables, in.v_P, in.w_IP_P, r[col::DYPRP], r[col::AMP],
        area, in.flux_load, in.clamp);
    out.f_aero_P = pl.f_Po_P;
    out.t_aero_P = pl.t_Po_P;
    r[col::CMP] = pl.cmp;
    r[col::CNP] = pl.cnp;
    r[col::ALPPE] = pl.alpha;
    r[col::CDAP] = pl.cap * area;  // CDAP = CAP·SP
  }
  r[col::TYPB] = out.t_aero_P.y();
  r[col::TZPB] = out.t_aero_P.z();
  out.f_I = in.R_PI.transpose() * out.f_aero_P + Eigen::Vector3d(0.0, 0.0, -in.mass * in.g);
  r[col::FXP] = out.f_I.x();
  r[col::FYP] = out.f_I.y();
  r[col::FZP] = out.f_I.z();
  out.q_psi_p = -out.t_aero_P.z() * in.R_PI(2, 2);  // eq. (151)
  out.q_theta_p = -out.t_aero_P.y();                // eq. (152)
  r[col::QPSIP] = out.q_psi_p;
  r[col::QTHEP] = out.q_theta_p;
  return out;
}

void WriteTetherColumns(const TetherColumnsInput& in, OutputRow& r) {
  r[col::LT] = in.length;
  r[col::TENS] = in.tension;
  r[col::TPD] = in.total;
  r[col::KS] = in.stiffness;
  const Eigen::Vector3d tpd_B = in.R_BI * in.f_tether_I;
  r[col::TPDXB] = tpd_B.x();
  r[col::TPDRB] = std::hypot(tpd_B.y(), tpd_B.z());
  // PULAN: the angle between tether and forebody centerline (180° when slack, as listed).
  r[col::PULAN] = in.length < in.unstretched_length ? units::kPi
                                                     : std::atan2(r[col::TPDRB], r[col::TPDXB]);
}

}  // namespace drogue::core::output
