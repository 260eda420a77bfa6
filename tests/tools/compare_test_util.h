#pragma once
/// @file
/// Helpers of the `drogue compare` tests: a fresh temporary directory, the command run as
/// from the command line, and the files it writes read back.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/drogue/compare_command.h"

namespace drogue::tools::test {

/// An empty directory `name` under the test's temporary directory, in subfolder `suite`.
inline std::filesystem::path TempDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / suite / name;
  std::filesystem::remove_all(dir);
  return dir;
}

/// Runs `drogue compare ARGS…`; returns its exit code.
inline int Compare(std::vector<std::string> args) {
  CLI::App app;
  CompareOptions options;
  RegisterCompareCommand(app, options);
  args.insert(args.begin(), "compare");
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  return RunCompareCommand(options);
}

inline nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace drogue::tools::test
