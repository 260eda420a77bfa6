#pragma once
/// @file
/// Time integrators for the quaternion formulation: fixed-step RK4 on any step schedule, and
/// adaptive Dormand–Prince 5(4) with dense output, output rows exactly on requested times,
/// scheduled stop times, and state events located on the dense output.
///
/// Why our own and not Boost.Odeint: odeint's runge_kutta_dopri5 has dense output, but no
/// event location (root finding on the interpolant with a restart at the root), no hook to
/// project the state after each accepted step while keeping the error estimate consistent,
/// and no "land exactly on this scheduled time" — all three are what a tether that goes slack
/// and a reefing schedule need. A DP5(4) with those is ~250 lines; wrapping odeint around them
/// would be longer and harder to read.
///
/// System concept (double path; the derivative itself is templated in the system):
///   void operator()(double t, const State& x, State& xdot) const;
///   void Project(State* x) const;   // called after every accepted step
/// State is an Eigen column vector of doubles: fixed size (the pair's 26) or Eigen::VectorXd
/// (a multibody model's size is known at run time). With a dynamic State every work vector
/// takes the size of the initial state; the arithmetic is the same element by element, so a
/// fixed-size state gives the results it gave before dynamic states were supported.
///
/// Quaternion norm: projection (renormalization of each quaternion) after every accepted step.
/// It is chosen over a Lie-group update because it keeps the integrators generic (any RK
/// tableau, dense output, error estimate on the raw components), and it costs nothing in
/// accuracy at the order of the method: the projection moves q radially by the step's norm
/// error, which is orthogonal to the attitude tangent to first order. The accuracy cost is
/// measured in tests/core/numerics/integrators_test.cc (RenormalizationCost).

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "core/models/error.h"  // header-only: the run failure type

namespace drogue::core::numerics {

namespace integrators_internal {

/// A work vector of the size of `like`: uninitialized for a fixed-size State (as before), of
/// like.size() elements for a dynamic one (Eigen::VectorXd).
template <class State>
State WorkVector(const State& like) {
  if constexpr (State::RowsAtCompileTime == Eigen::Dynamic) {
    return State(like.size());
  } else {
    static_cast<void>(like);
    return State();
  }
}

}  // namespace integrators_internal

/// One classical RK4 step of size h from (t, x); x is projected afterwards. Returns the
/// number of right-hand-side evaluations (4).
template <class System, class State>
int Rk4Step(const System& system, double t, double h, State* x) {
  using integrators_internal::WorkVector;
  State k1 = WorkVector(*x), k2 = WorkVector(*x), k3 = WorkVector(*x), k4 = WorkVector(*x);
  system(t, *x, k1);
  system(t + 0.5 * h, State(*x + (0.5 * h) * k1), k2);
  system(t + 0.5 * h, State(*x + (0.5 * h) * k2), k3);
  system(t + h, State(*x + h * k3), k4);
  *x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  system.Project(x);
  return 4;
}

/// RK4 along an externally given step schedule times[0] < times[1] < … (e.g. the 1974
/// program's DT changes). x holds the state at times[0] on entry and at times.back() on exit.
/// observer(t, x) is called at every schedule time, including the first.
template <class System, class State, class Observer>
long IntegrateRk4OnSchedule(const System& system, const std::vector<double>& times, State* x,
                            Observer&& observer) {
  long evaluations = 0;
  if (times.empty()) return 0;
  observer(times.front(), *x);
  for (std::size_t i = 1; i < times.size(); ++i) {
    evaluations += Rk4Step(system, times[i - 1], times[i] - times[i - 1], x);
    observer(times[i], *x);
  }
  return evaluations;
}

/// RK4 with constant step h from t0 to t_end (the last step is shortened to land on t_end).
template <class System, class State>
long IntegrateRk4(const System& system, double t0, double t_end, double h, State* x) {
  long evaluations = 0;
  const long n = static_cast<long>(std::ceil((t_end - t0) / h - 1e-9));
  for (long i = 0; i < n; ++i) {
    const double t = t0 + static_cast<double>(i) * h;
    const double t_next = (i + 1 == n) ? t_end : t0 + static_cast<double>(i + 1) * h;
    evaluations += Rk4Step(system, t, t_next - t, x);
  }
  return evaluations;
}

/// Settings of the adaptive integrator.
struct DormandPrinceOptions {
  double rtol{1e-8};          ///< relative tolerance
  double atol{1e-10};         ///< absolute tolerance, all components (see SetAbsoluteTolerance)
  double initial_step{0.0};   ///< [s] 0: Hairer's starting-step heuristic
  double max_step{std::numeric_limits<double>::infinity()};  ///< [s]
  double min_step{1e-14};     ///< [s] below this the integration throws
  long max_steps{50'000'000};
  double event_time_tolerance{1e-12};  ///< [s] width of the bracket a located root ends in
};

/// What the adaptive integrator did.
struct IntegrationStats {
  long rhs_evaluations{0};
  long accepted_steps{0};
  long rejected_steps{0};
  struct EventRecord {
    double t;   ///< [s] located time (the bracket end past the root)
    int index;  ///< index of the event in AddEvent order
    /// [s] the bracket end before the root (g not yet crossed; = t for a root hit exactly):
    /// the last time of the solution before the event, within event_time_tolerance of t
    double t_before = 0.0;
  };
  std::vector<EventRecord> events;
  bool terminated_by_event{false};
  bool stopped_by_observer{false};  ///< an observer returning bool asked to stop at a row
  double t_final{0.0};  ///< [s] where it ended; while it runs (or after it threw), the last accepted time
};

/// A state event: a root of g(t, x) (sign change in the given direction).
template <class State>
struct StateEvent {
  std::function<double(double, const State&)> g;
  int direction{0};       ///< +1: g rising through 0 only; −1: falling only; 0: both
  bool terminal{false};   ///< stop the integration at the root (e.g. altitude floor)
  std::function<void(double, State*)> on_event;  ///< optional: may change the state
};

/// Dormand–Prince 5(4) (Hairer, Nørsett & Wanner, Solving ODEs I, §II.5 and §II.6: tableau,
/// error estimate, 4th-order dense output), with local extrapolation (the 5th-order solution
/// is propagated), FSAL, and the standard step-size controller
/// h_new = h · clamp(0.9 err^(−1/5), 0.2, 5).
/// The error norm is the RMS of err_i / (atol_i + rtol · max(|x_i|, |x_new,i|)).
/// A derivative that throws std::runtime_error (e.g. RunError) inside a trial step rejects
/// that step (h ÷ 5, as a non-finite error estimate); the exception is rethrown when the
/// step would fall below min_step, and a throw at an accepted state propagates at once.
template <class System, class State>
class DormandPrince54 {
 public:
  DormandPrince54(const System& system, const DormandPrinceOptions& options)
      : system_(system), options_(options) {
    if constexpr (State::RowsAtCompileTime != Eigen::Dynamic) {
      atol_ = State::Constant(options.atol);
    }  // dynamic: sized to the state at Integrate, unless SetAbsoluteTolerance gave one
  }

