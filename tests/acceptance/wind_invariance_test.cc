/// A steady horizontal wind is a change of frame: with the wind w, a case runs as the same
/// case in still air started at the velocities v − w, seen from a frame drifting with w
/// (X(t) = X_still(t) + w (t − T0), XD = XD_still + w, the altitude, attitude, tether and
/// every aerodynamic column unchanged). Checked on the sample drogue case (both bodies, the
/// tether, the inflation and the decelerator's damping) in both formulations: a body whose
/// loads read v instead of v − w, or the decelerator's inflow velocity without the wind,
/// breaks it. The wind is horizontal: then the altitude history, so the atmosphere and
/// gravity along it, is the same in both runs.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/read_case.h"
#include "core/output/output_columns.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace drogue {
namespace {

using core::output::OutputRow;
namespace col = core::output::col;

/// [s] the first second of the sample case: inflation, first tether snatch and the tumble.
constexpr double kDuration = 1.0;
/// [m/s] a 15 m/s wind toward north-west-ish: both horizontal components non-zero.
constexpr double kWindX = 9.0, kWindY = -12.0;
/// The two runs differ by rounding only (the same steps on the same air-relative states,
/// v − w against v'): ~1e-13 relative per step, grown by the tumble's sensitivity over 1 s.
/// Measured below 1e-10 relative; 1e-9 leaves room and is 1e-8 of what a missing wind
/// term makes (15 m/s on ~170 m/s → the loads change by ~10 %).
constexpr double kFrameRel = 1e-9;

core::models::Case Sample() {
  core::models::Case c = core::io::ReadCase(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.toml");
  c.control.ttt = c.control.t0 + kDuration;
  return c;
}

/// Sets (V, GAM, CHI) to the velocity (XD, YD, ZD) = V (cos γ cos χ, cos γ sin χ, sin γ).
void SetVelocity(double vx, double vy, double vz, double* v, double* gam, double* chi) {
  *v = std::sqrt(vx * vx + vy * vy + vz * vz);
  *gam = std::atan2(vz, std::hypot(vx, vy));
  *chi = std::atan2(vy, vx);
}

/// The still-air case started at v − w for both bodies.
core::models::Case StillAirAtRelativeVelocities(const core::models::Case& c) {
  core::models::Case s = c;
  core::models::InitialState& i = s.initial;
  const auto shift = [](double v, double gam, double chi, double* vo, double* gamo, double* chio) {
    SetVelocity(v * std::cos(gam) * std::cos(chi) - kWindX, v * std::cos(gam) * std::sin(chi) - kWindY,
                v * std::sin(gam), vo, gamo, chio);
  };
  shift(c.initial.v, c.initial.gam, c.initial.chi, &i.v, &i.gam, &i.chi);
  shift(c.initial.vp, c.initial.gam_p, c.initial.chi_p, &i.vp, &i.gam_p, &i.chi_p);
  return s;
}

core::models::Case Windy(const core::models::Case& c) {
  core::models::Case w = c;
  w.wind.model = core::models::WindModel::kSteady;
  w.wind.velocity = {kWindX, kWindY, 0.0};
  return w;
}

using Runner = std::function<std::vector<OutputRow>(const core::models::Case&)>;

std::vector<OutputRow> Quaternion(const core::models::Case& c) {
  std::vector<OutputRow> rows;
  core::quaternion::RunQuaternion(c, core::quaternion::QuaternionOptions{}, [&](const OutputRow& r) { rows.push_back(r); });
  return rows;
}

std::vector<OutputRow> Legacy(const core::models::Case& c) {
  legacy_euler::LegacyOptions o;
  o.single_precision_trig = false;  // single-precision SIN/COS would round the two differently
  std::vector<OutputRow> rows;
  legacy_euler::RunLegacy(c, o, [&](const OutputRow& r) { rows.push_back(r); });
  return rows;
}

void ExpectFrameChange(const Runner& run) {
  const core::models::Case base = Sample();
  const std::vector<OutputRow> windy = run(Windy(base));
  const std::vector<OutputRow> still = run(StillAirAtRelativeVelocities(base));
  ASSERT_EQ(windy.size(), still.size());
  ASSERT_GT(windy.size(), 10u);
  const auto expect_near = [](double a, double b, double scale, const char* what, double t) {
    EXPECT_NEAR(a, b, kFrameRel * scale) << what << " at T = " << t;
  };
  for (std::size_t i = 0; i < windy.size(); ++i) {
    const OutputRow& w = windy[i];
    const OutputRow& s = still[i];
    const double t = w[col::T];
    const double dt = t - base.control.t0;
    const double span = std::abs(s[col::Z]);  // position scale [m]
    expect_near(w[col::X], s[col::X] + kWindX * dt, span, "X", t);
    expect_near(w[col::Y], s[col::Y] + kWindY * dt, span, "Y", t);
    expect_near(w[col::Z], s[col::Z], span, "Z", t);
    expect_near(w[col::XP], s[col::XP] + kWindX * dt, span, "XP", t);
    expect_near(w[col::YP], s[col::YP] + kWindY * dt, span, "YP", t);
    const double speed = std::abs(s[col::V]);
    expect_near(w[col::XD], s[col::XD] + kWindX, speed, "XD", t);
    expect_near(w[col::YD], s[col::YD] + kWindY, speed, "YD", t);
    expect_near(w[col::ZPD], s[col::ZPD], speed, "ZPD", t);
    expect_near(w[col::YPD], s[col::YPD] + kWindY, speed, "YPD", t);
    // The air-relative columns: airspeed, dynamic pressures, the tether.
    expect_near(w[col::V], s[col::V], speed, "V (airspeed)", t);
    expect_near(w[col::DYPR], s[col::DYPR], std::abs(s[col::DYPR]) + 1.0, "DYPR", t);
    expect_near(w[col::DYPRP], s[col::DYPRP], std::abs(s[col::DYPRP]) + 1.0, "DYPRP", t);
    expect_near(w[col::THEE], s[col::THEE], 1.0, "THEE", t);
    expect_near(w[col::TENS], s[col::TENS], std::abs(s[col::TENS]) + 1.0, "TENS", t);
  }
}

TEST(WindInvariance, QuaternionSteadyWindIsAFrameChange) { ExpectFrameChange(Quaternion); }
TEST(WindInvariance, LegacySteadyWindIsAFrameChange) { ExpectFrameChange(Legacy); }

}  // namespace
}  // namespace drogue
