// Tests core/io/decimal_format.h: FormatG10 against the C library's snprintf("%.10g") (the
// definition it must equal byte for byte) on random doubles over the whole exponent range,
// on decimals at and just beside the 10-digit rounding midpoints (exact ties, ties only in
// the digits, and fractions within and beyond the fast path's tie margin), and on the edge
// cases of the layout and of the rounding.
#include "core/io/decimal_format.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace drogue::core::io {
namespace {

using Limits = std::numeric_limits<double>;

std::string Printf(double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.10g", v);
  return std::string(buf, static_cast<std::size_t>(n));
}

/// FormatG10's text, checked against the promised kMaxG10Chars, with a guard past
/// kG10RoomChars that must stay untouched.
std::string Formatted(double v) {
  constexpr std::size_t kGuardChars = 8;
  char buf[kG10RoomChars + kGuardChars];
  std::memset(buf, '#', sizeof buf);
  const char* const end = FormatG10(v, buf);
  EXPECT_LE(static_cast<std::size_t>(end - buf), kMaxG10Chars) << Printf(v);
  EXPECT_EQ(std::string(buf + kG10RoomChars, kGuardChars), std::string(kGuardChars, '#'))
      << Printf(v);
  return std::string(static_cast<const char*>(buf), end);
}

/// Counts the values of `values` FormatG10 prints differently from printf, reporting the
/// first few (a count keeps a million-value loop from flooding the log).
int CountMismatches(const std::vector<double>& values) {
  constexpr int kReported = 10;
  int mismatches = 0;
  for (const double v : values) {
    const std::string expected = Printf(v);
    const std::string got = Formatted(v);
    if (got != expected && ++mismatches <= kReported) {
      char bits[32];
      std::snprintf(bits, sizeof bits, "%a", v);
      ADD_FAILURE() << bits << ": printf " << expected << ", FormatG10 " << got;
    }
  }
  return mismatches;
}

double FromBits(std::uint64_t bits) {
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

TEST(DecimalFormat, EdgeCasesMatchPrintf) {
  std::vector<double> values = {
      0.0, -0.0, 1.0, -1.0, 0.5, 0.1, 0.01,
      Limits::min(), -Limits::min(), Limits::max(), -Limits::max(),
      Limits::denorm_min(), -Limits::denorm_min(), Limits::min() / 3.0, 1e-310, 4.9e-320,
      std::nextafter(Limits::min(), 0.0),  // the largest subnormal
      Limits::infinity(), -Limits::infinity(), Limits::quiet_NaN(), -Limits::quiet_NaN(),
      Limits::epsilon(),
      // the fixed/exponent switch, before and after rounding
      1e-5, 1e-4, 9.99999999e-5, 0.00009999999999, 0.000099999999995, 0.00009999999999949,
      9999999999.0, 9999999999.4, 9999999999.5, 9.9999999995e9, 9.99999999949e9, 1e10,
      12345678901.0, 123456789012.0,
      // midpoints: exact ties (integers) and ties only in the digits
      12345678905.0, 12345678915.0, 98765432105.0, 0.12345678905, 1.0000000005, 2.0000000005,
      1.2345678905e-100, 1.2345678905e100, 9.9999999995, 0.99999999995,
      // just above a midpoint
      1.00000000051, 1.000000000500001, 9.999999999500001,
      // carries through every digit
      9.9999999996, 99999.999996, 0.099999999996, 9.99999999996e-5, 9.99999999996e9,
      9.99999999996e99, 9.99999999996e-100,
      // integers and three-digit exponents
      100.0, 123456.0, 1e15, 1e22, 1e100, 1e-100, 1e300, 1e-300, 1.5e308, 2.5e-308,
      123456.7890123, 2.0 / 3.0 * 1000.0, 1.0 / 3.0};
  for (int e = -308; e <= 308; ++e) {  // every power of ten, and its neighbours
    const double p = std::pow(10.0, e);
    values.push_back(p);
    values.push_back(std::nextafter(p, 0.0));
    values.push_back(std::nextafter(p, Limits::infinity()));
    values.push_back(-p);
  }
  EXPECT_EQ(CountMismatches(values), 0);
}

TEST(DecimalFormat, RandomBitPatternsMatchPrintf) {
  // Uniform over the bit patterns: every exponent equally likely, subnormals, inf and nan too.
  constexpr int kCount = 1'000'000;
  std::mt19937_64 rng(20240607);
  std::vector<double> values(kCount);
  for (double& v : values) v = FromBits(rng());
  EXPECT_EQ(CountMismatches(values), 0);
}

TEST(DecimalFormat, RandomNearTiesMatchPrintf) {
  // Doubles nearest to random 11-digit decimals, half of them ending in 5 (exact ties for
  // integers, ties in the digits only otherwise), and to decimals a few units of the 17th
  // digit beside them: the roundings a scaled value can get wrong.
  constexpr int kCount = 300'000;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> mantissa(10'000'000'000, 99'999'999'999);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::uniform_int_distribution<std::int64_t> offset_units(1, 99);
  std::vector<double> values;
  values.reserve(kCount);
  char text[40];
  for (int i = 0; i < kCount; ++i) {
    std::int64_t m = mantissa(rng);
    if (i % 2 == 0) m = m / 10 * 10 + 5;
    const int e = i % 4 < 2 ? 0 : exponent(rng);
    // The 11 digits as they are, or with 6 more: 1…99 units of the 17th digit above or below
    // (10^-6 to 10^-4 of the last digit kept, straddling kTieMargin).
    const std::int64_t offset = (i % 3 == 0 ? 0 : offset_units(rng)) * (i % 3 == 2 ? -1 : 1);
    const int extra_digits = i % 3 == 0 ? 0 : 6;
    std::int64_t scaled = m;
    for (int d = 0; d < extra_digits; ++d) scaled *= 10;
    std::snprintf(text, sizeof text, "%llde%d", static_cast<long long>(scaled + offset),
                  e - extra_digits);
    values.push_back(std::strtod(text, nullptr));
  }
  EXPECT_EQ(CountMismatches(values), 0);
}

TEST(DecimalFormat, LongestFieldIsTheDeclaredMaximum) {
  EXPECT_EQ(Formatted(-1.234567891e-300).size(), kMaxG10Chars);
}

}  // namespace
}  // namespace drogue::core::io