  /// Per-component absolute tolerances (e.g. metres for positions, radians/s for rates);
  /// a dynamic State's must have the state's size.
  void SetAbsoluteTolerance(const State& atol) { atol_ = atol; }
  /// Adds a state event; returns its index.
  int AddEvent(StateEvent<State> event) {
    events_.push_back(std::move(event));
    return static_cast<int>(events_.size()) - 1;
  }
  /// Times at which a step must end exactly (discontinuities: reefing stage times). The
  /// callback (may be empty) runs there and may change the state.
  void SetStopTimes(std::vector<double> times, std::function<void(double, State*)> on_stop) {
    std::sort(times.begin(), times.end());
    stop_times_ = std::move(times);
    on_stop_ = std::move(on_stop);
  }

  /// Called after each accepted step with the interval it covers, [t_old, t_new] or, when a
  /// root ends it, [t_old, the root's t_before]: DenseOutput gives the solution there (the
  /// peak loads between step ends, core/sequence/load_peaks.h). Empty: none.
  void SetStepObserver(std::function<void(double, double)> on_step) {
    on_step_ = std::move(on_step);
  }

  /// Integrates from (t0, *x) to t_end or a terminal event. observer(t, x) is called at each
  /// of output_times (ascending; those in [t0, t_end] and not past a terminal event) with the
  /// dense-output state, projected: the steps do not stop at output times, so outputs cost
  /// no restarts. An observer that returns bool stops the integration by returning true
  /// (stats.stopped_by_observer; *x is then that output's state and t_final its time).
  /// On exit *x is the state at stats.t_final.
  template <class Observer>
  IntegrationStats Integrate(double t0, State* x, double t_end,
                             const std::vector<double>& output_times, Observer&& observer) {
    IntegrationStats& stats = stats_;
    stats = IntegrationStats{};
    // Calls the observer; true when it asks to stop (only an observer returning bool can).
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
    stats.t_final = t0;  // kept at the last accepted step, so that a throw says how far it got
    State y = *x;
    if constexpr (State::RowsAtCompileTime == Eigen::Dynamic) {
      element_count_ = static_cast<double>(y.size());
      if (atol_.size() != y.size()) atol_ = State::Constant(y.size(), options_.atol);
      for (State& k : k_) k.resize(y.size());
    }
    std::exception_ptr trial_failure;  // the last trial step the derivative refused
    system_(t, y, k_[0]);
    ++stats.rhs_evaluations;
    double h = options_.initial_step > 0.0 ? options_.initial_step
                                           : InitialStep(t, y, t_end, &stats);
    std::vector<double> g_old(events_.size());
    for (std::size_t i = 0; i < events_.size(); ++i) g_old[i] = events_[i].g(t, y);

    // Emit outputs at exactly t0.
    while (next_output < output_times.size() && output_times[next_output] <= t) {
      if (observe(output_times[next_output], y)) return stats;
      ++next_output;
    }

    while (t < t_end) {
      if (stats.accepted_steps + stats.rejected_steps > options_.max_steps) {
        throw core::models::RunError("DormandPrince54: max_steps exceeded");
      }
      double t_target = t_end;
      if (next_stop < stop_times_.size() && stop_times_[next_stop] < t_target) {
        t_target = stop_times_[next_stop];
      }
      h = std::min(h, options_.max_step);
      const double h_free = h;  // the controller's proposal, before shortening onto a target
      bool lands_on_target = false;
      if (t + h >= t_target || t + 1.01 * h >= t_target) {
        h = t_target - t;
        lands_on_target = true;
      }
      if (h < options_.min_step) {
        // A trial the derivative refused all the way down: its failure is the run's.
        if (trial_failure) std::rethrow_exception(trial_failure);
        // A run failure like any other (RunError): rows written so far are kept.
        throw core::models::RunError("DormandPrince54: step underflow at T = " + std::to_string(t) +
                             " s (h = " + std::to_string(h) + " s; the tolerances may be too tight)");
      }

      double err = std::numeric_limits<double>::infinity();
      try {
        err = Step(t, y, h, &stats);
        trial_failure = nullptr;
      } catch (const std::runtime_error&) {
        // A derivative may refuse a trial state far off the solution (a tether table overrun
        // at a stage past a slack→taut event): reject the step like a non-finite error
        // estimate (CVODE's "recoverable" right-hand-side failure).
        trial_failure = std::current_exception();
      }
      if (!(err <= 1.0)) {
        ++stats.rejected_steps;
        const double factor = std::isfinite(err) ? std::max(0.2, 0.9 * std::pow(err, -0.2)) : 0.2;
        h *= factor;
        continue;
      }
      ++stats.accepted_steps;
      const double t_new = lands_on_target ? t_target : t + h;
      t_old_ = t;
      h_ = t_new - t;

      // Events: first sign change in [t, t_new] over all events, located on the dense output.
      int fired = -1;
      double t_event = t_new;
      double t_event_before = t_new;
      for (std::size_t i = 0; i < events_.size(); ++i) {
        const double g_new = events_[i].g(t_new, y_new_);
        if (Crossed(events_[i].direction, g_old[i], g_new)) {
          double before = t_new;
          const double te = LocateRoot(events_[i], g_old[i], g_new, &before);
          if (te < t_event || fired < 0) {
            t_event = te;
            t_event_before = before;
            fired = static_cast<int>(i);
          }
        }
      }

      const double t_reached = fired >= 0 ? t_event : t_new;
      if (on_step_) on_step_(t_old_, fired >= 0 ? t_event_before : t_new);
      while (next_output < output_times.size() && output_times[next_output] <= t_reached &&
             output_times[next_output] <= t_end) {
        const double to = output_times[next_output];
        State yo = (to == t_new && fired < 0) ? y_new_ : DenseOutput(to);
        system_.Project(&yo);
        if (observe(to, yo)) return stats;
        ++next_output;
      }

      bool restart = false;
      if (fired >= 0) {
        y = DenseOutput(t_event);
        system_.Project(&y);
        t = t_event;
        stats.t_final = t;
        stats.events.push_back({t_event, fired, t_event_before});
        if (events_[static_cast<std::size_t>(fired)].on_event) {
          events_[static_cast<std::size_t>(fired)].on_event(t, &y);
        }
        if (events_[static_cast<std::size_t>(fired)].terminal) {
          stats.terminated_by_event = true;
          break;
        }
        restart = true;
      } else {
        y = y_new_;
        system_.Project(&y);
        t = t_new;
        stats.t_final = t;
        if (lands_on_target && next_stop < stop_times_.size() && t == stop_times_[next_stop]) {
          if (on_stop_) on_stop_(t, &y);
          ++next_stop;
          restart = true;
        }
      }
      // FSAL: k7 at the new point is the next step's k1, unless the state was changed
      // (projection changes it only at the level of the norm error, which is kept).
      if (restart) {
        system_(t, y, k_[0]);
        ++stats.rhs_evaluations;
      } else {
        k_[0] = k_[6];
      }
      for (std::size_t i = 0; i < events_.size(); ++i) g_old[i] = events_[i].g(t, y);
      const double factor = err > 0.0 ? std::min(5.0, std::max(0.2, 0.9 * std::pow(err, -0.2)))
                                      : 5.0;
      // A step shortened to land on a target says nothing against the earlier proposal.
      h = lands_on_target ? std::max(h * factor, h_free) : h * factor;
    }
    *x = y;
    stats.t_final = t;
    return stats;
  }

