#pragma once
/// @file
/// Reading back a run's CSV (the one TrajectoryCsvWriter writes: one header row of column
/// names, one row per output time) by its header, with the units file beside it
/// (PATH.units: "column,unit" rows). The browser viewer reads runs so; any later reader of
/// run CSVs should use this one too.

#include <cstddef>
#include <string>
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

/// Reads `path` and `path`.units. Throws InputError naming the file (and the line and column
/// where it applies) when a file cannot be read, the header is empty or repeats a name, a
/// row has another number of fields than the header, a field is not a number, the file has
/// no data row, or the units file does not list a column of the header.
RunTable ReadRunTable(const std::string& path);

}  // namespace drogue::core::io
