#include "core/io/read_case.h"

#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "core/models/error.h"
#include "core/io/deck.h"
#include "core/io/output_paths.h"
#include "core/io/toml_case.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::models::OutputError;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;

enum class Format { kDeck, kToml };

Format FormatOf(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".deck") return Format::kDeck;
  if (ext == ".toml") return Format::kToml;
  throw InputError(path + ": unknown case file extension '" + ext + "' (expected .deck or .toml)");
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw OutputError(path.string() + ": cannot open for writing");
  out << text;
  CheckWritten(out, path.string());
}

}  // namespace

std::vector<Case> ReadCases(const std::string& path, const TomlReadOptions& options) {
  if (FormatOf(path) == Format::kDeck) return ReadDeckFile(path);
  return {ReadTomlFile(path, options)};
}

Case ReadCase(const std::string& path, const TomlReadOptions& options) {
  std::vector<Case> cases = ReadCases(path, options);
  if (cases.size() != 1) {
    throw InputError(path + ": holds " + std::to_string(cases.size()) +
                     " stacked cases where one was expected");
  }
  return std::move(cases.front());
}

std::vector<std::string> WriteCases(const std::vector<Case>& cases, const std::string& path,
                                    bool tables_csv, const std::vector<std::string>& inputs) {
  if (cases.empty()) throw InputError(path + ": no cases to write");
  std::vector<std::pair<fs::path, std::string>> files;  // (path, text), all made before writing
  if (FormatOf(path) == Format::kDeck) {
    files.emplace_back(path, WriteDeck(cases));
  } else {
    const fs::path target(path);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const fs::path file = NumberedOutputPath(target.string(), i + 1);
      TomlWriteOptions options;
      if (tables_csv) options.table_dir = file.stem().string() + "_tables";
      TomlOutput out = WriteTomlCase(cases[i], options);
      for (CsvFile& csv : out.csv_files) {
        files.emplace_back(file.parent_path() / csv.relative_path, std::move(csv.text));
      }
      files.emplace_back(file, std::move(out.toml));
    }
  }
  std::vector<OutputPath> outputs;
  for (const auto& [file, text] : files) outputs.push_back({file.string(), "-o"});
  CheckOutputPaths(outputs, inputs);
  std::vector<std::string> written;
  for (const auto& [file, text] : files) {
    if (file.has_parent_path()) {
      std::error_code ec;
      fs::create_directories(file.parent_path(), ec);
      if (ec) throw OutputError(file.parent_path().string() + ": cannot create (" + ec.message() + ")");
    }
    WriteText(file, text);
    written.push_back(file.string());
  }
  return written;
}

}  // namespace drogue::core::io
