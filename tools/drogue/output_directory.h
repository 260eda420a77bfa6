#pragma once
/// @file
/// The -o DIR argument of the subcommands that write several files.

#include <string>
#include <vector>

namespace drogue::tools {

/// Checks the files `names` that a command writes into `dir` against its `inputs` and each
/// other (core::io::CheckOutputPaths, named "-o DIR/NAME"), then creates `dir` (and its
/// parents) if needed; throws core::InputError "-o DIR: cannot create the output directory
/// (reason)" when it cannot be created or is not a directory.
void CreateOutputDirectory(const std::string& dir, const std::vector<std::string>& names = {},
                           const std::vector<std::string>& inputs = {});

}  // namespace drogue::tools
