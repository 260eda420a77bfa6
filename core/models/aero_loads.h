#pragma once
/// @file
/// Body-axis aerodynamic forces and torques of the forebody and the decelerator,
/// NASA-CR-120261 eq. 128–152 as the listing (SUBR 2620–2720, 2800–3230, 1040–1140, 2930–2934)
/// computes them. Discrepancies between the printed equations and the listing, and how they
/// were resolved, are in docs/legacy-reconstruction.md.
///
/// Frames (docs/conventions.md §1): B forebody body axes at O (X_b nose, Y_b left, Z_b up); P the
/// decelerator axes at its c.g. Po (X_pb toward the confluence point). Velocities are
/// air-relative (the 1974 program has no wind: inertial velocity).

#include <array>
#include <optional>

#include <Eigen/Core>

#include "core/models/aero_table.h"
#include "core/models/case.h"
#include "core/models/scalar_part.h"

namespace drogue::core::models {

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;

/// Forebody aerodynamic parameters (immutable during a run).
struct ForebodyAeroParams {
  double reference_area = 0;    ///< [m²] (1974: S)
  double reference_length = 0;  ///< [m] (1974: D)
  bool symmetric = false;       ///< CY = CLL = CLN = 0 (1974: OPSYM = 1)
  /// PHIAE = |PHIIE|: the listing's statement for a body with an aerodynamic plane of
  /// symmetry (SUBR 2720–2730; "should become a comment card if there is none").
  bool fold_roll = true;
  bool tabulated_damping = false;  ///< (1974: OPDA = 1)
  double cllp = 0;  ///< [1/rad] roll damping, constant when OPDA = 0 (1974: CLLP)
  double clmq = 0;  ///< [1/rad] pitch damping (1974: CLMQ)
  double clnr = 0;  ///< [1/rad] yaw damping (1974: CLNR)
};

/// Which tables have CA's axes node for node (AeroTable3::SameAxesAs), so that a lookup
/// reuses CA's axis positions; set by MakeForebodyAeroTables.
struct ForebodySharedAxes {
  bool cn = false, clm = false, cy = false, cll = false, cln = false;
  bool cllp = false, clmq = false, clnr = false;
};

/// The forebody's coefficient tables, built and validated once from the Case.
struct ForebodyAeroTables {
  AeroTable3 ca, cn, clm;                        ///< always present
  std::optional<AeroTable3> cy, cll, cln;        ///< when not symmetric (OPSYM = 0)
  std::optional<AeroTable3> cllp, clmq, clnr;    ///< when OPDA = 1
  ForebodySharedAxes shares_ca_axes;             ///< lookups that reuse CA's positions
};

/// Builds the tables of `data` (throws InputError naming the table on a bad axis).
ForebodyAeroTables MakeForebodyAeroTables(const ForebodyAeroData& data);
/// The parameters of `data` with the reference area and length (1974: S, D) [m², m].
ForebodyAeroParams MakeForebodyAeroParams(const ForebodyAeroData& data, double reference_area,
                                          double reference_length);

/// The forebody tables in the order of ForebodyTableScales (the 1974 array names).
enum class ForebodyTable { kCA, kCN, kCLM, kCY, kCLL, kCLN, kCLLP, kCLMQ, kCLNR };
inline constexpr int kForebodyTableCount = 9;
/// Factors on the tables' values, 1 for the case's own. Interpolation is linear in the
/// values, so a factor on the interpolated coefficient is the same factor on the whole table:
/// a sensitivity run takes ∂/∂factor through these (Jets), not through rebuilt tables.
template <typename T>
using ForebodyTableScales = std::array<T, kForebodyTableCount>;

/// Every intermediate the 1974 output prints for the forebody aerodynamics.
template <typename T>
struct ForebodyAeroLoads {
  T alpha;        ///< [rad] total angle of attack (1974: ALPE, printed in deg)
  T roll;         ///< [rad] aerodynamic roll angle φ_i = atan2(−ẏ_b, −ż_b) (PHIIE)
  T roll_folded;  ///< [rad] table roll |φ_i| when fold_roll (PHIAE)
  T ca, cn, cy, clm, cll, cln;  ///< [-] (CA, CN, CY, CLM, CLL, CLN)
  T cllp, clmq, clnr;           ///< [1/rad] damping coefficients used (CLLP, CLMQ, CLNR)
  Vector3<T> f_Bo_B;            ///< [N] aerodynamic force at O (FXB, FYB, FZB)
  Vector3<T> t_Bo_B;            ///< [N·m] aerodynamic torque about O (TXB, TYB, TZB)
};

/// Forebody loads from its air-relative velocity `v_B` [m/s] (the listing's XBD, YBD, ZBD),
/// body rates `w_IB_B` [rad/s] (OMXB, OMYB, OMZB), dynamic pressure `dynamic_pressure` [Pa]
/// (DYPR) and Mach `mach` (AM). Eq. 128–132, 136–138. Table-edge clamping goes to `log`;
/// `scales` (optional) multiplies each table's coefficient.
template <typename T>
ForebodyAeroLoads<T> CalcForebodyAeroLoads(const ForebodyAeroParams& params,
                                           const ForebodyAeroTables& tables,
                                           const Vector3<T>& v_B, const Vector3<T>& w_IB_B,
                                           const T& dynamic_pressure, const T& mach,
                                           ClampLog* log = nullptr,
                                           const ForebodyTableScales<T>* scales = nullptr) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  ForebodyAeroLoads<T> out;
  const T zero(0.0);
  // VPXB = SQRT(YBD**2 + ZBD**2); guarded so a Jet never takes sqrt(0).
  const T cross2 = v_B.y() * v_B.y() + v_B.z() * v_B.z();
  const bool has_cross = ScalarPart(cross2) > 0.0;
  const T cross = has_cross ? T(sqrt(cross2)) : zero;
  out.alpha = atan2(cross, v_B.x());  // ALPE = ATAN2(VPXB, XBD); atan2(0, 0) = 0 at rest
  // IF (VPXB) 213, 213, 214: no cross flow → φ_i = 0.
  out.roll = has_cross ? T(atan2(-v_B.y(), -v_B.z())) : zero;
  out.roll_folded = (params.fold_roll && ScalarPart(out.roll) < 0.0) ? T(-out.roll) : out.roll;
  const T& phi_t = out.roll_folded;
  // All tables are read at one point: locate it once on CA's axes and reuse that for the
  // tables with the same axes (the same values and clamp records as separate lookups).
  const AeroPoint3<T> at = tables.ca.Locate(phi_t, out.alpha, mach, log);
  const auto lookup = [&](const AeroTable3& table, bool shares_ca_axes) -> T {
    return shares_ca_axes ? table.InterpolateShared(at, phi_t, out.alpha, mach, log)
                          : table.Interpolate(phi_t, out.alpha, mach, log);
  };
  const ForebodySharedAxes& shared = tables.shares_ca_axes;
  out.ca = tables.ca.InterpolateAt(at);
  out.cn = lookup(tables.cn, shared.cn);
  out.clm = lookup(tables.clm, shared.clm);
  if (params.symmetric) {
    out.cy = zero;
    out.cll = zero;
    out.cln = zero;
  } else {
    out.cy = lookup(*tables.cy, shared.cy);
    out.cll = lookup(*tables.cll, shared.cll);
    out.cln = lookup(*tables.cln, shared.cln);
  }
  if (params.tabulated_damping) {
    out.cllp = lookup(*tables.cllp, shared.cllp);
    out.clmq = lookup(*tables.clmq, shared.clmq);
    out.clnr = lookup(*tables.clnr, shared.clnr);
  } else {
    out.cllp = T(params.cllp);
    out.clmq = T(params.clmq);
    out.clnr = T(params.clnr);
  }
  if (scales != nullptr) {
    const auto factor = [&](ForebodyTable k) { return (*scales)[static_cast<std::size_t>(k)]; };
    out.ca *= factor(ForebodyTable::kCA);
    out.cn *= factor(ForebodyTable::kCN);
    out.clm *= factor(ForebodyTable::kCLM);
    out.cy *= factor(ForebodyTable::kCY);
    out.cll *= factor(ForebodyTable::kCLL);
    out.cln *= factor(ForebodyTable::kCLN);
    if (params.tabulated_damping) {  // the constants CLLP, CLMQ, CLNR are scalar keys
      out.cllp *= factor(ForebodyTable::kCLLP);
      out.clmq *= factor(ForebodyTable::kCLMQ);
      out.clnr *= factor(ForebodyTable::kCLNR);
    }
  }
  // Forces and torques use the unfolded φ_i (SPHII = SIN(PHII)).
  const T s_phi = sin(out.roll);
  const T c_phi = cos(out.roll);
  const double s_ref = params.reference_area;
  const double d = params.reference_length;
  const T qs = dynamic_pressure * s_ref;
  out.f_Bo_B = Vector3<T>(-qs * out.ca, qs * (out.cn * s_phi - out.cy * c_phi),
                          qs * (out.cn * c_phi + out.cy * s_phi));
  // ω·d/(2V); V = |v_B|; at V = 0 the damping factor is set to 0 (q = 0 there anyway).
  const T v2 = cross2 + v_B.x() * v_B.x();
  const T half_d_over_v = ScalarPart(v2) > 0.0 ? T(d / (2.0 * sqrt(v2))) : zero;
  const T qsd = qs * d;
  out.t_Bo_B = Vector3<T>(
      qsd * (out.cll + out.cllp * w_IB_B.x() * half_d_over_v),
      qsd * (-out.clm * c_phi - out.cln * s_phi + out.clmq * w_IB_B.y() * half_d_over_v),
      qsd * (out.clm * s_phi - out.cln * c_phi + out.clnr * w_IB_B.z() * half_d_over_v));
  return out;
}

