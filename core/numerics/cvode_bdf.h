#pragma once
/// @file
/// SUNDIALS CVODE BDF (orders 1–5, Newton iteration, dense LU on the exact Jacobian from
/// ceres::Jet, core/numerics/jet_jacobian.h) behind DormandPrince54's interface
/// (core/numerics/integrators.h), for the phases of a sequence whose fastest modes are
/// overdamped (core/sequence/phase_stepper.h): output rows, stop times, state events and the
/// step observer behave as they do for DP5(4) and share its root location
/// (LocateRootOnDenseOutput) on CVODE's own interpolant (CVodeGetDky, the BDF step's
/// Nordsieck polynomial, exact to the integration's tolerance over the last step).
///
/// CVODE takes one step at a time (CV_ONE_STEP, the stop time set to the next stop or
/// t_end); after each step the events are checked at its end and located on the step's
/// interpolant, the observer is given [t_old, t_new] (or up to the root), and output times
/// within the step are written from the interpolant, projected. At a stop time the
/// integration is restarted (CVodeReInit) from the projected state: a kink in the derivative
/// (a drag area ramp's end) is not carried into the BDF history. The quaternions are not
/// renormalized between stops (the BDF history cannot be projected); the derivative is
/// homogeneous in |q| (RotationMatrixFromQuaternion), outputs are projected, and the drift is
/// of the order of the tolerance.
///
/// Events must be terminal and without on_event (the sequence runner's): the integration
/// ends at the first root. A derivative that throws std::runtime_error is a recoverable
/// failure for CVODE (it retries with a shorter step); when CVODE gives up, the exception is
/// rethrown, else a RunError naming CVODE's flag and the time.

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "core/models/error.h"
#include "core/numerics/integrators.h"
#include "core/numerics/jet_jacobian.h"

namespace drogue::core {

/// CVODE BDF with DormandPrince54's interface; System as there, plus a templated
/// CalcDerivative (for the Jet Jacobian).
template <class System>
class CvodeBdf {
 public:
  using State = Eigen::VectorXd;

  /// rtol, atol, max_step, max_steps and event_time_tolerance are used as by DP5(4);
  /// initial_step and min_step are CVODE's own (its initial-step estimate, no minimum).
  CvodeBdf(const System& system, const DormandPrinceOptions& options)
      : system_(system), options_(options) {}
  ~CvodeBdf() { Free(); }
  CvodeBdf(const CvodeBdf&) = delete;
  CvodeBdf& operator=(const CvodeBdf&) = delete;

  /// Adds a terminal state event (on_event unsupported); returns its index.
  int AddEvent(StateEvent<State> event) {
    if (!event.terminal || event.on_event) {
      throw std::invalid_argument("CvodeBdf: only terminal events without on_event");
    }
    events_.push_back(std::move(event));
    return static_cast<int>(events_.size()) - 1;
  }
  /// Times at which a step must end exactly; the integration restarts there.
  void SetStopTimes(std::vector<double> times, std::function<void(double, State*)> on_stop) {
    std::sort(times.begin(), times.end());
    stop_times_ = std::move(times);
    on_stop_ = std::move(on_stop);
  }
  /// As DormandPrince54::SetStepObserver.
  void SetStepObserver(std::function<void(double, double)> on_step) {
    on_step_ = std::move(on_step);
  }

