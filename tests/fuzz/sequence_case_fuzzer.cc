// libFuzzer harness for the recovery-sequence case reader (core/io/toml_sequence.h), behind
// the same screen in front of toml++ as the pair's TOML reader. Properties: the reader accepts
// the text or throws core::InputError (no crash, no toml++ assertion, no undefined behaviour
// under the sanitizers); the validation the runner applies before its first row
// (ValidateSequence) likewise accepts an accepted case or throws InputError. There is no
// sequence-case writer yet, so no round trip.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/sequence/sequence_validation.h"
#include "tests/fuzz/fuzz_check.h"

using drogue::core::models::InputError;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace drogue::core;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::SequenceCaseFile file;
  try {
    file = io::ParseSequenceCase(text, DROGUE_FUZZ_TABLE_DIR, "fuzz.toml");
  } catch (const InputError&) {
    return 0;
  }
  try {
    sequence::ValidateSequence(file.sequence);
  } catch (const InputError&) {
    return 0;  // refused before the run with a message naming the event or name
  }
  drogue::fuzz::Require(file.sequence.t_end_s > file.sequence.t0_s,
                        "an accepted sequence case ends before it starts");
  return 0;
}
