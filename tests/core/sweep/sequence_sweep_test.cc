// Tests core/sweep/sequence_sweep.h and sequence_metrics.h: a time-triggered release's event
// time equals the swept trigger value and an event that never fires gives no time; the peak
// tension metric is the largest row tension of its link; results (and every output byte)
// are the same on 1 and 2 threads; a rejected value and a run that fails are recorded and
// the other samples complete.
#include "core/sweep/sequence_sweep.h"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/io/sweep_spec.h"
#include "core/io/toml_sequence.h"

using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;

// A vehicle and a canopy on a line, falling through the 1962 atmosphere for 2 s: the line is released at a
// time the sweep disperses; an event below the ground (never reached) would add a second
// link. A few milliseconds per run.
const char* kCase = R"(
title = "SEQUENCE SWEEP TEST"
units = "metric"
[environment]
gravity = "constant"
g = 9.80665
[sequence]
t_end = 2.0
output_interval = 0.05
[[bodies]]
name = "vehicle"
kind = "point"
mass = 100.0
[bodies.initial]
position = [0.0, 0.0, 1000.0]
velocity = [50.0, 0.0, -20.0]
[[bodies]]
name = "canopy"
kind = "point"
mass = 2.0
drag_area = 5.0
[bodies.initial]
position = [-9.0, 0.0, 1000.0]
velocity = [50.0, 0.0, -20.0]
[[links]]
name = "line"
a = { body = "vehicle" }
b = { body = "canopy" }
rest_length = 10.0
stiffness = 2000.0
damping = 20.0
[[events]]
name = "release"
trigger = { time = 1.0 }
[[events.actions]]
type = "release_link"
link = "line"
[[events]]
name = "late"
trigger = { altitude = -100.0, body = "vehicle" }
[[events.actions]]
type = "add_link"
link = { name = "spare", a = { body = "vehicle" }, b = { body = "canopy" }, rest_length = 10.0, stiffness = 2000.0 }
)";

const io::SequenceCaseFile& Base() {
  static const io::SequenceCaseFile file = io::ParseSequenceCase(kCase, "", "sweep_test.toml");
  return file;
}

io::SweepSpec Spec(const std::string& body) {
  return io::ParseSweepSpec("[sweep]\nbase = \"unused.toml\"\n" + body, "", "spec.toml");
}

std::size_t MetricIndex(const PreparedSequenceSweep& p, const std::string& name) {
  const std::vector<SequenceMetricInfo>& m = p.metrics.metrics();
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m[i].name == name) return i;
  }
  ADD_FAILURE() << "no metric " << name;
  return 0;
}

TEST(SequenceSweep, MetricNamesFollowTheBase) {
  const PreparedSequenceSweep p = PrepareSequenceSweep(
      Spec("method = \"full-factorial\"\n[[sweep.parameters]]\nkey = \"events.release.value\"\nvalues = [1.0]\n"),
      Base());
  std::vector<std::string> names;
  for (const SequenceMetricInfo& m : p.metrics.metrics()) names.push_back(m.name);
  // Per phase: the line in the first phase only (released by "release"), the spare added by
  // "late"; then every body's two peaks (issue 22 item 5).
  EXPECT_EQ(names, (std::vector<std::string>{"peak_tension.line", "t_peak_tension.line", "peak_tension.spare",
                                             "t_peak_tension.spare", "peak_tension.line@start",
                                             "t_peak_tension.line@start", "peak_tension.spare@late",
                                             "t_peak_tension.spare@late", "peak_aero.vehicle",
                                             "t_peak_aero.vehicle", "peak_body_load.vehicle",
                                             "t_peak_body_load.vehicle", "peak_aero.canopy", "t_peak_aero.canopy",
                                             "peak_body_load.canopy", "t_peak_body_load.canopy",
                                             "t_event.release", "t_event.late", "t_end", "Z_end"}));
  EXPECT_EQ(p.metrics.LinkMetric("heavy/seg3"), -1);
  EXPECT_EQ(p.metrics.altitude_node(), "vehicle");
}

