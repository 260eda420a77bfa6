#pragma once
/// @file
/// Rules every output path follows before anything is written, and the check after: an
/// output is a regular file (or does not exist yet), it is never one of the inputs being
/// read, and a stream that failed is reported naming its path.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace drogue::core::io {

/// Throws InputError naming `option` and `path` when `path` exists but is not a regular file
/// (a directory, a device such as /dev/full, a FIFO), or is the same file as one of `inputs`
/// (same inode, through any link or spelling). Side files next to the output (OUT.csv.units)
/// are then created next to a regular file only.
void CheckOutputPath(const std::string& path, std::string_view option,
                     const std::vector<std::string>& inputs);

/// Flushes `out` and throws OutputError naming `path` when any write to it failed.
void CheckWritten(std::ostream& out, const std::string& path);

}  // namespace drogue::core::io
