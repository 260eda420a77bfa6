#include "core/sequence/sequence_runner.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <sstream>

#include "core/models/error.h"
#include "core/numerics/integrators.h"
#include "core/sequence/apply_actions.h"
#include "core/sequence/drag_area_steps.h"
#include "core/sequence/phase_state.h"
#include "core/sequence/sequence_work.h"
#include "core/sequence/triggers.h"

namespace drogue::core::multibody {

namespace {

using State = Eigen::VectorXd;
using Stepper = DormandPrince54<MultibodySystem, State>;

constexpr double kNotScheduled = std::numeric_limits<double>::quiet_NaN();

// Carries an exception of the row callback past the integrator (which treats a
// std::runtime_error inside a trial step as a refused step): not a std::exception.
struct RowCallbackFailure {};

// The bodies whose loads the peaks follow: every node but the riser beads ("R/bead<i>").
std::vector<std::string> ListSequenceBodies(const SequenceCase& c) {
  std::vector<std::string> bodies;
  for (std::string& n : ListSequenceNames(c).nodes) {
    if (n.find('/') == std::string::npos) bodies.push_back(std::move(n));
  }
  return bodies;
}

class Runner {
 public:
  Runner(const SequenceCase& c, const SequenceOptions& o, const SequenceRowCallback& on_row)
      : c_(c), o_(o), on_row_(on_row), fired_(c.events.size(), false),
        scheduled_(c.events.size(), kNotScheduled), peaks_(ListSequenceNames(c).links, ListSequenceBodies(c)) {
    interval_count_ = OutputIntervalCount(c.t0_s, c.t_end_s, c.output_interval_s);
    t_final_ = std::max(c.t_end_s, RowTime(static_cast<long>(interval_count_)));
    for (std::size_t i = 0; i < c.events.size(); ++i) {
      if (c.events[i].trigger.kind == Trigger::Kind::kTime) {
        scheduled_[i] = c.events[i].trigger.value;
      }
    }
  }

  SequenceResult Run() {
    try {
      RunPhases();
    } catch (const RowCallbackFailure&) {
      std::rethrow_exception(row_failure_);
    } catch (const std::runtime_error& e) {  // InputError at a firing, RunError, …
      result_.end = SequenceEnd::kError;
      result_.error = e.what();
    }
    result_.t_final_s = t_;
    result_.peaks = peaks_.peaks();
    return result_;
  }

 private:
  double RowTime(long k) const {
    return c_.t0_s + static_cast<double>(k) * c_.output_interval_s;
  }

  void Emit(SequenceRow::Kind kind, double t, const State& x, const std::string& event) {
    if (!x.allFinite()) {
      std::ostringstream msg;
      msg.precision(12);
      msg << "state became non-finite at T = " << t << " s";
      throw RunError(msg.str());
    }
    SequenceRow row;
    row.kind = kind;
    row.t_s = t;
    row.system = system_.get();
    row.x = &x;
    row.event = event;
    const int n_links = static_cast<int>(system_->model().links.size());
    row.links.reserve(static_cast<std::size_t>(n_links));
    for (int i = 0; i < n_links; ++i) row.links.push_back(system_->CalcLink(t, x, i));
    peaks_.ObserveLinks(t, row.links, x);
    try {
      on_row_(row);
    } catch (...) {
      row_failure_ = std::current_exception();
      throw RowCallbackFailure{};
    }
    ++result_.rows;
    last_row_t_ = t;
  }

  // The phase from t_ on (a drag area step at t_ already at its new value, a canopy stage
  // due at t_ begun).
  void StartPhase(PhaseState phase) {
    phase_ = std::move(phase);
    SettleDragAreas(t_, &phase_.nodes, &phase_.model);
    system_ = std::make_unique<MultibodySystem>(phase_.model);
    x_ = system_->PackState(phase_.nodes);
    peaks_.SetSystem(*system_);
  }

  // Whether event i is due at t on the present phase: its scheduled time is reached, or its
  // state trigger holds (a root located at t, or already past when the phase began).
  bool IsDue(std::size_t i, double t) const {
    if (fired_[i]) return false;
    if (scheduled_[i] <= t) return true;
    TriggerFunction f;
    if (!IsStateTrigger(c_.events[i].trigger) ||
        !MakeTriggerFunction(c_.events[i].trigger, *system_, phase_, &f)) {
      return false;
    }
    return TriggerHolds(f, t, x_);
  }

  // Fires, in the case's order, every event due at t_, each judged on the model the events
  // fired before it left (one that removed its node or link stops it); an `after` event of
  // delay 0 follows its cause. Each event fires at most once and `after` cycles are refused
  // by ValidateSequence, so this ends after at most events.size() firings.
  void FireDue() {
    for (;;) {
      int due = -1;
      for (std::size_t i = 0; i < c_.events.size() && due < 0; ++i) {
        if (IsDue(i, t_)) due = static_cast<int>(i);
      }
      if (due < 0) return;
      Fire(due, t_);
    }
  }

