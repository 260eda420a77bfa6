#include "core/sequence/sequence_runner.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <sstream>
#include <type_traits>

#include "core/models/error.h"
#include "core/multibody/case_1974_run.h"
#include "core/numerics/fixed_step_grid.h"
#include "core/numerics/integrators.h"
#include "core/sequence/apply_actions.h"
#include "core/sequence/drag_area_steps.h"
#include "core/sequence/phase_state.h"
#include "core/sequence/riser_reduction.h"
#include "core/sequence/sequence_work.h"
#include "core/sequence/triggers.h"

using drogue::core::multibody::Case1974InflationBreakpoints;
using drogue::core::models::CheckWorkCount;
using drogue::core::models::ClampLog;
using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::models::FormatCount;
using drogue::core::multibody::HasCase1974Inflation;
using drogue::core::models::InflationState;
using drogue::core::models::InputError;
using drogue::core::numerics::IntegrationStats;
using drogue::core::multibody::LatchCase1974Inflation;
using drogue::core::multibody::Link;
using drogue::core::multibody::LinkLaw;
using drogue::core::multibody::Model;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeInitialState;
using drogue::core::models::OutputIntervalCount;
using drogue::core::numerics::Rk4Step;
using drogue::core::numerics::RunFixedStepGrid;
using drogue::core::models::RunError;
using drogue::core::numerics::StateEvent;
using drogue::core::models::UnpackRigidBody;
using drogue::core::models::kGridSlack;
using drogue::core::multibody::kLatchAtBoundaryWindow;
using drogue::core::models::kMaxWorkLimit;

namespace drogue::core::sequence {

namespace {

constexpr double kNotScheduled = std::numeric_limits<double>::quiet_NaN();
// ArmEvents' mark of a reduced riser's switch back (a slack/taut root, a fast load).
constexpr int kSwitchBack = -2;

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

// The one run loop of every multibody run (sequence cases and the 1974 pair): State is
// Eigen::VectorXd, or the pair's state at its size fixed at compile time (RunSequenceOfSize).
template <class State>
class Runner {
  using Stepper = DormandPrince54<MultibodySystem, State>;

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
      if (o_.integrator == SequenceIntegrator::kRk4) {
        RunFixedStep();
      } else {
        RunPhases();
      }
    } catch (const RowCallbackFailure&) {
      std::rethrow_exception(row_failure_);
    } catch (const RunError& e) {
      result_.end = SequenceEnd::kError;
      result_.error = e.what();
      result_.error_tension_exceeded = e.tension_exceeded;
    } catch (const std::runtime_error& e) {  // InputError at a firing, RunError, …
      result_.end = SequenceEnd::kError;
      result_.error = e.what();
    }
    if (reduced_) {
      result_.final_state = Expanded(x_);
      result_.reduced_spans_s.back()[1] = t_;
    }
    result_.t_final_s = t_;
    result_.peaks = peaks_.peaks();
    if (!reduced_) result_.final_state = Eigen::VectorXd(x_);
    result_.final_state_t_s = t_state_;
    result_.final_inflation = inflation_;
    if (!clamp_.empty()) {
      std::istringstream in(clamp_.Summary());
      for (std::string line; std::getline(in, line);) {
        if (!line.empty()) result_.clamping.push_back(line);
      }
    }
    return result_;
  }

 private:
  double RowTime(long k) const {
    return c_.t0_s + static_cast<double>(k) * c_.output_interval_s;
  }

  // Writes a row; true when SequenceOptions::stop_after_row stops the run there.
  bool Emit(SequenceRow::Kind kind, double t, const State& x, const std::string& event) {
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
    row.event = event;
    if (reduced_) {  // the rows of a reduced phase: the beaded riser on its static shape
      row.system = beaded_system_.get();
      row_x_ = Expanded(x);
      row.x = &row_x_;
    } else if constexpr (std::is_same_v<State, Eigen::VectorXd>) {
      row.x = &x;
    } else {
      row_x_ = x;
      row.x = &row_x_;
    }
    if (o_.link_loads) {
      row.system->CalcLinks(t, *row.x, &row.links);
      peaks_.ObserveLinks(t, row.links, *row.x);
    }
    bool stop = false;
    try {
      on_row_(row);
      stop = o_.stop_after_row && o_.stop_after_row(row);
    } catch (...) {
      row_failure_ = std::current_exception();
      throw RowCallbackFailure{};
    }
    ++result_.rows;
    last_row_t_ = t;
    t_state_ = t;
    return stop;
  }

