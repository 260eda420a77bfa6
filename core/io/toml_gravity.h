#pragma once
/// @file
/// The gravity keys of a TOML case's [environment] table (internal to drogue::io):
///
/// ```toml
/// [environment]
/// gravity = "inverse-square"        # default: the 1974 law G0·(RE/(RE + Z))²
/// gravity = "constant"              # with g = 9.81 (case units, magnitude, along −Z)
/// gravity = "table"                 # with gravity_table = "g.csv": rows "altitude, g",
///                                   # altitudes strictly increasing; outside them an error
/// ```

#include <string>

#include "core/io/toml_table.h"
#include "core/models/case.h"

namespace drogue::core::io {

/// Reads gravity, g and gravity_table of [environment] (which may be absent) into c.gravity,
/// in SI (c.units gives the case's units). Marks only its own keys used.
void ReadGravity(Table& environment, models::Case& c);

/// The [environment] lines of c.gravity in c.units (empty for the default law); a table law
/// names its CSV file again and its text is returned in `csv_text`.
std::string WriteGravityLines(const models::Case& c, std::string* csv_text);

}  // namespace drogue::core::io