  // The earliest unfired scheduled time after t (+inf: none).
  double NextScheduled(double t) const {
    double next = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < scheduled_.size(); ++i) {
      if (!fired_[i] && scheduled_[i] > t) next = std::min(next, scheduled_[i]);
    }
    return next;
  }

  void Fire(int index, double t) {
    const Event& event = c_.events[static_cast<std::size_t>(index)];
    if (before_root_) {  // the first event at a located root: the state just before it
      Emit(SequenceRow::Kind::kBeforeEvent, before_root_->first, before_root_->second, event.name);
      before_root_.reset();
    } else {
      Emit(SequenceRow::Kind::kBeforeEvent, t, x_, event.name);
    }
    phase_.nodes = system_->UnpackState(x_);
    try {
      StartPhase(ApplyEvent(phase_, event, t));
    } catch (const InputError& e) {  // fits the listed order (validated), not this one
      throw RunError("at T = " + FormatCount(t) + " s: " + e.what());
    }
    fired_[static_cast<std::size_t>(index)] = true;
    peaks_.BeginPhase(event.name, t);
    ++result_.phases;
    result_.events.push_back({event.name, t, DescribeTrigger(event.trigger)});
    for (std::size_t j = 0; j < c_.events.size(); ++j) {
      const Trigger& tr = c_.events[j].trigger;
      if (!fired_[j] && tr.kind == Trigger::Kind::kAfterEvent && tr.event == event.name) {
        scheduled_[j] = t + tr.delay_s;
      }
    }
    Emit(SequenceRow::Kind::kEvent, t, x_, event.name);
  }

  // The first node's c.g. at or below the floor (ValidateSequence puts the start above it).
  bool FloorReached() const {
    return t_ > c_.t0_s && x_[system_->layout().offset(0) + 2] <= c_.floor_altitude_m;
  }

  // At a drag area jump or a canopy stage's start (a segment end): the same phase from here
  // with the new value.
  void SettleJumps() {
    PhaseState settled = phase_;
    settled.nodes = system_->UnpackState(x_);
    if (!SettleDragAreas(t_, &settled.nodes, &settled.model)) return;
    StartPhase(std::move(settled));
  }

