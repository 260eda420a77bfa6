// A sequence case can fly the 1974 drogue (issue 21 item 4): data/sequences/
// sample_drogue_1974.toml holds only the sample's booster and drogue (law_1974 bodies and
// tether, [case_1974] = the items of data/sample/sample_54ft_drogue.toml) from the sample's
// initial state. Read as a sequence case and flown by RunSequence, its rows' 1974 columns
// (PairRows) reproduce the sample's quaternion run (RunQuaternion of the pair case) — every
// column of every row within 1e-9 of that column's largest magnitude over the run, with RK4
// at the sample's DT1 and with DP5(4) stepped as the pair's run steps. The pair's run is
// itself checked against the printed sample (sample_run_test); this test checks the way in:
// the sequence reader's [case_1974] and law_1974, the binding of the laws to the sequence's
// bodies wherever they are in its state, and the 1974 columns read from a sequence row.
//
// Tolerance 1e-9 of scale: the two runs do the same arithmetic except that the sequence
// holds its state as a dynamic vector (the pair's is fixed-size 26), which may reorder the
// DP5(4) error norm's sum in the last bit; RK4 has no such reduction and is expected bit for
// bit (checked at 0 too).

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/toml_case.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/output/output_schema.h"
#include "core/quaternion/pair_rows.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/sequence/sequence_runner.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::quaternion::MakeQuaternionModel;
using drogue::core::output::OutputColumns;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::PairRows;
using drogue::core::quaternion::QuaternionIntegrator;
using drogue::core::multibody::QuaternionModel;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RunQuaternion;
using drogue::core::output::kNumColumns;

