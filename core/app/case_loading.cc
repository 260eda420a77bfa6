#include "core/app/case_loading.h"

#include "core/io/read_case.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"

namespace drogue::core::app {

std::vector<Case> LoadCases(const std::string& path, bool allow_any_table_path) {
  io::TomlReadOptions options;
  options.allow_any_table_path = allow_any_table_path;
  return io::ReadCases(path, options);
}

Case LoadCase(const std::string& path, int index, bool allow_any_table_path) {
  return PickCase(LoadCases(path, allow_any_table_path), path, index);
}

Case PickCase(const std::vector<Case>& cases, const std::string& path, int index) {
  if (index < 1 || static_cast<std::size_t>(index) > cases.size()) {
    throw InputError(path + ": case " + std::to_string(index) + " requested, the file has " +
                     std::to_string(cases.size()));
  }
  return cases[static_cast<std::size_t>(index - 1)];
}

void RefuseSequenceCase(const std::string& path, const std::string& why) {
  if (io::IsSequenceCaseFile(path)) {
    throw InputError(path + ": is a sequence case (bodies, links and events; " +
                     "docs/multibody-case.md): " + why + "; `drogue run` runs it");
  }
}

}  // namespace drogue::core::app
