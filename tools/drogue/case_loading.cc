#include "tools/drogue/case_loading.h"

#include "core/models/error.h"
#include "core/io/read_case.h"
#include "core/io/toml_sequence.h"

namespace drogue::tools {

std::vector<core::Case> LoadCases(const std::string& path, bool allow_any_table_path) {
  core::io::TomlReadOptions options;
  options.allow_any_table_path = allow_any_table_path;
  return core::io::ReadCases(path, options);
}

core::Case LoadCase(const std::string& path, int index, bool allow_any_table_path) {
  return PickCase(LoadCases(path, allow_any_table_path), path, index);
}

core::Case PickCase(const std::vector<core::Case>& cases, const std::string& path, int index) {
  if (index < 1 || static_cast<std::size_t>(index) > cases.size()) {
    throw core::InputError(path + ": case " + std::to_string(index) + " requested, the file has " +
                           std::to_string(cases.size()));
  }
  return cases[static_cast<std::size_t>(index - 1)];
}

void RefuseSequenceCase(const std::string& path, const std::string& why) {
  if (core::io::IsSequenceCaseFile(path)) {
    throw core::InputError(path + ": is a sequence case (bodies, links and events; " +
                           "docs/multibody-case.md): " + why + "; `drogue run` runs it");
  }
}

void AddTablePathFlag(CLI::App* sub, bool* flag) {
  sub->add_flag("--allow-any-table-path", *flag,
                "TOML case: accept table files named by absolute paths, outside the case's "
                "folder, or not regular files (the size limit stays)");
}

}  // namespace drogue::tools
