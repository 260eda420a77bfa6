#include "tools/drogue/convert_command.h"

#include <iostream>
#include <vector>

#include "core/models/error.h"
#include "core/io/read_case.h"

namespace drogue::tools {

CLI::App* RegisterConvertCommand(CLI::App& app, ConvertOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "convert", "Convert a case between a 1974 card deck (*.deck) and a TOML case (*.toml)");
  sub->add_option("input", options.input_path, "Case to read (*.deck or *.toml)")->required();
  sub->add_option("-o,--output", options.output_path, "Case to write (*.deck or *.toml)")->required();
  sub->add_flag("--tables-csv", options.tables_csv,
                "TOML output: write the forebody aerodynamic tables as CSV files in <stem>_tables/");
  return sub;
}

int RunConvertCommand(const ConvertOptions& options) {
  try {
    const std::vector<core::Case> cases = core::io::ReadCases(options.input_path);
    const std::vector<std::string> written =
        core::io::WriteCases(cases, options.output_path, options.tables_csv);
    for (const std::string& path : written) std::cout << "wrote " << path << '\n';
    return 0;
  } catch (const core::InputError& e) {
    std::cerr << "drogue convert: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {  // file system errors
    std::cerr << "drogue convert: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace drogue::tools
