#pragma once
/// @file
/// The [environment] table of a TOML case: the atmosphere (atmosphere = "1962" | "1976" |
/// "table", atmosphere_table = "file.csv") and [environment.wind] (model = "steady" |
/// "shear" | "table"). data/README.md lists the keys. A private header of drogue::io.

#include <functional>
#include <string>

#include "core/models/case.h"

namespace drogue::core::io {

class Table;

/// Reads the atmosphere and wind keys of `environment` (absent: the 1962 atmosphere, still
/// air) into c.atmosphere and c.wind, in the case's units (ConvertCase converts them); marks
/// them used, and leaves the table's Finish to the caller (other keys share the table).
/// Throws InputError naming the key and the value.
void ReadEnvironment(Table& environment, models::Case& c);

/// The atmosphere lines of [environment] and the [environment.wind] table of case `c` (in
/// its units: after ConvertCase kFromSi), numbers written by `number`; empty for the
/// defaults. The caller writes the [environment] header (gravity shares it). Tables are
/// written inline (the reader takes an array of rows as well as a CSV file name).
std::string WriteEnvironmentLines(const models::Case& c,
                                  const std::function<std::string(double)>& number);

/// The first environment key of `c` (SI) that a 1974 deck cannot express, with its value
/// ("environment.atmosphere = \"1976\""), or empty when the environment is the deck's own
/// (the 1962 atmosphere, still air).
std::string EnvironmentKeyNotInDeck(const models::Case& c);

}  // namespace drogue::core::io