  /// The counts of the last (or current) Integrate call, also after it threw.
  const IntegrationStats& stats() const { return stats_; }

  /// The dense output of the last accepted step at t in [t_old, t_old + h] (4th order).
  State DenseOutput(double t) const {
    const double s = (t - t_old_) / h_;
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
    State dy = State::Zero(y_old_.size());
    for (int i = 0; i < 7; ++i) {
      const double b = kP[i][0] * s + kP[i][1] * s2 + kP[i][2] * s3 + kP[i][3] * s4;
      if (b != 0.0) dy += b * k_[static_cast<std::size_t>(i)];
    }
    return y_old_ + h_ * dy;
  }

 private:
  static bool Crossed(int direction, double g0, double g1) {
    const bool rising = g0 < 0.0 && g1 >= 0.0;
    const bool falling = g0 > 0.0 && g1 <= 0.0;
    return (direction >= 0 && rising) || (direction <= 0 && falling);
  }

  // Illinois false position on the dense output; returns the bracket end past the root, so
  // that the event function has its new sign there and the restart does not re-detect it,
  // and sets *before to the other end (the root itself when g is 0 there).
  double LocateRoot(const StateEvent<State>& event, double g_a, double g_b,
                    double* before) const {
    double a = t_old_, b = t_old_ + h_;
    double fa = g_a, fb = g_b;
    int side = 0;
    for (int iter = 0; iter < 100 && (b - a) > options_.event_time_tolerance; ++iter) {
      double c = b - fb * (b - a) / (fb - fa);
      if (!(c > a && c < b)) c = 0.5 * (a + b);
      const double fc = event.g(c, DenseOutput(c));
      if ((fc < 0.0) == (fb < 0.0) && fc != 0.0) {
        b = c;
        fb = fc;
        if (side == -1) fa *= 0.5;
        side = -1;
      } else {
        a = c;
        fa = fc;
        if (side == +1) fb *= 0.5;
        side = +1;
      }
      if (fc == 0.0) {
        *before = c;
        return c;
      }
    }
    *before = a;
    return b;
  }

