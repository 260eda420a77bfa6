#pragma once
/// @file
/// Reading a sequence case from its TOML text (edited with replaced_text.h), for the tests of the
/// sequence reader (tests/core/io/toml_sequence_test.cc, toml_canopy_test.cc).

#include <string>

#include <gtest/gtest.h>

#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "tests/core/io/replaced_text.h"

namespace drogue::core::test {

/// The case `text` as the reader reads a file case.toml in ".".
inline io::SequenceCaseFile ReadSequenceText(const std::string& text) {
  return io::ParseSequenceCase(text, ".", "case.toml");
}

/// The InputError message of reading `text` ("" when it reads).
inline std::string SequenceTextError(const std::string& text) {
  try {
    ReadSequenceText(text);
  } catch (const models::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace drogue::core::test