/// CalcForebodyAeroLoads in the air: from O's air-relative velocity `v_air_Bo_I` [m/s]
/// (inertial axes), the rotation `R_BI`, the body rates, the air density [kg/m³] and speed of
/// sound [m/s], with q = ½ρ|v|² and Mach |v|/a formed once for every caller (the quaternion
/// case loads and the multibody forebody-tables node).
template <typename T>
ForebodyAeroLoads<T> CalcForebodyAeroLoadsInAir(const ForebodyAeroParams& params,
                                                const ForebodyAeroTables& tables,
                                                const Eigen::Matrix<T, 3, 3>& R_BI,
                                                const Vector3<T>& v_air_Bo_I,
                                                const Vector3<T>& w_IB_B, const T& density,
                                                const T& speed_of_sound,
                                                ClampLog* log = nullptr,
                                                const ForebodyTableScales<T>* scales = nullptr) {
  using std::sqrt;
  const Vector3<T> v_B = R_BI * v_air_Bo_I;
  const T v2 = v_air_Bo_I.squaredNorm();
  const T v = ScalarPart(v2) > 0 ? T(sqrt(v2)) : T(0.0);
  const T q = 0.5 * density * v2;
  return CalcForebodyAeroLoads<T>(params, tables, v_B, w_IB_B, q, T(v / speed_of_sound), log,
                                  scales);
}

