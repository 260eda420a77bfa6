#include "core/io/decimal_format.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace drogue::core::io {
namespace {

/// Longest shortest-form text of a double: "-d.dddddddddddddddde-308" (17 digits).
constexpr std::size_t kMaxShortestChars = 24;
/// Most significant digits of a shortest round-trip form.
constexpr int kMaxShortestDigits = 17;

/// The fixed-precision path: std::to_chars(general, p) is printf's "%.pg" in the C locale
/// (the standard says so), and the reference this file's fast path must equal.
char* FormatG10Exact(double value, char* out) {
  return std::to_chars(out, out + kMaxG10Chars, value, std::chars_format::general,
                       kG10SignificantDigits)
      .ptr;
}

/// Writes the decimal exponent of the "e" form: sign and at least two digits, as printf does.
char* WriteExponent(int exponent, char* out) {
  *out++ = 'e';
  if (exponent < 0) {
    *out++ = '-';
    exponent = -exponent;
  } else {
    *out++ = '+';
  }
  if (exponent >= 100) {
    *out++ = static_cast<char>('0' + exponent / 100);
    exponent %= 100;
  }
  *out++ = static_cast<char>('0' + exponent / 10);
  *out++ = static_cast<char>('0' + exponent % 10);
  return out;
}

char* Copy(const char* from, int count, char* out) {
  std::memcpy(out, from, static_cast<std::size_t>(count));
  return out + count;
}

char* Fill(char c, int count, char* out) {
  std::memset(out, c, static_cast<std::size_t>(count));
  return out + count;
}

}  // namespace

// Why rounding the shortest digits is exact, except for one case.
//
// Let x be the double (finite, normal, non-zero), I the interval of reals that parse back to
// x (its width is at most one ulp, ≤ 2^-52·|x| ≈ 2.2e-16·|x|), and D the shortest digits
// to_chars prints: D lies in I, and no decimal with fewer significant digits does. Near x the
// decimals of at most 11 significant digits are spaced by more than 1e-11·|x|, so I holds at
// most one of them. "%.10g" rounds x to 10 digits; its result changes only at the midpoints
// of the 10-digit decimals, which are 11-digit decimals ending in 5. Rounding D instead of x
// can differ only if such a midpoint M lies between D and x (or is one of them, where the tie
// rule decides), so in I. Then M is the only decimal of ≤ 11 digits in I; D, the shortest in
// I, has ≤ 11 digits, so D = M. Hence, unless D has exactly 11 digits and the 11th is 5,
// rounding D to 10 digits gives what rounding x gives (D of ≤ 10 digits is then its own
// rounding); in that one case (a tie in D that need not be a tie in x, e.g. 12345678905
// exactly vs 0.12345678905, whose binary value is not the decimal) the fixed-precision path
// decides. With 12 or more digits and an 11th digit 5, D lies strictly above the midpoint
// (its last digit is not 0), so it rounds up. Subnormals have an ulp that is not small
// against 1e-11·|x| and take the fixed-precision path, as do zero's sign, inf and nan (zero
// is written here).
char* FormatG10(double value, char* out) {
  if (value == 0.0) {
    if (std::signbit(value)) *out++ = '-';
    *out++ = '0';
    return out;
  }
  const double magnitude = std::fabs(value);
  if (!(magnitude >= std::numeric_limits<double>::min() &&
        magnitude <= std::numeric_limits<double>::max())) {
    return FormatG10Exact(value, out);  // subnormal, inf, nan
  }

  char shortest[kMaxShortestChars];
  const char* const shortest_end =
      std::to_chars(shortest, shortest + kMaxShortestChars, value, std::chars_format::scientific)
          .ptr;
  // "[-]d[.ddd]e±XX[X]": collect the digits and the exponent.
  const char* p = shortest;
  const bool negative = *p == '-';
  if (negative) ++p;
  char digits[kMaxShortestDigits];
  int num_digits = 0;
  digits[num_digits++] = *p++;
  if (*p == '.') {
    for (++p; *p != 'e'; ++p) digits[num_digits++] = *p;
  }
  ++p;  // 'e'
  const bool exponent_negative = *p++ == '-';
  int exponent = 0;
  for (; p != shortest_end; ++p) exponent = exponent * 10 + (*p - '0');
  if (exponent_negative) exponent = -exponent;

  if (num_digits > kG10SignificantDigits) {
    const char first_dropped = digits[kG10SignificantDigits];
    if (num_digits == kG10SignificantDigits + 1 && first_dropped == '5') {
      return FormatG10Exact(value, out);  // a tie in D, maybe not in x (see above)
    }
    num_digits = kG10SignificantDigits;
    if (first_dropped >= '5') {
      int i = num_digits - 1;
      for (; i >= 0 && digits[i] == '9'; --i) digits[i] = '0';
      if (i >= 0) {
        ++digits[i];
      } else {  // 9.999999999|5… → 1e(exponent + 1)
        digits[0] = '1';
        ++exponent;
      }
    }
    while (num_digits > 1 && digits[num_digits - 1] == '0') --num_digits;
  }

  if (negative) *out++ = '-';
  if (exponent < -4 || exponent >= kG10SignificantDigits) {  // d.ddde±XX
    *out++ = digits[0];
    if (num_digits > 1) {
      *out++ = '.';
      out = Copy(digits + 1, num_digits - 1, out);
    }
    return WriteExponent(exponent, out);
  }
  if (exponent < 0) {  // 0.000ddd
    *out++ = '0';
    *out++ = '.';
    out = Fill('0', -exponent - 1, out);
    return Copy(digits, num_digits, out);
  }
  const int integer_digits = exponent + 1;  // ddd[.ddd]
  if (num_digits <= integer_digits) {
    out = Copy(digits, num_digits, out);
    return Fill('0', integer_digits - num_digits, out);
  }
  out = Copy(digits, integer_digits, out);
  *out++ = '.';
  return Copy(digits + integer_digits, num_digits - integer_digits, out);
}

}  // namespace drogue::core::io