  // The run ends at a row stop_after_row chose.
  void StopAtRow() { result_.end = SequenceEnd::kStopped; }

  // The phase from t_ on (a drag area step at t_ already at its new value, a canopy stage
  // due at t_ begun).
  // With the 1974 laws (Model::case_1974) the phase's system reads this run's inflation
  // latch and writes its clamping log: it is this run's.
  void StartPhase(PhaseState phase) {
    phase_ = std::move(phase);
    SettleDragAreas(t_, &phase_.nodes, &phase_.model);
    if (phase_.model.case_1974) {
      phase_.model.case_1974->inflation = &inflation_;
      phase_.model.case_1974->clamp = &clamp_;
    }
    system_ = std::make_unique<MultibodySystem>(phase_.model);
    x_ = system_->PackState(phase_.nodes);
    if (o_.link_loads) peaks_.SetSystem(*system_);
    reduced_.reset();
    beaded_system_.reset();
    reducible_.clear();
    settled_since_ = kNotScheduled;
    if (o_.reduce_risers && !phase_.model.case_1974) reducible_ = FindReducibleRisers(phase_);
  }

  // The reduction of the phase's reducible risers (they have settled) from t_ on: the
  // integration goes on with the reduced phase, rows and peaks see the beaded one expanded.
  void ReduceRisers() {
    phase_.nodes = Unpack();
    auto reduced = std::make_unique<ReducedRisers>(phase_, reducible_);
    std::unique_ptr<MultibodySystem> beaded = std::move(system_);
    phase_ = reduced->reduced();
    system_ = std::make_unique<MultibodySystem>(phase_.model);
    x_ = system_->PackState(phase_.nodes);
    reducible_.clear();
    reduced_ = std::move(reduced);
    beaded_system_ = std::move(beaded);
    if (o_.link_loads) peaks_.SetSystem(*beaded_system_);
    result_.reduced_spans_s.push_back({t_, t_final_});
  }

  // Back to the beaded risers at t_ (an event, a line stretch or slack, a fast load).
  void ExpandRisers() {
    const PhaseState beaded = reduced_->Expand(system_->UnpackState(Dynamic()));
    result_.reduced_spans_s.back()[1] = t_;
    StartPhase(beaded);
  }

  // A reduced phase's state as the beaded phase's (its rows, peaks and final state).
  Eigen::VectorXd Expanded(const State& x) const {
    reduced_->ExpandNodes(system_->UnpackState(Eigen::VectorXd(x)), &expanded_nodes_);
    return beaded_system_->PackState(expanded_nodes_);
  }

  // At a row of a beaded phase with reducible risers: true when they have been settled at
  // rows spanning the dwell (RiserReductionCriteria), so that the phase is reduced there.
  bool SettledAtRow(double t, const State& x) {
    if (reducible_.empty()) return false;
    if (!RisersSettled(*system_, reducible_, criteria_, t, Eigen::VectorXd(x))) {
      settled_since_ = kNotScheduled;
      return false;
    }
    if (std::isnan(settled_since_)) settled_since_ = t;
    double dwell = 0.0;
    for (const ReducibleRiser& r : reducible_) {
      dwell = std::max(dwell, criteria_.dwell_transit_times * r.transit_s);
    }
    return t - settled_since_ >= dwell;
  }

  // XPBDI of the 1974 laws at t (a step start with the step `window`, or a segment's end).
  void Latch(double t, double window) {
    LatchCase1974Inflation(phase_.model, system_->layout(), t, window, x_, &inflation_);
  }

  // The first kink or jump of the 1974 drag-area history after t (+inf: none).
  double NextInflationBreakpoint(double t) const {
    for (double b : Case1974InflationBreakpoints(phase_.model, inflation_)) {
      if (b > t) return b;
    }
    return std::numeric_limits<double>::infinity();
  }

  // The phase's node states (for the next phase).
  std::vector<NodeInitialState> Unpack() const { return system_->UnpackState(Dynamic()); }

