#pragma once
/// @file
/// Reading the CASE argument of the subcommands: core/app/case_loading.h (shared with the
/// Python module), and the command line's --allow-any-table-path flag.

#include <CLI/CLI.hpp>

#include "core/app/case_loading.h"

namespace drogue::tools {

using core::app::LoadCase;
using core::app::LoadCases;
using core::app::PickCase;
using core::app::RefuseSequenceCase;

/// Registers --allow-any-table-path on `sub`, setting `*flag`.
void AddTablePathFlag(CLI::App* sub, bool* flag);

}  // namespace drogue::tools
