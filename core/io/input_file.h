#pragma once
/// @file
/// How the readers open files: a case file and the table files it names are bounded in
/// size, table files stay inside the case's folder and are regular files, and messages show
/// at most a short printable excerpt of what a file holds (docs/reliability.md).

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

/// The text of `path`, read in binary. Throws InputError naming `path` and `what` ("the
/// deck") when it cannot be opened, is a directory, or holds more than kMaxInputFileBytes.
std::string ReadInputFile(const std::string& path, std::string_view what);

/// Where a table file named in a case resolves to: `name` relative to `case_dir`. Unless
/// `allow_any` (--allow-any-table-path), an absolute name, one that leaves the folder above
/// `case_dir` (the case's folder and its siblings: data/cases/ names data/sample/'s tables;
/// by "..", or a symbolic link that points out), and anything but a regular file are refused:
/// returns the reason, empty when `name` is acceptable; `*resolved` is then the path to read.
std::string ResolveTablePath(const std::string& case_dir, const std::string& name, bool allow_any,
                             std::string* resolved);

/// `text` as a message may quote it: at most kMaxExcerptChars characters, bytes outside
/// printable ASCII shown as \xNN, "…" appended when cut.
std::string Excerpt(std::string_view text);

}  // namespace drogue::core::io