  // x_ as an Eigen::VectorXd (itself, or a copy in row_x_).
  const Eigen::VectorXd& Dynamic() const {
    if constexpr (std::is_same_v<State, Eigen::VectorXd>) {
      return x_;
    } else {
      row_x_ = x_;
      return row_x_;
    }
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
    return TriggerHolds(f, t, Dynamic());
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
    if (reduced_) ExpandRisers();  // every event acts on the beaded risers
    phase_.nodes = Unpack();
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
  // A reefing cutter that begins a canopy's stage here begins a peak phase "NODE.cutterK".
  void SettleJumps() {
    // Each canopy's stage before the jump, by name: a reduced phase numbers its nodes
    // otherwise, and expanding it (StartPhase) already settles the beaded phase's areas.
    std::map<std::string, int> stage_before;
    for (const Node& n : phase_.model.nodes) stage_before[n.name] = n.aero.canopy.stage;
    PhaseState settled = phase_;
    settled.nodes = Unpack();
    if (!SettleDragAreas(t_, &settled.nodes, &settled.model)) return;
    if (reduced_) {  // a load's jump: back to the beads first
      ExpandRisers();
      settled = phase_;
      settled.nodes = Unpack();
      SettleDragAreas(t_, &settled.nodes, &settled.model);
    }
    std::vector<std::string> cutters;
    for (const Node& n : settled.model.nodes) {
      const int k = n.aero.canopy.stage;
      const auto before = stage_before.find(n.name);
      if (k >= 1 && before != stage_before.end() && k > before->second) {
        cutters.push_back(n.name + ".cutter" + std::to_string(k));
      }
    }
    StartPhase(std::move(settled));
    for (const std::string& name : cutters) peaks_.BeginPhase(name, t_);
  }

  // The 1974 pair's fixed-step run (SequenceIntegrator::kRk4): rk4_steps_per_row steps per
  // output interval, XPBDI latched at each step start, rows on the absolute grid.
  void RunFixedStep() {
    t_ = c_.t0_s;
    peaks_.BeginPhase("", t_);
    StartPhase(InitialPhase(c_));
    result_.phases = 1;
    const long per_row = o_.rk4_steps_per_row;
    const double interval = c_.output_interval_s;
    const double h = interval / static_cast<double>(per_row);
    const long last_row = static_cast<long>(interval_count_);
    const bool stopped = RunFixedStepGrid(
        c_.t0_s, h, interval, per_row, last_row,
        [&](double ts, double step) { Latch(ts, step); },  // XPBDI at step starts, as the listing
        [&](double ts, double step) {
          result_.rhs_evaluations += Rk4Step(*system_, ts, step, &x_);
          ++result_.accepted_steps;
        },
        [&](long k, double t_row) {
          if (k > 0) {
            t_ = t_row;
            t_state_ = t_;
          }
          return Emit(SequenceRow::Kind::kGrid, t_, x_, "");
        });
    if (stopped) return StopAtRow();
    result_.end = SequenceEnd::kEndTime;
  }

  void RunPhases() {
    t_ = c_.t0_s;
    peaks_.BeginPhase("", t_);
    StartPhase(InitialPhase(c_));
    result_.phases = 1;
    // The 1974 laws: XPBDI at T0 (a reefing boundary there), and a row at a segment's end
    // written after the latch there, as a row at TOTRk always was.
    const bool latches = HasCase1974Inflation(phase_.model);
    if (latches) Latch(t_, kLatchAtBoundaryWindow);
    if (Emit(SequenceRow::Kind::kGrid, t_, x_, "")) return StopAtRow();
    long next_row = 1;
    const long last_row = static_cast<long>(interval_count_);
    const double max_steps = std::min(o_.limits.max_steps, kMaxWorkLimit);
    const double max_work = std::min(o_.limits.max_work, kMaxWorkLimit);
    double step_guess = o_.first_step_s;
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
      const double t_seg = std::min({t_final_, t_next_event, NextDragAreaChange(phase_.model, t_),
                                     NextInflationBreakpoint(t_)});
      // The grid rows this segment may write are next_row, next_row + 1, …; a state event
      // can end it before some of them, which the next segment then writes.
      const long first_row = next_row;
      long written_rows = 0;
      const std::vector<double> row_times =
          SegmentRowTimes(t_seg, t_next_event, latches, last_row, &next_row);
      const double state_size = static_cast<double>(system_->state_size());
      Stepper stepper(*system_, SegmentOptions(t_seg, step_guess, max_steps, max_work));
      const std::vector<int> event_of = ArmEvents(&stepper);
      stepper.SetStopTimes(DragAreaKinks(phase_.model, t_, t_seg), {});
      if (o_.link_loads) {
        stepper.SetStepObserver([&](double t0, double t1) {
          peaks_.ObserveStep(t0, t1, [&](double t) {
            Eigen::VectorXd y = stepper.DenseOutput(t);
            system_->Project(&y);
            return reduced_ ? Expanded(y) : y;
          });
        });
      }
      const double t_start = t_;
      IntegrationStats st;
      try {
        st = stepper.Integrate(t_, &x_, t_seg, row_times, [&](double t_row, const State& xs) {
          // The latest state known, should a later step fail (Integrate reads x_ only on
          // entry and writes it on exit).
          t_ = t_row;
          x_ = xs;
          ++written_rows;
          if (Emit(SequenceRow::Kind::kGrid, t_row, xs, "")) return true;
          reduce_now_ = SettledAtRow(t_row, xs);
          return reduce_now_;
        });
      } catch (const std::runtime_error&) {
        Count(stepper.stats(), state_size);
        t_ = std::max(t_, stepper.stats().t_final);  // the failure's time, not the last row's
        CheckLimits(max_steps, max_work);  // a limit reached is the failure's cause
        throw;
      }
      Count(st, state_size);
      t_ = st.t_final;
      if (st.stopped_by_observer && !reduce_now_) return StopAtRow();  // x_ is that row's state
      if (written_rows < static_cast<long>(row_times.size()) || st.t_final < t_seg) {
        next_row = first_row + written_rows;  // ended early: hand the rest to the next segment
      }
      if (o_.carry_step && !st.terminated_by_event && st.accepted_steps > 0) {
        step_guess = (t_seg - t_start) / static_cast<double>(st.accepted_steps);
      }
      t_state_ = t_;
      if (latches && !st.terminated_by_event) Latch(t_, kLatchAtBoundaryWindow);  // XPBDI at TOTRk
      if (!x_.allFinite()) {
        std::ostringstream msg;
        msg.precision(12);
        msg << "state became non-finite at T = " << t_ << " s";
        throw RunError(msg.str());
      }
      if (reduce_now_) {  // stopped at the row where the risers settled
        reduce_now_ = false;
        ReduceRisers();
        continue;
      }
      if (st.terminated_by_event) {
        // The earliest root; every trigger that holds there fires at the loop's top, in the
        // case's order (equal roots together), the later ones on the next phase.
        const IntegrationStats::EventRecord& root = st.events.back();
        if (event_of[static_cast<std::size_t>(root.index)] == kSwitchBack) {
          ExpandRisers();
          continue;
        }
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
        if (latches && next_row <= last_row && RowTime(next_row) == t_seg &&
            t_seg < t_next_event) {
          ++next_row;
          if (Emit(SequenceRow::Kind::kGrid, t_, x_, "")) return StopAtRow();
        }
      }
    }
    if (last_row_t_ != t_) Emit(SequenceRow::Kind::kEnd, t_, x_, "");
    result_.end = SequenceEnd::kEndTime;
  }

