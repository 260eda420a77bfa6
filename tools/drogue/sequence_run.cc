#include "tools/drogue/sequence_run.h"

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/app/sequence_case_run.h"
#include "core/io/output_paths.h"
#include "tools/drogue/exit_codes.h"

namespace drogue::tools {

int RunSequenceCase(const RunOptions& options) {
  try {
    std::vector<std::string> given;
    if (options.request.dt1) given.push_back("dt1");
    if (options.case_index) given.push_back("case");
    if (options.request.double_trig) given.push_back("double_trig");
    // --added-mass-terms reaches a sequence's canopies (its apparent mass); the rest are the pair's.
    for (const std::string& key : options.pair_options_given) {
      if (key != "added_mass_terms") given.push_back(key);
    }
    core::app::RefusePairOptions(options.case_path, options.request.model, given,
                                 core::app::OptionStyle::kCommandLine);
    core::app::SequenceRunRequest request;
    request.rtol = options.request.rtol;
    request.atol = options.request.atol;
    request.limits = options.request.limits;
    request.resolve_risers = options.resolve_risers;
    request.allow_any_table_path = options.allow_any_table_path;
    request.added_mass_terms = options.request.added_mass_terms;
    const core::app::SequenceCaseRun run =
        core::app::RunSequenceCaseFile(options.case_path, request, options.csv_path,
                                       options.report_path, core::app::OptionStyle::kCommandLine);
    std::ostringstream summary;
    core::app::PrintSequenceRunSummary(summary, run);
    std::cout << summary.str();
    if (!options.report_path.empty()) {
      std::ofstream report(options.report_path);
      report << summary.str();
      core::io::CheckWritten(report, options.report_path);
    }
    return run.result.end == core::sequence::SequenceEnd::kError ? kExitRun : kExitOk;
  } catch (...) {
    return ReportFailure("drogue run");
  }
}

}  // namespace drogue::tools
