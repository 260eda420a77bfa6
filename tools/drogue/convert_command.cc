#include "tools/drogue/convert_command.h"

#include <iostream>
#include <vector>

#include "core/models/error.h"
#include "tools/drogue/case_loading.h"
#include "tools/drogue/exit_codes.h"
#include "core/io/read_case.h"

namespace drogue::tools {

CLI::App* RegisterConvertCommand(CLI::App& app, ConvertOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "convert", "Convert a case between a 1974 card deck (*.deck) and a TOML case (*.toml)");
  sub->add_option("input", options.input_path, "Case to read (*.deck or *.toml)")->required();
  sub->add_option("-o,--output", options.output_path, "Case to write (*.deck or *.toml)")->required();
  AddTablePathFlag(sub, &options.allow_any_table_path);
  sub->add_flag("--tables-csv", options.tables_csv,
                "TOML output: write the forebody aerodynamic tables as CSV files in <stem>_tables/");
  return sub;
}

int RunConvertCommand(const ConvertOptions& options) {
  try {
    RefuseSequenceCase(options.input_path,
                       "drogue convert translates the 1974 forebody-decelerator pair between a card "
                       "deck and TOML, and a sequence case has no card-deck form");
    core::io::TomlReadOptions read_options;
    read_options.allow_any_table_path = options.allow_any_table_path;
    const std::vector<core::models::Case> cases = core::io::ReadCases(options.input_path, read_options);
    const std::vector<std::string> written =
        core::io::WriteCases(cases, options.output_path, options.tables_csv,
                             {options.input_path});
    for (const std::string& path : written) std::cout << "wrote " << path << '\n';
    return 0;
  } catch (...) {
    return ReportFailure("drogue convert");
  }
}

}  // namespace drogue::tools