  // The grid times from row *next_row on that the segment to t_seg writes (advancing
  // *next_row past them). A grid time at a scheduled event's time (within the grid slack:
  // 3 × 0.1 is not 0.3) is written as the event's two rows; with the 1974 latch (`latches`) a
  // row at the segment's end is written after it (not here).
  std::vector<double> SegmentRowTimes(double t_seg, double t_next_event, bool latches,
                                      long last_row, long* next_row) const {
    const double slack = kGridSlack * c_.output_interval_s;
    std::vector<double> row_times;
    while (*next_row <= last_row) {
      const double t_row = RowTime(*next_row);
      if (t_seg == t_next_event && std::abs(t_row - t_seg) <= slack) {
        ++*next_row;
      } else if (t_row < t_seg || (t_row == t_seg && t_seg < t_next_event && !latches)) {
        row_times.push_back(t_row);
        ++*next_row;
      } else {
        break;
      }
    }
    return row_times;
  }

  // DP5(4)'s settings for the segment from t_ to t_seg: the tolerances, the steps and work
  // left of the run's limits, the first step (`step_guess` > 0; else Hairer's heuristic).
  DormandPrinceOptions SegmentOptions(double t_seg, double step_guess, double max_steps,
                                      double max_work) const {
    DormandPrinceOptions dpo;
    dpo.rtol = o_.rtol;
    dpo.atol = o_.atol;
    if (o_.max_step_s > 0.0) dpo.max_step = o_.max_step_s;
    dpo.event_time_tolerance = o_.event_time_tolerance_s;
    const double used = static_cast<double>(result_.accepted_steps + result_.rejected_steps);
    const double state_size = static_cast<double>(system_->state_size());
    dpo.max_steps = static_cast<long>(
        std::max(0.0, std::min(max_steps - used, (max_work - work_) / state_size)));
    if (step_guess > 0.0) dpo.initial_step = std::min(step_guess, t_seg - t_);
    return dpo;
  }

