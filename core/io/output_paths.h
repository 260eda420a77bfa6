#pragma once
/// @file
/// Rules every output path follows before anything is written, and the check after: an
/// output is a regular file (or does not exist yet), it is never one of the inputs being
/// read, and a stream that failed is reported naming its path.

#include <cstddef>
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

/// The output path of the `index`-th (1-based) of several cases written from one input (a
/// stacked deck): `path` for the first, STEM-N.EXT for the others; "" stays "". Both
/// `drogue convert` and `drogue run` name a stack's outputs so.
std::string NumberedOutputPath(const std::string& path, std::size_t index);

/// Flushes `out` and throws OutputError naming `path` when any write to it failed.
void CheckWritten(std::ostream& out, const std::string& path);

}  // namespace drogue::core::io
