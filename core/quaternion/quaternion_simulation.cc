#include "core/quaternion/quaternion_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/models/added_mass.h"
#include "core/models/aero_loads.h"
#include "core/models/aero_table.h"
#include "core/models/atmosphere.h"
#include "core/models/automatic_step.h"
#include "core/models/case_models.h"
#include "core/models/error.h"
#include "core/models/work_limits.h"
#include "core/numerics/integrators.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/output/load_columns.h"
#include "core/quaternion/quaternion_model.h"
#include "core/models/parachute_inflation.h"
#include "core/quaternion/rigid_body_dynamics.h"
#include "core/models/tether_spring.h"
#include "core/multibody/multibody_system.h"
#include "core/multibody/tension_only_link.h"
#include "core/sequence/sequence_runner.h"

namespace drogue::core {

namespace {

// ---------------------------------------------------------------------------------------
// Output rows.
// ---------------------------------------------------------------------------------------

// The pair's multibody state (CaseMultibodyIndex) is held at its size fixed at compile time,
// 26 or 13 (Eigen::Matrix<double, N, 1>): the DP5(4) error norm then reduces as it always has.
using multibody::MultibodySystem;
constexpr int kDeceleratorOffset = RigidBodyStateIndex::kSize;  // node 1's 13 states

/// Altitude Z of O, the row's Z.
template <class State>
double AltitudeOfO(const QuaternionModel& m, const State& x) {
  const RigidBodyKinematics<double> fb = UnpackRigidBody<double>(x, 0);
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
  out.tether = CalcTensionOnlyLink<double>(
      dc.PointPosition(p_PoPc_P) - fb.PointPosition(p_BcmBt_B), law.unstretched_length(),
      [&] { return Eigen::Vector3d(dc.PointVelocity(p_PoPc_P) - fb.PointVelocity(p_BcmBt_B)); },
      [&](double length, double length_rate) {
        return law.CalcTension(t, fb, dc, length, length_rate, env);
      });
  out.length = std::sqrt(out.tether.length_squared);
  const double lt = out.length;
  const Eigen::Vector3d v_BtPc_I = dc.PointVelocity(p_PoPc_P) - fb.PointVelocity(p_BcmBt_B);
  const double ltd = lt > 0 ? out.tether.p_BtPc_I.dot(v_BtPc_I) / lt : 0.0;
  out.load = law.CalcLoad(t, fb, dc, lt, ltd, env);
  out.tens = out.tether.slack ? 0.0 : out.load.tension;
  return out;
}

/// What the run summary and the altitude stop need of an output row (Z, TENS), without
/// assembling it: for a run whose rows nobody consumes. The same arithmetic as FillRow's.
template <class State>
void RowSummaryValues(const QuaternionModel& m, const InflationState& inflation, double t,
                      const State& x, double* z, double* tens) {
  *z = AltitudeOfO(m, x);
  *tens = std::numeric_limits<double>::quiet_NaN();  // no tether: TENS is empty
  if (m.has_decelerator) {
    const RigidBodyKinematics<double> fb = UnpackRigidBody<double>(x, 0);
    const RigidBodyKinematics<double> dc = UnpackRigidBody<double>(x, kDeceleratorOffset);
    const DeceleratorEnvironment<double> env =
        CalcDeceleratorEnvironment(m, inflation, t, fb, dc);
    *tens = CalcRowTether(m, inflation, t, fb, dc, env).tens;
  }
}

/// What the rows of one run carry from row to row: KS kept while the tether is slack, and the
/// last row's Euler angles of each body (EulerBranch::kContinuous takes the next row's
/// nearest them; the case's initial angles before the first row).
struct PairRowState {
  double reported_stiffness = 0;  ///< [N/m]
  EulerAngles1974 row_euler;
  DeceleratorAngles1974 row_decelerator_angles;
};

/// Fills the columns of o.row_columns that the quaternion state defines; the rest are NaN
/// (documented "empty"). Reads the run's inflation latch `inflation`; keeps in `run` KS while
/// slack and the row's Euler angles (the next row's branch, o.euler_branch).
template <class State>
void FillRow(const QuaternionModel& m, const MultibodySystem& system,
             const QuaternionOptions& o, double t, const State& x,
             const InflationState& inflation, PairRowState* run, OutputRow* row_out) {
  using RIdx = RigidBodyStateIndex;
  OutputRow& r = *row_out;
  r.fill(std::numeric_limits<double>::quiet_NaN());
  const bool all = o.row_columns == RowColumns::kAll;
  const bool continuous = o.euler_branch == EulerBranch::kContinuous;
  State xdot;
  if (all) system(t, x, xdot);  // the accelerations' columns only
  const RigidBodyKinematics<double> fb = UnpackRigidBody<double>(x, 0);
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
    const Eigen::Vector3d wdot = xdot.template segment<3>(RIdx::kWx);
    const Eigen::Vector3d a_cm = xdot.template segment<3>(RIdx::kVx);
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
  if (kHoldsDecelerator && m.has_decelerator) {
    const RigidBodyKinematics<double> dc = UnpackRigidBody<double>(x, kDeceleratorOffset);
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
      const Eigen::Vector3d a_P = xdot.template segment<3>(kDeceleratorOffset + RIdx::kVx);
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
          m.mass_rates == ApparentMassRates::kLegacyMassFlux ? env.mass.qmaxpb : 0.0;
      WriteDeceleratorLoadColumns(pin, r);
    }

    // Tether: the same geometry and law as the derivative.
    const RowTether rt = CalcRowTether(m, inflation, t, fb, dc, env);
    const TetherState<double>& tether = rt.tether;
    const double lt = rt.length;
    run->reported_stiffness = ReportedStiffness(rt.load, run->reported_stiffness);
    TetherColumnsInput tin;
    tin.length = lt;
    tin.unstretched_length = system.model().links[CaseMultibodyIndex::kTether].law.rest_length_m;
    tin.tension = rt.tens;
    tin.total = tether.tension;  // what acts: TENS + DAMP, clamped at 0 (tension only)
    tin.stiffness = run->reported_stiffness;
    tin.f_tether_I =
        lt > 0 ? Eigen::Vector3d(tether.tension / lt * tether.p_BtPc_I) : Eigen::Vector3d::Zero();
    tin.R_BI = R_BI;
    WriteTetherColumns(tin, r);
    r[c::QP0] = P.q_IP.w();
    r[c::QP1] = P.q_IP.x();
    r[c::QP2] = P.q_IP.y();
    r[c::QP3] = P.q_IP.z();
  }
}

// ---------------------------------------------------------------------------------------
// The run: the case's pair as a scenario of the one run loop (RunSequenceOfSize).
// ---------------------------------------------------------------------------------------

/// One run of the model m on the one run loop (core/sequence/sequence_runner.h) with the
/// pair's particulars: the integrator (RK4 at DT1 with XPBDI at step starts, or DP5(4)
/// restarting at the 1974 kinks and starting each segment with the previous one's mean
/// step), rows on the DT1·DTP grid as the 1974 columns (FillRow), the altitude stop HHH at
/// rows, the work limits' messages in the pair's inputs.
template <int N>
QuaternionRunSummary Run(const QuaternionModel& m, const QuaternionOptions& o,
                         const QuaternionRowSink& sink) {
  using State = Eigen::Matrix<double, N, 1>;
  QuaternionRunSummary summary;
  const double dt1 = m.step;
  const double dtp = m.output_steps;
  const double interval = dt1 * dtp;
  summary.output_interval = interval;
  const double t0 = m.t0;
  const double t_end = o.t_end.value_or(m.t_final);
  // Output index k covers t0 + k·interval ≤ t_end (OutputIntervalCount's slack absorbs TTT
  // written as a decimal multiple of the interval). Counted in double and checked against
  // the limits before any conversion: TTT = 1e300 or DT1 = 1e-300 is refused, not UB.
  const double rows_needed = OutputIntervalCount(t0, t_end, interval);
  const std::string grid = (o.t_end ? "--t-end = " : "TTT = ") + FormatCount(t_end) +
                           " s, T0 = " + FormatCount(t0) + " s, DT1 = " + FormatCount(dt1) +
                           " s, DTP = " + FormatCount(dtp);
  CheckWorkCount(rows_needed, o.limits.max_rows, "output rows", grid, "--max-rows");
  const long n_rows = static_cast<long>(rows_needed);

  multibody::SequenceOptions so;
  so.link_loads = false;  // the rows compute their own tether columns
  so.limits.max_steps = o.limits.max_steps;
  so.limits.max_rows = o.limits.max_rows;
  so.limits.max_work = kMaxWorkLimit;  // the pair's bound is its steps
  if (o.integrator == QuaternionIntegrator::kRk4) {
    summary.integrator = "RK4";
    const double h = o.dt.value_or(dt1);
    if (!(h > 0)) throw InputError("--dt: the RK4 step must be positive");
    const double ratio = interval / h;
    // Every row interval is `ratio` steps (checked in double, before lround).
    const std::string steps = grid + ", RK4 step " + FormatCount(h) + " s";
    CheckWorkCount(rows_needed * ratio, o.limits.max_steps, "RK4 steps", steps, "--max-steps");
    if (!(ratio <= kMaxWorkLimit)) {
      throw InputError("DT1·DTP is " + FormatCount(ratio) + " RK4 steps (" + steps +
                       "), more than " + FormatCount(kMaxWorkLimit) + ": lower DTP1");
    }
    const long per_row = std::lround(ratio);
    // The output interval must be a whole number of steps (to rounding of decimal inputs).
    constexpr double kWholeStepsTolerance = 1e-6;
    if (per_row < 1 || std::abs(ratio - static_cast<double>(per_row)) > kWholeStepsTolerance) {
      throw InputError("--dt: DT1·DTP = " + std::to_string(interval) +
                       " s is not a whole number of RK4 steps of " + std::to_string(h) + " s");
    }
    summary.dt = interval / static_cast<double>(per_row);
    so.integrator = multibody::SequenceIntegrator::kRk4;
    so.rk4_steps_per_row = per_row;
  } else {
    summary.integrator = "DP5(4)";
    so.rtol = o.rtol;
    so.atol = o.atol;
    so.first_step_s = std::min(dt1, interval);
    so.carry_step = true;
    so.run_label = "the DP5(4) run";
  }

  PairRowState rows;
  rows.row_euler = m.initial_euler;  // the first row's branch: the case's angles
  rows.row_decelerator_angles = m.initial_decelerator_angles;
  OutputRow row{};
  std::string sink_error;  // a RunError of the sink (a failed write) ends the run there
  double sink_tension = std::numeric_limits<double>::quiet_NaN();
  double z = 0;
  // An output row: assembled only for a sink; the summary's peak TENS and the altitude
  // stop need only Z and TENS.
  const auto on_row = [&](const multibody::SequenceRow& r) {
    const State xs = *r.x;
    const InflationState& inflation = *r.system->model().case_1974->inflation;
    double tens = 0;
    if (sink) {
      FillRow(m, *r.system, o, r.t_s, xs, inflation, &rows, &row);
      try {
        sink(row);
      } catch (const RunError& e) {
        sink_error = e.what();
        sink_tension = e.tension_exceeded;
      }
      z = row[col::Z];
      tens = row[col::TENS];
    } else {
      RowSummaryValues(m, inflation, r.t_s, xs, &z, &tens);
    }
    ++summary.rows;
    if (tens > summary.peak_tens) {
      summary.peak_tens = tens;
      summary.peak_tens_time = r.t_s;
    }
  };
  so.stop_after_row = [&](const multibody::SequenceRow&) {
    return !sink_error.empty() || z < m.min_altitude;  // the listing's constraint, at rows
  };
  const multibody::SequenceResult result =
      multibody::RunSequenceOfSize<N>(MakeCaseSequence(m, n_rows), so, on_row);

  summary.steps = result.accepted_steps;
  summary.rejected_steps = result.rejected_steps;
  summary.rhs_evaluations = result.rhs_evaluations;
  if (!sink_error.empty()) {
    summary.reason = QuaternionEndReason::kError;
    summary.error = sink_error;
    summary.error_tension_exceeded = sink_tension;
  } else if (result.end == multibody::SequenceEnd::kStopped) {
    summary.reason = QuaternionEndReason::kAltitude;
  } else if (result.end == multibody::SequenceEnd::kError) {
    summary.reason = QuaternionEndReason::kError;
    summary.error = result.error;
    summary.error_tension_exceeded = result.error_tension_exceeded;
  }
  summary.t_end = result.final_state_t_s;
  summary.final_state = result.final_state;
  summary.final_inflation_state = result.final_inflation;
  summary.clamping = result.clamping;
  return summary;
}

}  // namespace

