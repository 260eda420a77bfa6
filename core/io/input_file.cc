#include "core/io/input_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/models/error.h"

namespace drogue::core::io {

namespace fs = std::filesystem;

std::string ReadInputFile(const std::string& path, std::string_view what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError(path + ": is a directory, not " + std::string(what));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + std::string(what));
  std::string text;
  char buffer[1 << 16];
  // Read by blocks up to one byte past the cap: a device (/dev/zero) ends here too.
  while (text.size() <= kMaxInputFileBytes) {
    in.read(buffer, sizeof buffer);
    const std::streamsize n = in.gcount();
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  if (text.size() > kMaxInputFileBytes) {
    throw InputError(path + ": " + std::string(what) + " is larger than " +
                     std::to_string(kMaxInputFileBytes >> 20) + " MiB, the limit of a case or table file");
  }
  if (in.bad()) throw InputError(path + ": read error in " + std::string(what));
  return text;
}

std::string ResolveTablePath(const std::string& case_dir, const std::string& name, bool allow_any,
                             std::string* resolved) {
  const fs::path relative(name);
  const fs::path base = case_dir.empty() ? fs::path(".") : fs::path(case_dir);
  const fs::path path = relative.is_absolute() ? relative : base / relative;
  *resolved = path.string();
  if (allow_any) return {};
  if (name.empty()) return "an empty file name";
  if (relative.is_absolute() || relative.has_root_name()) {
    return "an absolute path (table files are named relative to the case's folder; "
           "--allow-any-table-path lifts this)";
  }
  std::error_code ec;
  // The case's folder and its siblings: data/cases/ shares data/sample/'s tables.
  const fs::path real_base = fs::weakly_canonical(base / "..", ec);
  if (ec) return "cannot resolve the case's folder (" + ec.message() + ")";
  const fs::path real = fs::weakly_canonical(path, ec);
  if (ec) return "cannot resolve the path (" + ec.message() + ")";
  // Inside: relative to it without a leading "..".
  const fs::path inside = real.lexically_relative(real_base);
  if (inside.empty() || *inside.begin() == "..") {
    return "a path that leaves the case's folder (--allow-any-table-path lifts this)";
  }
  const fs::file_status status = fs::status(real, ec);
  if (!fs::exists(status)) return "no such file";
  if (!fs::is_regular_file(status)) {
    return "not a regular file (--allow-any-table-path lifts this)";
  }
  return {};
}

std::string Excerpt(std::string_view text) {
  std::string out;
  std::size_t shown = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (shown == kMaxExcerptChars) return out + "…";
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte >= 0x20 && byte < 0x7f) {
      out += static_cast<char>(byte);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", byte);
      out += hex;
    }
    ++shown;
  }
  return out;
}

}  // namespace drogue::core::io