TEST(SequenceSweep, EventTimeIsTheSweptTriggerAndPeaksAreTheIntegrations) {
  const std::vector<double> times = {0.5, 0.8, 1.1, 1.35};
  const PreparedSequenceSweep p = PrepareSequenceSweep(
      Spec("method = \"full-factorial\"\n[[sweep.parameters]]\nkey = \"events.release.value\"\n"
           "values = [0.5, 0.8, 1.1, 1.35]\n"),
      Base());
  const std::vector<SequenceSampleResult> results = RunSequenceSweep(p, {});
  ASSERT_EQ(results.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    ASSERT_TRUE(results[i].ok) << results[i].error;
    const SequenceMetricValues& v = *results[i].metrics;
    // A time trigger is a scheduled stop: located at the value itself, exactly.
    EXPECT_EQ(v[MetricIndex(p, "t_event.release")], times[i]);
    EXPECT_TRUE(std::isnan(v[MetricIndex(p, "t_event.late")]));
    EXPECT_TRUE(std::isnan(v[MetricIndex(p, "peak_tension.spare")])) << "never added";
    EXPECT_EQ(v[MetricIndex(p, "t_end")], 2.0);
    // The peak and its time are those found on the integration (issue 22: not the rows'),
    // recomputed here from a run of the same sample's case; no row exceeds it.
    double peak = -1, at = -1, z = 0;
    const sequence::SequenceResult run = sequence::RunSequence(SampleSequence(p, static_cast<std::int64_t>(i)), {}, [&](const sequence::SequenceRow& row) {
      const mb::Model& m = row.system->model();
      for (std::size_t k = 0; k < m.links.size(); ++k) {
        if (m.links[k].name == "line" && row.links[k].tension_N > peak) {
          peak = row.links[k].tension_N;
          at = row.t_s;
        }
      }
      z = (*row.x)[row.system->layout().offset(0) + 2];
    });
    EXPECT_GT(peak, 0.0);
    ASSERT_EQ(run.peaks.links.front(), "line");
    EXPECT_EQ(v[MetricIndex(p, "peak_tension.line")], run.peaks.overall.front().tension_N);
    EXPECT_EQ(v[MetricIndex(p, "t_peak_tension.line")], run.peaks.overall.front().t_s);
    EXPECT_GE(v[MetricIndex(p, "peak_tension.line")], peak);
    EXPECT_LE(v[MetricIndex(p, "t_peak_tension.line")], times[i]) << "no tension after the release";
    EXPECT_LE(at, times[i]) << "no tension after the release";
    EXPECT_EQ(v[MetricIndex(p, "Z_end")], z);
    // Per phase (issue 22 item 5): the line's peak in the phase before its release is the
    // run's first phase's; the spare never came ("late" never fired): NaN.
    ASSERT_EQ(run.peaks.phases.front().name, "start");
    EXPECT_EQ(v[MetricIndex(p, "peak_tension.line@start")], run.peaks.phases.front().links.front().tension_N);
    EXPECT_EQ(v[MetricIndex(p, "t_peak_tension.line@start")], run.peaks.phases.front().links.front().t_s);
    EXPECT_TRUE(std::isnan(v[MetricIndex(p, "peak_tension.spare@late")]));
    // Body loads: the run's peaks of the canopy's drag and of its load (drag + line).
    ASSERT_EQ(run.peaks.bodies, (std::vector<std::string>{"vehicle", "canopy"}));
    EXPECT_EQ(v[MetricIndex(p, "peak_aero.canopy")], run.peaks.overall_aero[1].tension_N);
    EXPECT_EQ(v[MetricIndex(p, "t_peak_aero.canopy")], run.peaks.overall_aero[1].t_s);
    EXPECT_EQ(v[MetricIndex(p, "peak_body_load.canopy")], run.peaks.overall_body_load[1].tension_N);
    EXPECT_EQ(v[MetricIndex(p, "t_peak_body_load.vehicle")], run.peaks.overall_body_load[0].t_s);
    // At t = 0 the line is slack (9 m of 10): both peaks are the first instant's drag there.
    EXPECT_GE(v[MetricIndex(p, "peak_body_load.canopy")], v[MetricIndex(p, "peak_aero.canopy")]);
  }
}