bool FillsColumn(RowColumns columns, std::size_t column) {
  if (columns == RowColumns::kAll) return true;
  namespace c = col;
  // What FillRow leaves out of kStateAndLoads rows.
  static constexpr std::size_t kDerivativeColumns[] = {
      c::XDD,    c::YDD,    c::ZDD,    c::GAME,   c::CHIE,   c::PSIDE,  c::THEDE,
      c::PHIDE,  c::PSIDDE, c::THEDDE, c::PHIDDE, c::XPDD,   c::YPDD,   c::ZPDD,
      c::GAMPE,  c::PSIPE,  c::THEPE,  c::PSIPDE, c::THEPDE};
  for (const std::size_t k : kDerivativeColumns) {
    if (k == column) return false;
  }
  return true;
}

QuaternionRunSummary RunQuaternion(const QuaternionModel& m, const QuaternionOptions& options,
                                   const QuaternionRowSink& sink) {
  if (options.mass_rates != m.mass_rates) {
    throw InputError("RunQuaternion: the options' mass_rates differ from the model's (a model "
                     "option: build the model with them)");
  }
  if (options.decelerator_damping != m.decelerator_damping) {
    throw InputError("RunQuaternion: the options' decelerator_damping differs from the "
                     "model's (a model option: build the model with it)");
  }
  if (options.added_mass_terms != m.added_mass_terms) {
    throw InputError("RunQuaternion: the options' added_mass_terms differ from the model's (a "
                     "model option: build the model with them)");
  }
  // Everything this run changes is the run loop's and the rows'; the model stays untouched.
  if (m.has_decelerator) return Run<CaseMultibodyIndex::kPairStateSize>(m, options, sink);
  return Run<RigidBodyStateIndex::kSize>(m, options, sink);
}

QuaternionRunSummary RunQuaternion(const Case& c, const QuaternionOptions& options,
                                   const QuaternionRowSink& sink) {
  return RunQuaternion(MakeQuaternionModel(c, options), options, sink);
}

}  // namespace drogue::core
