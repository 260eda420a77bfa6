#pragma once
/// @file
/// printf's "%.10g" for one double, byte for byte, several times faster than
/// std::to_chars(general, 10): the value scaled by a tabled power of ten to about a 10-digit
/// integer (one multiplication) and rounded here unless its fraction is too close
/// to ½ to call; those, subnormals and values below 1e-299 take std::to_chars(general, 10)
/// (decimal_format.cc says why that is exact).

#include <cstddef>

namespace drogue::core::io {

/// Significant digits FormatG10 prints (the "10" of "%.10g").
inline constexpr int kG10SignificantDigits = 10;
/// Longest text FormatG10 writes: sign, 10 digits, point, "e-308".
inline constexpr std::size_t kMaxG10Chars = 17;
/// Room FormatG10 needs at `out`: past the end it returns it may leave scratch digits (it
/// copies all ten digits at once), up to here.
inline constexpr std::size_t kG10RoomChars = 24;

/// Writes `value` at `out` exactly as snprintf("%.10g") does in the C locale (10 significant
/// digits, trailing zeros and a bare point dropped, exponent form "d.ddde±XX" when the
/// exponent after rounding is < −4 or ≥ 10, "-0", "inf", "-inf", "nan", "-nan"); `out` must
/// hold kG10RoomChars. Returns the end of the text, at most kMaxG10Chars on (no NUL).
char* FormatG10(double value, char* out);

}  // namespace drogue::core::io
