#include "core/quaternion/pair_rows.h"

#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include "core/models/aero_loads.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/models/parachute_inflation.h"
#include "core/models/tether_spring.h"
#include "core/multibody/multibody_system.h"
#include "core/multibody/tension_only_link.h"
#include "core/output/load_columns.h"
#include "core/models/rigid_body_dynamics.h"

using drogue::core::models::AsDecelerator;
using drogue::core::multibody::CalcDeceleratorEnvironment;
using drogue::core::models::CalcEdotTimesRates;
using drogue::core::multibody::CalcForebodyAir;
using drogue::core::output::CalcPathAngles;
using drogue::core::multibody::CalcTensionOnlyLink;
using drogue::core::multibody::CaseTetherLaw;
using drogue::core::models::DeceleratorAngles1974;
using drogue::core::multibody::DeceleratorEnvironment;
using drogue::core::models::DeceleratorKinematics;
using drogue::core::output::DeceleratorLoadInput;
using drogue::core::models::DeceleratorRatesFromAxis1974;
using drogue::core::models::EulerAngles1974;
using drogue::core::models::EulerRatesFromBodyRates1974;
using drogue::core::models::EulerSines1974;
using drogue::core::models::ExtractDeceleratorAngles1974;
using drogue::core::models::ExtractDeceleratorAnglesNear1974;
using drogue::core::models::ExtractEulerAngles1974;
using drogue::core::models::ExtractEulerAnglesNear1974;
using drogue::core::multibody::ForebodyAir;
using drogue::core::output::ForebodyLoadInput;
using drogue::core::models::InflationState;
using drogue::core::multibody::MultibodySystem;
using drogue::core::output::OutputRow;
using drogue::core::multibody::QuaternionModel;
using drogue::core::models::ReportedStiffness;
using drogue::core::models::RigidBodyKinematics;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::models::SinesOf1974;
using drogue::core::output::TetherColumnsInput;
using drogue::core::models::TetherLoad;
using drogue::core::multibody::TetherState;
using drogue::core::models::UnpackRigidBody;
using drogue::core::output::WriteDeceleratorLoadColumns;
using drogue::core::output::WriteForebodyLoadColumns;
using drogue::core::output::WriteTetherColumns;
namespace col = drogue::core::output::col;
namespace units = drogue::core::models::units;