namespace drogue::core {
namespace {

namespace mb = multibody;

const std::string kData = DROGUE_DATA_DIR;
const std::string kSequencePath = kData + "/sequences/sample_drogue_1974.toml";
constexpr double kRelativeTolerance = 1e-9;  // of each column's largest magnitude

std::vector<OutputRow> PairRun(const QuaternionOptions& o) {
  const Case c = io::ReadTomlFile(kData + "/sample/sample_54ft_drogue.toml");
  std::vector<OutputRow> rows;
  const quaternion::RunSummary s =
      RunQuaternion(c, o, [&](const OutputRow& r) { rows.push_back(r); });
  EXPECT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
  return rows;
}

std::vector<OutputRow> SequenceRun(const sequence::SequenceCase& s, const sequence::SequenceOptions& so,
                                   const QuaternionOptions& o) {
  PairRows<Eigen::VectorXd> view(*s.case_1974_model, o);
  std::vector<OutputRow> rows;
  const sequence::SequenceResult r = sequence::RunSequence(s, so, [&](const sequence::SequenceRow& row) {
    OutputRow out{};
    view.Fill(row, &out);
    rows.push_back(out);
  });
  EXPECT_EQ(r.end, sequence::SequenceEnd::kEndTime) << r.error;
  return rows;
}

// The largest |difference| over rows and 1974 columns, each relative to its column's largest
// magnitude in `want`; NaN (an empty column) must be NaN in both.
double WorstRelativeDifference(const std::vector<OutputRow>& want,
                               const std::vector<OutputRow>& got, std::string* where) {
  double worst = 0;
  for (std::size_t k = 0; k < kNumColumns; ++k) {
    double scale = 0;
    for (const OutputRow& r : want) {
      if (!std::isnan(r[k])) scale = std::max(scale, std::abs(r[k]));
    }
    for (std::size_t i = 0; i < want.size() && i < got.size(); ++i) {
      if (std::isnan(want[i][k]) || std::isnan(got[i][k])) {
        EXPECT_EQ(std::isnan(want[i][k]), std::isnan(got[i][k]))
            << "column " << OutputColumns()[k].name << " row " << i;
        continue;
      }
      const double d = std::abs(want[i][k] - got[i][k]);
      const double rel = scale > 0 ? d / scale : d;
      if (rel > worst) {
        worst = rel;
        *where = std::string(OutputColumns()[k].name) + " at row " + std::to_string(i);
      }
    }
  }
  return worst;
}

QuaternionOptions PairOptions(QuaternionIntegrator integrator) {
  QuaternionOptions o;
  o.integrator = integrator;
  o.t_end = 0.5;  // the sequence case's t_end
  return o;
}

TEST(Sequence1974Drogue, Rk4ReproducesTheSamplesQuaternionRun) {
  const QuaternionOptions o = PairOptions(QuaternionIntegrator::kRk4);
  const std::vector<OutputRow> pair = PairRun(o);
  const io::SequenceCaseFile file = io::ReadSequenceFile(kSequencePath);
  ASSERT_TRUE(file.sequence.case_1974_model);
  // The sequence's rows every 0.01 s are the sample's DT1·DTP (its automatic DT1).
  ASSERT_EQ(file.sequence.output_interval_s,
            file.sequence.case_1974_model->step * file.sequence.case_1974_model->output_steps);
  sequence::SequenceOptions so;
  so.integrator = sequence::SequenceIntegrator::kRk4;
  so.rk4_steps_per_row = 1;
  const std::vector<OutputRow> seq = SequenceRun(file.sequence, so, o);
  ASSERT_EQ(pair.size(), 51u);
  ASSERT_EQ(seq.size(), pair.size());
  std::string where;
  EXPECT_LE(WorstRelativeDifference(pair, seq, &where), 0.0) << where;
}

TEST(Sequence1974Drogue, Dp54ReproducesTheSamplesQuaternionRun) {
  const QuaternionOptions o = PairOptions(QuaternionIntegrator::kDormandPrince54);
  const std::vector<OutputRow> pair = PairRun(o);
  const io::SequenceCaseFile file = io::ReadSequenceFile(kSequencePath);
  sequence::SequenceOptions so;  // as RunQuaternion steps the pair
  so.rtol = o.rtol;
  so.atol = o.atol;
  so.first_step_s = file.sequence.output_interval_s;  // min(DT1, DT1·DTP)
  so.carry_step = true;
  const std::vector<OutputRow> seq = SequenceRun(file.sequence, so, o);
  ASSERT_EQ(seq.size(), pair.size());
  std::string where;
  const double worst = WorstRelativeDifference(pair, seq, &where);
  std::ostringstream w;
  w << worst;
  RecordProperty("worst_relative_difference", w.str());
  EXPECT_LE(worst, kRelativeTolerance) << where;
}

// The pair's bodies need not come first: listed after a free body and in the other order, the
// laws are bound to them where they are, and the rows' 1974 columns are theirs.
TEST(Sequence1974Drogue, ThePairsBodiesMayBeAnywhereInTheSequence) {
  const QuaternionOptions o = PairOptions(QuaternionIntegrator::kRk4);
  const std::vector<OutputRow> pair = PairRun(o);
  std::string text = io::ReadSequenceFile(kSequencePath).sequence.title;  // read check only
  std::ifstream in(kSequencePath);
  std::stringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  const std::string booster = "[[bodies]]\nname = \"booster\"\nlaw_1974 = \"forebody\"\n";
  const std::string drogue = "[[bodies]]\nname = \"drogue\"\nlaw_1974 = \"decelerator\"\n";
  ASSERT_NE(text.find(booster), std::string::npos);
  ASSERT_NE(text.find(drogue), std::string::npos);
  text.erase(text.find(booster), booster.size());
  text.erase(text.find(drogue), drogue.size());
  // A far-away free point mass first (its own gravity, no link), then drogue, then booster.
  const std::string bodies =
      "[[bodies]]\nname = \"ball\"\nkind = \"point\"\nmass = 1.0\n"
      "[bodies.initial]\nposition = [0.0, 5000.0, 19000.0]\nvelocity = [0.0, 0.0, 0.0]\n\n" +
      drogue + "\n" + booster + "\n";
  text.insert(text.find("[[links]]"), bodies);
  const io::SequenceCaseFile file =
      io::ParseSequenceCase(text, kData + "/sequences", "reordered.toml");
  ASSERT_EQ(file.sequence.initial.case_1974->forebody, 2);
  ASSERT_EQ(file.sequence.initial.case_1974->decelerator, 1);
  sequence::SequenceOptions so;
  so.integrator = sequence::SequenceIntegrator::kRk4;
  so.rk4_steps_per_row = 1;
  const std::vector<OutputRow> seq = SequenceRun(file.sequence, so, o);
  ASSERT_EQ(seq.size(), pair.size());
  std::string where;
  EXPECT_LE(WorstRelativeDifference(pair, seq, &where), 0.0) << where;
}

TEST(Sequence1974Drogue, BadLaw1974InputsNameTheKey) {
  std::ifstream in(kSequencePath);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const auto error = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    try {
      io::ParseSequenceCase(t, kData + "/sequences", "case.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("law_1974 = \"decelerator\"", "law_1974 = \"canopy\"")
                .find("bodies[2].law_1974 = \"canopy\" must be \"forebody\" | \"decelerator\""),
            std::string::npos);
  EXPECT_NE(error("law_1974 = \"decelerator\"", "law_1974 = \"forebody\"")
                .find("bodies[2].law_1974 = \"forebody\" is given to two bodies"),
            std::string::npos);
  EXPECT_NE(error("name = \"drogue\"\nlaw_1974", "name = \"drogue\"\nmass = 3.0\nlaw_1974")
                .find("bodies[2].mass is not a known key"),
            std::string::npos);
  EXPECT_NE(error("WT = 163300.0", "WT = -1.0").find("case_1974.forebody.WT"), std::string::npos);
  EXPECT_NE(error("[[links]]\nname = \"tether\"\nlaw_1974 = \"tether\"\n", "")
                .find("case_1974 has a [tether] but no [[links]] has law_1974 = \"tether\""),
            std::string::npos);
  EXPECT_NE(error("[case_1974.initial]", "[case_1974.control]\nTTT = 5.0\n[case_1974.initial]")
                .find("case_1974.control is not a known key"),
            std::string::npos);
}

// The pair's particulars the one loop composes, at their edges: a run of no whole interval
// (t_end within one interval of T0, as linearize --at T0) writes the row at T0 alone and ends
// by time with the state at T0; a fixed-step run refuses what it cannot locate.
TEST(OneRunLoop, ARunOfNoIntervalWritesTheRowAtT0Only) {
  const Case c = io::ReadTomlFile(kData + "/sample/sample_54ft_drogue.toml");
  for (const QuaternionIntegrator integrator :
       {QuaternionIntegrator::kRk4, QuaternionIntegrator::kDormandPrince54}) {
    QuaternionOptions o;
    o.integrator = integrator;
    o.t_end = 0.0;
    const QuaternionModel m = MakeQuaternionModel(c, o);
    long rows = 0;
    const quaternion::RunSummary s = RunQuaternion(m, o, [&](const OutputRow&) { ++rows; });
    EXPECT_EQ(s.reason, quaternion::EndReason::kTime) << s.error;
    EXPECT_EQ(rows, 1);
    EXPECT_EQ(s.t_end, 0.0);
    EXPECT_EQ(s.steps, 0);
    EXPECT_TRUE(s.final_state == m.initial_state);
  }
}

TEST(OneRunLoop, TheFixedStepRunRefusesWhatItCannotLocate) {
  io::SequenceCaseFile file = io::ReadSequenceFile(kSequencePath);
  sequence::SequenceOptions so;
  so.integrator = sequence::SequenceIntegrator::kRk4;
  so.rk4_steps_per_row = 1;
  const auto refusal = [&](const sequence::SequenceCase& s) {
    try {
      sequence::RunSequence(s, so, [](const sequence::SequenceRow&) {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  sequence::SequenceCase with_floor = file.sequence;
  with_floor.floor_altitude_m = 0.0;
  EXPECT_EQ(refusal(with_floor), "RK4: the case has a floor altitude: the RK4 run locates nothing (DP5(4) does)");
  sequence::SequenceCase with_event = file.sequence;
  sequence::Event release;
  release.name = "release";
  release.trigger.kind = sequence::Trigger::Kind::kTime;
  release.trigger.value = 0.2;
  with_event.events.push_back(release);
  EXPECT_EQ(refusal(with_event), "RK4: the case has events: the RK4 run locates nothing (DP5(4) does)");
  so.rk4_steps_per_row = 0;
  EXPECT_EQ(refusal(file.sequence), "RK4: 0 steps per output interval (at least 1)");
}

}  // namespace
}  // namespace drogue::core
