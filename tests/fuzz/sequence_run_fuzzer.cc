// libFuzzer harness for a recovery-sequence run (core/sequence/sequence_runner.h) and a
// short sweep on it (core/sweep/sequence_sweep.h), from a fuzzed sequence case. The reader
// is sequence_case_fuzzer's; here an accepted case is run, bounded so that every input is
// cheap: t_end capped at t0 + kMaxRunSeconds, at most kMaxSteps steps, kMaxWork state-steps
// and kMaxRows rows. Properties: the run ends (t_end, floor or a run error with its message)
// or is refused before its first row with InputError, never a crash, hang or undefined
// behaviour; rows come in time order within [t0, t_end], and the result counts them; the
// sweep of two samples on the case as base (the first body's mass in case units, 1 and 2)
// records each sample as done or failed, never stops.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/sweep_spec.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/sequence/sequence_runner.h"
#include "core/sweep/sequence_sweep.h"
#include "tests/fuzz/fuzz_check.h"

using drogue::core::models::InputError;

namespace {

using namespace drogue::core;
namespace mb = multibody;

// Small enough that a campaign reaches 10^6 inputs under ASan on one core in well under an
// hour (at 10^4 steps and 2·10^5 state-steps the rate fell to ~60 inputs/s as the corpus
// filled with long runs); the limits' own errors are exercised all the same.
constexpr double kMaxRunSeconds = 2.0;  ///< [s] simulated per run
constexpr double kMaxSteps = 1e3;
constexpr double kMaxWork = 2e4;        ///< state-steps: well under a ms of derivatives
constexpr double kMaxRows = 200;

sequence::SequenceOptions BoundedOptions() {
  sequence::SequenceOptions o;
  o.limits.max_steps = kMaxSteps;
  o.limits.max_work = kMaxWork;
  o.limits.max_rows = kMaxRows;
  return o;
}

void CheckRun(const sequence::SequenceCase& c) {
  long rows = 0;
  double last_t = c.t0_s;
  sequence::SequenceResult r;
  try {
    r = sequence::RunSequence(c, BoundedOptions(), [&](const sequence::SequenceRow& row) {
      drogue::fuzz::Require(row.t_s >= last_t && row.t_s <= c.t_end_s + 1e-9 * (c.t_end_s - c.t0_s),
                            "a row out of time order or past t_end");
      drogue::fuzz::Require(row.system != nullptr && row.x != nullptr &&
                                row.x->size() == row.system->state_size() &&
                                row.links.size() == row.system->model().links.size(),
                            "a row without its phase's state and links");
      last_t = row.t_s;
      ++rows;
    });
  } catch (const InputError&) {
    drogue::fuzz::Require(rows == 0, "an InputError after the first row");
    return;  // refused before the run, with a message
  }
  drogue::fuzz::Require(r.rows == rows, "the result miscounts the rows");
  drogue::fuzz::Require((r.end == sequence::SequenceEnd::kError) == !r.error.empty(),
                        "an error without a message, or a message without an error");
  drogue::fuzz::Require(r.t_final_s >= c.t0_s && r.t_final_s <= c.t_end_s + 1.0,
                        "the run ended outside [t0, t_end]");
}

void CheckSweep(const io::SequenceCaseFile& file) {
  const std::string spec_text = "[sweep]\nbase = \"fuzz.toml\"\nmethod = \"full-factorial\"\n"
                                "[[sweep.parameters]]\nkey = \"bodies." +
                                file.sequence.initial.nodes.front().name +
                                ".mass\"\nvalues = [1.0, 2.0]\n";
  io::SweepSpec spec;
  sweep::PreparedSequenceSweep prepared;
  try {
    spec = io::ParseSweepSpec(spec_text, "", "fuzz_sweep.toml");
    prepared = sweep::PrepareSequenceSweep(spec, file);
  } catch (const InputError&) {
    return;
  }
  sweep::SequenceSweepOptions options;
  options.run = BoundedOptions();
  options.threads = 2;
  const auto results = sweep::RunSequenceSweep(prepared, options);
  drogue::fuzz::Require(results.size() == 2, "a sweep of two samples without two results");
  for (const sweep::SequenceSampleResult& r : results) {
    drogue::fuzz::Require(r.ok == r.error.empty(), "a failed sample without its reason");
    drogue::fuzz::Require(!r.ok || r.metrics.has_value(), "a sample done without its metrics");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::SequenceCaseFile file;
  try {
    file = io::ParseSequenceCase(text, DROGUE_FUZZ_TABLE_DIR, "fuzz.toml");
  } catch (const InputError&) {
    return 0;
  }
  sequence::SequenceCase& c = file.sequence;
  if (c.t_end_s > c.t0_s + kMaxRunSeconds) c.t_end_s = c.t0_s + kMaxRunSeconds;
  CheckRun(c);
  CheckSweep(file);
  return 0;
}
