#pragma once
/// @file
/// Reading the CASE argument of the subcommands.

#include <string>

#include "core/models/case.h"

namespace drogue::tools {

/// The `index`-th (1-based) case of a deck (*.deck) or TOML case (*.toml); throws
/// core::InputError naming the file and what is wrong.
core::Case LoadCase(const std::string& path, int index = 1);

}  // namespace drogue::tools
