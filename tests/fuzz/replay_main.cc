// A deterministic stand-in for libFuzzer's driver, so the normal (gcc) build runs every
// harness: it feeds LLVMFuzzerTestOneInput the seed corpus, then a fixed number of inputs
// mutated from it by a seeded generator (byte flips, insertions, deletions, splices, and
// tokens that have broken readers before: NUL, "И", quotes, huge numbers). The same
// arguments give the same inputs on every machine. libFuzzer itself (scripts/fuzz.sh,
// -DDROGUE_FUZZ=ON with clang) explores far more; this keeps the properties in every
// test run.
//
// Usage: REPLAY [--mutations N] [--seed S] [--ext .deck] PATH...   (files or folders)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

/// xorshift64*: small, fast and the same everywhere.
struct Random {
  std::uint64_t state;
  std::uint64_t Next() {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return state * 0x2545F4914F6CDD1DULL;
  }
  std::size_t Below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(Next() % n); }
};

const std::vector<std::string>& Tokens() {
  static const std::vector<std::string> kTokens{
      std::string(1, '\0'), "\xd0\x98", "\xff", "\r", "\t", "\n", "\"", "'", "'''", "\"\"\"",
      "\\", "\\u0001", "[", "]", "[[", "=", "#", ",", ".", "-", "E", "D", "1e308", "-1e308",
      "nan", "inf", "1e-300", "0", "1", "99999999.", "true", "{", "}", "../", "CCA.csv",
      "          ", "[forebody]", "[decelerator]", "[tether]", "KS = 1e9", "title = \"\"",
      "[sweep.set]", "[[sweep.parameters]]", "\"scale.tether.load\"", "\"forebody.WT\"",
      "values = [", "1e10", "-1e10", "1e9", "1e-9", "median = ", "mu = 700"};
  return kTokens;
}

std::string Mutate(std::string s, Random& rng) {
  const std::size_t edits = 1 + rng.Below(4);
  for (std::size_t e = 0; e < edits; ++e) {
    const std::size_t at = rng.Below(s.size() + 1);
    switch (rng.Below(6)) {
      case 0:  // flip a byte
        if (!s.empty()) s[std::min(at, s.size() - 1)] ^= static_cast<char>(1u << rng.Below(8));
        break;
      case 1:  // insert a random byte
        s.insert(at, 1, static_cast<char>(rng.Below(256)));
        break;
      case 2:  // delete a short range
        s.erase(at, 1 + rng.Below(16));
        break;
      case 3: {  // duplicate a range elsewhere
        const std::size_t from = rng.Below(s.size() + 1);
        const std::string piece = s.substr(from, 1 + rng.Below(80));
        s.insert(rng.Below(s.size() + 1), piece);
        break;
      }
      default:  // insert a token
        s.insert(at, Tokens()[rng.Below(Tokens().size())]);
        break;
    }
  }
  return s;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Run(const std::string& input) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t mutations = 2000;
  std::uint64_t seed = 1;
  std::string ext;
  std::vector<fs::path> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--mutations" && i + 1 < argc) {
      mutations = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--ext" && i + 1 < argc) {
      ext = argv[++i];
    } else {
      paths.emplace_back(arg);
    }
  }
  std::vector<fs::path> files;
  for (const fs::path& p : paths) {
    if (fs::is_directory(p)) {
      for (const auto& entry : fs::recursive_directory_iterator(p)) {
        if (entry.is_regular_file() && (ext.empty() || entry.path().extension() == ext ||
                                        p.string().find("corpus") != std::string::npos)) {
          files.push_back(entry.path());
        }
      }
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());  // directory order differs between machines
  std::vector<std::string> seeds;
  for (const fs::path& f : files) seeds.push_back(ReadFile(f));
  if (seeds.empty()) {
    std::fprintf(stderr, "replay: no seed inputs\n");
    return 2;
  }
  for (const std::string& s : seeds) Run(s);
  Random rng{seed * 0x9E3779B97F4A7C15ULL + 1};
  for (std::size_t i = 0; i < mutations; ++i) Run(Mutate(seeds[rng.Below(seeds.size())], rng));
  std::printf("replay: %zu seeds, %zu mutated inputs, no property violated\n", seeds.size(),
              mutations);
  return 0;
}
