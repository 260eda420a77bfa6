// Tests the work-limit arithmetic (core/models/work_limits.h): counts in double, refused
// before any conversion, with a message naming the inputs and the option.
#include "core/models/work_limits.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/models/error.h"

using drogue::core::models::CheckWorkCount;
using drogue::core::models::InputError;
using drogue::core::models::OutputIntervalCount;
using drogue::core::models::kMaxWorkLimit;

namespace drogue::core {
namespace {

TEST(OutputIntervalCount, DecimalEndTimeKeepsItsLastRow) {
  // 0.5 / 0.01 is 49.999… in double; the slack keeps row 50.
  EXPECT_EQ(OutputIntervalCount(0.0, 0.5, 0.01), 50.0);
  EXPECT_EQ(OutputIntervalCount(0.0, 0.505, 0.01), 50.0);
}

TEST(OutputIntervalCount, EndBeforeStartIsNoInterval) {
  EXPECT_EQ(OutputIntervalCount(1.0, 0.0, 0.01), 0.0);
  EXPECT_EQ(OutputIntervalCount(0.0, -1e300, 1e-300), 0.0);  // -inf ratio: 0, no UB
}

TEST(OutputIntervalCount, ExtremeRatiosStayDoubles) {
  EXPECT_EQ(OutputIntervalCount(0.0, 1e300, 0.01), std::floor(1e300 / 0.01));
  EXPECT_GT(OutputIntervalCount(0.0, 5.0, 1e-300), 1e300);  // DT1 = 1e-300: no overflow
}

TEST(CheckWorkCount, AcceptsUpToTheLimit) {
  EXPECT_NO_THROW(CheckWorkCount(0, 10, "rows", "x", "--max-rows"));
  EXPECT_NO_THROW(CheckWorkCount(10, 10, "rows", "x", "--max-rows"));
}

TEST(CheckWorkCount, RefusesMoreNanAndInfNamingInputsAndOption) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const double count : {11.0, nan, inf, -1.0}) {
    try {
      CheckWorkCount(count, 10, "output rows", "TTT = 5 s", "--max-rows");
      ADD_FAILURE() << count << " was accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("output rows"), std::string::npos) << m;
      EXPECT_NE(m.find("TTT = 5 s"), std::string::npos) << m;
      EXPECT_NE(m.find("limit of 10"), std::string::npos) << m;
      EXPECT_NE(m.find("--max-rows"), std::string::npos) << m;
    }
  }
}

TEST(CheckWorkCount, NoLimitBeyondWhatALongCounts) {
  EXPECT_NO_THROW(CheckWorkCount(kMaxWorkLimit, 1e300, "steps", "x", "--max-steps"));
  EXPECT_THROW(CheckWorkCount(2 * kMaxWorkLimit, 1e300, "steps", "x", "--max-steps"), InputError);
}

}  // namespace
}  // namespace drogue::core