/// Decelerator aerodynamic parameters (immutable during a run).
struct DeceleratorAeroParams {
  double reference_length = 0;   ///< [m] nominal diameter (1974: DP)
  double cg_to_confluence = 0;   ///< [m] c.g. to confluence point, for CMP' (1974: AP)
  double pitch_damping = 0.1;    ///< [-] the listing's constant in CMP − 0.1·θ̇p·DP/VP
};

/// The decelerator's tables CAP, CNP, CMP over (Mach, α).
struct DeceleratorAeroTables {
  AeroTable2 cap, cnp, cmp;
  /// Whether CNP, CMP have CAP's axes (their lookups reuse CAP's positions); set by
  /// MakeDeceleratorAeroTables.
  bool cnp_shares_cap_axes = false, cmp_shares_cap_axes = false;
};
DeceleratorAeroTables MakeDeceleratorAeroTables(const DeceleratorAeroData& data);

/// Factors on CAP, CNP, CMP (in that order), as ForebodyTableScales.
template <typename T>
using DeceleratorTableScales = std::array<T, 3>;

/// Every intermediate the 1974 output prints for the decelerator aerodynamics.
template <typename T>
struct DeceleratorAeroLoads {
  T alpha;      ///< [rad] (1974: ALPP; ALPPE printed in deg)
  T roll;       ///< [rad] φ_pi = atan2(−ẏ_pb, −ż_pb) (PHIPI)
  T cap, cnp;   ///< [-] (CAP, CNP)
  T cmp_table;  ///< [-] CMP as tabulated (about the aerodynamic reference)
  T cmp;        ///< [-] CMP' = CMP + CNP·AP/DP, transferred to the c.g. (printed CMP)
  Vector3<T> f_Po_P;  ///< [N] (FXPB, FYPB, FZPB)
  Vector3<T> t_Po_P;  ///< [N·m] (0, TYPB, TZPB)
};

