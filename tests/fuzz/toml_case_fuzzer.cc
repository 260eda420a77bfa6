// libFuzzer harness for the TOML case reader (core/io/toml_case.h), including the screen in
// front of toml++ (core/io/toml_screen.h). Properties: the reader accepts the text or
// throws core::InputError (no crash, no toml++ assertion, no undefined behaviour under the
// sanitizers); an accepted case written out (tables inline) reads back as the same case
// (its TOML text is a fixed point); when a deck can hold it, its deck reads back too.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/io/deck.h"
#include "core/io/toml_case.h"
#include "core/models/error.h"
#include "tests/fuzz/fuzz_check.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace drogue::core;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Case c;
  try {
    // Table files resolve against the sample's folder (its seed names its CSV tables).
    c = io::ParseTomlCase(text, DROGUE_FUZZ_TABLE_DIR, "fuzz.toml");
  } catch (const InputError&) {
    return 0;
  }
  const std::string written = io::WriteTomlCase(c).toml;
  try {
    const Case back = io::ParseTomlCase(written, "", "written.toml");
    drogue::fuzz::Require(io::WriteTomlCase(back).toml == written,
                          "an accepted TOML case, written out, reads back as another case");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    drogue::fuzz::Require(false, "an accepted TOML case, written out, does not read back");
  }
  std::string deck;
  try {
    deck = io::WriteDeck({c});
  } catch (const InputError&) {
    return 0;  // not a deck case (no decelerator, constant tether, …): refused by the writer
  }
  try {
    io::ParseDeck(deck, "written.deck");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    drogue::fuzz::Require(false, "an accepted TOML case, written as a deck, does not read back");
  }
  return 0;
}