  void RunPhases() {
    t_ = c_.t0_s;
    peaks_.BeginPhase("", t_);
    StartPhase(InitialPhase(c_));
    result_.phases = 1;
    Emit(SequenceRow::Kind::kGrid, t_, x_, "");
    long next_row = 1;
    const long last_row = static_cast<long>(interval_count_);
    const double max_steps = std::min(o_.limits.max_steps, kMaxWorkLimit);
    const double max_work = std::min(o_.limits.max_work, kMaxWorkLimit);
    const double slack = kGridSlack * c_.output_interval_s;
    for (;;) {
      FireDue();
      before_root_.reset();
      if (FloorReached()) {  // an event at the floor's root stopped the step first
        Emit(SequenceRow::Kind::kEnd, t_, x_, "");
        result_.end = SequenceEnd::kFloor;
        return;
      }
      if (t_ >= t_final_) break;
      const double t_next_event = NextScheduled(t_);
      const double t_seg =
          std::min({t_final_, t_next_event, NextDragAreaChange(phase_.model, t_)});
      // The grid rows this segment may write are next_row, next_row + 1, …; a state event
      // can end it before some of them, which the next segment then writes.
      const long first_row = next_row;
      long written_rows = 0;
      // A grid time at a scheduled event's time (within the grid slack: 3 × 0.1 is not 0.3)
      // is written as the event's two rows.
      std::vector<double> row_times;
      while (next_row <= last_row) {
        const double t_row = RowTime(next_row);
        if (t_seg == t_next_event && std::abs(t_row - t_seg) <= slack) {
          ++next_row;
        } else if (t_row < t_seg || (t_row == t_seg && t_seg < t_next_event)) {
          row_times.push_back(t_row);
          ++next_row;
        } else {
          break;
        }
      }
      DormandPrinceOptions dpo;
      dpo.rtol = o_.rtol;
      dpo.atol = o_.atol;
      if (o_.max_step_s > 0.0) dpo.max_step = o_.max_step_s;
      dpo.event_time_tolerance = o_.event_time_tolerance_s;
      const double used = static_cast<double>(result_.accepted_steps + result_.rejected_steps);
      const double state_size = static_cast<double>(system_->state_size());
      dpo.max_steps = static_cast<long>(
          std::max(0.0, std::min(max_steps - used, (max_work - work_) / state_size)));
      Stepper stepper(*system_, dpo);
      std::vector<int> event_of;  // the sequence event of each integrator event; −1: floor
      for (std::size_t i = 0; i < c_.events.size(); ++i) {
        TriggerFunction f;
        if (fired_[i] || !MakeTriggerFunction(c_.events[i].trigger, *system_, phase_, &f)) {
          continue;
        }
        StateEvent<State> e;
        e.g = f.g;
        e.direction = f.direction;
        e.terminal = true;  // the event changes the model: the phase ends there
        stepper.AddEvent(std::move(e));
        event_of.push_back(static_cast<int>(i));
      }
      {
        StateEvent<State> floor;
        const int iz = system_->layout().offset(0) + 2;  // the first node's altitude
        const double z_floor = c_.floor_altitude_m;
        floor.g = [iz, z_floor](double, const State& x) { return x[iz] - z_floor; };
        floor.direction = -1;
        floor.terminal = true;
        stepper.AddEvent(std::move(floor));
        event_of.push_back(-1);
      }
      stepper.SetStopTimes(DragAreaKinks(phase_.model, t_, t_seg), {});
      stepper.SetStepObserver([&](double t0, double t1) {
        peaks_.ObserveStep(t0, t1, [&](double t) {
          State y = stepper.DenseOutput(t);
          system_->Project(&y);
          return y;
        });
      });
      IntegrationStats st;
      try {
        st = stepper.Integrate(t_, &x_, t_seg, row_times, [&](double t_row, const State& xs) {
          t_ = t_row;
          ++written_rows;
          Emit(SequenceRow::Kind::kGrid, t_row, xs, "");
        });
      } catch (const std::runtime_error&) {
        Count(stepper.stats(), state_size);
        t_ = std::max(t_, stepper.stats().t_final);  // the failure's time, not the last row's
        if (static_cast<double>(result_.accepted_steps + result_.rejected_steps) > max_steps) {
          throw RunError("the sequence run took more than " + FormatCount(max_steps) +
                         " steps by T = " + FormatCount(t_) +
                         " s (the limit): raise it with --max-steps");
        }
        if (work_ > max_work) {
          throw RunError("the sequence run took more than " + FormatCount(max_work) +
                         " state-steps (steps × state size) by T = " + FormatCount(t_) +
                         " s (the limit): raise it with --max-work");
        }
        throw;
      }
      Count(st, state_size);
      t_ = st.t_final;
      if (written_rows < static_cast<long>(row_times.size()) || st.t_final < t_seg) {
        next_row = first_row + written_rows;  // ended early: hand the rest to the next segment
      }
      if (!x_.allFinite()) {
        std::ostringstream msg;
        msg.precision(12);
        msg << "state became non-finite at T = " << t_ << " s";
        throw RunError(msg.str());
      }
      if (st.terminated_by_event) {
        // The earliest root; every trigger that holds there fires at the loop's top, in the
        // case's order (equal roots together), the later ones on the next phase.
        const IntegrationStats::EventRecord& root = st.events.back();
        if (event_of[static_cast<std::size_t>(root.index)] < 0) {
          Emit(SequenceRow::Kind::kEnd, t_, x_, "");
          result_.end = SequenceEnd::kFloor;
          return;
        }
        State before = stepper.DenseOutput(root.t_before);
        system_->Project(&before);
        before_root_.emplace(root.t_before, std::move(before));
      } else {
        SettleJumps();
      }
    }
    if (last_row_t_ != t_) Emit(SequenceRow::Kind::kEnd, t_, x_, "");
    result_.end = SequenceEnd::kEndTime;
  }

  void Count(const IntegrationStats& st, double state_size) {
    result_.accepted_steps += st.accepted_steps;
    result_.rejected_steps += st.rejected_steps;
    result_.rhs_evaluations += st.rhs_evaluations;
    work_ += static_cast<double>(st.accepted_steps + st.rejected_steps) * state_size;
  }

  const SequenceCase& c_;
  const SequenceOptions& o_;
  const SequenceRowCallback& on_row_;
  std::vector<bool> fired_;
  std::vector<double> scheduled_;  // [s] kTime / kAfterEvent firing times; NaN: not yet
  double interval_count_ = 0.0;
  double t_final_ = 0.0;
  double t_ = 0.0;
  double last_row_t_ = std::numeric_limits<double>::quiet_NaN();
  PhaseState phase_;
  std::unique_ptr<MultibodySystem> system_;
  State x_;
  SequenceResult result_;
  double work_ = 0.0;  // state-steps so far (WorkLimits::max_work)
  std::exception_ptr row_failure_;
  PeakTracker peaks_;
  // (t, x) at the near bracket end of the root that ended the last segment, until the first
  // event there fires.
  std::optional<std::pair<double, State>> before_root_;
};

}  // namespace

SequenceResult RunSequence(const SequenceCase& sequence, const SequenceOptions& options,
                           const SequenceRowCallback& on_row) {
  ValidateSequence(sequence);
  const double rows = OutputIntervalCount(sequence.t0_s, sequence.t_end_s,
                                          sequence.output_interval_s) + 1.0;
  std::ostringstream inputs;
  inputs << "t_end = " << FormatCount(sequence.t_end_s) << " s, t0 = "
         << FormatCount(sequence.t0_s) << " s, output interval = "
         << FormatCount(sequence.output_interval_s) << " s";
  CheckWorkCount(rows, options.limits.max_rows, "output rows", inputs.str(), "--max-rows");
  CheckSequenceWork(sequence, options.limits);
  Runner runner(sequence, options, on_row);
  return runner.Run();
}

}  // namespace drogue::core::multibody
