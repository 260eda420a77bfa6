#pragma once
/// @file
/// A sweep ready to run: the base case (read, with the spec's fixed overrides applied), each
/// parameter resolved against it, and every sample's inputs.

#include <vector>

#include "core/io/sweep_spec.h"
#include "core/models/case.h"
#include "core/sweep/case_overlay.h"
#include "core/sweep/sampling.h"

namespace drogue::core::sweep {

/// The immutable inputs of a sweep run.
struct PreparedSweep {
  models::Case base;                               ///< SI, overrides applied
  std::vector<CaseOverlayTarget> targets;  ///< one per spec parameter, same order
  SampleDesign design;
};

/// Reads the base case, applies [sweep.set], resolves the parameters, checks the
/// sensitivities keys and designs the samples: every key of the spec is checked before a
/// sample runs. Throws InputError naming the spec entry ("sweep.parameters[2].key = …: …").
PreparedSweep PrepareSweep(const io::SweepSpec& spec);

/// As PrepareSweep, with the base case given (tests, or a base read elsewhere).
PreparedSweep PrepareSweep(const io::SweepSpec& spec, const models::Case& base);

}  // namespace drogue::core::sweep
