#pragma once
/// @file
/// Reading a case file of either format, chosen by the file's extension: `.deck` (a 1974
/// card deck, core/io/deck.h) or `.toml` (core/io/toml_case.h).

#include <string>
#include <vector>

#include "core/models/case.h"

namespace drogue::core::io {

/// Every case in the file: a deck may stack several; a TOML file holds one.
std::vector<Case> ReadCases(const std::string& path);

/// The one case in the file; a deck with stacked cases throws InputError (use ReadCases).
Case ReadCase(const std::string& path);

/// Writes cases to `path` in the format its extension names. TOML holds one case: several
/// go to PATH, then PATH with "-2", "-3" … before the extension. With `tables_csv`, the
/// TOML writer puts the forebody tables into CSV files in a folder "<stem>_tables" beside
/// it. Returns the files written.
std::vector<std::string> WriteCases(const std::vector<Case>& cases, const std::string& path,
                                    bool tables_csv = false);

}  // namespace drogue::core::io