// Issue 21: each sample's envelope trace holds, at every grid point, the first body's
// altitude and each link's tension of its row there (recomputed here from a run of the
// sample's case); a link released or never added has none; the bands are over the samples.
TEST(SequenceSweep, EnvelopesHoldEachSamplesGridRows) {
  const PreparedSequenceSweep p = PrepareSequenceSweep(
      Spec("method = \"full-factorial\"\n[[sweep.parameters]]\nkey = \"events.release.value\"\n"
           "values = [0.5, 0.8, 1.1]\n"),
      Base());
  const SequenceSweepOptions options = SequenceSweepOptionsFor(p, 1, true);
  ASSERT_EQ(options.envelope_grid.points, 41u);  // 2 s every 0.05 s
  std::vector<std::string> names;
  for (const EnvelopeColumnInfo& c : p.envelopes.columns()) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"vehicle.z", "line.T", "spare.T"}));
  const std::vector<SequenceSampleResult> results = RunSequenceSweep(p, options);
  ASSERT_EQ(results.size(), 3u);
  std::vector<double> largest(41, -1.0);
  for (std::size_t i = 0; i < results.size(); ++i) {
    ASSERT_TRUE(results[i].ok) << results[i].error;
    const std::vector<double>& v = results[i].envelope.values();
    ASSERT_EQ(v.size(), 41u * 3u);
    int grid_rows = 0;
    sequence::RunSequence(SampleSequence(p, static_cast<std::int64_t>(i)), {}, [&](const sequence::SequenceRow& row) {
      // The grid rows; at a scheduled event on the grid (each release time here) the event's
      // second row stands for the grid row (core/sequence/sequence_runner.h).
      const double on = row.t_s / 0.05;
      const bool grid = row.kind == sequence::SequenceRow::Kind::kGrid ||
                        (row.kind == sequence::SequenceRow::Kind::kEvent && std::abs(on - std::round(on)) < 1e-9);
      if (!grid) return;
      const auto k = static_cast<std::size_t>(std::lround(on));
      ++grid_rows;
      EXPECT_EQ(v[k * 3], (*row.x)[row.system->layout().offset(0) + 2]) << k;
      double line = std::nan("");
      const mb::Model& m = row.system->model();
      for (std::size_t l = 0; l < m.links.size(); ++l) {
        if (m.links[l].name == "line") line = row.links[l].tension_N;
      }
      if (std::isnan(line)) {
        EXPECT_TRUE(std::isnan(v[k * 3 + 1])) << "released: no tension at " << row.t_s;
      } else {
        EXPECT_EQ(v[k * 3 + 1], line) << k;
        largest[k] = std::max(largest[k], line);
      }
      EXPECT_TRUE(std::isnan(v[k * 3 + 2])) << "never added";
    });
    EXPECT_EQ(grid_rows, 41);
  }
  std::vector<const EnvelopeTrace*> traces;
  for (const SequenceSampleResult& r : results) traces.push_back(&r.envelope);
  const Envelopes e = CalcEnvelopes(options.envelope_grid, p.envelopes.ColumnIds(), traces);
  for (std::size_t k = 0; k < 41; ++k) {
    EXPECT_EQ(e.count[k], 3u);
    if (largest[k] >= 0) {
      EXPECT_EQ(e.bands[1].max[k], largest[k]) << k;
    }
  }
}

// 12 Monte Carlo samples over the release time, the line's stiffness and the canopy's
// drag area, one sample forced to fail (below).
const char* kMonteCarlo = R"(
samples = 12
seed = 7
[[sweep.parameters]]
key = "events.release.value"
distribution = "uniform"
min = 0.5
max = 1.5
[[sweep.parameters]]
key = "links.line.stiffness"
distribution = "lognormal"
median = 2000.0
sigma = 0.2
[[sweep.parameters]]
key = "bodies.canopy.drag_area"
distribution = "normal"
mean = 5.0
sigma = 0.5
)";

