#pragma once
/// @file
/// The 1974 printed output: the 7-line block of 14 variables at each output time (report
/// Ch. III §3, FORMAT 51 of the listing), under the same 7 header lines, in case units.

#include <array>
#include <ostream>
#include <string>

#include "core/output/output_schema.h"
#include "core/models/units.h"

namespace drogue::core::io {

/// Decimals the 1974 program prints for each of the 98 variables (FORMAT 51, as the sample
/// output shows them). Tests use them to state the printed precision of reference values.
const std::array<int, output::kNumLegacyColumns>& PrintedDecimals();

/// Writes the 1974 block report.
class TextReportWriter {
 public:
  /// `title` is the COM card.
  TextReportWriter(std::ostream& out, const std::string& title, models::units::UnitSystem system);
  /// Appends the 7-line block of one row (SI in); a header every 6 blocks, as the listing.
  void Write(const output::OutputRow& row);
  /// The closing line ("RUN ENDED BY CONSTRAINTS." or the error).
  void Close(const std::string& closing_line);

 private:
  void Header();
  std::ostream& out_;
  models::units::UnitSystem system_;
  int blocks_on_page_ = 0;
};

}  // namespace drogue::core::io