  // The phase's events on the stepper: every unfired state trigger it can fire (terminal),
  // the floor (terminal), the 1974 tether's slack/taut roots (not terminal). Returns the
  // sequence event of each terminal one in AddEvent order (−1: the floor).
  std::vector<int> ArmEvents(Stepper* stepper) const {
    std::vector<int> event_of;
    for (std::size_t i = 0; i < c_.events.size(); ++i) {
      TriggerFunction f;
      if (fired_[i] || !MakeTriggerFunction(c_.events[i].trigger, *system_, phase_, &f)) {
        continue;
      }
      StateEvent<State> e;
      if constexpr (std::is_same_v<State, Eigen::VectorXd>) {
        e.g = f.g;
      } else {
        e.g = [g = f.g](double t, const State& x) { return g(t, Eigen::VectorXd(x)); };
      }
      e.direction = f.direction;
      e.terminal = true;  // the event changes the model: the phase ends there
      stepper->AddEvent(std::move(e));
      event_of.push_back(static_cast<int>(i));
    }
    StateEvent<State> floor;
    const int iz = system_->layout().offset(0) + 2;  // the first node's altitude
    const double z_floor = c_.floor_altitude_m;
    floor.g = [iz, z_floor](double, const State& x) { return x[iz] - z_floor; };
    floor.direction = -1;
    floor.terminal = true;
    stepper->AddEvent(std::move(floor));
    event_of.push_back(-1);
    if (reduced_) AddSwitchBackEvents(stepper, &event_of);
    AddSlackTautEvents(stepper);
    return event_of;
  }

  // A reduced phase's ends (docs/riser.md): the line stretch or slack of any link joined to
  // a reduced riser (L² − L0² through 0: a snatch, or the riser going slack), and a reduced riser's load changing within a few
  // transit times (g = load_change·T − transit_times·τ·|Ṫ| falling through 0).
  void AddSwitchBackEvents(Stepper* stepper, std::vector<int>* event_of) const {
    const MultibodySystem* s = system_.get();
    std::vector<int> ends;
    for (const ReducibleRiser& r : reduced_->risers()) {
      const int l = FindLink(s->model(), r.name);
      const Link& link = s->model().links[static_cast<std::size_t>(l)];
      ends.insert(ends.end(), {link.a.node, link.b.node});
    }
    for (int l : FindJoinedLinks(s->model(), ends)) {
      StateEvent<State> stretch;
      stretch.g = [s, l](double t, const State& x) {
        return s->CalcLinkStretchFunction(t, Eigen::VectorXd(x), l);
      };
      stretch.terminal = true;
      stepper->AddEvent(std::move(stretch));
      event_of->push_back(kSwitchBack);
    }
    for (const ReducibleRiser& r : reduced_->risers()) {
      const int l = FindLink(s->model(), r.name);
      const double horizon = criteria_.transit_times * r.transit_s;
      const double share = criteria_.load_change;
      StateEvent<State> fast;
      fast.g = [s, l, horizon, share](double t, const State& xs) {
        const Eigen::VectorXd x(xs);
        return share * s->CalcLink(t, x, l).tension_N - horizon * std::abs(CalcTensionRate(*s, l, t, x));
      };
      fast.direction = -1;
      fast.terminal = true;
      stepper->AddEvent(std::move(fast));
      event_of->push_back(kSwitchBack);
    }
  }

  // After a failed segment: a RunError naming the limit when the run's steps or work passed it.
  void CheckLimits(double max_steps, double max_work) const {
    if (static_cast<double>(result_.accepted_steps + result_.rejected_steps) > max_steps) {
      throw RunError(o_.run_label + " took more than " + FormatCount(max_steps) +
                     " steps by T = " + FormatCount(t_) +
                     " s (the limit): raise it with --max-steps");
    }
    if (work_ > max_work) {
      throw RunError(o_.run_label + " took more than " + FormatCount(max_work) +
                     " state-steps (steps × state size) by T = " + FormatCount(t_) +
                     " s (the limit): raise it with --max-work");
    }
  }

