/// Tests of core/numerics/integrators.h: RK4 order and step schedules, DP5(4) accuracy and dense
/// output on exact output times, stop times, located events (terminal floor, slack↔taut),
/// and the accuracy cost of renormalizing the quaternion after each step.

#include "core/numerics/integrators.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/models/error.h"

#include "core/multibody/multibody_system.h"
#include "tests/core/multibody/single_body_system.h"
#include "tests/benchmarks/tethered_pair_case.h"
#include "tests/core/multibody/quat_test_util.h"

using drogue::core::numerics::DormandPrince54;
using drogue::core::numerics::DormandPrinceOptions;
using drogue::core::numerics::IntegrateRk4;
using drogue::core::numerics::IntegrateRk4OnSchedule;
using drogue::core::models::RigidBodyParameters;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::numerics::Rk4Step;
using drogue::core::numerics::StateEvent;

namespace drogue::core {
namespace {

using test::RigidBodyStated;
using test::SingleBodySystem;

using Vec2 = Eigen::Vector2d;

/// x'' = −x, exact x = cos t, x' = −sin t.
struct Oscillator {
  void operator()(double, const Vec2& x, Vec2& xdot) const { xdot << x(1), -x(0); }
  void Project(Vec2*) const {}
};

TEST(Integrators, Rk4IsFourthOrder) {
  const Oscillator system;
  double errors[2];
  const double steps[2] = {0.1, 0.05};
  for (int k = 0; k < 2; ++k) {
    Vec2 x(1.0, 0.0);
    IntegrateRk4(system, 0.0, 10.0, steps[k], &x);
    errors[k] = std::hypot(x(0) - std::cos(10.0), x(1) + std::sin(10.0));
  }
  // Halving h divides the global error by 2⁴ = 16 in the asymptotic range; 10 % slack for
  // the higher-order terms at h = 0.1.
  constexpr double kOrderRatioTolerance = 1.6;
  EXPECT_NEAR(errors[0] / errors[1], 16.0, kOrderRatioTolerance);
}

TEST(Integrators, Rk4FollowsGivenSchedule) {
  const Oscillator system;
  const std::vector<double> schedule = {0.0, 0.1, 0.15, 0.4, 0.41, 1.0};
  std::vector<double> seen;
  Vec2 x(1.0, 0.0);
  const long evaluations =
      IntegrateRk4OnSchedule(system, schedule, &x, [&](double t, const Vec2&) { seen.push_back(t); });
  EXPECT_EQ(seen, schedule);  // exactly the schedule's times, bit for bit
  EXPECT_EQ(evaluations, 4 * 5);
  // Largest step 0.6: RK4 local error ~h⁵/120 ≈ 6e-4·…; 1e-3 bounds the 1 s error.
  constexpr double kScheduleAccuracy = 1e-3;
  EXPECT_NEAR(x(0), std::cos(1.0), kScheduleAccuracy);
}

TEST(Integrators, DormandPrinceStepUnderflowIsARunError) {
  // A NaN tolerance rejects every step until the step underflows: that is a run failure
  // (core::RunError, rows kept), not a bare std::runtime_error that aborts the program.
  const Oscillator system;
  DormandPrinceOptions options;
  options.rtol = std::nan("");
  DormandPrince54<Oscillator, Vec2> dp(system, options);
  Vec2 x(1.0, 0.0);
  EXPECT_THROW(dp.Integrate(0.0, &x, 1.0, {}, [](double, const Vec2&) {}), core::models::RunError);
}

TEST(Integrators, DormandPrinceDenseOutputLandsOnRequestedTimes) {
  const Oscillator system;
  DormandPrinceOptions options;
  options.rtol = 1e-10;
  options.atol = 1e-10;
  DormandPrince54<Oscillator, Vec2> dp(system, options);
  std::vector<double> out;
  for (int i = 0; i <= 578; ++i) out.push_back(0.0173 * i);  // off any step grid, < 10 s
  std::vector<double> seen;
  double max_error = 0.0;
  Vec2 x(1.0, 0.0);
  const auto stats = dp.Integrate(0.0, &x, 10.0, out, [&](double t, const Vec2& y) {
    seen.push_back(t);
    max_error = std::max(max_error, std::hypot(y(0) - std::cos(t), y(1) + std::sin(t)));
  });
  EXPECT_EQ(seen, out);
  // Fewer steps than outputs: the rows really come from the interpolant.
  EXPECT_LT(stats.accepted_steps, static_cast<long>(out.size()));
  std::printf("dense output: %ld steps for %zu rows, max error %.2e\n", stats.accepted_steps,
              out.size(), max_error);
  // The 4th-order interpolant's error is of the order of the local error (≤ rtol per step)
  // and the global error grows ~linearly over 10 s: 1e-8 bounds both with margin.
  constexpr double kDenseOutputTolerance = 1e-8;
  EXPECT_LT(max_error, kDenseOutputTolerance);
  EXPECT_DOUBLE_EQ(stats.t_final, 10.0);
}

TEST(Integrators, DormandPrinceObserverReturningTrueStopsAtThatOutput) {
  const Oscillator system;
  DormandPrinceOptions options;
  options.rtol = 1e-10;
  options.atol = 1e-10;
  DormandPrince54<Oscillator, Vec2> dp(system, options);
  const std::vector<double> out = {0.25, 0.5, 0.75, 1.0};
  std::vector<double> seen;
  Vec2 observed = Vec2::Zero();
  Vec2 x(1.0, 0.0);
  const auto stats = dp.Integrate(0.0, &x, 10.0, out, [&](double t, const Vec2& y) -> bool {
    seen.push_back(t);
    observed = y;
    return t >= 0.5;  // e.g. a row below the altitude floor
  });
  EXPECT_TRUE(stats.stopped_by_observer);
  EXPECT_EQ(stats.t_final, 0.5);  // exactly the output time
  EXPECT_EQ(seen, (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(x, observed);  // *x is the stopping output's state
}

/// The oscillator whose derivative refuses states with |x| > 1.05 (the exact |cos t| ≤ 1):
/// a domain a large trial step leaves, as a tether table overrun at a stage past a taut event.
struct DomainOscillator {
  mutable int refusals = 0;
  double refuse_after = std::numeric_limits<double>::infinity();  ///< [s] refuse every t past
  void operator()(double t, const Vec2& x, Vec2& xdot) const {
    if (std::abs(x(0)) > 1.05 || t > refuse_after) {
      ++refusals;
      throw std::runtime_error("outside the domain");
    }
    xdot << x(1), -x(0);
  }
  void Project(Vec2*) const {}
};

TEST(Integrators, DormandPrinceRejectsATrialTheDerivativeRefuses) {
  const DomainOscillator system;
  DormandPrinceOptions options;
  options.rtol = 1e-10;
  options.atol = 1e-10;
  options.initial_step = 3.0;  // a first trial far beyond the domain
  DormandPrince54<DomainOscillator, Vec2> dp(system, options);
  Vec2 x(1.0, 0.0);
  const auto stats = dp.Integrate(0.0, &x, 10.0, {}, [](double, const Vec2&) {});
  EXPECT_GT(system.refusals, 0);
  EXPECT_GT(stats.rejected_steps, 0);
  constexpr double kTolerance = 1e-8;  // rtol 1e-10 over 10 s, as the dense-output test
  EXPECT_NEAR(x(0), std::cos(10.0), kTolerance);
}

TEST(Integrators, DormandPrinceRethrowsARefusalThatPersists) {
  DomainOscillator system;
  system.refuse_after = 0.5;  // a failure of the solution itself, not of a trial
  DormandPrinceOptions options;
  DormandPrince54<DomainOscillator, Vec2> dp(system, options);
  Vec2 x(1.0, 0.0);
  try {
    dp.Integrate(0.0, &x, 1.0, {}, [](double, const Vec2&) {});
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "outside the domain");  // the derivative's own error, not underflow
  }
  EXPECT_GT(dp.stats().accepted_steps, 0);  // the counts survive the throw
}

TEST(Integrators, DormandPrinceStopTimesAreHitExactly) {
  // An impulse at a scheduled time (a reefing stage change is the same kind of event).
  const Oscillator system;
  DormandPrinceOptions options;
  options.rtol = 1e-11;
  options.atol = 1e-11;
  DormandPrince54<Oscillator, Vec2> dp(system, options);
  const double t_stop = 1.2345;
  std::vector<double> stops_seen;
  dp.SetStopTimes({t_stop}, [&](double t, Vec2* x) {
    stops_seen.push_back(t);
    (*x)(1) += 1.0;  // velocity kick
  });
  Vec2 x(1.0, 0.0);
  dp.Integrate(0.0, &x, 3.0, {}, [](double, const Vec2&) {});
  ASSERT_EQ(stops_seen.size(), 1u);
  EXPECT_EQ(stops_seen[0], t_stop);  // exactly, not merely near
  // After the kick the exact solution is cos t + sin(t − t_stop).
  constexpr double kTolerance = 1e-9;  // rtol 1e-11, 3 s, restart at the kick
  EXPECT_NEAR(x(0), std::cos(3.0) + std::sin(3.0 - t_stop), kTolerance);
}

TEST(Integrators, TerminalEventStopsAtAltitudeFloor) {
  RigidBodyParameters body;
  const SingleBodySystem<> system(body, Eigen::Vector3d(0.0, 0.0, -9.81));
  RigidBodyStated x = RigidBodyStated::Zero();
  x(RigidBodyStateIndex::kPx + 2) = 1000.0;
  x(RigidBodyStateIndex::kVx + 2) = 20.0;
  x(RigidBodyStateIndex::kQ0) = 1.0;
  DormandPrinceOptions options;
  options.rtol = 1e-10;
  DormandPrince54<SingleBodySystem<>, RigidBodyStated> dp(system, options);
  StateEvent<RigidBodyStated> floor;
  floor.g = [](double, const RigidBodyStated& y) { return y(RigidBodyStateIndex::kPx + 2) - 100.0; };
  floor.direction = -1;
  floor.terminal = true;
  dp.AddEvent(floor);
  std::vector<double> out;
  for (int i = 0; i <= 100; ++i) out.push_back(i * 1.0);
  double last_output = -1.0;
  const auto stats =
      dp.Integrate(0.0, &x, 100.0, out, [&](double t, const RigidBodyStated&) { last_output = t; });
  // z = 1000 + 20 t − 4.905 t² = 100 → t = (20 + √(400 + 4·4.905·900)) / 9.81.
  const double t_hit = (20.0 + std::sqrt(400.0 + 4.0 * 4.905 * 900.0)) / 9.81;
  EXPECT_TRUE(stats.terminated_by_event);
  // Root found on the dense output to event_time_tolerance (1e-12 s); the interpolant of a
  // quadratic is exact, so only the bracket width and roundoff remain.
  constexpr double kEventTimeTolerance = 1e-9;
  EXPECT_NEAR(stats.t_final, t_hit, kEventTimeTolerance);
  EXPECT_NEAR(x(RigidBodyStateIndex::kPx + 2), 100.0, 20.0 * 3 * kEventTimeTolerance + 1e-9);
  EXPECT_LE(last_output, t_hit);
  EXPECT_EQ(last_output, std::floor(t_hit));
}

TEST(Integrators, SlackTautEventsAreLocatedOnTheTetherKink) {
  const multibody::MultibodySystem system(
      bench::PairModel(bench::TetheredPairParameters(), bench::TetheredPairTether()));
  bench::PairState x = bench::TetheredPairInitialState();
  DormandPrinceOptions options;
  options.rtol = 1e-9;
  options.atol = 1e-9;
  DormandPrince54<multibody::MultibodySystem, bench::PairState> dp(system, options);
  StateEvent<bench::PairState> event;
  double max_residual = 0.0;
  event.g = [&](double t, const bench::PairState& y) {
    return system.CalcLinkStretchFunction(t, y, 0);
  };
  event.on_event = [&](double t, bench::PairState* y) {
    max_residual = std::max(max_residual, std::abs(system.CalcLinkStretchFunction(t, *y, 0)));
  };
  dp.AddEvent(event);
  const auto stats = dp.Integrate(0.0, &x, 10.0, {}, [](double, const bench::PairState&) {});
  std::printf("tethered pair: %zu slack/taut events, first at %.6f s, max |L²−L0²| there %.2e m²\n",
              stats.events.size(), stats.events.empty() ? -1.0 : stats.events[0].t, max_residual);
  ASSERT_GE(stats.events.size(), 2u);
  // The case: "the tether goes slack early"; the first event is slack (L through L0 from above).
  EXPECT_LT(stats.events[0].t, 1.0);
  // |d(L²)/dt| = 2 L |L̇| ≲ 2·2 m·10 m/s, times the 1e-12 s bracket, plus the interpolant's
  // own error (~rtol·L²): 1e-8 m² bounds the residual.
  constexpr double kEventResidualTolerance = 1e-8;
  EXPECT_LT(max_residual, kEventResidualTolerance);
}

/// The single-body system without the projection step (for the renormalization cost).
struct UnprojectedSingleBody {
  const SingleBodySystem<>& system;
  void operator()(double t, const RigidBodyStated& x, RigidBodyStated& xdot) const {
    system(t, x, xdot);
  }
  void Project(RigidBodyStated*) const {}
};

TEST(Integrators, RenormalizationCost) {
  // RK4 on the near-separatrix asymmetric top (the hardest torque-free case), with and
  // without renormalizing q after each step, against the closed-form reference.
  const test::CsvTable ref(test::ReferencePath(
      "torque_free_rigid_body/"
      "asymmetric_top_near_intermediate_axis_reference_jsbsim_case.csv"));
  RigidBodyParameters body;
  body.I_Bcm_B = Eigen::Vector3d(10.0, 20.0, 26.0).asDiagonal();
  const SingleBodySystem<> projected(body, Eigen::Vector3d::Zero());
  const UnprojectedSingleBody unprojected{projected};
  const auto run = [&](const auto& system, double* attitude_error, double* norm_error) {
    RigidBodyStated x = RigidBodyStated::Zero();
    x(RigidBodyStateIndex::kQ0) = 1.0;
    x.segment<3>(RigidBodyStateIndex::kWx) << 1.0, 15.0, 1.0;
    *attitude_error = 0.0;
    *norm_error = 0.0;
    const int substeps = 10;  // h = 1/600 s
    for (std::size_t row = 1; row < ref.rows(); ++row) {
      const double t0 = ref(row - 1, "time_s"), t1 = ref(row, "time_s");
      for (int j = 0; j < substeps; ++j) {
        Rk4Step(system, t0 + (t1 - t0) * j / substeps, (t1 - t0) / substeps, &x);
      }
      const Eigen::Quaterniond q(x(6), x(7), x(8), x(9));
      const Eigen::Quaterniond q_ref(ref(row, "quat0_body_to_inertial"), ref(row, "quat1"),
                                     ref(row, "quat2"), ref(row, "quat3"));
      *attitude_error = std::max(*attitude_error, test::AttitudeErrorAngle(q, q_ref));
      *norm_error = std::max(*norm_error, std::abs(q.norm() - 1.0));
    }
  };
  double att_p, norm_p, att_u, norm_u;
  run(projected, &att_p, &norm_p);
  run(unprojected, &att_u, &norm_u);
  std::printf("RK4 h=1/600 s, 10 s: renormalized attitude error %.4e rad (|q|-1 %.1e); "
              "unnormalized %.4e rad (|q|-1 %.1e)\n", att_p, norm_p, att_u, norm_u);
  // Projection removes the norm drift entirely (to roundoff)…
  constexpr double kUnitNormTolerance = 1e-15;
  EXPECT_LT(norm_p, kUnitNormTolerance);
  EXPECT_GT(norm_u, 1e3 * norm_p);
  // …and costs no accuracy in attitude: the radial correction is orthogonal to the attitude
  // to first order. Within 1 % of the unprojected run's error (both are RK4 truncation).
  constexpr double kAccuracyCostTolerance = 0.01;
  EXPECT_LT(att_p, (1.0 + kAccuracyCostTolerance) * att_u);
}

}  // namespace
}  // namespace drogue::core
