#include "tools/drogue/output_directory.h"

#include <filesystem>
#include <system_error>

#include "core/io/output_paths.h"
#include "core/models/error.h"

namespace drogue::tools {

void CreateOutputDirectory(const std::string& dir, const std::vector<std::string>& names,
                           const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::vector<core::io::OutputPath> outputs;
  for (const std::string& name : names) outputs.push_back({(fs::path(dir) / name).string(), "-o"});
  core::io::CheckOutputPaths(outputs, inputs);  // before the folder exists: a refusal leaves none
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw core::models::InputError("-o " + dir + ": cannot create the output directory (" +
                           (ec ? ec.message() : std::string("not a directory")) + ")");
  }
}

}  // namespace drogue::tools