TEST(SequenceSweep, SameBytesOnOneAndTwoThreads) {
  const io::SweepSpec spec = Spec(kMonteCarlo);
  const PreparedSequenceSweep p = PrepareSequenceSweep(spec, Base());
  SequenceSweepOptions one, two;
  two.threads = 2;
  const std::vector<SequenceSampleResult> a = RunSequenceSweep(p, one);
  const std::vector<SequenceSampleResult> b = RunSequenceSweep(p, two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(a[i].ok && b[i].ok) << a[i].error << b[i].error;
    ASSERT_EQ(a[i].metrics->size(), b[i].metrics->size());
    EXPECT_EQ(std::memcmp(a[i].metrics->data(), b[i].metrics->data(), sizeof(double) * a[i].metrics->size()), 0)
        << "sample " << i;
  }
  const SweepTexts ta = RenderSequenceSweepOutputs(spec, p, a);
  const SweepTexts tb = RenderSequenceSweepOutputs(spec, p, b);
  EXPECT_EQ(ta.samples_csv, tb.samples_csv);
  EXPECT_EQ(ta.summary_json, tb.summary_json);
  EXPECT_EQ(ta.summary_txt, tb.summary_txt);
  EXPECT_EQ(ta.samples_csv.find("index,status,events.release.value,links.line.stiffness,"
                                "bodies.canopy.drag_area,sequence.peak_tension.line,"),
            0u);
  EXPECT_NE(ta.summary_txt.find("model:        sequence"), std::string::npos);
}

TEST(SequenceSweep, FailingSamplesAreRecordedAndTheRestRun) {
  // One at a time: sample 0 the base, then the canopy's mass at 1 and −1 (refused by the
  // overlay), then the line at 1e9 N/m (a run the step limit stops part-way).
  const io::SweepSpec spec = Spec(
      "method = \"one-at-a-time\"\n"
      "[[sweep.parameters]]\nkey = \"bodies.canopy.mass\"\nvalues = [1.0, -1.0]\n"
      "[[sweep.parameters]]\nkey = \"links.line.stiffness\"\nvalues = [1e9]\n");
  const PreparedSequenceSweep p = PrepareSequenceSweep(spec, Base());
  SequenceSweepOptions options;
  options.threads = 2;
  // A limit the base runs well within (a few hundred steps) and the 1e9 N/m line
  // (ω = √(k/m) ≈ 2·10⁴ rad/s on the 2 kg canopy) does not.
  options.run.limits.max_steps = 20000;
  const std::vector<SequenceSampleResult> r = RunSequenceSweep(p, options);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(r[0].ok) << r[0].error;
  EXPECT_TRUE(r[1].ok) << r[1].error;
  EXPECT_FALSE(r[2].ok);
  EXPECT_EQ(r[2].error, "rejected: bodies.canopy.mass = -1: must be positive");
  EXPECT_FALSE(r[2].metrics);
  EXPECT_FALSE(r[3].ok);
  EXPECT_EQ(r[3].error.rfind("sequence: ", 0), 0u) << r[3].error;
  const SweepTexts t = RenderSequenceSweepOutputs(spec, p, r);
  EXPECT_NE(t.summary_txt.find("samples:      4 (2 failed)"), std::string::npos) << t.summary_txt;
  EXPECT_NE(t.summary_txt.find("  sample 2: rejected: bodies.canopy.mass = -1"), std::string::npos);
  EXPECT_NE(t.samples_csv.find("\n2,failed,-1,"), std::string::npos);
}

