#include "tools/drogue/view_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "core/io/input_file.h"
#include "core/io/output_paths.h"
#include "core/io/run_table.h"
#include "core/models/error.h"
#include "tools/drogue/case_loading.h"
#include "tools/drogue/exit_codes.h"
#include "tools/drogue/view_data.h"
#include "tools/drogue/view_page.h"

namespace drogue::tools {

CLI::App* RegisterViewCommand(CLI::App& app, ViewOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "view", "Write a self-contained HTML page replaying a run in 3-D (a second run as a ghost)");
  sub->add_option("RUN", options.runs, "Run CSV (drogue run / compare), then optionally a second "
                                       "one drawn as a ghost; each with its .units file beside it")
      ->required()
      ->expected(1, 2);
  sub->add_option("-o,--output", options.output, "The HTML page to write")->required();
  sub->add_option("--case", options.case_path,
                  "Case file (*.deck or *.toml) of the runs, for the geometry (D, A B C, AP)");
  sub->add_option("--case-index", options.case_index, "Which case of a stacked deck (1-based)");
  AddTablePathFlag(sub, &options.allow_any_table_path);
  return sub;
}

namespace {

/// A sequence run's CSV (core/io/sequence_csv.h: its header starts "t,event,") is refused
/// naming what it is: the viewer draws the 1974 pair only (a sequence's bodies and links are
/// not drawn yet). A file that cannot be read, or is not a regular file (a FIFO would block
/// the read here), is left to ReadRunTable's message.
void RefuseSequenceCsv(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return;
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, sizeof head);
  if (in.gcount() == sizeof head && std::string(head, sizeof head) == "t,event,") {
    throw core::models::InputError(path + ": a recovery-sequence run's CSV (t, event, NODE.x …, "
                           "LINK.T): drogue view replays a 1974-pair run only (its bodies and "
                           "links are not drawn yet; scripts/plot_sequence.py plots its tensions)");
  }
}

}  // namespace

nlohmann::json ViewDataForRuns(const std::vector<std::string>& runs, const std::string& case_path,
                               int case_index, bool allow_any_table_path) {
  if (runs.empty() || runs.size() > 2) {
    throw core::models::InputError("view: expected one or two run CSVs, got " +
                           std::to_string(runs.size()));
  }
  std::vector<core::io::RunTable> tables;
  for (const std::string& path : runs) {
    RefuseSequenceCsv(path);
    tables.push_back(core::io::ReadRunTable(path));
  }
  const std::string length_unit = tables.front().Unit("X");
  for (const core::io::RunTable& t : tables) {
    if (t.Unit("X") != length_unit) {
      throw core::models::InputError(t.path + ": X is in " + core::io::Excerpt(t.Unit("X")) + ", " +
                             tables.front().path + " in " + core::io::Excerpt(length_unit) +
                             ": runs of one case are in one unit system");
    }
  }
  std::optional<ViewGeometry> geometry;
  if (!case_path.empty()) {
    geometry = GeometryFromCase(LoadCase(case_path, case_index, allow_any_table_path),
                                length_unit);
  }
  nlohmann::json data = {{"title", std::filesystem::path(runs.front()).filename().string()},
                         {"runs", nlohmann::json::array()}};
  for (const core::io::RunTable& t : tables) {
    const ViewGeometry g = geometry ? *geometry : DefaultGeometry(tables.front());
    data["runs"].push_back(
        ViewRunJson(t, g, std::filesystem::path(t.path).stem().string()));
  }
  if (!case_path.empty()) data["case"] = case_path;
  return data;
}

int RunViewCommand(const ViewOptions& options) {
  try {
    // The runs, their units files and the case are inputs: -o may be none of them.
    std::vector<std::string> inputs;
    for (const std::string& run : options.runs) {
      inputs.push_back(run);
      inputs.push_back(run + ".units");
    }
    if (!options.case_path.empty()) inputs.push_back(options.case_path);
    core::io::CheckOutputPaths({{options.output, "-o"}}, inputs);
    const nlohmann::json data = ViewDataForRuns(options.runs, options.case_path,
                                                options.case_index, options.allow_any_table_path);
    WriteViewHtml(data, options.output);
    std::cout << "wrote " << options.output << "\n";
    return kExitOk;
  } catch (const ViewerMissingError& e) {
    std::cerr << "drogue view: " << e.what() << "\n";
    return kExitNoPlots;
  } catch (...) {
    return ReportFailure("drogue view");
  }
}

}  // namespace drogue::tools
