#pragma once
/// @file
/// Running the built drogue program (DROGUE_EXE) from a test through the shell: its exit
/// code and everything it printed, a fresh temporary folder, a file read back.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

// Under ASan a child cannot run below an address-space limit (`ulimit -v`): its shadow
// memory alone reserves terabytes of address space. Tests that need one drop it or skip.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DROGUE_TEST_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define DROGUE_TEST_UNDER_ASAN 1
#endif

namespace drogue::tools::test {

struct CliResult {
  int code = -1;       ///< exit code, or 128 + signal
  std::string output;  ///< stdout and stderr
};

/// Runs `drogue ARGS` through the shell (`prefix` runs first, e.g. a ulimit or `timeout 20`).
inline CliResult Drogue(const std::string& args, const std::string& prefix = "") {
  const std::string command = prefix + " '" + std::string(DROGUE_EXE) + "' " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(("sh -c \"" + command + "\"").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// An empty folder `name` under the test's temporary directory, in subfolder `suite`.
inline std::filesystem::path CliTempDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / suite / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The bytes of `path` ("" when it cannot be read).
inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool Mentions(const CliResult& r, const std::string& part) {
  return r.output.find(part) != std::string::npos;
}

}  // namespace drogue::tools::test