  /// As DormandPrince54::Integrate.
  template <class Observer>
  IntegrationStats Integrate(double t0, State* x, double t_end,
                             const std::vector<double>& output_times, Observer&& observer) {
    IntegrationStats& stats = stats_;
    stats = IntegrationStats{};
    stats.t_final = t0;
    const auto observe = [&](double to, const State& yo) -> bool {
      if constexpr (std::is_same_v<std::invoke_result_t<Observer&, double, const State&>,
                                   bool>) {
        if (!observer(to, yo)) return false;
        *x = yo;
        stats.stopped_by_observer = true;
        stats.t_final = to;
        return true;
      } else {
        observer(to, yo);
        return false;
      }
    };
    std::size_t next_output = 0;
    while (next_output < output_times.size() && output_times[next_output] < t0) ++next_output;
    std::size_t next_stop = 0;
    while (next_stop < stop_times_.size() && stop_times_[next_stop] <= t0) ++next_stop;

    double t = t0;
    State y = *x;
    std::vector<double> g_old(events_.size());
    for (std::size_t i = 0; i < events_.size(); ++i) g_old[i] = events_[i].g(t, y);
    while (next_output < output_times.size() && output_times[next_output] <= t) {
      if (observe(output_times[next_output], y)) return stats;
      ++next_output;
    }
    if (!(t < t_end)) return stats;

    Start(t, y);
    double t_target = Target(next_stop, t_end);
    Check(CVodeSetStopTime(memory_, t_target), "CVodeSetStopTime");
    while (t < t_end) {
      if (stats.accepted_steps + stats.rejected_steps > options_.max_steps) {
        throw core::RunError("CvodeBdf: max_steps exceeded");
      }
      double t_new = t;
      rhs_failure_ = nullptr;
      const int flag = CVode(memory_, t_target, y_, &t_new, CV_ONE_STEP);
      Count(&stats);
      if (flag < 0) {
        if (rhs_failure_) std::rethrow_exception(rhs_failure_);
        throw core::RunError("CVODE BDF failed (flag " + std::to_string(flag) + ", " +
                             CVodeGetReturnFlagName(flag) + ") at T = " +
                             std::to_string(t) + " s");
      }
      const Eigen::Map<const State> y_new(NV_DATA_S(y_), y.size());

      int fired = -1;
      double t_event = t_new, t_event_before = t_new;
      for (std::size_t i = 0; i < events_.size(); ++i) {
        const double g_new = events_[i].g(t_new, y_new);
        if (EventCrossed(events_[i].direction, g_old[i], g_new)) {
          double before = t_new;
          const double te = LocateRootOnDenseOutput(
              events_[i], t, t_new, g_old[i], g_new, options_.event_time_tolerance,
              [this](double tv) { return DenseOutput(tv); }, &before);
          if (te < t_event || fired < 0) {
            t_event = te;
            t_event_before = before;
            fired = static_cast<int>(i);
          }
        } else {
          g_old[i] = g_new;
        }
      }
      const double t_reached = fired >= 0 ? t_event : t_new;
      if (on_step_) on_step_(t, fired >= 0 ? t_event_before : t_new);
      while (next_output < output_times.size() && output_times[next_output] <= t_reached &&
             output_times[next_output] <= t_end) {
        State yo = DenseOutput(output_times[next_output]);
        system_.Project(&yo);
        if (observe(output_times[next_output], yo)) return stats;
        ++next_output;
      }
      if (fired >= 0) {
        y = DenseOutput(t_event);
        system_.Project(&y);
        t = t_event;
        stats.t_final = t;
        stats.events.push_back({t_event, fired, t_event_before});
        stats.terminated_by_event = true;
        break;
      }
      t = t_new;
      stats.t_final = t;
      if (flag == CV_TSTOP_RETURN) {
        y = y_new;
        system_.Project(&y);
        if (next_stop < stop_times_.size() && t == stop_times_[next_stop]) {
          if (on_stop_) on_stop_(t, &y);
          ++next_stop;
        }
        if (!(t < t_end)) break;
        for (std::size_t i = 0; i < events_.size(); ++i) g_old[i] = events_[i].g(t, y);
        Restart(t, y);
        t_target = Target(next_stop, t_end);
        Check(CVodeSetStopTime(memory_, t_target), "CVodeSetStopTime");
      }
    }
    if (!stats.terminated_by_event) {
      y = Eigen::Map<const State>(NV_DATA_S(y_), y.size());
      system_.Project(&y);
    }
    *x = y;
    stats.t_final = t;
    return stats;
  }

  /// The counts of the last (or current) Integrate call, also after it threw. Evaluations:
  /// CVODE's calls of ẋ plus one per Jet pass of the Jacobian (each kJetJacobianChunk
  /// columns); the Jacobians formed: jacobian_evaluations().
  const IntegrationStats& stats() const { return stats_; }
  long jacobian_evaluations() const { return jacobians_; }

  /// CVODE's interpolant of the last step at t in [t_old, t_new] (not projected).
  State DenseOutput(double t) const {
    State out(n_);
    N_Vector v = N_VMake_Serial(static_cast<sunindextype>(n_), out.data(), context_);
    const int flag = CVodeGetDky(memory_, t, 0, v);
    N_VDestroy(v);
    Check(flag, "CVodeGetDky");
    return out;
  }

 private:
  static void Check(int flag, const char* what) {
    if (flag < 0) {
      throw core::RunError(std::string("CVODE: ") + what + " failed (flag " +
                           std::to_string(flag) + ")");
    }
  }

  double Target(std::size_t next_stop, double t_end) const {
    return next_stop < stop_times_.size() && stop_times_[next_stop] < t_end
               ? stop_times_[next_stop]
               : t_end;
  }