TEST(SequenceSweep, AReefedDragAreaAboveTheFullOneIsARejectedSample) {
  // Issue 24: a case file with reefed_drag_area = 30 > drag_area = 25 is refused; a sweep
  // setting the reefed drogue's starting area (bodies.drogue.drag_area) to 30, or its
  // disreef's area below the reefed 8, ran silently. One at a time: sample 0 the base, 1 a
  // reefed 20 (≤ 25), 2 a reefed 30, 3 a disreef to 5.
  const io::SequenceCaseFile base =
      io::ReadSequenceFile(std::string(DROGUE_DATA_DIR) + "/sequences/drogue_release_sequence.toml");
  const io::SweepSpec spec = Spec(
      "method = \"one-at-a-time\"\n"
      "[[sweep.parameters]]\nkey = \"bodies.drogue.drag_area\"\nvalues = [20.0, 30.0]\n"
      "[[sweep.parameters]]\nkey = \"events.disreef.drag_area\"\nvalues = [5.0]\n");
  const PreparedSequenceSweep p = PrepareSequenceSweep(spec, base);
  EXPECT_NO_THROW(SampleSequence(p, 0));
  EXPECT_NO_THROW(SampleSequence(p, 1));
  const auto error_of = [&](std::int64_t i) {
    try {
      SampleSequence(p, i);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of(2).rfind("bodies.drogue.drag_area = 30 exceeds events.disreef.drag_area = 25, ", 0), 0u)
      << error_of(2);
  EXPECT_EQ(error_of(3).rfind("bodies.drogue.drag_area = 8 exceeds events.disreef.drag_area = 5, ", 0), 0u)
      << error_of(3);
  SequenceSweepOptions options;
  const SequenceSampleResult r = RunSequenceSample(p, 2, options);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("rejected: bodies.drogue.drag_area = 30 exceeds", 0), 0u) << r.error;
}

// Issue 24: a base whose events remove the last body in firing order (not in listed order,
// which the validation refuses): the samples where "drop" fires before "add" record a run
// error; the sweep does not crash and the others run.
TEST(SequenceSweep, SamplesThatRemoveTheLastBodyAreRecordedAsFailed) {
  const io::SequenceCaseFile base = io::ParseSequenceCase(R"(
title = "LAST BODY"
units = "metric"
[environment]
gravity = "constant"
g = 9.80665
[sequence]
t_end = 3.0
output_interval = 0.5
[[bodies]]
name = "vehicle"
kind = "point"
mass = 100.0
[bodies.initial]
position = [0.0, 0.0, 1000.0]
velocity = [0.0, 0.0, 0.0]
[[events]]
name = "add"
trigger = { time = 1.5 }
[[events.actions]]
type = "add_body"
body = { name = "spare", kind = "point", mass = 1.0 }
at = { body = "vehicle" }
[[events]]
name = "drop"
trigger = { time = 1.0 }
[[events.actions]]
type = "remove_body"
body = "vehicle"
)", "", "last_body.toml");
  const io::SweepSpec spec = Spec(
      "method = \"full-factorial\"\n[[sweep.parameters]]\nkey = \"events.drop.value\"\nvalues = [0.5, 2.0]\n");
  const PreparedSequenceSweep p = PrepareSequenceSweep(spec, base);
  SequenceSweepOptions options;
  options.threads = 2;
  const std::vector<SequenceSampleResult> r = RunSequenceSweep(p, options);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_FALSE(r[0].ok);
  EXPECT_NE(r[0].error.find("sequence: at T = 0.5 s: event 'drop', action 1 (remove_body): removes "
                            "'vehicle', the last body"), std::string::npos) << r[0].error;
  EXPECT_TRUE(r[1].ok) << r[1].error;
}

TEST(SequenceSweep, SetAndParameterErrorsNameTheSpecEntry) {
  const auto error = [](const std::string& body) {
    try {
      PrepareSequenceSweep(Spec(body), Base());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("samples = 2\nseed = 1\n[[sweep.parameters]]\nkey = \"links.main.stiffness\"\n"
                  "distribution = \"uniform\"\nmin = 1\nmax = 2\n"),
            "spec.toml: sweep.parameters[1].key: links.main.stiffness: the base case has no link \"main\"");
  EXPECT_EQ(error("samples = 2\nseed = 1\n[sweep.set]\n\"forebody.WT\" = 3\n[[sweep.parameters]]\n"
                  "key = \"events.release.value\"\ndistribution = \"uniform\"\nmin = 1\nmax = 2\n")
                .rfind("spec.toml: sweep.set: forebody.WT: not a key of a sequence case", 0),
            0u);
}

}  // namespace
}  // namespace drogue::core::sweep
