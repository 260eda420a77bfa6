#pragma once
/// @file
/// The output-row load breakdown, once for both formulations: from the shared models'
/// results (atmosphere, aerodynamic tables, inflation, added mass, tether law) it computes
/// the body-axis and inertial loads both bodies feel and writes their columns (V … DYPR,
/// the aerodynamic coefficients, TXB … FZ, QPSI … QPHI, the decelerator's AMP … QTHEP, the
/// tether's LT … PULAN, the path angles). The legacy port calls it inside SUBR (the row is
/// the record of the last evaluation, and it uses the returned loads in its equations of
/// motion); the quaternion formulation calls it when it assembles an output row.
///
/// Each formulation passes its own attitude (R_BI from the Euler angles or the quaternion)
/// and its own tether load; the rules that turn them into columns are here only.

#include <Eigen/Core>

#include "core/models/added_mass.h"
#include "core/models/aero_loads.h"
#include "core/models/aero_table.h"
#include "core/models/atmosphere.h"
#include "core/models/decelerator_damping.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/models/parachute_inflation.h"
#include "core/output/output_schema.h"

namespace drogue::core::output {

/// The listing's π in the path angle (GAM = 3.14159265 − GAM when XD < 0), which the legacy
/// rows keep; the quaternion rows use units::kPi (they differ by 3.6e-9 rad).
inline constexpr double kListingPathAnglePi = 3.14159265;

/// The path angles of a velocity v_I [m/s]: CHI = ATAN2(YD, XD), GAM = ATAN2(ZD, √(XD² + YD²)),
/// `pi` − GAM when XD < 0 (the listing). [rad]
void CalcPathAngles(const Eigen::Vector3d& v_I, double pi, double* gam, double* chi);

/// The forebody loads a row reports (and the legacy equations use).
struct ForebodyLoadBreakdown {
  Eigen::Vector3d f_aero_B;  ///< [N] aerodynamic force at O, body axes (FXB, FYB, FZB)
  Eigen::Vector3d t_aero_B;  ///< [N·m] aerodynamic torque about O, body axes (TXB, TYB, TZB)
  Eigen::Vector3d f_I;       ///< [N] aerodynamic force + weight, inertial (FX, FY, FZ)
};

/// What the forebody's load breakdown needs.
struct ForebodyLoadInput {
  const models::ForebodyAeroParams* params = nullptr;
  const models::ForebodyAeroTables* tables = nullptr;  ///< null: no forebody aerodynamics (all zero)
  models::AtmosphereSample<double> atm;                ///< at the forebody's altitude
  double g = 0;                                ///< [m/s²] gravity there
  double mass = 0;                             ///< [kg] (1974: M = WT/GO)
  Eigen::Vector3d v_IBo_I;                     ///< [m/s] air-relative velocity of O, inertial
  Eigen::Vector3d w_IB_B;                      ///< [rad/s] body rates
  Eigen::Matrix3d R_BI;                        ///< [C]: inertial → body components
  models::EulerSines1974<double> sines;                ///< of the 1974 angles (for Eᵀ τ)
  models::ClampLog* clamp = nullptr;                   ///< table-edge clamping log (null: none)
};

/// Writes V, AM, DYPR, the forebody aerodynamic columns (CA … PHIAE), TXB … TZB, FX … FZ and
/// the generalized torques QPSI, QTHE, QPHI = Eᵀ τ (eq. 139–141), and returns the loads.
ForebodyLoadBreakdown WriteForebodyLoadColumns(const ForebodyLoadInput& in, OutputRow& r);

/// The decelerator loads a row reports (and the legacy equations use).
struct DeceleratorLoadBreakdown {
  Eigen::Vector3d f_aero_P;  ///< [N] aerodynamic force at Po (with the flux load), P axes
  Eigen::Vector3d t_aero_P;  ///< [N·m] aerodynamic torque about Po, P axes (0, TYPB, TZPB)
  Eigen::Vector3d f_I;       ///< [N] aerodynamic force + weight, inertial (FXP, FYP, FZP)
  double q_psi_p = 0;        ///< [N·m] generalized torque QPSIP (eq. 151)
  double q_theta_p = 0;      ///< [N·m] generalized torque QTHEP (eq. 152)
};

/// What the decelerator's load breakdown needs.
struct DeceleratorLoadInput {
  const models::DeceleratorAeroParams* params = nullptr;
  const models::DeceleratorAeroTables* tables = nullptr;  ///< null: only the flux load (and weight)
  models::AtmosphereSample<double> atm;  ///< the atmosphere it flies in (1974: the forebody's DENS(Z))
  double g = 0;                  ///< [m/s²]
  double mass = 0;               ///< [kg] real mass (1974: MP)
  double speed = 0;              ///< [m/s] |v_IPo_I| (for AMP, DYPRP)
  Eigen::Vector3d v_P;           ///< [m/s] air-relative velocity of Po, P axes (XPBD …)
  Eigen::Vector3d w_IP_P = Eigen::Vector3d::Zero();  ///< [rad/s] decelerator body rates
  /// The damping law (the legacy port: always the listing's, θ̇p = −ω_P,y).
  models::DeceleratorDamping damping = models::DeceleratorDamping::kListing;
  Eigen::Matrix3d R_PI;          ///< [Cp]: inertial → decelerator components
  models::InflationOutput<double> inflation;
  models::DeceleratorMassProperties<double> mass_properties;
  double flux_load = 0;  ///< [N] axial load of the mass flux applied (QMAXPB, or 0)
  models::ClampLog* clamp = nullptr;
};

/// Writes AMP, DYPRP, the inflation columns, the mass columns, CDAP, CNP, CMP, ALPPE,
/// TYPB, TZPB, FXP … FZP, QPSIP, QTHEP, and returns the loads.
DeceleratorLoadBreakdown WriteDeceleratorLoadColumns(const DeceleratorLoadInput& in,
                                                     OutputRow& r);

/// The tether's columns from a formulation's tether load.
struct TetherColumnsInput {
  double length = 0;              ///< [m] LT
  double unstretched_length = 0;  ///< [m] LTO (PULAN is π below it)
  double tension = 0;             ///< [N] TENS (the spring's tension, as reported)
  double total = 0;               ///< [N] TPD (what acts: tension + damping)
  double stiffness = 0;           ///< [N/m] KS as reported
  Eigen::Vector3d f_tether_I;     ///< [N] tether force on the forebody, inertial
  Eigen::Matrix3d R_BI;           ///< [C]
};

/// Writes LT, TENS, TPD, KS, TPDXB, TPDRB and PULAN (the angle between the tether and the
/// forebody centerline).
void WriteTetherColumns(const TetherColumnsInput& in, OutputRow& r);

}  // namespace drogue::core::output
