// A load–strain table is not extrapolated silently (issue 22, item 6): a link strained past
// its table's last point stops the run with an error naming the link, the strain and the
// table, the rows before it kept; with the law's `extrapolate` the last slope goes on.
//
// The case: a 10 kg mass leaves a 10⁶ kg anchor at 20 m/s on a slack 10 m line whose table
// ends at 5 % strain (1000 N), below the strain of the snatch.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/sequence/sequence_runner.h"
#include "tests/core/sequence/sequence_test_models.h"

using drogue::core::multibody::Link;
using drogue::core::multibody::LinkLaw;
using drogue::core::sequence::RunSequence;
using drogue::core::sequence::SequenceCase;
using drogue::core::sequence::SequenceEnd;
using drogue::core::sequence::SequenceOptions;
using drogue::core::sequence::SequenceResult;
using drogue::core::sequence::SequenceRow;
using drogue::core::models::TableOverrun;

namespace drogue::core::multibody {
namespace {

using seqtest::At;

constexpr double kRest = 10.0;        // [m]
constexpr double kSpeed = 20.0;       // [m/s] of the mass away from the anchor
constexpr double kMass = 10.0;        // [kg]
constexpr double kLastStrain = 0.05;  // the table's last point
constexpr double kLastLoad = 1000.0;  // [N]

// Anchor (heavy, at rest relative to the mass at first) and mass in free fall together; the
// mass moves away along x at kSpeed, the line's rest length reached at t = 0.5 s. The table
// is linear, k = 1000 N / (0.05·10 m) = 2000 N/m, so the elastic snatch stretches it by
// v·√(m/k) = 20·√(10/2000) = 1.41 m ≫ 0.5 m, the table's end.
SequenceCase Snatch(bool extrapolate) {
  SequenceCase c;
  c.initial = seqtest::EmptyModel();
  c.initial.nodes = {seqtest::PointMass("anchor", 1e6), seqtest::PointMass("mass", kMass)};
  c.initial_state = {At({0.0, 0.0, 1000.0}, {0.0, 0.0, 0.0}),
                     At({0.0, 0.0, 1000.0}, {kSpeed, 0.0, 0.0})};
  Link line;
  line.name = "line";
  line.a.node = 0;
  line.b.node = 1;
  line.law.form = LinkLaw::Form::kTable;
  line.law.rest_length_m = kRest;
  line.law.strain = {0.0, kLastStrain};
  line.law.load_N = {0.0, kLastLoad};
  line.law.extrapolate = extrapolate;
  c.initial.links = {line};
  c.t_end_s = 1.0;
  c.output_interval_s = 0.01;
  return c;
}

struct Rows {
  std::vector<double> t;
  double max_tension_N = 0.0;
};

TEST(TableOverrun, PastTheLastPointTheRunStopsNamingTheLinkStrainAndTable) {
  Rows rows;
  const SequenceResult r = RunSequence(Snatch(false), SequenceOptions{}, [&](const SequenceRow& row) {
    rows.t.push_back(row.t_s);
    rows.max_tension_N = std::max(rows.max_tension_N, row.links[0].tension_N);
  });
  ASSERT_EQ(r.end, SequenceEnd::kError);
  EXPECT_NE(r.error.find("link line: strain 0.05"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("past the last point of its load-strain table (strain 0.05, load 1000 N"),
            std::string::npos)
      << r.error;
  EXPECT_NE(r.error.find("extrapolate = true"), std::string::npos) << r.error;
  // The line reaches 5 % at 0.5 s + (1/ω)·asin(0.5 m·ω/v), ω = √(k/m) = √200 rad/s, and the
  // run fails there; every row up to it was written (rows every 0.01 s from t0).
  const double omega = std::sqrt(kLastLoad / (kLastStrain * kRest) / kMass);
  const double t_end_of_table =
      kRest / kSpeed + std::asin(kLastStrain * kRest * omega / kSpeed) / omega;
  EXPECT_NEAR(r.t_final_s, t_end_of_table, 1e-6);  // [s] the located strain's time, DP5 at 1e-8
  ASSERT_FALSE(rows.t.empty());
  EXPECT_EQ(rows.t.size(), static_cast<std::size_t>(std::floor(t_end_of_table / 0.01)) + 1);
  EXPECT_LE(rows.max_tension_N, kLastLoad);  // no row past the table
}

TEST(TableOverrun, ALawThatExtrapolatesContinuesTheLastSlope) {
  double max_tension_N = 0.0;
  const SequenceResult r = RunSequence(Snatch(true), SequenceOptions{}, [&](const SequenceRow& row) {
    max_tension_N = std::max(max_tension_N, row.links[0].tension_N);
  });
  ASSERT_EQ(r.end, SequenceEnd::kEndTime) << r.error;
  // The elastic snatch on k = 2000 N/m: T_max = v·√(k·m) (the 1e6 kg anchor barely moves:
  // reduced mass 10·(1 − 1e-5) kg); rows every 0.01 s see it within 1 − cos(ω·0.005) = 0.25 %.
  const double k = kLastLoad / (kLastStrain * kRest);
  EXPECT_NEAR(max_tension_N, kSpeed * std::sqrt(k * kMass), 0.003 * kSpeed * std::sqrt(k * kMass));
}

}  // namespace
}  // namespace drogue::core::multibody
