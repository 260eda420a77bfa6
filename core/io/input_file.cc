#include "core/io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::io {

namespace fs = std::filesystem;

namespace {

/// Closes a file descriptor on every path out of ReadInputFile.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

/// What a file that is not a regular one is, for the message.
std::string_view KindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string ReadInputFile(const std::string& path, std::string_view what,
                          const InputFileLimit& limit, bool regular_only) {
  const std::string about = std::string(what);
  // O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer; the type is
  // then checked on the descriptor itself, so no other file can be swapped in between.
  const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC)};
  if (file.fd < 0) {
    throw InputError(path + ": cannot open " + about + " (" + std::strerror(errno) + ")");
  }
  struct stat status {};
  if (::fstat(file.fd, &status) != 0) {
    throw InputError(path + ": cannot inspect " + about + " (" + std::strerror(errno) + ")");
  }
  if (S_ISDIR(status.st_mode)) throw InputError(path + ": is a directory, not " + about);
  const bool regular = S_ISREG(status.st_mode);
  if (!regular && regular_only) {
    throw InputError(path + ": is " + std::string(KindOf(status.st_mode)) + ", not a regular file; " +
                     about + " is read from a regular file only");
  }
  const std::string too_large = path + ": " + about + " is larger than " +
                                std::to_string(limit.max_bytes >> 20) + " MiB, the limit of " +
                                std::string(limit.kind);
  if (regular && static_cast<std::uintmax_t>(status.st_size) > limit.max_bytes) {
    throw InputError(too_large);
  }
  // A device read on purpose (--allow-any-table-path) blocks as a normal read does.
  if (!regular) ::fcntl(file.fd, F_SETFL, ::fcntl(file.fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  char buffer[1 << 16];
  // Read by blocks up to one byte past the cap: a device (/dev/zero) or a file that grows
  // while it is read ends here too.
  while (text.size() <= limit.max_bytes) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": read error in " + about + " (" + std::strerror(errno) + ")");
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  if (text.size() > limit.max_bytes) throw InputError(too_large);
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
  const fs::path real_case_dir = fs::weakly_canonical(base, ec);
  if (ec) return "cannot resolve the case's folder (" + ec.message() + ")";
  // The case's folder and its siblings: data/cases/ shares data/sample/'s tables. Never the
  // whole file system: for a case in /tmp or /home, only the case's own folder.
  fs::path real_base = real_case_dir.parent_path();
  if (real_base == real_base.root_path()) real_base = real_case_dir;
  if (real_base == real_base.root_path()) {
    return "a case in the root folder names its tables with --allow-any-table-path only";
  }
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
