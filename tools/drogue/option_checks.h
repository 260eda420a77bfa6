#pragma once
/// @file
/// CLI11 validators for numeric options: every number given on the command line is finite
/// and in its range before a command sees it (a failed check is a parse error: exit 2).

#include <CLI/CLI.hpp>

#include "core/models/work_limits.h"

namespace drogue::tools {

/// A finite number (rejects nan, inf).
const CLI::Validator& FiniteNumber();

/// A finite number > 0.
const CLI::Validator& PositiveFinite();

/// A finite number >= 0.
const CLI::Validator& NonNegativeFinite();

/// Adds `--max-steps`, `--max-rows` and `--max-work` (core/models/work_limits.h), each in
/// [1, kMaxWorkLimit], writing into *limits.
void AddWorkLimitOptions(CLI::App* sub, core::models::WorkLimits* limits);

}  // namespace drogue::tools