namespace drogue::core::quaternion {

namespace {

// ---------------------------------------------------------------------------------------
// Output rows.
// ---------------------------------------------------------------------------------------

using multibody::MultibodySystem;

/// Where the pair's bodies and tether are in a run's multibody model (Model::case_1974): the
/// state offsets of the forebody and the decelerator (−1: none), the tether's link index.
struct PairPlaces {
  int forebody = 0;
  int decelerator = -1;
  int tether = -1;
};

PairPlaces PlacesOf(const MultibodySystem& system) {
  const multibody::Model& model = system.model();
  PairPlaces out;
  out.forebody = system.layout().offset(model.case_1974->forebody);
  if (model.case_1974->decelerator >= 0) {
    out.decelerator = system.layout().offset(model.case_1974->decelerator);
  }
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    if (model.links[l].law.form == multibody::LinkLaw::Form::kCase1974) out.tether = static_cast<int>(l);
  }
  return out;
}

/// Altitude Z of O, the row's Z.
template <class State>
double AltitudeOfO(const QuaternionModel& m, const State& x, int forebody) {
  const RigidBodyKinematics<double> fb = UnpackRigidBody<double>(x, forebody);
  return fb.PointPosition(Eigen::Vector3d(-m.p_BoBcm_B)).z();
}

/// The tether of an output row: its geometry, length LT, the tension law's load at LT and
/// its rate, and TENS (the law's tension, 0 while slack).
struct RowTether {
  TetherState<double> tether;
  double length = 0;
  TetherLoad<double> load;
  double tens = 0;
};

/// With `env` the row's decelerator environment: the tether the derivative sees (the
/// engine's kCase1974 link, CalcTensionOnlyLink with CaseTetherLaw) and the law's load at LT.
RowTether CalcRowTether(const QuaternionModel& m, const InflationState& inflation, double t,
                        const RigidBodyKinematics<double>& fb,
                        const RigidBodyKinematics<double>& dc,
                        const DeceleratorEnvironment<double>& env) {
  const CaseTetherLaw<double> law{&m, &inflation, CaseParametersOf(m)};
  const Eigen::Vector3d p_BcmBt_B = TetherPointOnForebody(m);
  const Eigen::Vector3d p_PoPc_P = TetherPointOnDecelerator(m);
  RowTether out;
  // The law's load where the link evaluated it (taut by length), kept for LT and its rate.
  std::optional<TetherLoad<double>> at_link;
  double link_length = 0, link_rate = 0;
  out.tether = CalcTensionOnlyLink<double>(
      dc.PointPosition(p_PoPc_P) - fb.PointPosition(p_BcmBt_B), law.unstretched_length(),
      [&] { return Eigen::Vector3d(dc.PointVelocity(p_PoPc_P) - fb.PointVelocity(p_BcmBt_B)); },
      [&](double length, double length_rate) {
        link_length = length;
        link_rate = length_rate;
        return at_link.emplace(law.CalcLoad(t, fb, dc, length, length_rate, env)).total;
      });
  out.length = std::sqrt(out.tether.length_squared);
  const double lt = out.length;
  const Eigen::Vector3d v_BtPc_I = dc.PointVelocity(p_PoPc_P) - fb.PointVelocity(p_BcmBt_B);
  const double ltd = lt > 0 ? out.tether.p_BtPc_I.dot(v_BtPc_I) / lt : 0.0;
  // The same operations give the same LT and rate as the link's (then its load, not a
  // second evaluation of the law); a slack tether's load is evaluated here.
  const bool same = at_link && link_length == lt && link_rate == ltd;
  out.load = same ? *at_link : law.CalcLoad(t, fb, dc, lt, ltd, env);
  out.tens = out.tether.slack ? 0.0 : out.load.tension;
  return out;
}

/// What the run summary and the altitude stop need of an output row (Z, TENS), without
/// assembling it: for a run whose rows nobody consumes. The same arithmetic as FillRow's.
template <class State>
void RowSummaryValues(const QuaternionModel& m, const InflationState& inflation, double t,
                      const State& x, const PairPlaces& at, double* z, double* tens) {
  *z = AltitudeOfO(m, x, at.forebody);
  *tens = std::numeric_limits<double>::quiet_NaN();  // no tether: TENS is empty
  if (m.has_decelerator && at.decelerator >= 0 && at.tether >= 0) {
    const RigidBodyKinematics<double> fb = UnpackRigidBody<double>(x, at.forebody);
    const RigidBodyKinematics<double> dc = UnpackRigidBody<double>(x, at.decelerator);
    const DeceleratorEnvironment<double> env =
        CalcDeceleratorEnvironment(m, inflation, t, fb, dc);
    *tens = CalcRowTether(m, inflation, t, fb, dc, env).tens;
  }
}

/// Fills the columns of o.row_columns that the quaternion state defines; the rest are NaN
/// (documented "empty"). Reads the run's inflation latch `inflation`; keeps in `run` KS while
/// slack and the row's Euler angles (the next row's branch, o.euler_branch).
template <class State>
void FillRow(const QuaternionModel& m, const MultibodySystem& system,
             const QuaternionOptions& o, double t, const State& x,
             const InflationState& inflation, const PairPlaces& at, PairRowState* run,
             OutputRow* row_out) {
  using RIdx = RigidBodyStateIndex;
  OutputRow& r = *row_out;
  r.fill(std::numeric_limits<double>::quiet_NaN());
  const bool all = o.row_columns == RowColumns::kAll;
  const bool continuous = o.euler_branch == EulerBranch::kContinuous;
  State xdot;
  if (all) system(t, x, xdot);  // the accelerations' columns only
  const RigidBodyKinematics<double> fb = UnpackRigidBody<double>(x, at.forebody);
  const Eigen::Matrix3d R_BI = fb.R_IB.transpose();
  const ForebodyAir<double> air = CalcForebodyAir(m, fb);
  const Eigen::Vector3d p_BcmBo_B = -m.p_BoBcm_B;
  const Eigen::Vector3d w = fb.w_IB_B;
  const Eigen::Vector3d p_O = fb.PointPosition(p_BcmBo_B);
  namespace c = col;
  r[c::T] = t;
  r[c::X] = p_O.x();
  r[c::Y] = p_O.y();
  r[c::Z] = p_O.z();
  r[c::XD] = air.v_IBo_I.x();
  r[c::YD] = air.v_IBo_I.y();
  r[c::ZD] = air.v_IBo_I.z();
  r[c::OMXBE] = w.x();
  r[c::OMYBE] = w.y();
  r[c::OMZBE] = w.z();

  // Euler angles, rates and accelerations of the 1974 sequence from the quaternion state.
  const EulerAngles1974 e =
      continuous ? ExtractEulerAnglesNear1974(R_BI, run->row_euler) : ExtractEulerAngles1974(R_BI);
  run->row_euler = e;
  const EulerSines1974<double> sines = SinesOf1974(e);
  r[c::PSIE] = e.psi;
  r[c::THEE] = e.theta;
  r[c::PHIE] = e.phi;
  if (all) {
    const Eigen::Vector3d wdot = xdot.template segment<3>(at.forebody + RIdx::kWx);
    const Eigen::Vector3d a_cm = xdot.template segment<3>(at.forebody + RIdx::kVx);
    const Eigen::Vector3d a_O =
        a_cm + fb.R_IB * (wdot.cross(p_BcmBo_B) + w.cross(w.cross(p_BcmBo_B)));
    r[c::XDD] = a_O.x();
    r[c::YDD] = a_O.y();
    r[c::ZDD] = a_O.z();
    CalcPathAngles(air.v_IBo_I, units::kPi, &r[c::GAME], &r[c::CHIE]);
    const Eigen::Vector3d rates = EulerRatesFromBodyRates1974(sines, w);
    // ω̇ = E ü + Ė u  ⇒  ü = E⁻¹ (ω̇ − Ė u), E⁻¹ applied as the rates map.
    const Eigen::Vector3d accels = EulerRatesFromBodyRates1974(
        sines, Eigen::Vector3d(wdot - CalcEdotTimesRates(sines, rates)));
    r[c::PSIDE] = rates.x();
    r[c::THEDE] = rates.y();
    r[c::PHIDE] = rates.z();
    r[c::PSIDDE] = accels.x();
    r[c::THEDDE] = accels.y();
    r[c::PHIDDE] = accels.z();
  }

  // Forebody loads (the same call as the derivative; recomputed for its outputs), with the
  // generalized torques of the Euler formulation, Eᵀ τ, for comparison.
  ForebodyLoadInput fin;
  fin.params = &m.f_params;
  fin.tables = m.f_tables ? &*m.f_tables : nullptr;
  fin.atm = air.atm;
  fin.g = air.g;
  fin.mass = m.forebody_mass;
  fin.v_IBo_I = air.v_air_Bo_I;
  fin.w_IB_B = w;
  fin.R_BI = R_BI;
  fin.sines = sines;
  WriteForebodyLoadColumns(fin, r);
  r[c::TNINY] = 0.0;
  r[c::FROZEN] = 0.0;
  r[c::Q0] = fb.q_IB.w();
  r[c::Q1] = fb.q_IB.x();
  r[c::Q2] = fb.q_IB.y();
  r[c::Q3] = fb.q_IB.z();

  // A forebody-alone state (13 numbers) holds no decelerator: said at compile time too, so
  // the compiler does not see reads past its end on the branch that never runs.
  constexpr bool kHoldsDecelerator = State::RowsAtCompileTime != RIdx::kSize;
  if (kHoldsDecelerator && m.has_decelerator && at.decelerator >= 0) {
    const RigidBodyKinematics<double> dc = UnpackRigidBody<double>(x, at.decelerator);
    const DeceleratorKinematics<double> P = AsDecelerator(dc);
    const DeceleratorEnvironment<double> env =
        CalcDeceleratorEnvironment(m, inflation, t, fb, dc);
    const Eigen::Matrix3d R_PI = P.R_IP.transpose();
    r[c::XP] = P.p_IPo_I.x();
    r[c::YP] = P.p_IPo_I.y();
    r[c::ZP] = P.p_IPo_I.z();
    r[c::XPD] = P.v_IPo_I.x();
    r[c::YPD] = P.v_IPo_I.y();
    r[c::ZPD] = P.v_IPo_I.z();
    if (all) {
      const Eigen::Vector3d a_P = xdot.template segment<3>(at.decelerator + RIdx::kVx);
      r[c::XPDD] = a_P.x();
      r[c::YPDD] = a_P.y();
      r[c::ZPDD] = a_P.z();
      double chip = 0;
      CalcPathAngles(P.v_IPo_I, units::kPi, &r[c::GAMPE], &chip);

      // Decelerator attitude from its X axis x_P = R_IP e_x (the first row of [Cp]).
      const Eigen::Vector3d x_P = P.R_IP.col(0);
      const Eigen::Vector3d x_P_dot = P.R_IP * P.w_IP_P.cross(Eigen::Vector3d::UnitX());
      const DeceleratorAngles1974 ep =
          continuous ? ExtractDeceleratorAnglesNear1974(x_P, run->row_decelerator_angles)
                     : ExtractDeceleratorAngles1974(x_P);
      run->row_decelerator_angles = ep;
      const Eigen::Vector2d rates_p = DeceleratorRatesFromAxis1974(x_P, x_P_dot);
      r[c::PSIPE] = ep.psi_p;
      r[c::THEPE] = ep.theta_p;
      r[c::PSIPDE] = rates_p.x();
      r[c::THEPDE] = rates_p.y();
    }

    // Decelerator loads, as the legacy reports them (QPSIP, QTHEP of eq. 151–152), with the
    // model's damping law (the derivative's); a direct decelerator has none of these
    // columns (its drag is no 1974 coefficient): they stay empty.
    if (!m.direct_decelerator) {
      DeceleratorLoadInput pin;
      pin.params = &m.p_params;
      pin.tables = m.p_tables ? &*m.p_tables : nullptr;
      pin.atm = env.air.atm;
      pin.g = env.air.g;
      pin.mass = m.mass_model.real_mass;
      // Air-relative speed; without a wind |v_IPo_I| as before (the same digits).
      pin.speed = m.environment.has_wind() ? env.v_P.norm() : P.v_IPo_I.norm();
      pin.v_P = env.v_P;
      pin.w_IP_P = P.w_IP_P;
      pin.damping = m.decelerator_damping;
      pin.R_PI = R_PI;
      pin.inflation = env.inflation;
      pin.mass_properties = env.mass;
      pin.flux_load =
          m.mass_rates == models::ApparentMassRates::kLegacyMassFlux ? env.mass.qmaxpb : 0.0;
      WriteDeceleratorLoadColumns(pin, r);
    }

    // Tether: the same geometry and law as the derivative (none once a sequence released it).
    if (at.tether >= 0) {
      const RowTether rt = CalcRowTether(m, inflation, t, fb, dc, env);
      const TetherState<double>& tether = rt.tether;
      const double lt = rt.length;
      run->reported_stiffness = ReportedStiffness(rt.load, run->reported_stiffness);
      TetherColumnsInput tin;
      tin.length = lt;
      tin.unstretched_length =
          system.model().links[static_cast<std::size_t>(at.tether)].law.rest_length_m;
      tin.tension = rt.tens;
      tin.total = tether.tension;  // what acts: TENS + DAMP, clamped at 0 (tension only)
      tin.stiffness = run->reported_stiffness;
      tin.f_tether_I =
          lt > 0 ? Eigen::Vector3d(tether.tension / lt * tether.p_BtPc_I) : Eigen::Vector3d::Zero();
      tin.R_BI = R_BI;
      WriteTetherColumns(tin, r);
    }
    r[c::QP0] = P.q_IP.w();
    r[c::QP1] = P.q_IP.x();
    r[c::QP2] = P.q_IP.y();
    r[c::QP3] = P.q_IP.z();
  }
}

}  // namespace

template <class State>
PairRows<State>::PairRows(const QuaternionModel& m, const QuaternionOptions& o) : m_(m), o_(o) {
  state_.row_euler = m.initial_euler;  // the first row's branch: the case's angles
  state_.row_decelerator_angles = m.initial_decelerator_angles;
}

template <class State>
void PairRows<State>::Fill(const sequence::SequenceRow& row, OutputRow* out) {
  const State x = *row.x;
  FillRow(m_, *row.system, o_, row.t_s, x, *row.system->model().case_1974->inflation,
          PlacesOf(*row.system), &state_, out);
}

template <class State>
void PairRows<State>::SummaryValues(const sequence::SequenceRow& row, double* z,
                                    double* tens) const {
  const State x = *row.x;
  RowSummaryValues(m_, *row.system->model().case_1974->inflation, row.t_s, x,
                   PlacesOf(*row.system), z, tens);
}

template class PairRows<Eigen::Matrix<double, CaseMultibodyIndex::kPairStateSize, 1>>;
template class PairRows<Eigen::Matrix<double, RigidBodyStateIndex::kSize, 1>>;
template class PairRows<Eigen::VectorXd>;

}  // namespace drogue::core::quaternion
