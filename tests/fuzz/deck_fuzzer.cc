// libFuzzer harness for the 1974 card-deck reader (core/io/deck.h). Properties: the reader
// either accepts the text or throws core::InputError (nothing else, no crash, no undefined
// behaviour under the sanitizers); an accepted deck written out reads back, and writing that
// again gives the same text (the deck writer's fixed point) and the same case (compared
// through its TOML text, 15 significant digits).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/deck.h"
#include "core/io/toml_case.h"
#include "core/models/error.h"
#include "tests/fuzz/fuzz_check.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;

namespace {

std::string TomlText(const std::vector<drogue::core::models::Case>& cases) {
  std::string out;
  for (const drogue::core::models::Case& c : cases) out += drogue::core::io::WriteTomlCase(c).toml;
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace drogue::core;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<Case> cases;
  try {
    cases = io::ParseDeck(text, "fuzz.deck");
  } catch (const InputError&) {
    return 0;  // refused: the expected outcome for most inputs
  }
  std::string written;
  try {
    written = io::WriteDeck(cases);
  } catch (const InputError&) {
    return 0;  // e.g. stacked cases that do not share items a–x: refused by the writer
  }
  std::vector<Case> back;
  try {
    back = io::ParseDeck(written, "written.deck");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    drogue::fuzz::Require(false, "an accepted deck, written out, does not read back");
  }
  drogue::fuzz::Require(back.size() == cases.size(), "the written deck has another case count");
  drogue::fuzz::Require(io::WriteDeck(back) == written, "the deck writer has no fixed point");
  drogue::fuzz::Require(TomlText(back) == TomlText(cases), "the deck read back is another case");
  // The TOML form of an accepted deck reads back too (both formats hold every deck case).
  for (const Case& c : cases) {
    const std::string toml = io::WriteTomlCase(c).toml;
    try {
      const Case t = io::ParseTomlCase(toml, "", "written.toml");
      drogue::fuzz::Require(io::WriteTomlCase(t).toml == toml, "deck → TOML → case differs");
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      drogue::fuzz::Require(false, "an accepted deck, converted to TOML, does not read back");
    }
  }
  return 0;
}
