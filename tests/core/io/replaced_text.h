#pragma once
/// @file
/// One edit of a case text, for the tests that vary a case file item by item.

#include <string>

#include <gtest/gtest.h>

namespace drogue::core::test {

/// `text` with `from` replaced by `to`; `from` must occur.
inline std::string Replaced(const std::string& from, const std::string& to, std::string text) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace drogue::core::test
