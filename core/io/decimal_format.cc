#include "core/io/decimal_format.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace drogue::core::io {
namespace {

/// 10^k for k = 0…308, each the double nearest to it (a decimal literal is converted to the
/// nearest double or a neighbour: within one ulp, a relative error ≤ 2^-52).
constexpr int kMaxPowerOfTen = 308;
constexpr double kPowersOfTen[kMaxPowerOfTen + 1] = {
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9,
    1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
    1e20, 1e21, 1e22, 1e23, 1e24, 1e25, 1e26, 1e27, 1e28, 1e29,
    1e30, 1e31, 1e32, 1e33, 1e34, 1e35, 1e36, 1e37, 1e38, 1e39,
    1e40, 1e41, 1e42, 1e43, 1e44, 1e45, 1e46, 1e47, 1e48, 1e49,
    1e50, 1e51, 1e52, 1e53, 1e54, 1e55, 1e56, 1e57, 1e58, 1e59,
    1e60, 1e61, 1e62, 1e63, 1e64, 1e65, 1e66, 1e67, 1e68, 1e69,
    1e70, 1e71, 1e72, 1e73, 1e74, 1e75, 1e76, 1e77, 1e78, 1e79,
    1e80, 1e81, 1e82, 1e83, 1e84, 1e85, 1e86, 1e87, 1e88, 1e89,
    1e90, 1e91, 1e92, 1e93, 1e94, 1e95, 1e96, 1e97, 1e98, 1e99,
    1e100, 1e101, 1e102, 1e103, 1e104, 1e105, 1e106, 1e107, 1e108, 1e109,
    1e110, 1e111, 1e112, 1e113, 1e114, 1e115, 1e116, 1e117, 1e118, 1e119,
    1e120, 1e121, 1e122, 1e123, 1e124, 1e125, 1e126, 1e127, 1e128, 1e129,
    1e130, 1e131, 1e132, 1e133, 1e134, 1e135, 1e136, 1e137, 1e138, 1e139,
    1e140, 1e141, 1e142, 1e143, 1e144, 1e145, 1e146, 1e147, 1e148, 1e149,
    1e150, 1e151, 1e152, 1e153, 1e154, 1e155, 1e156, 1e157, 1e158, 1e159,
    1e160, 1e161, 1e162, 1e163, 1e164, 1e165, 1e166, 1e167, 1e168, 1e169,
    1e170, 1e171, 1e172, 1e173, 1e174, 1e175, 1e176, 1e177, 1e178, 1e179,
    1e180, 1e181, 1e182, 1e183, 1e184, 1e185, 1e186, 1e187, 1e188, 1e189,
    1e190, 1e191, 1e192, 1e193, 1e194, 1e195, 1e196, 1e197, 1e198, 1e199,
    1e200, 1e201, 1e202, 1e203, 1e204, 1e205, 1e206, 1e207, 1e208, 1e209,
    1e210, 1e211, 1e212, 1e213, 1e214, 1e215, 1e216, 1e217, 1e218, 1e219,
    1e220, 1e221, 1e222, 1e223, 1e224, 1e225, 1e226, 1e227, 1e228, 1e229,
    1e230, 1e231, 1e232, 1e233, 1e234, 1e235, 1e236, 1e237, 1e238, 1e239,
    1e240, 1e241, 1e242, 1e243, 1e244, 1e245, 1e246, 1e247, 1e248, 1e249,
    1e250, 1e251, 1e252, 1e253, 1e254, 1e255, 1e256, 1e257, 1e258, 1e259,
    1e260, 1e261, 1e262, 1e263, 1e264, 1e265, 1e266, 1e267, 1e268, 1e269,
    1e270, 1e271, 1e272, 1e273, 1e274, 1e275, 1e276, 1e277, 1e278, 1e279,
    1e280, 1e281, 1e282, 1e283, 1e284, 1e285, 1e286, 1e287, 1e288, 1e289,
    1e290, 1e291, 1e292, 1e293, 1e294, 1e295, 1e296, 1e297, 1e298, 1e299,
    1e300, 1e301, 1e302, 1e303, 1e304, 1e305, 1e306, 1e307, 1e308,
};
/// 10-digit integers are [kTenDigitsBegin, kTenDigitsEnd).
constexpr std::uint64_t kTenDigitsBegin = 1'000'000'000;
constexpr std::uint64_t kTenDigitsEnd = 10'000'000'000;
/// How close to ½ the scaled value's fraction may come before the rounding is left to the
/// fixed-precision path: more than the largest error of the scaling, 3·2^-53·2^34 < 2^-17
/// (see FormatG10).
constexpr double kTieMargin = 0x1p-16;

/// The fixed-precision path: std::to_chars(general, p) is printf's "%.pg" in the C locale
/// (the standard says so), and the reference this file's fast path must equal.
char* FormatG10Exact(double value, char* out) {
  return std::to_chars(out, out + kMaxG10Chars, value, std::chars_format::general,
                       kG10SignificantDigits)
      .ptr;
}

/// "00" … "99".
constexpr char kTwoDigits[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// Writes `n` < 100000 as exactly five digits (leading zeros kept).
void WriteFiveDigits(std::uint32_t n, char* out) {
  const std::uint32_t high = n / 10'000;
  const std::uint32_t low = n % 10'000;
  out[0] = static_cast<char>('0' + high);
  std::memcpy(out + 1, kTwoDigits + 2 * (low / 100), 2);
  std::memcpy(out + 3, kTwoDigits + 2 * (low % 100), 2);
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

// Why the fast path is exact.
//
// For a normal |x| with decimal exponent E (10^E ≤ |x| < 10^(E+1)), "%.10g" prints N, the
// integer nearest to t = |x|·10^s with s = 9 − E (ties to even), 10^9 ≤ N ≤ 10^10, where
// N = 10^10 means 1·10^(E+1). y = fl(|x|·P) (s ≥ 0) or fl(|x| / P) (s < 0), P the table's
// 10^|s| (relative error ≤ 2u, u = 2^-53), carries a relative error ≤ (1 + 2u)(1 + u) − 1
// < 3.01u, so |y − t| < 3.01·2^-53·2^34 < 2^-17 while t < 2^34. When y's fractional part is
// farther than kTieMargin = 2^-16 from ½, t lies on the same side of the half-integer as y,
// so round(t) = round(y) whatever the tie rule; nearer (a tie, or too close to call) the
// fixed-precision path decides. E is first estimated as ⌊e2·log10 2⌋ from the binary
// exponent e2, which is E or E − 1; with E − 1 the rounded value exceeds 10^10 and the next
// exponent is tried (a value of exactly 10^10 there means 10^10 ≤ t < 10^10 + ½: the
// 10-digit rounding is 1·10^(E−1+1), which is what is written). Subnormals, E < −299 (10^s
// would overflow), inf and nan take the fixed-precision path; zero is written here.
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
  std::uint64_t bits;
  std::memcpy(&bits, &magnitude, sizeof bits);
  const int binary_exponent = static_cast<int>(bits >> 52) - 1023;
  // ⌊e2·log10 2⌋ for |e2| ≤ 1650 (78913 / 2^18 = log10 2 to 6·10^-7, arithmetic shift = floor).
  int exponent = (binary_exponent * 78913) >> 18;
  std::uint64_t rounded = 0;
  for (;;) {
    const int scale = kG10SignificantDigits - 1 - exponent;
    if (scale > kMaxPowerOfTen) {
      return FormatG10Exact(value, out);
    }
    const double y = scale >= 0 ? magnitude * kPowersOfTen[scale]
                                : magnitude / kPowersOfTen[-scale];
    const auto whole = static_cast<std::uint64_t>(y);  // ⌊y⌋: 1 ≤ y < 2^37
    const double fraction = y - static_cast<double>(whole);  // exact (Sterbenz)
    if (std::fabs(fraction - 0.5) <= kTieMargin) return FormatG10Exact(value, out);
    rounded = whole + (fraction > 0.5 ? 1 : 0);
    if (rounded <= kTenDigitsEnd) break;
    ++exponent;  // the estimate was E − 1
  }
  if (rounded < kTenDigitsBegin) return FormatG10Exact(value, out);  // not reached (see above)
  if (rounded == kTenDigitsEnd) {  // 9.999999999|5… → 1e(E + 1)
    rounded = kTenDigitsBegin;
    ++exponent;
  }
  char digits[kG10SignificantDigits];
  WriteFiveDigits(static_cast<std::uint32_t>(rounded / 100'000), digits);
  WriteFiveDigits(static_cast<std::uint32_t>(rounded % 100'000), digits + 5);
  int num_digits = kG10SignificantDigits;
  while (num_digits > 1 && digits[num_digits - 1] == '0') --num_digits;
  const bool negative = value < 0;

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
