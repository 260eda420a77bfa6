#include "core/io/trajectory_csv.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "core/models/error.h"

using drogue::core::models::InputError;
using drogue::core::output::OutputColumns;
using drogue::core::output::OutputRow;
using drogue::core::models::RunError;
using drogue::core::output::kNumColumns;
namespace units = drogue::core::models::units;

namespace drogue::core::io {

namespace {

/// Per column, units::ToSiFactor of its dimension: the SI size of one case unit.
OutputRow SiPerCaseUnit(units::UnitSystem system) {
  OutputRow factors;
  const auto& columns = OutputColumns();
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    factors[i] = units::ToSiFactor(columns[i].dimension, system);
  }
  return factors;
}

/// units::FromSi of every column (value / ToSiFactor), the factors looked up beforehand.
OutputRow DivideBy(const OutputRow& row, const OutputRow& si_per_case_unit) {
  OutputRow out;
  for (std::size_t i = 0; i < kNumColumns; ++i) out[i] = row[i] / si_per_case_unit[i];
  return out;
}

}  // namespace

OutputRow ToCaseUnits(const OutputRow& row, units::UnitSystem system) {
  return DivideBy(row, SiPerCaseUnit(system));
}

char* FormatCsvLine(const OutputRow& r, char* out) {
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    if (i) *out++ = ',';
    // "%.10g" is what an ostream at precision 10 in the default float field prints.
    if (!std::isnan(r[i])) out = FormatG10(r[i], out);  // a quantity a model lacks: empty
  }
  *out++ = '\n';
  return out;
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::string& path, units::UnitSystem system)
    : path_(path), si_per_case_unit_(SiPerCaseUnit(system)),
      file_(std::fopen(path.c_str(), "w")),
      buffer_(kCsvBlockBytes) {
  if (file_ == nullptr) {
    throw InputError("cannot write the output CSV '" + path + "': " + std::strerror(errno));
  }
  // Unbuffered: the writer's own blocks go straight to write(2), so its errors show there.
  std::setvbuf(file_, nullptr, _IONBF, 0);
  const auto& columns = OutputColumns();
  std::ofstream units_file(path + ".units");
  if (!units_file) throw InputError("cannot write the units file '" + path + ".units'");
  units_file << "column,unit\n";
  std::string header;
  for (std::size_t i = 0; i < kNumColumns; ++i) {
    header += (i ? "," : "");
    header += columns[i].name;
    units_file << columns[i].name << ',' << units::UnitSymbol(columns[i].dimension, system)
               << '\n';
  }
  header += '\n';
  units_file.flush();
  if (!units_file) throw InputError("cannot write the units file '" + path + ".units'");
  if (header.size() > buffer_.size()) buffer_.resize(header.size());
  std::memcpy(buffer_.data(), header.data(), header.size());
  used_ = header.size();
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() {
  try {
    Close();
  } catch (const RunError&) {
    // Reported only to a caller of Close; a destructor must not throw.
  }
}

void TrajectoryCsvWriter::Write(const OutputRow& row) {
  if (!error_.empty()) throw RunError(error_);
  if (file_ == nullptr) {
    throw RunError("the output CSV '" + path_ + "' is closed: no row can be added");
  }
  if (used_ + kMaxCsvLineChars > buffer_.size()) WriteBlock();
  char* const end = FormatCsvLine(DivideBy(row, si_per_case_unit_), buffer_.data() + used_);
  used_ = static_cast<std::size_t>(end - buffer_.data());
}

void TrajectoryCsvWriter::WriteBlock() {
  if (!error_.empty()) throw RunError(error_);
  if (used_ == 0) return;
  if (std::fwrite(buffer_.data(), 1, used_, file_) != used_ || std::fflush(file_) != 0) {
    error_ = "cannot write the output CSV '" + path_ + "': " + std::strerror(errno);
    throw RunError(error_);
  }
  used_ = 0;
}

void TrajectoryCsvWriter::Flush() { WriteBlock(); }

void TrajectoryCsvWriter::Close() {
  if (file_ == nullptr) {
    if (!error_.empty()) throw RunError(error_);
    return;
  }
  try {
    WriteBlock();
  } catch (const RunError&) {
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) {
    error_ = "cannot write the output CSV '" + path_ + "': " + std::strerror(errno);
    throw RunError(error_);
  }
}

}  // namespace drogue::core::io
