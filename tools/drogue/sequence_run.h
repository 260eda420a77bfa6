#pragma once
/// @file
/// `drogue run CASE` on a sequence case (docs/multibody-case.md): the run, its CSV and
/// summary of core/app/sequence_case_run.h (shared with drogue.run), the summary on stdout
/// and in `--report`. Options that belong to the 1974 pair (`--model legacy`, `--dt1`,
/// `--case`, `--double-trig`, the quaternion pair's) are refused naming why.

#include "tools/drogue/run_command.h"

namespace drogue::tools {

/// Runs the sequence case options.case_path; returns the exit code (docs/reliability.md).
int RunSequenceCase(const RunOptions& options);

}  // namespace drogue::tools
