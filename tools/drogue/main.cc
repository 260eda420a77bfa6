#include <CLI/CLI.hpp>

#include "tools/drogue/compare_command.h"
#include "tools/drogue/convert_command.h"
#include "tools/drogue/exit_codes.h"
#include "tools/drogue/linearize_command.h"
#include "tools/drogue/run_command.h"
#include "tools/drogue/study_command.h"
#include "tools/drogue/sweep_command.h"
#include "tools/drogue/view_command.h"

int main(int argc, char** argv) {
  try {
    CLI::App app{"drogue: a tumbling forebody and a drogue parachute on an elastic tether"};
    app.require_subcommand(1);
    drogue::tools::RunOptions run_options;
    CLI::App* run = drogue::tools::RegisterRunCommand(app, run_options);
    drogue::tools::ConvertOptions convert_options;
    CLI::App* convert = drogue::tools::RegisterConvertCommand(app, convert_options);
    drogue::tools::LinearizeOptions linearize_options;
    CLI::App* linearize = drogue::tools::RegisterLinearizeCommand(app, linearize_options);
    drogue::tools::CompareOptions compare_options;
    CLI::App* compare = drogue::tools::RegisterCompareCommand(app, compare_options);
    drogue::tools::StudyFreezeOptions study_options;
    CLI::App* study_freeze = drogue::tools::RegisterStudyCommand(app, study_options);
    drogue::tools::SweepOptions sweep_options;
    CLI::App* sweep = drogue::tools::RegisterSweepCommand(app, sweep_options);
    drogue::tools::ViewOptions view_options;
    CLI::App* view = drogue::tools::RegisterViewCommand(app, view_options);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      // --help and --version are "errors" with code 0; every other parse error is bad input
      // (CLI11's own codes 101–115 are not the documented ones).
      const int code = app.exit(e);
      return code == 0 ? drogue::tools::kExitOk : drogue::tools::kExitInput;
    }
    if (run->parsed()) return drogue::tools::RunRunCommand(run_options);
    if (convert->parsed()) return drogue::tools::RunConvertCommand(convert_options);
    if (linearize->parsed()) return drogue::tools::RunLinearizeCommand(linearize_options);
    if (compare->parsed()) return drogue::tools::RunCompareCommand(compare_options);
    if (study_freeze->parsed()) return drogue::tools::RunStudyFreezeCommand(study_options);
    if (sweep->parsed()) return drogue::tools::RunSweepCommand(sweep_options);
    if (view->parsed()) return drogue::tools::RunViewCommand(view_options);
    return drogue::tools::kExitOk;
  } catch (...) {
    return drogue::tools::ReportFailure("drogue");
  }
}
