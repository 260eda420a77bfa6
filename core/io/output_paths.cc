#include "core/io/output_paths.h"

#include <filesystem>
#include <system_error>

#include "core/models/error.h"

using drogue::core::models::InputError;
using drogue::core::models::OutputError;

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
    if (SameFile(path, input)) {
      throw InputError(where + ": is the input " + input + "; it would be overwritten");
    }
  }
}

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
  if (!ea && !eb && ca == cb) return true;
  std::error_code eq;
  return fs::equivalent(a, b, eq) && !eq;
}

void CheckOutputPaths(const std::vector<OutputPath>& outputs, const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    CheckOutputPath(outputs[i].path, outputs[i].option, inputs);
    for (std::size_t j = 0; j < i; ++j) {
      if (SameFile(outputs[i].path, outputs[j].path)) {
        throw InputError(outputs[i].option + " " + outputs[i].path + ": is also the output of " +
                         outputs[j].option + " " + outputs[j].path + "; one would overwrite the other");
      }
    }
  }
}

std::vector<OutputPath> RunOutputPaths(const std::string& csv_path, const std::string& report_path) {
  std::vector<OutputPath> outputs;
  if (!csv_path.empty()) {
    outputs.push_back({csv_path, "-o"});
    outputs.push_back({csv_path + ".units", "-o (its units file)"});
  }
  if (!report_path.empty()) outputs.push_back({report_path, "--report"});
  return outputs;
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
