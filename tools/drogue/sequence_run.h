#pragma once
/// @file
/// `drogue run CASE` on a sequence case (docs/multibody-case.md): RunSequence
/// (core/sequence/sequence_runner.h) on the case, the CSV of every node's state and every
/// link's tension (core/io/sequence_csv.h), and the summary — the end, every event with its
/// located time and trigger, the peak tension of each link with its time — on stdout and in
/// `--report`. Options that belong to the 1974 pair (`--model legacy`, `--dt1`, `--case`,
/// `--double-trig`) are refused naming why.

#include <ostream>
#include <string>
#include <vector>

#include "core/io/toml_sequence.h"
#include "core/sequence/sequence_runner.h"
#include "tools/drogue/run_command.h"

namespace drogue::tools {

/// The largest tension of one link over the output rows, and when.
struct LinkPeak {
  std::string link;
  double tension_N = 0.0;
  double t_s = 0.0;
  bool seen = false;  ///< the link existed at some row
};

/// The summary of a sequence run, in the case's units: the end, every event with its time
/// and trigger, the peak tension of each link (in the order of `peaks`).
void PrintSequenceRunSummary(std::ostream& out, const core::io::SequenceCaseFile& file,
                             const core::multibody::SequenceResult& result,
                             const std::vector<LinkPeak>& peaks,
                             const core::multibody::SequenceOptions& options);

/// Runs the sequence case options.case_path; returns the exit code (docs/reliability.md).
int RunSequenceCase(const RunOptions& options);

}  // namespace drogue::tools
