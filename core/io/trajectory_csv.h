#pragma once
/// @file
/// Writes output rows as drogue's run CSV: one header row of the 1974 names (+ FROZEN,
/// Q0..QP3), one row per output time, in the case's units (angles in degrees). Each value is
/// printed as printf's "%.10g" (10 significant digits, trailing zeros dropped, exponent form
/// below 1e-4 or from 1e10); a quantity the formulation does not have (NaN) is an empty field.
/// Rows are formatted by FormatG10 (core/io/decimal_format.h) into a buffer and written in
/// blocks of kCsvBlockBytes; Flush/Close (and the destructor) write what is buffered, so a
/// caller that closes the writer after a failed run keeps every row before the failure.
/// A units file beside the CSV (`<csv>.units`) names each column's unit.

#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "core/io/decimal_format.h"
#include "core/output/output_schema.h"
#include "core/models/units.h"

namespace drogue::core::io {

/// Longest field: the longest "%.10g" value and the comma.
inline constexpr std::size_t kMaxCsvFieldChars = kMaxG10Chars + 1;
/// Room FormatCsvLine needs: every field at its longest, the newline, and the scratch
/// FormatG10 may leave past the last field.
inline constexpr std::size_t kMaxCsvLineChars =
    output::kNumColumns * kMaxCsvFieldChars + 1 + (kG10RoomChars - kMaxG10Chars);
/// Size of the blocks the writer hands to the file: large enough that the write calls cost
/// nothing against the formatting, small enough to lose little if the process is killed.
inline constexpr std::size_t kCsvBlockBytes = 64 * 1024;

/// Formats one row that is already in case units as a CSV line ("%.10g" values, NaN empty,
/// '\n' at the end) at `out`, which must hold kMaxCsvLineChars; returns the end.
char* FormatCsvLine(const output::OutputRow& row_case_units, char* out);

/// Writes output rows to a CSV file in blocks.
class TrajectoryCsvWriter {
 public:
  /// Opens `path`, writes `path`.units and buffers the header; throws InputError naming the
  /// path when either file cannot be opened or the units file cannot be written.
  TrajectoryCsvWriter(const std::string& path, models::units::UnitSystem system);
  /// Writes what is buffered; a failure here is lost (call Close to see it).
  ~TrajectoryCsvWriter();
  TrajectoryCsvWriter(const TrajectoryCsvWriter&) = delete;
  TrajectoryCsvWriter& operator=(const TrajectoryCsvWriter&) = delete;

  /// Appends one row (SI in, case units out); writes a block when the buffer is full.
  /// Throws RunError naming the path when a block cannot be written; the writer then stays
  /// failed and every later call throws the same error.
  void Write(const output::OutputRow& row);
  /// Writes every buffered row to the file (RunError naming the path on failure).
  void Flush();
  /// Flush, then close the file (RunError naming the path on failure). Idempotent.
  void Close();

 private:
  void WriteBlock();
  std::string path_;
  output::OutputRow si_per_case_unit_;  ///< ToSiFactor per column, looked up once (not per row)
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::string error_;  ///< the first write failure (sticky)
};

/// One row converted to case units (angles in degrees).
output::OutputRow ToCaseUnits(const output::OutputRow& row, models::units::UnitSystem system);

}  // namespace drogue::core::io
