#pragma once
/// @file
/// Reading the case a front end is given (the CASE argument of the subcommands, the path of
/// drogue.load_case): a deck, a TOML case, or the refusal of a sequence case where only a
/// 1974-pair case will do.

#include <string>
#include <vector>

#include "core/models/case.h"

namespace drogue::core::app {

/// The `index`-th (1-based) case of a deck (*.deck) or TOML case (*.toml); throws
/// core::InputError naming the file and what is wrong.
/// `allow_any_table_path` lets a TOML case name table files anywhere (core/io/input_file.h).
models::Case LoadCase(const std::string& path, int index = 1, bool allow_any_table_path = false);

/// Every case of the file (a deck may stack several); throws core::InputError as LoadCase.
std::vector<models::Case> LoadCases(const std::string& path, bool allow_any_table_path = false);

/// The `index`-th (1-based) of `cases`, read from `path`; throws core::InputError naming the
/// file and the number of cases when there is no such case.
models::Case PickCase(const std::vector<models::Case>& cases, const std::string& path, int index);

/// The cases `drogue compare` runs both formulations on: every case of a deck or TOML pair
/// case (LoadCases), or of a sequence case its 1974 pair — the [case_1974] items of its
/// law_1974 bodies and tether, on the sequence's schedule (io::SequenceCaseFile::case_1974)
/// — with `note` naming what of the sequence the comparison leaves out (its other bodies,
/// links, risers and events; empty: nothing). A sequence case without a 1974 pair throws
/// core::InputError saying why.
std::vector<models::Case> LoadComparedCases(const std::string& path, bool allow_any_table_path,
                                    std::string* note);

/// Throws core::InputError "PATH: is a sequence case …: WHY" when `path` is a sequence case
/// (core/io/toml_sequence.h), which only `drogue run` runs; `why` says what the command
/// needs that such a case has not.
void RefuseSequenceCase(const std::string& path, const std::string& why);

}  // namespace drogue::core::app
