#pragma once
/// @file
/// The 1974 equations of motion (report eq. 106–127) as the listing's SUBR solves them:
/// Lagrange's equations in (ψ, θ, φ, X, Y, Z) for the forebody and (ψp, θp, Xp, Yp, Zp) for
/// the decelerator, with generalized forces from the body-axis loads and the tether.
///
/// The forebody equations are formed from eq. (18)–(19) by projecting the Newton–Euler
/// equations about O onto the Euler coordinates with E of eq. (12)–(14): the mass matrix is
/// [[Eᵀ I_O E, Eᵀ m [r]× C], [symmetric, m 1]] and every generalized force is Eᵀ times a
/// moment about O. This is term for term the same system as the listing's DD/EE (the
/// simplified branch OPOS = 0 is checked against the transcribed listing in the tests); we
/// form it this way because the OCR of the general branch (OPOS = 1) is too damaged to
/// transcribe (docs/legacy-reconstruction.md, "General forebody equations").

#include <Eigen/Dense>

#include "legacy_euler/euler_kinematics.h"

namespace drogue::legacy_euler {

/// Forebody mass properties as eq. (18) uses them.
struct ForebodyMass {
  double m = 0;        ///< [kg] (1974: M = WT/GO)
  Matrix3 inertia_O;   ///< [kg m²] about the body axes at O, products with eq. (18)'s sign
  Vector3 p_BoBcm_B;   ///< [m] (XBAR, YBAR, ZBAR)
  bool general = false;  ///< OPOS = 1: c.g. offsets / products present
};

/// What acts on the forebody in one evaluation.
struct ForebodyLoads {
  Vector3 f_I;         ///< [N] aerodynamic force + weight, inertial (1974: FX, FY, FZ)
  Vector3 tau_aero_B;  ///< [N m] aerodynamic torque about O, body axes (TXB, TYB, TZB)
  Vector3 f_tether_I;  ///< [N] tether force on the forebody, inertial (TPD·(Ā, B̄, C̄)/LT)
  Vector3 p_BoBt_B;    ///< [m] tether attachment (A, B, C)
  double g = 0;        ///< [m/s²] gravity at the current altitude (G)
};

/// Forebody accelerations: the listing's EE(1..6). Zero until set: an Eigen vector's default
/// constructor leaves it uninitialised, and `ForebodyAccelerations{}` (LegacyRunState::held
/// before the first freeze) would copy indeterminate values (GCC's -Wmaybe-uninitialized).
struct ForebodyAccelerations {
  Vector3 euler_dd = Vector3::Zero();  ///< [rad/s²] (ψ̈, θ̈, φ̈)
  Vector3 a_IBo_I = Vector3::Zero();   ///< [m/s²] (Ẍ, Ÿ, Z̈) of O
};

/// The forebody's linear system DD·(ψ̈, θ̈, φ̈, Ẍ, Ÿ, Z̈) = EE as SUBR assembles it before
/// PIVERT, rows in the order of the listing's DD/EE (the Lagrange equations of ψ, θ, φ, X, Y,
/// Z). OPOS = 0: block-diagonal (the translations uncoupled, DD(4..6) = M·1, EE(4..6) = F).
struct ForebodySystem {
  Eigen::Matrix<double, 6, 6> dd;  ///< generalized mass matrix
  Eigen::Matrix<double, 6, 1> ee;  ///< generalized forces minus velocity terms
};

/// Assembles the forebody equations (OPOS = 0: eq. 117–122; OPOS = 1: eq. 106–108, 112–114).
ForebodySystem AssembleForebody(const EulerSines& s, const Matrix3& c, const Vector3& euler_rates,
                                const ForebodyMass& mass, const ForebodyLoads& loads);

/// Solves the forebody equations (OPOS = 0: eq. 117–122; OPOS = 1: eq. 106–108, 112–114).
ForebodyAccelerations SolveForebody(const EulerSines& s, const Matrix3& c,
                                    const Vector3& euler_rates, const ForebodyMass& mass,
                                    const ForebodyLoads& loads);

/// Decelerator mass properties (apparent masses and inertias of the current evaluation).
struct DeceleratorMass {
  double mp = 0;    ///< [kg] real mass (MP)
  double mpl = 0;   ///< [kg] apparent longitudinal mass (MPL = MP + MPAL)
  double mps = 0;   ///< [kg] apparent side mass (MPS = MP + MPAS)
  double ixpb = 0;  ///< [kg m²] apparent roll inertia (IXPB)
  double iypb = 0;  ///< [kg m²] apparent pitch inertia (IYPB)
  bool added_mass = false;  ///< OPAM = 1: eq. (109)–(111), (115)–(116); else (123)–(127)
};

/// What acts on the decelerator in one evaluation.
struct DeceleratorLoads {
  Vector3 f_I;          ///< [N] aerodynamic force + weight (FXP, FYP, FZP)
  double q_psi_p = 0;   ///< [N m] aerodynamic generalized torque (QPSIP)
  double q_theta_p = 0; ///< [N m] (QTHEP)
  Vector3 f_tether_I;   ///< [N] tether force on the decelerator
  double ap = 0;        ///< [m] c.g. to confluence point along X_pb (AP)
};

/// Decelerator accelerations: the listing's FF(1..5).
struct DeceleratorAccelerations {
  double psi_p_dd = 0;    ///< [rad/s²]
  double theta_p_dd = 0;  ///< [rad/s²]
  Vector3 a_IPo_I;        ///< [m/s²]
};

/// The decelerator's equations DDP·(ψ̈p, θ̈p, Ẍp, Ÿp, Z̈p) = EEP as SUBR forms them (the
/// Lagrange equations of ψp, θp, Xp, Yp, Zp): the angular rows diagonal (eq. 115–116 or
/// 126–127), the translations MP·1 (OPAM = 0) or the listing's DDP = Cpᵀ diag(MPL, MPS, MPS) Cp.
struct DeceleratorSystem {
  Eigen::Matrix<double, 5, 5> ddp;  ///< generalized mass matrix
  Eigen::Matrix<double, 5, 1> eep;  ///< generalized forces minus velocity terms
};

/// Assembles the decelerator equations; arguments as SolveDecelerator.
DeceleratorSystem AssembleDecelerator(const EulerSinesP& s, const Eigen::Vector2d& rates_p,
                                      const Vector3& v_IPo_I, const DeceleratorMass& mass,
                                      const DeceleratorLoads& loads);

/// Solves the decelerator equations. `rates_p` = (ψ̇p, θ̇p); `v_IPo_I` its c.g. velocity.
DeceleratorAccelerations SolveDecelerator(const EulerSinesP& s, const Eigen::Vector2d& rates_p,
                                          const Vector3& v_IPo_I, const DeceleratorMass& mass,
                                          const DeceleratorLoads& loads);

}  // namespace drogue::legacy_euler
