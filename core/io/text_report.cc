#include "core/io/text_report.h"

#include <cmath>
#include <cstdio>

#include "core/io/trajectory_csv.h"

using drogue::core::output::OutputColumns;
using drogue::core::output::OutputRow;
using drogue::core::output::kNumLegacyColumns;
namespace units = drogue::core::models::units;

namespace drogue::core::io {

const std::array<int, kNumLegacyColumns>& PrintedDecimals() {
  // Line by line as the sample output prints them (the OCR of FORMAT 51 is damaged).
  static const std::array<int, kNumLegacyColumns> kDecimals{{
      4, 0, 3, 3, 0, 3, 2, 0, 0, 2, 2, 0, 3, 3,  // T … CMP
      0, 0, 3, 3, 3, 3, 3, 3, 0, 2, 2, 3, 3, 3,  // TXB … AMP
      0, 0, 3, 3, 0, 3, 2, 0, 0, 2, 2, 0, 0, 2,  // TYB … DYPRP
      0, 3, 3, 3, 0, 3, 3, 3, 3, 3, 3, 0, 0, 3,  // TZB … ALPPE
      3, 3, 3, 3, 0, 3, 3, 3, 3, 3, 3, 0, 0, 3,  // GAME … GAMPE
      3, 3, 3, 3, 0, 3, 3, 3, 0, 3, 3, 3, 0, 0,  // CHIE … PULAN
      1, 1, 2, 1, 1, 1, 1, 2, 2, 2, 5, 5, 5, 2,  // MPAL … XPBDI
  }};
  return kDecimals;
}

TextReportWriter::TextReportWriter(std::ostream& out, const std::string& title,
                                   units::UnitSystem system)
    : out_(out), system_(system) {
  out_ << "     TRAJECTORY OF A RIGID BODY WITH 6 D.O.F. CONNECTED TO A RIGID PARACHUTE WITH "
          "5 D.O.F. BY AN ELASTIC TETHER\n\n"
       << "                       " << title << "\n\n";
}

void TextReportWriter::Header() {
  const auto& columns = OutputColumns();
  out_ << '\n';
  for (std::size_t line = 0; line < 7; ++line) {
    out_ << "   ";
    for (std::size_t k = 0; k < 14; ++k) {
      char buf[16];
      std::snprintf(buf, sizeof buf, "%9s", std::string(columns[line * 14 + k].name).c_str());
      out_ << buf;
    }
    out_ << '\n';
  }
}

void TextReportWriter::Write(const OutputRow& row) {
  if (blocks_on_page_ % 6 == 0) Header();
  ++blocks_on_page_;
  const OutputRow r = ToCaseUnits(row, system_);
  const auto& decimals = PrintedDecimals();
  out_ << '\n';
  for (std::size_t line = 0; line < 7; ++line) {
    out_ << "   ";
    for (std::size_t k = 0; k < 14; ++k) {
      const std::size_t i = line * 14 + k;
      char buf[32];
      std::snprintf(buf, sizeof buf, "%9.*f", decimals[i], r[i]);
      out_ << buf;
    }
    out_ << '\n';
  }
}

void TextReportWriter::Close(const std::string& closing_line) {
  out_ << "\n     " << closing_line << "\n";
}

}  // namespace drogue::core::io
