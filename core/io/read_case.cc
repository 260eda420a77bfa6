#include "core/io/read_case.h"

#include <filesystem>
#include <fstream>

#include "core/models/error.h"
#include "core/io/deck.h"
#include "core/io/toml_case.h"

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
  if (!out) throw InputError(path.string() + ": cannot write");
  out << text;
  if (!out) throw InputError(path.string() + ": write failed");
}

}  // namespace

std::vector<Case> ReadCases(const std::string& path) {
  if (FormatOf(path) == Format::kDeck) return ReadDeckFile(path);
  return {ReadTomlFile(path)};
}

Case ReadCase(const std::string& path) {
  std::vector<Case> cases = ReadCases(path);
  if (cases.size() != 1) {
    throw InputError(path + ": holds " + std::to_string(cases.size()) +
                     " stacked cases where one was expected");
  }
  return std::move(cases.front());
}

std::vector<std::string> WriteCases(const std::vector<Case>& cases, const std::string& path,
                                    bool tables_csv) {
  if (cases.empty()) throw InputError(path + ": no cases to write");
  if (FormatOf(path) == Format::kDeck) {
    WriteText(path, WriteDeck(cases));
    return {path};
  }
  std::vector<std::string> written;
  const fs::path target(path);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    fs::path file = target;
    if (i > 0) file.replace_filename(target.stem().string() + "-" + std::to_string(i + 1) + ".toml");
    TomlWriteOptions options;
    if (tables_csv) options.table_dir = file.stem().string() + "_tables";
    const TomlOutput out = WriteTomlCase(cases[i], options);
    for (const CsvFile& csv : out.csv_files) {
      const fs::path csv_path = file.parent_path() / csv.relative_path;
      fs::create_directories(csv_path.parent_path());
      WriteText(csv_path, csv.text);
      written.push_back(csv_path.string());
    }
    WriteText(file, out.toml);
    written.push_back(file.string());
  }
  return written;
}

}  // namespace drogue::core::io
