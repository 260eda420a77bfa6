#include "core/sequence/sequence_validation.h"

#include <cmath>
#include <functional>
#include <set>
#include <sstream>

#include "core/models/error.h"
#include "core/multibody/multibody_system.h"
#include "core/sequence/apply_actions.h"
#include "core/sequence/phase_state.h"

using drogue::core::models::InputError;
using drogue::core::multibody::Link;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;

namespace drogue::core::sequence {

namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

[[noreturn]] void FailEvent(const Event& e, const std::string& what) {
  throw InputError("event '" + e.name + "': " + what);
}

void CheckTimes(const SequenceCase& c) {
  if (!std::isfinite(c.t0_s)) throw InputError("sequence: t0 = " + Num(c.t0_s) + " s is not finite");
  if (!(std::isfinite(c.t_end_s) && c.t_end_s > c.t0_s)) {
    throw InputError("sequence: t_end = " + Num(c.t_end_s) + " s (must be finite and after t0 = " +
                     Num(c.t0_s) + " s)");
  }
  if (!(std::isfinite(c.output_interval_s) && c.output_interval_s > 0.0)) {
    throw InputError("sequence: output interval = " + Num(c.output_interval_s) +
                     " s (must be finite and > 0)");
  }
  if (std::isnan(c.floor_altitude_m)) throw InputError("sequence: floor altitude is NaN");
  if (c.initial.nodes.empty()) throw InputError("sequence: no bodies (a run needs at least one)");
  if (c.initial_state.size() != c.initial.nodes.size()) {
    throw InputError("sequence: " + std::to_string(c.initial_state.size()) +
                     " initial states for " + std::to_string(c.initial.nodes.size()) + " nodes");
  }
  // The floor is a falling crossing of the first body's altitude: from at or below it, it
  // would never fire and the run would pass through the floor silently.
  const double z0 = c.initial_state.front().p_IBcm_I.z();
  if (!(c.floor_altitude_m < z0)) {
    throw InputError("sequence: floor_altitude = " + Num(c.floor_altitude_m) +
                     " m is not below the start altitude " + Num(z0) + " m of the first body '" +
                     c.initial.nodes.front().name + "' (the run ends when it falls to the floor)");
  }
}

int FindEvent(const SequenceCase& c, const std::string& name) {
  for (std::size_t i = 0; i < c.events.size(); ++i) {
    if (c.events[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void CheckTrigger(const SequenceCase& c, const Event& e) {
  const Trigger& t = e.trigger;
  switch (t.kind) {
    case Trigger::Kind::kTime:
      if (!(std::isfinite(t.value) && t.value >= c.t0_s)) {
        FailEvent(e, "time trigger at " + Num(t.value) + " s (must be finite and ≥ t0 = " +
                         Num(c.t0_s) + " s)");
      }
      break;
    case Trigger::Kind::kAltitude:
      if (!std::isfinite(t.value)) FailEvent(e, "altitude trigger value " + Num(t.value) + " m");
      if (t.node.empty()) FailEvent(e, "altitude trigger without a node");
      break;
    case Trigger::Kind::kDynamicPressure:
      if (!(std::isfinite(t.value) && t.value >= 0.0)) {
        FailEvent(e, "dynamic pressure trigger value " + Num(t.value) +
                         " Pa (must be finite and ≥ 0)");
      }
      if (t.direction != 1 && t.direction != -1) {
        FailEvent(e, "dynamic pressure trigger direction " + std::to_string(t.direction) +
                         " (must be +1 rising or -1 falling)");
      }
      if (t.node.empty()) FailEvent(e, "dynamic pressure trigger without a node");
      break;
    case Trigger::Kind::kLinkStretch:
      if (t.link.empty()) FailEvent(e, "link stretch trigger without a link");
      break;
    case Trigger::Kind::kAfterEvent:
      if (!(std::isfinite(t.delay_s) && t.delay_s >= 0.0)) {
        FailEvent(e, "delay " + Num(t.delay_s) + " s (must be finite and ≥ 0)");
      }
      if (t.event == e.name) FailEvent(e, "fires after itself");
      if (FindEvent(c, t.event) < 0) FailEvent(e, "fires after unknown event '" + t.event + "'");
      break;
  }
}

// Each kAfterEvent chain must reach an event of another trigger: a cycle never fires.
void CheckNoCycle(const SequenceCase& c) {
  for (const Event& start : c.events) {
    std::set<std::string> seen{start.name};
    std::string chain = start.name;
    const Event* e = &start;
    while (e->trigger.kind == Trigger::Kind::kAfterEvent) {
      e = &c.events[static_cast<std::size_t>(FindEvent(c, e->trigger.event))];
      chain += " -> " + e->name;
      if (!seen.insert(e->name).second) {
        throw InputError("events fire after each other in a cycle, so none of them fires: " +
                         chain);
      }
    }
  }
}

// The trigger's node or link exists in `phase` (the events listed before it applied).
void CheckTriggerNames(const Event& e, const PhaseState& phase) {
  const Trigger& t = e.trigger;
  if ((t.kind == Trigger::Kind::kAltitude || t.kind == Trigger::Kind::kDynamicPressure) &&
      FindNode(phase.model, t.node) < 0) {
    FailEvent(e, "trigger on unknown node '" + t.node + "'");
  }
  if (t.kind == Trigger::Kind::kLinkStretch && FindLink(phase.model, t.link) < 0 &&
      FindRiser(phase, t.link) < 0) {
    FailEvent(e, "trigger on unknown link '" + t.link + "'");
  }
}

}  // namespace

void ForEachSequencePhase(const SequenceCase& c,
                          const std::function<void(const PhaseState&)>& visit) {
  PhaseState phase = InitialPhase(c);
  try {
    const MultibodySystem check(phase.model);
  } catch (const InputError& err) {
    throw InputError(std::string("sequence: the initial model: ") + err.what());
  }
  visit(phase);
  for (const Event& e : c.events) {
    CheckTriggerNames(e, phase);
    phase = ApplyEvent(phase, e, c.t0_s);
    try {
      const MultibodySystem check(phase.model);
    } catch (const InputError& err) {
      FailEvent(e, std::string("the model after it: ") + err.what());
    }
    visit(phase);
  }
}

void ValidateSequence(const SequenceCase& sequence) {
  CheckTimes(sequence);
  std::set<std::string> names;
  for (const Event& e : sequence.events) {
    if (e.name.empty()) throw InputError("sequence: an event without a name");
    if (!names.insert(e.name).second) throw InputError("sequence: two events named '" + e.name + "'");
  }
  for (const Event& e : sequence.events) CheckTrigger(sequence, e);
  CheckNoCycle(sequence);
  ForEachSequencePhase(sequence, [](const PhaseState&) {});
}

SequenceNames ListSequenceNames(const SequenceCase& sequence) {
  SequenceNames out;
  std::set<std::string> nodes, links;
  ForEachSequencePhase(sequence, [&](const PhaseState& phase) {
    for (const Node& n : phase.model.nodes) {
      if (nodes.insert(n.name).second) out.nodes.push_back(n.name);
    }
    for (const Link& l : phase.model.links) {
      if (links.insert(l.name).second) out.links.push_back(l.name);
    }
  });
  return out;
}

}  // namespace drogue::core::sequence
