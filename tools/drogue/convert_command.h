#pragma once
/// @file
/// `drogue convert IN.deck -o OUT.toml` and `drogue convert IN.toml -o OUT.deck`: a case from
/// one format to the other (deck → deck or TOML → TOML rewrites it canonically). Formats go by
/// extension. A deck's stacked cases become OUT.toml, OUT-2.toml …

#include <string>

#include <CLI/CLI.hpp>

namespace drogue::tools {

/// Options of `drogue convert`.
struct ConvertOptions {
  std::string input_path;   ///< *.deck or *.toml
  std::string output_path;  ///< *.deck or *.toml
  bool allow_any_table_path = false;  ///< --allow-any-table-path
  bool tables_csv = false;  ///< TOML output: forebody tables as CSV files beside it
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* RegisterConvertCommand(CLI::App& app, ConvertOptions& options);

/// Runs it; returns the process exit code: 0, or 2 for bad input (printed naming the field),
/// as the other subcommands.
int RunConvertCommand(const ConvertOptions& options);

}  // namespace drogue::tools
