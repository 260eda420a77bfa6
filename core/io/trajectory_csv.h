#pragma once
/// @file
/// Writes output rows as the CSV of DESIGN.md: one header row of the 1974 names (+ FROZEN,
/// Q0..QP3), one row per output time, in the case's units (angles in degrees). Each row is
/// flushed as it is written, so a run that fails part-way keeps every row before the failure.
/// A units file beside the CSV (`<csv>.units`) names each column's unit.

#include <fstream>
#include <string>

#include "core/output/output_schema.h"
#include "core/models/units.h"

namespace drogue::core::io {

/// Streams output rows to a CSV file.
class TrajectoryCsvWriter {
 public:
  /// Opens `path` and writes the header (and `path`.units); throws InputError naming the path
  /// when it cannot be written.
  TrajectoryCsvWriter(const std::string& path, units::UnitSystem system);
  /// Appends one row (SI in, case units out) and flushes.
  void Write(const OutputRow& row);

 private:
  std::ofstream out_;
  units::UnitSystem system_;
};

/// One row converted to case units (angles in degrees).
OutputRow ToCaseUnits(const OutputRow& row, units::UnitSystem system);

}  // namespace drogue::core::io
