#include "tools/drogue/case_loading.h"

#include "core/models/error.h"
#include "core/io/read_case.h"

namespace drogue::tools {

core::Case LoadCase(const std::string& path, int index) {
  const std::vector<core::Case> cases = core::io::ReadCases(path);
  if (index < 1 || static_cast<std::size_t>(index) > cases.size()) {
    throw core::InputError(path + ": case " + std::to_string(index) + " requested, the file has " +
                           std::to_string(cases.size()));
  }
  return cases[static_cast<std::size_t>(index - 1)];
}

}  // namespace drogue::tools
