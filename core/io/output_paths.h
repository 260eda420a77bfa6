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
/// (SameFile: through any link or spelling). Side files next to the output (OUT.csv.units)
/// are then created next to a regular file only.
void CheckOutputPath(const std::string& path, std::string_view option,
                     const std::vector<std::string>& inputs);

/// One output of a command: the file and the option that names it ("-o", "--report",
/// "-o (its units file)").
struct OutputPath {
  std::string path;
  std::string option;
};

/// The check every command makes on all its outputs at once, before it writes any: each as
/// CheckOutputPath (an existing non-regular file, or one of `inputs`, is refused), and no
/// two outputs the same file. Paths are compared canonically (core::io::SameFile), so a
/// symbolic link or a "./x" spelling is the same file. Throws InputError naming the options
/// and the path.
void CheckOutputPaths(const std::vector<OutputPath>& outputs, const std::vector<std::string>& inputs);

/// The outputs of a run: the CSV at `csv_path` ("-o") and its units file CSV.units beside it,
/// the report at `report_path` ("--report"); an empty path is no output.
std::vector<OutputPath> RunOutputPaths(const std::string& csv_path, const std::string& report_path);

/// Whether `a` and `b` name the same file: the same canonical path (symbolic links, "." and
/// ".." resolved, also for a file that does not exist yet), or the same inode (a hard link).
bool SameFile(const std::string& a, const std::string& b);

/// The output path of the `index`-th (1-based) of several cases written from one input (a
/// stacked deck): `path` for the first, STEM-N.EXT for the others; "" stays "". Both
/// `drogue convert` and `drogue run` name a stack's outputs so.
std::string NumberedOutputPath(const std::string& path, std::size_t index);

/// Flushes `out` and throws OutputError naming `path` when any write to it failed.
void CheckWritten(std::ostream& out, const std::string& path);

}  // namespace drogue::core::io