  double InitialStep(double t, const State& y, double t_end, IntegrationStats* stats) {
    const State scale = atol_ + options_.rtol * y.cwiseAbs();
    const double d0 = std::sqrt(y.cwiseQuotient(scale).squaredNorm() / element_count_);
    const double d1 = std::sqrt(k_[0].cwiseQuotient(scale).squaredNorm() / element_count_);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, t_end - t);
    State f1 = integrators_internal::WorkVector(y);
    system_(t + h0, State(y + h0 * k_[0]), f1);
    ++stats->rhs_evaluations;
    const double d2 =
        std::sqrt((f1 - k_[0]).cwiseQuotient(scale).squaredNorm() / element_count_) / h0;
    const double dm = std::max(d1, d2);
    const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 0.2);
    return std::min(100.0 * h0, h1);
  }

  // One trial step from (t, y) with k_[0] = f(t, y); fills k_[1..6], y_new_, y_old_; returns
  // the scaled error norm.
  double Step(double t, const State& y, double h, IntegrationStats* stats) {
    y_old_ = y;
    system_(t + kC[1] * h, State(y + h * (kA21 * k_[0])), k_[1]);
    system_(t + kC[2] * h, State(y + h * (kA31 * k_[0] + kA32 * k_[1])), k_[2]);
    system_(t + kC[3] * h, State(y + h * (kA41 * k_[0] + kA42 * k_[1] + kA43 * k_[2])), k_[3]);
    system_(t + kC[4] * h,
            State(y + h * (kA51 * k_[0] + kA52 * k_[1] + kA53 * k_[2] + kA54 * k_[3])), k_[4]);
    system_(t + h,
            State(y + h * (kA61 * k_[0] + kA62 * k_[1] + kA63 * k_[2] + kA64 * k_[3] +
                           kA65 * k_[4])),
            k_[5]);
    y_new_ = y + h * (kB1 * k_[0] + kB3 * k_[2] + kB4 * k_[3] + kB5 * k_[4] + kB6 * k_[5]);
    system_(t + h, y_new_, k_[6]);
    stats->rhs_evaluations += 6;
    const State err = h * (kE1 * k_[0] + kE3 * k_[2] + kE4 * k_[3] + kE5 * k_[4] +
                           kE6 * k_[5] + kE7 * k_[6]);
    const State scale = atol_ + options_.rtol * y.cwiseAbs().cwiseMax(y_new_.cwiseAbs());
    return std::sqrt(err.cwiseQuotient(scale).squaredNorm() / element_count_);
  }

  // The error norm's element count: the fixed size, or the state's at Integrate.
  double element_count_ = static_cast<double>(State::RowsAtCompileTime);
  // Dormand & Prince (1980) tableau.
  static constexpr double kC[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
  static constexpr double kA21 = 1.0 / 5;
  static constexpr double kA31 = 3.0 / 40, kA32 = 9.0 / 40;
  static constexpr double kA41 = 44.0 / 45, kA42 = -56.0 / 15, kA43 = 32.0 / 9;
  static constexpr double kA51 = 19372.0 / 6561, kA52 = -25360.0 / 2187,
                          kA53 = 64448.0 / 6561, kA54 = -212.0 / 729;
  static constexpr double kA61 = 9017.0 / 3168, kA62 = -355.0 / 33, kA63 = 46732.0 / 5247,
                          kA64 = 49.0 / 176, kA65 = -5103.0 / 18656;
  static constexpr double kB1 = 35.0 / 384, kB3 = 500.0 / 1113, kB4 = 125.0 / 192,
                          kB5 = -2187.0 / 6784, kB6 = 11.0 / 84;
  // Error coefficients b − b̂ (b̂: the embedded 4th-order weights).
  static constexpr double kE1 = 71.0 / 57600, kE3 = -71.0 / 16695, kE4 = 71.0 / 1920,
                          kE5 = -17253.0 / 339200, kE6 = 22.0 / 525, kE7 = -1.0 / 40;
  // Dense output: y(t + s h) = y + h Σ_i k_i (P_i0 s + P_i1 s² + P_i2 s³ + P_i3 s⁴)
  // (Hairer's continuous extension, in the power form used by SciPy's RK45).
  static constexpr double kP[7][4] = {
      {1.0, -8048581381.0 / 2820520608.0, 8663915743.0 / 2820520608.0,
       -12715105075.0 / 11282082432.0},
      {0.0, 0.0, 0.0, 0.0},
      {0.0, 131558114200.0 / 32700410799.0, -68118460800.0 / 10900136933.0,
       87487479700.0 / 32700410799.0},
      {0.0, -1754552775.0 / 470086768.0, 14199869525.0 / 1410260304.0,
       -10690763975.0 / 1880347072.0},
      {0.0, 127303824393.0 / 49829197408.0, -318862633887.0 / 49829197408.0,
       701980252875.0 / 199316789632.0},
      {0.0, -282668133.0 / 205662961.0, 2019193451.0 / 616988883.0,
       -1453857185.0 / 822651844.0},
      {0.0, 40617522.0 / 29380423.0, -110615467.0 / 29380423.0, 69997945.0 / 29380423.0}};

  const System& system_;
  DormandPrinceOptions options_;
  State atol_;
  std::vector<StateEvent<State>> events_;
  std::vector<double> stop_times_;
  std::function<void(double, State*)> on_stop_;
  std::function<void(double, double)> on_step_;
  State k_[7];
  State y_old_, y_new_;
  double t_old_{0.0}, h_{1.0};
  IntegrationStats stats_;

 public:
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace drogue::core::numerics