  // The 1974 tether's slack/taut transitions (a kink of the tension): the step restarts at
  // each root of L² − L0² (not terminal).
  void AddSlackTautEvents(Stepper* stepper) const {
    const Model& model = system_->model();
    for (const Link& link : model.links) {
      if (link.law.form != LinkLaw::Form::kCase1974) continue;
      StateEvent<State> stretch;
      const int oa = system_->layout().offset(link.a.node);
      const int ob = system_->layout().offset(link.b.node);
      stretch.g = [oa, ob, &link](double, const State& xs) {
        const auto ka = UnpackRigidBody<double>(xs, oa);
        const auto kb = UnpackRigidBody<double>(xs, ob);
        const Eigen::Vector3d p = kb.PointPosition(link.b.p_BcmQ_B) - ka.PointPosition(link.a.p_BcmQ_B);
        const double l0 = link.law.rest_length_m;
        return p.squaredNorm() - l0 * l0;
      };
      stepper->AddEvent(stretch);
    }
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
  double t_state_ = 0.0;          // [s] the time of the last state known (a row, a segment end)
  mutable Eigen::VectorXd row_x_;  // a fixed-size x_ as Eigen::VectorXd (rows, triggers)
  InflationState inflation_;       // the 1974 laws' latch (Model::case_1974), this run's
  ClampLog clamp_;                 // the 1974 laws' table-edge clamping, this run's
  SequenceResult result_;
  double work_ = 0.0;  // state-steps so far (WorkLimits::max_work)
  std::exception_ptr row_failure_;
  PeakTracker peaks_;
  // The reduction of settled risers (riser_reduction.h): the present beaded phase's
  // reducible risers and since when they are settled; in a reduced phase, the reduction and
  // the beaded phase's system (rows, peaks).
  RiserReductionCriteria criteria_;
  std::vector<ReducibleRiser> reducible_;
  double settled_since_ = kNotScheduled;
  bool reduce_now_ = false;
  std::unique_ptr<ReducedRisers> reduced_;
  std::unique_ptr<MultibodySystem> beaded_system_;
  mutable std::vector<NodeInitialState> expanded_nodes_;  // Expanded's scratch
  // (t, x) at the near bracket end of the root that ended the last segment, until the first
  // event there fires.
  std::optional<std::pair<double, State>> before_root_;
};

}  // namespace

namespace {

// What a fixed-step run cannot do (nothing is located): InputError naming it.
void CheckFixedStep(const SequenceCase& sequence, const SequenceOptions& options) {
  if (options.integrator != SequenceIntegrator::kRk4) return;
  const std::string why = ": the RK4 run locates nothing (DP5(4) does)";
  if (options.rk4_steps_per_row < 1) {
    throw InputError("RK4: " + std::to_string(options.rk4_steps_per_row) +
                     " steps per output interval (at least 1)");
  }
  if (!sequence.events.empty()) throw InputError("RK4: the case has events" + why);
  if (sequence.floor_altitude_m > -1e30) throw InputError("RK4: the case has a floor altitude" + why);
  if (std::isfinite(NextDragAreaChange(sequence.initial, sequence.t0_s))) {
    throw InputError("RK4: a body's drag area changes during the run" + why);
  }
}

template <class State>
SequenceResult RunSequenceAs(const SequenceCase& sequence, const SequenceOptions& options,
                             const SequenceRowCallback& on_row) {
  ValidateSequence(sequence);
  CheckFixedStep(sequence, options);
  const double rows = OutputIntervalCount(sequence.t0_s, sequence.t_end_s,
                                          sequence.output_interval_s) + 1.0;
  std::ostringstream inputs;
  inputs << "t_end = " << FormatCount(sequence.t_end_s) << " s, t0 = "
         << FormatCount(sequence.t0_s) << " s, output interval = "
         << FormatCount(sequence.output_interval_s) << " s";
  CheckWorkCount(rows, options.limits.max_rows, "output rows", inputs.str(), "--max-rows");
  CheckSequenceWork(sequence, options.limits);
  Runner<State> runner(sequence, options, on_row);
  return runner.Run();
}

}  // namespace

SequenceResult RunSequence(const SequenceCase& sequence, const SequenceOptions& options,
                           const SequenceRowCallback& on_row) {
  return RunSequenceAs<Eigen::VectorXd>(sequence, options, on_row);
}

template <int N>
SequenceResult RunSequenceOfSize(const SequenceCase& sequence, const SequenceOptions& options,
                                 const SequenceRowCallback& on_row) {
  return RunSequenceAs<Eigen::Matrix<double, N, 1>>(sequence, options, on_row);
}
template SequenceResult RunSequenceOfSize<13>(const SequenceCase&, const SequenceOptions&,
                                              const SequenceRowCallback&);
template SequenceResult RunSequenceOfSize<26>(const SequenceCase&, const SequenceOptions&,
                                              const SequenceRowCallback&);

}  // namespace drogue::core::sequence
