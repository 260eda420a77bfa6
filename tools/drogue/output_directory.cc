#include "tools/drogue/output_directory.h"

#include <filesystem>
#include <system_error>

#include "core/models/error.h"

namespace drogue::tools {

void CreateOutputDirectory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw core::InputError("-o " + dir + ": cannot create the output directory (" +
                           (ec ? ec.message() : std::string("not a directory")) + ")");
  }
}

}  // namespace drogue::tools
