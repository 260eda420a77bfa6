#pragma once
/// @file
/// The text of data/benchmarks/tethered_pair.toml and edits of it, for the tests of cases
/// with bodies given directly (tests/core/io/toml_bodies_test.cc,
/// tests/core/quaternion/direct_bodies_test.cc).

#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "tests/core/io/replaced_text.h"

namespace drogue::core::test {

inline const std::string kPairPath = std::string(DROGUE_DATA_DIR) + "/benchmarks/tethered_pair.toml";

/// The benchmark case's TOML text.
inline std::string PairText() {
  std::ifstream in(kPairPath);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `text` (the pair's by default) with `from` replaced by `to`; `from` must occur.
inline std::string With(const std::string& from, const std::string& to, std::string text = PairText()) {
  return Replaced(from, to, std::move(text));
}

}  // namespace drogue::core::test
