#include "core/models/automatic_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::AutomaticStep;
using drogue::core::models::AutomaticStepParams;
using drogue::core::models::CalcAutomaticStep;
using drogue::core::models::InputError;
using drogue::core::models::TruncateToOneSignificantDigit;
namespace units = drogue::core::models::units;

namespace drogue::core {
namespace {

constexpr double kLbf = units::kNewtonPerPoundForce;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// The sample (seed lines 3866–3876): LS = 100 ft, WTP = 870 lb, WT = 163,300 lb (the OCR of the
// echo reads 143,300; see docs/legacy-reconstruction.md), GLOAD = 3, FSULT = 3, AERATO = 1.
// Printed FREQP = 7.234 1/s and DT1 = .0100 s.
AutomaticStepParams SampleParams() {
  AutomaticStepParams p;
  p.line_length = 100.0 * units::kMetrePerFoot;
  p.decelerator_weight = 870.0 * kLbf;
  p.forebody_weight = 163300.0 * kLbf;
  p.limit_load_factor = 3.0;
  p.ultimate_safety_factor = 3.0;
  p.line_ae_ratio = 1.0;
  return p;
}

TEST(AutomaticStepTest, SampleFrequencyAndStep) {
  const AutomaticStep step = CalcAutomaticStep(SampleParams());
  // Hand: DTT = .04735·√(100·870/(3·163300·3·1)) = 0.0115203 s.
  const double dtt = 0.04735 * std::sqrt(100.0 * 870.0 / (3.0 * 163300.0 * 3.0));
  EXPECT_NEAR(step.dtt, dtt, 16 * kEps * dtt);
  // FREQP = 7.2336, printed by F10.3 as 7.234. Tolerance: half a unit of the printed digit.
  constexpr double kFreqpTolerance = 0.0005;  // [1/s]
  EXPECT_NEAR(step.frequency, 7.234, kFreqpTolerance);
  EXPECT_DOUBLE_EQ(step.dt1, 0.01);
}

TEST(AutomaticStepTest, TruncationToOneSignificantDigitAsTheListingLoop) {
  EXPECT_DOUBLE_EQ(TruncateToOneSignificantDigit(0.0115), 0.01);
  EXPECT_DOUBLE_EQ(TruncateToOneSignificantDigit(0.0099), 0.009);
  EXPECT_DOUBLE_EQ(TruncateToOneSignificantDigit(0.27), 0.2);
  EXPECT_DOUBLE_EQ(TruncateToOneSignificantDigit(2.7), 2.0);
  EXPECT_DOUBLE_EQ(TruncateToOneSignificantDigit(23.7), 23.0);  // NN keeps the integer part
}

TEST(AutomaticStepTest, PeriodScalesAsTheRootOfLineLength) {
  AutomaticStepParams p = SampleParams();
  const double dtt1 = CalcAutomaticStep(p).dtt;
  p.line_length *= 4.0;
  EXPECT_NEAR(CalcAutomaticStep(p).dtt / dtt1, 2.0, 16 * kEps);
}

TEST(AutomaticStepTest, NonPositiveInputNamesTheField) {
  AutomaticStepParams p = SampleParams();
  p.ultimate_safety_factor = 0.0;
  try {
    CalcAutomaticStep(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("FSULT"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace drogue::core
