#pragma once
/// @file
/// The checks of a whole sequence case before it runs, so that a bad case fails before the
/// first row, and the names a run of it can show (a CSV's fixed column set).

#include <functional>
#include <string>
#include <vector>

#include "core/sequence/phase_state.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::sequence {

/// Throws InputError unless the case can run: the times and interval are finite and ordered,
/// the initial model has a body, one state per node and is valid, the floor altitude is below
/// the first body's start, event names are unique and non-empty, triggers' values finite
/// (delays, fill times ≥ 0), kAfterEvent names another existing event and the kAfterEvent
/// references have no cycle; and, applying the events in the order they are listed, every
/// name a trigger or an action uses exists when it is used (an event may use what the initial
/// model or an event listed before it added and no event listed before it removed), no
/// action removes the last body, and every phase model that makes is valid (MultibodySystem's
/// checks). Messages name the event, the action and the name or value.
void ValidateSequence(const SequenceCase& sequence);

/// Applies the events in listed order to the initial phase, calling `visit` with each phase
/// (the initial one first), as ValidateSequence does (after its own checks of the times and
/// names); InputError names the event whose actions fail or whose model is invalid.
void ForEachSequencePhase(const SequenceCase& sequence,
                          const std::function<void(const PhaseState&)>& visit);

/// Every node and every link name that can appear in a run of `sequence`: the initial
/// model's, then those added by each event in listed order (a riser's segments and beads as
/// ExpandRiser names them), each once. A CSV writer's fixed column set.
struct SequenceNames {
  std::vector<std::string> nodes;
  std::vector<std::string> links;
};
SequenceNames ListSequenceNames(const SequenceCase& sequence);

}  // namespace drogue::core::sequence
