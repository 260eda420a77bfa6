#pragma once
/// @file
/// The 1974 program's printed input listing (main program lines 1600–1830, FORMATs 11–21
/// and 5–67; the sample's echo is seed lines 3861–4211): the body characteristics and
/// control variables, the tether, decelerator and inflation data with the derived AP, FREQP
/// and WTP, the load–strain arrays, the TTIP/SSP history and, when OPPRIN = 1, every
/// aerodynamic table. `drogue run --report` writes it before the first output block.
///
/// Layout: the listing's labels and value order, in columns of 10 (the tables in the
/// listing's 16F8.3, 8F15.3 and 8F10.3), numbers as FORTRAN F editing prints them (no
/// leading zero: ".0100", "-2.000"; a whole option flag as "1."). The listing's FORMAT
/// statements are damaged in the OCR, so the column positions are not the 1974 ones
/// character for character; the labels, the order and the printed decimals are.

#include <ostream>
#include <string>

#include "core/models/case.h"

namespace drogue::core::io {

/// A value as FORTRAN Fw.d editing prints it, right-justified in `width` columns: `decimals`
/// digits after the point, no zero before it (".010", "-.5"), and "1." for d = 0.
std::string FortranFixed(double value, int width, int decimals);

/// Writes the input listing of `c` (SI inside; printed in the case's units). The title
/// lines are the report's own (TextReportWriter); this is what follows them.
void WriteInputEcho(std::ostream& out, const models::Case& c);

}  // namespace drogue::core::io
