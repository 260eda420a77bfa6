#pragma once
/// @file
/// Reading a case file of either format, chosen by the file's extension: `.deck` (a 1974
/// card deck, core/io/deck.h) or `.toml` (core/io/toml_case.h).

#include <string>
#include <vector>

#include "core/models/case.h"
#include "core/io/toml_case.h"

namespace drogue::core::io {

/// Every case in the file: a deck may stack several; a TOML file holds one. `options` say
/// which table files a TOML case may name.
std::vector<models::Case> ReadCases(const std::string& path, const TomlReadOptions& options = {});

/// The one case in the file; a deck with stacked cases throws InputError (use ReadCases).
models::Case ReadCase(const std::string& path, const TomlReadOptions& options = {});

/// Writes cases to `path` in the format its extension names. TOML holds one case: several
/// go to PATH, then PATH with "-2", "-3" … before the extension. With `tables_csv`, the
/// TOML writer puts the forebody tables into CSV files in a folder "<stem>_tables" beside
/// it. Every file is checked before any is written (core/io/output_paths.h): none may be one
/// of `inputs` or an existing non-regular file. Returns the files written.
std::vector<std::string> WriteCases(const std::vector<models::Case>& cases, const std::string& path,
                                    bool tables_csv = false,
                                    const std::vector<std::string>& inputs = {});

}  // namespace drogue::core::io
