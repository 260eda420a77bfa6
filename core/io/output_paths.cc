#include "core/io/output_paths.h"

#include <filesystem>
#include <system_error>

#include "core/models/error.h"

namespace drogue::core::io {

namespace fs = std::filesystem;

void CheckOutputPath(const std::string& path, std::string_view option,
                     const std::vector<std::string>& inputs) {
  const std::string where = std::string(option) + " " + path;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && status.type() != fs::file_type::not_found) {
    throw InputError(where + ": cannot inspect the output (" + ec.message() + ")");
  }
  if (!fs::exists(status)) return;  // a new file cannot be an input
  if (!fs::is_regular_file(status)) {
    throw InputError(where + ": not a regular file; outputs are written to regular files only");
  }
  for (const std::string& input : inputs) {
    std::error_code eq;
    if (fs::equivalent(path, input, eq) && !eq) {
      throw InputError(where + ": is the input " + input + "; it would be overwritten");
    }
  }
}

void CheckWritten(std::ostream& out, const std::string& path) {
  out.flush();
  if (!out) throw OutputError(path + ": write failed (disk full or I/O error)");
}

std::string NumberedOutputPath(const std::string& path, std::size_t index) {
  if (path.empty() || index == 1) return path;
  const fs::path p(path);
  fs::path numbered = p;
  numbered.replace_filename(p.stem().string() + "-" + std::to_string(index) +
                            p.extension().string());
  return numbered.string();
}

}  // namespace drogue::core::io