  void Start(double t, const State& y) {
    Free();
    n_ = y.size();
    Check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    y_ = N_VNew_Serial(static_cast<sunindextype>(n_), context_);
    Eigen::Map<State>(NV_DATA_S(y_), n_) = y;
    A_ = SUNDenseMatrix(static_cast<sunindextype>(n_), static_cast<sunindextype>(n_), context_);
    solver_ = SUNLinSol_Dense(y_, A_, context_);
    memory_ = CVodeCreate(CV_BDF, context_);
    if (memory_ == nullptr || y_ == nullptr || A_ == nullptr || solver_ == nullptr) {
      throw core::RunError("CVODE: creating the integrator failed");
    }
    Check(CVodeInit(memory_, &CvodeBdf::Rhs, t, y_), "CVodeInit");
    Check(CVodeSetUserData(memory_, this), "CVodeSetUserData");
    Check(CVodeSStolerances(memory_, options_.rtol, options_.atol), "CVodeSStolerances");
    Check(CVodeSetLinearSolver(memory_, solver_, A_), "CVodeSetLinearSolver");
    Check(CVodeSetJacFn(memory_, &CvodeBdf::Jacobian), "CVodeSetJacFn");
    Check(CVodeSetMaxNumSteps(memory_, -1), "CVodeSetMaxNumSteps");  // our own limit
    if (std::isfinite(options_.max_step)) {
      Check(CVodeSetMaxStep(memory_, options_.max_step), "CVodeSetMaxStep");
    }
  }

  void Restart(double t, const State& y) {
    long steps = 0, fails = 0;
    CVodeGetNumSteps(memory_, &steps);
    CVodeGetNumErrTestFails(memory_, &fails);
    steps_base_ += steps;
    fails_base_ += fails;
    CVodeGetNumNonlinSolvConvFails(memory_, &fails);
    fails_base_ += fails;
    Eigen::Map<State>(NV_DATA_S(y_), n_) = y;
    Check(CVodeReInit(memory_, t, y_), "CVodeReInit");
  }

  // The counts so far (CVODE's restart at each CVodeReInit: the bases carry them over).
  void Count(IntegrationStats* stats) const {
    long steps = 0, fails = 0, conv_fails = 0;
    CVodeGetNumSteps(memory_, &steps);
    CVodeGetNumErrTestFails(memory_, &fails);
    CVodeGetNumNonlinSolvConvFails(memory_, &conv_fails);
    stats->accepted_steps = steps_base_ + steps;
    stats->rejected_steps = fails_base_ + fails + conv_fails;
    stats->rhs_evaluations = rhs_calls_ + jet_passes_;
  }

  void Free() {
    if (memory_ != nullptr) CVodeFree(&memory_);
    if (solver_ != nullptr) SUNLinSolFree(solver_);
    if (A_ != nullptr) SUNMatDestroy(A_);
    if (y_ != nullptr) N_VDestroy(y_);
    if (context_ != nullptr) SUNContext_Free(&context_);
    memory_ = nullptr;
    solver_ = nullptr;
    A_ = nullptr;
    y_ = nullptr;
    context_ = nullptr;
  }

  // A std::runtime_error is recoverable (CVODE retries shorter); anything else stops it.
  template <class F>
  int Guard(F&& f) noexcept {
    try {
      f();
      return 0;
    } catch (const std::runtime_error&) {
      rhs_failure_ = std::current_exception();
      return 1;
    } catch (...) {
      rhs_failure_ = std::current_exception();
      return -1;
    }
  }

  static int Rhs(double t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<CvodeBdf*>(data);
    return self->Guard([&] {
      self->x_work_ = Eigen::Map<const State>(NV_DATA_S(y), self->n_);
      self->system_.CalcDerivative(t, self->x_work_, &self->xdot_work_);
      Eigen::Map<State>(NV_DATA_S(ydot), self->n_) = self->xdot_work_;
      ++self->rhs_calls_;
    });
  }

  static int Jacobian(double t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector,
                      N_Vector, N_Vector) {
    auto* self = static_cast<CvodeBdf*>(data);
    return self->Guard([&] {
      self->x_work_ = Eigen::Map<const State>(NV_DATA_S(y), self->n_);
      self->jet_passes_ += CalcJacobianByJets(
          self->system_, t, self->x_work_,
          [J](Eigen::Index j) { return SM_COLUMN_D(J, static_cast<sunindextype>(j)); });
      ++self->jacobians_;
    });
  }

  const System& system_;
  DormandPrinceOptions options_;
  std::vector<StateEvent<State>> events_;
  std::vector<double> stop_times_;
  std::function<void(double, State*)> on_stop_;
  std::function<void(double, double)> on_step_;
  IntegrationStats stats_;
  Eigen::Index n_ = 0;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* memory_ = nullptr;
  std::exception_ptr rhs_failure_;
  State x_work_, xdot_work_;
  long rhs_calls_ = 0, jet_passes_ = 0, jacobians_ = 0;
  long steps_base_ = 0, fails_base_ = 0;
};

}  // namespace drogue::core
