#include "legacy_euler/equations_of_motion.h"

#include "legacy_euler/pivert.h"

namespace drogue::legacy_euler {
namespace {

Matrix3 Skew(const Vector3& v) {
  Matrix3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

ForebodySystem AssembleForebody(const EulerSines& s, const Matrix3& c, const Vector3& euler_rates,
                                const ForebodyMass& mass, const ForebodyLoads& loads) {
  const Matrix3 e = CalcE(s);
  const Vector3 w_B = e * euler_rates;
  const Vector3 edot_u = CalcEdotTimesRates(s, euler_rates);
  const Matrix3& i_o = mass.inertia_O;
  const Vector3& r = mass.p_BoBcm_B;

  // Moment about O, body axes: aerodynamics (already about O), tether at (A, B, C), and the
  // weight at the c.g. (eq. 19's mg[Z + X̄ sθ + …] gives exactly r × W).
  const Vector3 f_tether_B = c * loads.f_tether_I;
  const Vector3 weight_B = c * Vector3(0.0, 0.0, -mass.m * loads.g);
  const Vector3 m_o_B = loads.tau_aero_B + loads.p_BoBt_B.cross(f_tether_B) + r.cross(weight_B);
  const Vector3 f_total_I = loads.f_I + loads.f_tether_I;

  ForebodySystem sys;
  // Rows 1–3: Eᵀ[I_O α + m r × a_O,B] = Eᵀ[M_O − ω × I_O ω],  α = E ü + Ė u.
  sys.dd.topLeftCorner<3, 3>() = e.transpose() * i_o * e;
  sys.ee.head<3>() = e.transpose() * (m_o_B - w_B.cross(i_o * w_B) - i_o * edot_u);
  sys.dd.bottomRightCorner<3, 3>() = mass.m * Matrix3::Identity();
  if (!mass.general) {
    // OPOS = 0 (eq. 117–122): translations uncoupled.
    sys.dd.topRightCorner<3, 3>().setZero();
    sys.dd.bottomLeftCorner<3, 3>().setZero();
    sys.ee.tail<3>() = f_total_I;
    return sys;
  }
  // OPOS = 1 (eq. 106–108, 112–114), rows 4–6: m a_O + m Cᵀ(α × r) + m Cᵀ(ω × (ω × r)) = F.
  const Matrix3 ct = c.transpose();
  sys.dd.topRightCorner<3, 3>() = mass.m * e.transpose() * Skew(r) * c;
  sys.dd.bottomLeftCorner<3, 3>() = sys.dd.topRightCorner<3, 3>().transpose();
  sys.ee.tail<3>() = f_total_I - mass.m * ct * (edot_u.cross(r) + w_B.cross(w_B.cross(r)));
  return sys;
}

ForebodyAccelerations SolveForebody(const EulerSines& s, const Matrix3& c,
                                    const Vector3& euler_rates, const ForebodyMass& mass,
                                    const ForebodyLoads& loads) {
  const ForebodySystem sys = AssembleForebody(s, c, euler_rates, mass, loads);
  ForebodyAccelerations out;
  if (!mass.general) {
    // OPOS = 0: the three Euler equations through PIVERT, the translations directly.
    const Matrix3 dd = sys.dd.topLeftCorner<3, 3>();
    const Vector3 ee = sys.ee.head<3>();
    out.euler_dd = Pivert<3>(dd, ee, "FOREBODY");
    out.a_IBo_I = sys.ee.tail<3>() / mass.m;
    return out;
  }
  // OPOS = 1: the coupled 6×6 system through PIVERT.
  const Eigen::Matrix<double, 6, 1> x = Pivert<6>(sys.dd, sys.ee, "FOREBODY");
  out.euler_dd = x.head<3>();
  out.a_IBo_I = x.tail<3>();
  return out;
}

DeceleratorSystem AssembleDecelerator(const EulerSinesP& s, const Eigen::Vector2d& rates_p,
                                      const Vector3& v_IPo_I, const DeceleratorMass& mass,
                                      const DeceleratorLoads& loads) {
  const double psipd = rates_p.x(), thepd = rates_p.y();
  const double s2thep = 2.0 * s.sthep * s.cthep;
  const double ixmypb = mass.ixpb - mass.iypb;

  // Generalized tether torques: E_pᵀ (r₂ × F_P) with r₂ = (AP, 0, 0) (eq. 40–51).
  const Matrix3 cp = CalcCp(s);
  const Vector3 f_tether_P = cp * loads.f_tether_I;
  const Vector3 m_tether_P = Vector3(loads.ap, 0.0, 0.0).cross(f_tether_P);
  // ω_P = (−ψ̇p sθp, −θ̇p, −ψ̇p cθp): columns of E_p for ψ̇p and θ̇p (eq. 15–17).
  const double q_tether_psi = -s.sthep * m_tether_P.x() - s.cthep * m_tether_P.z();
  const double q_tether_theta = -m_tether_P.y();

  DeceleratorSystem sys;
  sys.ddp.setZero();
  double extra_psi = 0.0, extra_theta = 0.0;
  const Vector3 f_total_I = loads.f_I + loads.f_tether_I;
  if (!mass.added_mass) {
    sys.ddp.bottomRightCorner<3, 3>() = mass.mp * Matrix3::Identity();  // eq. (123)–(125)
    sys.eep.tail<3>() = f_total_I;
  } else {
    // Translational kinetic energy ½ vᵀ M_I v with M_I = Cpᵀ diag(MPL, MPS, MPS) Cp.
    const Eigen::Vector3d diag(mass.mpl, mass.mps, mass.mps);
    const Matrix3 m_i = cp.transpose() * diag.asDiagonal() * cp;
    const Matrix3 dcp_dpsi = CalcDCpDpsi(s), dcp_dthe = CalcDCpDtheta(s);
    const Matrix3 dm_dpsi = dcp_dpsi.transpose() * diag.asDiagonal() * cp +
                            cp.transpose() * diag.asDiagonal() * dcp_dpsi;
    const Matrix3 dm_dthe = dcp_dthe.transpose() * diag.asDiagonal() * cp +
                            cp.transpose() * diag.asDiagonal() * dcp_dthe;
    const Matrix3 m_dot = dm_dpsi * psipd + dm_dthe * thepd;
    // d/dt(M_I v) = F  (eq. 109–111), the listing's DDP/EEP.
    sys.ddp.bottomRightCorner<3, 3>() = m_i;
    sys.eep.tail<3>() = f_total_I - m_dot * v_IPo_I;
    // −∂T/∂q of the translational energy enters the angular equations (eq. 115–116).
    extra_psi = 0.5 * v_IPo_I.dot(dm_dpsi * v_IPo_I);
    extra_theta = 0.5 * v_IPo_I.dot(dm_dthe * v_IPo_I);
  }
  // eq. (126)/(115): (IXPB s²θp + IYPB c²θp) ψ̈p = −(IXPB − IYPB) S2θp ψ̇p θ̇p + …
  sys.ddp(0, 0) = mass.ixpb * s.sthep * s.sthep + mass.iypb * s.cthep * s.cthep;
  sys.eep(0) = -psipd * thepd * s2thep * ixmypb + extra_psi + q_tether_psi + loads.q_psi_p;
  // eq. (127)/(116): IYPB θ̈p = ½ (IXPB − IYPB) S2θp ψ̇p² + …
  sys.ddp(1, 1) = mass.iypb;
  sys.eep(1) = 0.5 * psipd * psipd * s2thep * ixmypb + extra_theta + q_tether_theta +
               loads.q_theta_p;
  return sys;
}

DeceleratorAccelerations SolveDecelerator(const EulerSinesP& s, const Eigen::Vector2d& rates_p,
                                          const Vector3& v_IPo_I, const DeceleratorMass& mass,
                                          const DeceleratorLoads& loads) {
  const DeceleratorSystem sys = AssembleDecelerator(s, rates_p, v_IPo_I, mass, loads);
  DeceleratorAccelerations out;
  if (!mass.added_mass) {
    out.a_IPo_I = sys.eep.tail<3>() / mass.mp;
  } else {
    const Matrix3 m_i = sys.ddp.bottomRightCorner<3, 3>();
    const Vector3 rhs = sys.eep.tail<3>();
    out.a_IPo_I = Pivert<3>(m_i, rhs, "PARACHUTE");  // PIVERT, as the listing's DDP/EEP
  }
  out.psi_p_dd = sys.eep(0) / sys.ddp(0, 0);
  out.theta_p_dd = sys.eep(1) / sys.ddp(1, 1);
  return out;
}

}  // namespace drogue::legacy_euler
