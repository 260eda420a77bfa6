// Tests the quaternion run's work limits (issue 9, defect 2): a case whose rows or steps
// exceed the limits is refused with an InputError before the run, counted in double so that
// TTT = 1e300 or DT1 = 1e-300 is no longer undefined behaviour (it wrote one row and "ended").
#include <string>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/models/error.h"
#include "core/quaternion/quaternion_simulation.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::QuaternionIntegrator;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RunQuaternion;
using drogue::core::models::kMaxWorkLimit;

namespace drogue::core {
namespace {

const std::string kFreeTumble =
    std::string(DROGUE_DATA_DIR) + "/cases/free_tumble_through_vertical.toml";

/// The InputError message of a run of `c` with `o`, or "" when it is not refused.
std::string Refusal(const Case& c, const QuaternionOptions& o) {
  int rows = 0;
  try {
    RunQuaternion(c, o, [&](const OutputRow&) { ++rows; });
  } catch (const InputError& e) {
    EXPECT_EQ(rows, 0) << "refused after a row";
    return e.what();
  }
  return "";
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(QuaternionWorkLimits, HugeTttIsRefusedBeforeTheRunNamingIt) {
  Case c = io::ReadCases(kFreeTumble).at(0);
  c.control.ttt = 1e300;
  for (const QuaternionIntegrator integrator :
       {QuaternionIntegrator::kRk4, QuaternionIntegrator::kDormandPrince54}) {
    QuaternionOptions o;
    o.integrator = integrator;
    const std::string m = Refusal(c, o);
    EXPECT_TRUE(Has(m, "TTT = 1e+300")) << m;
    EXPECT_TRUE(Has(m, "--max-rows")) << m;
  }
}

TEST(QuaternionWorkLimits, TinyDt1IsRefusedBeforeTheRun) {
  Case c = io::ReadCases(kFreeTumble).at(0);
  c.control.dt1 = 1e-300;
  const std::string m = Refusal(c, QuaternionOptions{});
  EXPECT_TRUE(Has(m, "DT1 = 1e-300")) << m;
  EXPECT_TRUE(Has(m, "--max-rows")) << m;
}

TEST(QuaternionWorkLimits, Rk4StepsBeyondTheLimitAreRefused) {
  const Case c = io::ReadCases(kFreeTumble).at(0);  // 200 rows of one step
  QuaternionOptions o;
  o.limits.max_steps = 199;
  EXPECT_TRUE(Has(Refusal(c, o), "--max-steps"));
  o.limits.max_steps = 200;  // raised to what the case needs: it runs
  EXPECT_EQ(Refusal(c, o), "");
  o.dt = 1e-300;  // a huge number of steps per row: refused before lround
  o.limits.max_steps = kMaxWorkLimit;
  EXPECT_TRUE(Has(Refusal(c, o), "RK4 steps")) << Refusal(c, o);
}

TEST(QuaternionWorkLimits, RowsBeyondTheLimitAreRefusedAndTheLimitRaisesIt) {
  const Case c = io::ReadCases(kFreeTumble).at(0);  // rows 0 … 200
  QuaternionOptions o;
  o.limits.max_rows = 199;
  EXPECT_TRUE(Has(Refusal(c, o), "200 output rows"));
  o.limits.max_rows = 200;
  EXPECT_EQ(Refusal(c, o), "");
}

TEST(QuaternionWorkLimits, DormandPrinceStopsAtTheStepLimitNamingTheOption) {
  const Case c = io::ReadCases(kFreeTumble).at(0);
  QuaternionOptions o;
  o.integrator = QuaternionIntegrator::kDormandPrince54;
  o.limits.max_steps = 5;
  std::size_t rows = 0;
  const quaternion::RunSummary s = RunQuaternion(c, o, [&](const OutputRow&) { ++rows; });
  EXPECT_EQ(s.reason, quaternion::EndReason::kError);
  EXPECT_TRUE(Has(s.error, "--max-steps")) << s.error;
  EXPECT_LE(s.steps + s.rejected_steps, 6);  // the limit, and the step that crossed it
  EXPECT_GE(rows, 1u);                       // the rows before it are kept
}

}  // namespace
}  // namespace drogue::core
