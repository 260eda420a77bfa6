#pragma once
/// @file
/// Reading back a run's CSV (the one TrajectoryCsvWriter writes: one header row of column
/// names, one row per output time) by its header, with the units file beside it
/// (PATH.units: "column,unit" rows). The browser viewer reads runs so; any later reader of
/// run CSVs should use this one too.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace drogue::core::io {

/// A run's columns by name, as read from its CSV (values in the file's units).
struct RunTable {
  std::string path;                          ///< the CSV read
  std::vector<std::string> names;            ///< header, in file order
  std::vector<std::string> units;            ///< unit of each column ("" dimensionless)
  std::vector<std::vector<double>> columns;  ///< values by column; an empty field is NaN

  /// Number of data rows.
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  /// Whether the header has `name`.
  bool Has(const std::string& name) const;
  /// The column `name`; InputError naming the file and the column when it is absent.
  const std::vector<double>& Column(const std::string& name) const;
  /// The unit of column `name` (InputError when absent).
  const std::string& Unit(const std::string& name) const;
};

/// The largest run CSV read [bytes]: a full 107-column row is ~1.2 kB, so 256 MiB is some
/// 200 000 rows (the data/ cases write at most a few thousand); it bounds what an endless or
/// growing file can make `drogue view` hold.
inline constexpr std::size_t kMaxRunCsvBytes = std::size_t{256} << 20;

/// The largest units file read [bytes]: one short line per column (~2 kB for 107 columns).
inline constexpr std::size_t kMaxRunUnitsBytes = std::size_t{1} << 20;

/// Parses a run CSV's text and its units file's text; `path` and `units_path` name them in
/// messages. Throws InputError naming the file (and the line and column where it applies)
/// when the header is empty or repeats a name, a row has another number of fields than the
/// header, a field is not a number, there is no data row, a unit is not printable ASCII, or
/// the units file does not list a column of the header. Text from the files is quoted in a
/// message only as a short excerpt (core/io/input_file.h).
RunTable ParseRunTable(std::string_view csv, std::string_view units, const std::string& path,
                       const std::string& units_path);

/// Reads `path` and `path`.units (regular files within kMaxRunCsvBytes and kMaxRunUnitsBytes,
/// core/io/input_file.h) and parses them as ParseRunTable does.
RunTable ReadRunTable(const std::string& path);

}  // namespace drogue::core::io
