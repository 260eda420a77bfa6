#pragma once
/// @file
/// The run summary printed on stdout after a run.

#include <ostream>

#include "core/models/case.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue::tools {

/// End reason, peak TENS and its time, TNINY (as counted and true), frozen steps, windows,
/// table-edge clamping — in the case's units.
void PrintRunSummary(std::ostream& out, const core::models::Case& c,
                     const legacy_euler::RunSummary& s);

/// End reason, integrator and its work, peak TENS and its time, table-edge clamping.
void PrintQuaternionRunSummary(std::ostream& out, const core::models::Case& c,
                               const core::quaternion::RunSummary& s);

}  // namespace drogue::tools
