#pragma once
/// @file
/// How the readers open files: a case file, the table files it names, a sweep spec and a
/// run CSV are regular files bounded in size (opened without blocking, so a FIFO never
/// hangs a reader), table files stay inside the case's folder, and messages show at most a
/// short printable excerpt of what a file holds (docs/reliability.md).

#include <cstddef>
#include <string>
#include <string_view>

namespace drogue::core::io {

/// The largest case or table file read [bytes]: the sample deck is 9 kB, its biggest CSV
/// table 2 kB; 16 MiB is far beyond any 1974 table and bounds what a device such as
/// /dev/zero can make a reader allocate.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{16} << 20;

/// The longest excerpt of input text a message quotes [characters].
inline constexpr std::size_t kMaxExcerptChars = 40;

/// The size cap of one kind of input file, and what the message calls that kind.
struct InputFileLimit {
  std::size_t max_bytes;  ///< [bytes]
  std::string_view kind;  ///< e.g. "a case or table file"
};

/// Case files (decks, TOML cases, sequence cases), their table files and sweep specs.
inline constexpr InputFileLimit kCaseFileLimit{kMaxInputFileBytes, "a case or table file"};

/// The text of `path`, read in binary. Throws InputError naming `path` and `what` ("the
/// deck") when it cannot be opened, is a directory, is not a regular file (a FIFO, a device,
/// a socket; unless `regular_only` is false, as --allow-any-table-path asks for tables), or
/// holds more than `limit.max_bytes`. The file is opened with O_NONBLOCK: opening a FIFO
/// never waits for a writer.
std::string ReadInputFile(const std::string& path, std::string_view what,
                          const InputFileLimit& limit = kCaseFileLimit, bool regular_only = true);

/// Where a table file named in a case resolves to: `name` relative to `case_dir`. Unless
/// `allow_any` (--allow-any-table-path), an absolute name, one that leaves the folder above
/// `case_dir` (the case's folder and its siblings: data/cases/ names data/sample/'s tables;
/// by "..", or a symbolic link that points out; for a case in a top-level folder such as
/// /tmp, whose folder above is the root, the case's own folder), and anything but a regular
/// file are refused: returns the reason, empty when `name` is acceptable; `*resolved` is then
/// the path to read. No refused file is opened, so no reason quotes what it holds.
std::string ResolveTablePath(const std::string& case_dir, const std::string& name, bool allow_any,
                             std::string* resolved);

/// `text` as a message may quote it: at most kMaxExcerptChars characters, bytes outside
/// printable ASCII shown as \xNN, "…" appended when cut.
std::string Excerpt(std::string_view text);

}  // namespace drogue::core::io
