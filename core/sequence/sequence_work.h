#pragma once
/// @file
/// The work of a sequence run bounded before it starts (issue 24): a phase whose links are
/// stiff (a riser of many beads, a stiff line on a light body) makes DP5(4) take steps no
/// longer than its stability limit, core/multibody/stable_step.h, and each step costs in
/// proportion to the state size. A run that would need more steps than WorkLimits::max_steps,
/// or more state-steps (steps × state size) than WorkLimits::max_work, is refused before its
/// first row, naming the riser (and the most beads that fit) or the body that sets the step.

#include "core/models/work_limits.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::sequence {

/// Throws InputError when a phase of `sequence` (each as ForEachSequencePhase makes it),
/// charged for the whole run t_end − t0 at its stable step, needs more steps or state-steps
/// than `limits` allow. The estimate is the fewest steps at any tolerance (the step can only
/// be shorter than the stability limit), exact for a riser's chain (stable_step.h).
void CheckSequenceWork(const SequenceCase& sequence, const models::WorkLimits& limits);

}  // namespace drogue::core::sequence
