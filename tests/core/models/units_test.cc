#include "core/models/units.h"

#include <gtest/gtest.h>

namespace drogue::core::models::units {
namespace {

// The report's printed factors (Ch. III §6) are cut after 8–14 significant digits, some
// truncated rather than rounded (47.880258 for 47.88025898…): ours must agree to within one
// unit of the last printed digit, `last_digit`.
void ExpectPrinted(double ours, double printed, double last_digit) {
  EXPECT_NEAR(ours, printed, last_digit) << "ours " << ours << " printed " << printed;
}

TEST(UnitsTest, EnglishFactorsMatchTheReportTable) {
  const UnitSystem en = UnitSystem::kEnglish;
  ExpectPrinted(ToSiFactor(Dimension::kForce, en), 4.4482216152605, 1e-13);
  ExpectPrinted(ToSiFactor(Dimension::kMass, en), 14.5939029, 1e-7);
  ExpectPrinted(ToSiFactor(Dimension::kPressure, en), 47.880258, 1e-6);
  ExpectPrinted(ToSiFactor(Dimension::kArea, en), 0.09290304, 1e-8);
  // The report formed this one from its truncated slug (14.5939029 × 0.09290304 = 1.3558179453).
  ExpectPrinted(ToSiFactor(Dimension::kInertia, en), 1.355817945, 4e-9);
  ExpectPrinted(ToSiFactor(Dimension::kTorque, en), 1.355817948, 1e-9);
  ExpectPrinted(ToSiFactor(Dimension::kStiffness, en), 14.59390293, 1e-8);
  // The report prints 515.379 (6 digits) for density.
  EXPECT_NEAR(ToSiFactor(Dimension::kDensity, en) / 515.379, 1.0, 1e-6);
}

TEST(UnitsTest, MetricIsSiExceptAngles) {
  const UnitSystem si = UnitSystem::kMetric;
  EXPECT_EQ(ToSiFactor(Dimension::kForce, si), 1.0);
  EXPECT_EQ(ToSiFactor(Dimension::kInertia, si), 1.0);
  EXPECT_DOUBLE_EQ(ToSiFactor(Dimension::kAngle, si), kPi / 180.0);
}

TEST(UnitsTest, RoundTripIsExactToRounding) {
  for (auto d : {Dimension::kLength, Dimension::kForce, Dimension::kDensity, Dimension::kAngle}) {
    const double v = 12345.678;
    EXPECT_NEAR(FromSi(ToSi(v, d, UnitSystem::kEnglish), d, UnitSystem::kEnglish), v,
                4 * 2.2e-16 * v);
  }
}

TEST(UnitsTest, SymbolsNameTheUnits) {
  EXPECT_EQ(UnitSymbol(Dimension::kForce, UnitSystem::kEnglish), "lbf");
  EXPECT_EQ(UnitSymbol(Dimension::kForce, UnitSystem::kMetric), "N");
}

}  // namespace
}  // namespace drogue::core::units
