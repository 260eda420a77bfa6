#include "core/io/trajectory_csv.h"

#include <cmath>
#include <iomanip>

#include "core/models/error.h"

namespace drogue::core::io {

OutputRow ToCaseUnits(const OutputRow& row, units::UnitSystem system) {
  OutputRow out = row;
  const auto& columns = OutputColumns();
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    out[i] = units::FromSi(row[i], columns[i].dimension, system);
  }
  return out;
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path, units::UnitSystem system)
    : out_(path), system_(system) {
  if (!out_) throw InputError("cannot write the output CSV '" + path + "'");
  const auto& columns = OutputColumns();
  std::ofstream units_file(path + ".units");
  if (!units_file) throw InputError("cannot write the units file '" + path + ".units'");
  units_file << "column,unit\n";
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    out_ << (i ? "," : "") << columns[i].name;
    units_file << columns[i].name << ',' << units::UnitSymbol(columns[i].dimension, system)
               << '\n';
  }
  out_ << '\n';
  out_ << std::setprecision(10);
  out_.flush();
}

void TrajectoryCsvWriter::Write(const OutputRow& row) {
  const OutputRow r = ToCaseUnits(row, system_);
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    if (i) out_ << ',';
    if (!std::isnan(r[i])) out_ << r[i];  // a quantity a model does not have stays empty
  }
  out_ << '\n';
  out_.flush();
}

}  // namespace drogue::core::io
