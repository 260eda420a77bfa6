#pragma once
/// @file
/// The TOML form of a recovery-sequence case (issue 14; docs/multibody-case.md gives the
/// schema): a tree of bodies joined by links and risers, and the events that change it during
/// the run. A file is a sequence case when it has any of the top-level tables `[sequence]`,
/// `[[bodies]]`, `[[links]]`, `[[risers]]` or `[[events]]`; the 1974-pair reader
/// (core/io/toml_case.h) refuses such a file, naming why.
///
/// Read through the same machinery as the TOML case (core/io/toml_parse.h, toml_table.h):
/// the same screen, size cap, table-file rules (TomlReadOptions), units ("english" |
/// "metric", every value in that system, angles in degrees), [environment] (atmosphere, wind,
/// gravity: core/io/toml_environment.h, toml_gravity.h) and body keys (mass, inertia,
/// initial state: core/io/toml_bodies.h). Every malformed item throws InputError naming the
/// key ("events[2].trigger.altitude") and the value.

#include <optional>
#include <string>
#include <string_view>

#include "core/io/toml_case.h"
#include "core/models/units.h"
#include "core/models/case.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::io {

/// A sequence case as read: the SequenceCase (SI) and the unit system of its file, in which
/// the outputs are written.
struct SequenceCaseFile {
  sequence::SequenceCase sequence;
  models::units::UnitSystem units = models::units::UnitSystem::kMetric;
  /// [case_1974] as a pair Case (SI) on the sequence's schedule (T0 = t_start, TTT = t_end,
  /// DT1 = output_interval, DTP1 = 1, no altitude stop, EPSI = ETA1 = 0), whose model the
  /// law_1974 bodies and tether take; empty without [case_1974].
  std::optional<models::Case> case_1974;
};

/// Whether the TOML file at `path` (a *.toml name) is a sequence case: false for another
/// extension; reads and parses the file (InputError as the reader's on a bad file).
bool IsSequenceCaseFile(const std::string& path);

/// Reads a sequence case file (at most kMaxInputFileBytes).
SequenceCaseFile ReadSequenceFile(const std::string& path, const TomlReadOptions& options = {});

/// Parses sequence case text; CSV table paths resolve against `base_dir`, `source` prefixes
/// messages.
SequenceCaseFile ParseSequenceCase(std::string_view text, const std::string& base_dir,
                                   const std::string& source = "",
                                   const TomlReadOptions& options = {});

}  // namespace drogue::core::io