/// Decelerator loads from its air-relative velocity `v_P` [m/s] (XPBD, YPBD, ZPBD), its
/// pitch rate `pitch_rate` [rad/s] (1974: THEPD, dθp/dt), dynamic pressure [Pa] (DYPRP),
/// Mach (AMP), current reference area `reference_area` [m²] (SP) and the apparent-mass drag
/// `added_mass_drag` [N] (QMAXPB). Eq. 142–147 as the listing. `scales` (optional)
/// multiplies CAP, CNP and the tabulated CMP.
template <typename T>
DeceleratorAeroLoads<T> CalcDeceleratorAeroLoads(const DeceleratorAeroParams& params,
                                                 const DeceleratorAeroTables& tables,
                                                 const Vector3<T>& v_P, const T& pitch_rate,
                                                 const T& dynamic_pressure, const T& mach,
                                                 const T& reference_area,
                                                 const T& added_mass_drag,
                                                 ClampLog* log = nullptr,
                                                 const DeceleratorTableScales<T>* scales = nullptr) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  DeceleratorAeroLoads<T> out;
  const T zero(0.0);
  const T cross2 = v_P.y() * v_P.y() + v_P.z() * v_P.z();
  const bool has_cross = ScalarPart(cross2) > 0.0;
  const T cross = has_cross ? T(sqrt(cross2)) : zero;
  out.alpha = atan2(cross, v_P.x());                                  // SUBR 1070–1080
  out.roll = has_cross ? T(atan2(-v_P.y(), -v_P.z())) : zero;         // 1100–1130
  const AeroPoint2<T> at = tables.cap.Locate(mach, out.alpha, log);  // as the forebody's
  out.cap = tables.cap.InterpolateAt(at);
  out.cnp = tables.cnp_shares_cap_axes ? tables.cnp.InterpolateShared(at, mach, out.alpha, log)
                                       : tables.cnp.Interpolate(mach, out.alpha, log);
  out.cmp_table = tables.cmp_shares_cap_axes
                      ? tables.cmp.InterpolateShared(at, mach, out.alpha, log)
                      : tables.cmp.Interpolate(mach, out.alpha, log);
  if (scales != nullptr) {
    out.cap *= (*scales)[0];
    out.cnp *= (*scales)[1];
    out.cmp_table *= (*scales)[2];
  }
  const double dp = params.reference_length;
  out.cmp = out.cmp_table + out.cnp * (params.cg_to_confluence / dp);  // 2610
  const T s_phi = sin(out.roll);
  const T c_phi = cos(out.roll);
  const T qs = dynamic_pressure * reference_area;
  out.f_Po_P = Vector3<T>(-qs * out.cap - added_mass_drag, qs * out.cnp * s_phi,
                          qs * out.cnp * c_phi);
  const T v2 = cross2 + v_P.x() * v_P.x();
  const T damping = ScalarPart(v2) > 0.0
                        ? T(params.pitch_damping * pitch_rate * dp / sqrt(v2))
                        : zero;
  // The listing multiplies the damping term by cos φ_pi / sin φ_pi too, so its sign follows
  // the cross-flow direction (the sample output's TYPB flips at T ≈ 0.46 s when α_p → 0).
  const T moment = qs * dp * (out.cmp - damping);
  out.t_Po_P = Vector3<T>(zero, -moment * c_phi, moment * s_phi);
  return out;
}

}  // namespace drogue::core::models
