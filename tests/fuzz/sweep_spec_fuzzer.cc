// libFuzzer harness for the sweep-spec reader (core/io/sweep_spec.h), with what `drogue
// sweep` does next with an accepted spec, against the report's sample case as the base (the
// spec's own `base` is not read: the harness reads no file per input). Properties: the
// reader accepts the text or throws core::InputError (no crash, no toml++ assertion, no
// undefined behaviour under the sanitizers); applying an accepted spec to the base — its
// [sweep.set] overrides, each parameter's target, a few samples of its design — succeeds or
// throws InputError, nothing else; the base with [sweep.set] applied is a case the TOML
// reader accepts (written out, it reads back), and so is each accepted sample (its numbers
// one by one and the relations between them, core/io/case_relations.h). The spec has no
// writer, so there is no spec round trip to check.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/read_case.h"
#include "core/io/sweep_spec.h"
#include "core/io/toml_case.h"
#include "core/models/error.h"
#include "core/sweep/sampling.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"
#include "tests/fuzz/fuzz_check.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;

namespace {

using namespace drogue::core;

/// Samples designed per input: enough to reach each distribution's tails and a grid's
/// corners, few enough to keep an execution short (a spec may ask for 10^7).
constexpr std::int64_t kSamplesPerInput = 4;

/// The largest grid designed in full (a grid's design is its whole enumeration).
constexpr std::int64_t kMaxGridDesign = 4096;

const Case& BaseCase() {
  static const Case base = io::ReadCase(DROGUE_FUZZ_TABLE_DIR "/sample_54ft_drogue.toml");
  return base;
}

/// A case the sweep would run must be one the case reader accepts.
void RequireReadable(const Case& c, const char* what) {
  const std::string toml = io::WriteTomlCase(c).toml;
  try {
    io::ParseTomlCase(toml, "", "sample.toml");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    drogue::fuzz::Require(false, what);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::SweepSpec spec;
  try {
    spec = io::ParseSweepSpec(text, DROGUE_FUZZ_TABLE_DIR, "fuzz.toml");
  } catch (const InputError&) {
    return 0;  // refused: the expected outcome for most inputs
  }
  drogue::fuzz::Require(spec.samples >= 1, "an accepted spec has no sample");
  drogue::fuzz::Require(!spec.parameters.empty(), "an accepted spec has no parameter");
  if (spec.method == io::SweepMethod::kMonteCarlo) {
    spec.samples = std::min(spec.samples, kSamplesPerInput);
  } else if (spec.samples > kMaxGridDesign) {
    spec.parameters.resize(1);  // keeps the property checks; the design of one axis is small
    spec.samples = static_cast<std::int64_t>(spec.parameters[0].grid.size()) +
                   (spec.method == io::SweepMethod::kOneAtATime ? 1 : 0);
  }
  sweep::PreparedSweep prepared;
  try {
    prepared = sweep::PrepareSweep(spec, BaseCase());
  } catch (const InputError&) {
    return 0;  // a key the base has no quantity for, or a [sweep.set] value it refuses
  }
  RequireReadable(prepared.base, "the base with [sweep.set] applied is not a readable case");
  drogue::fuzz::Require(prepared.design.samples == spec.samples &&
                            prepared.design.values.size() ==
                                static_cast<std::size_t>(spec.samples) * spec.parameters.size(),
                        "the design does not hold samples × parameters values");
  const std::int64_t step = std::max<std::int64_t>(1, spec.samples / kSamplesPerInput);
  for (std::int64_t i = 0; i < spec.samples; i += step) {
    Case c;
    try {
      c = sweep::SampleCase(prepared.base, prepared.targets, prepared.design, i);
    } catch (const InputError&) {
      continue;  // the sweep records the sample as rejected
    }
    RequireReadable(c, "an accepted sample is not a case the reader accepts");
  }
  return 0;
}
