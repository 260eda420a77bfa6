#pragma once
/// @file
/// The -o DIR argument of the subcommands that write several files.

#include <string>

namespace drogue::tools {

/// Creates `dir` (and its parents) if needed; throws core::InputError "-o DIR: cannot create
/// the output directory (reason)" when it cannot be created or is not a directory.
void CreateOutputDirectory(const std::string& dir);

}  // namespace drogue::tools
