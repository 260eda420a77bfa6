#pragma once
/// @file
/// What the 1974-pair TOML reader (core/io/toml_case.cc) and the sequence reader
/// (core/io/toml_sequence.cc) take from each other. Private to drogue_io (toml++).

#include <toml++/toml.h>

#include "core/io/toml_table.h"
#include "core/models/case.h"

namespace drogue::core::io {

/// Whether `root` is a sequence case: it has a top-level [sequence], [[bodies]], [[links]],
/// [[risers]] or [[events]] (core/io/toml_sequence.h). The pair reader refuses such a file.
bool IsSequenceCaseRoot(const toml::table& root);

/// The keys of a [forebody.aero] table (OPSYM OPDA PPHIE … CCA …, as the pair reader reads
/// them) and the reference area and length S and D beside them, into c.forebody_aero and
/// c.forebody.ref_area / ref_length in c.units (ConvertCase converts them); finishes `aero`.
void ReadForebodyAeroWithReference(Table& aero, models::Case& c);

/// The 1974 pair inside another case (a sequence's [case_1974], core/io/toml_sequence.h): the
/// pair case's tables under `table` ([forebody] [forebody.aero] [decelerator]
/// [decelerator.aero] [tether] [inflation] [initial], keys as core/io/toml_case.h), read by
/// the pair reader in `units`; the title, units, OPPRIN/OPPLOT, [environment] and [control]
/// are the embedding case's (not read here: the returned Case, in SI, keeps their defaults).
models::Case ReadEmbeddedPairCase(const toml::table& table, const std::string& path, const Context& context,
                          models::units::UnitSystem units);

}  // namespace drogue::core::io
