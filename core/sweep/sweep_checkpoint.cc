#include "core/sweep/sweep_checkpoint.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/input_file.h"
#include "core/models/error.h"

using drogue::core::models::InputError;
using drogue::core::models::OutputError;

namespace drogue::core::sweep {
namespace {

constexpr const char* kMagic = "drogue-sweep-checkpoint 1";

std::string Hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// '=' then the text with '%', and every byte outside '!' … '~', as %XX: one field, no blank.
std::string EncodeText(const std::string& text) {
  std::string out = "=";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c > ' ' && c < 0x7f && c != '%') {
      out += ch;
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

bool HexDigit(char c, unsigned* v) {
  if (c >= '0' && c <= '9') *v = static_cast<unsigned>(c - '0');
  else if (c >= 'a' && c <= 'f') *v = static_cast<unsigned>(c - 'a' + 10);
  else if (c >= 'A' && c <= 'F') *v = static_cast<unsigned>(c - 'A' + 10);
  else return false;
  return true;
}

/// Reads one line's fields, failing with the path and line number.
class LineReader {
 public:
  LineReader(const std::string& path, std::string line, std::size_t number)
      : path_(path), in_(std::move(line)), number_(number) {}
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(path_ + ": line " + std::to_string(number_) + ": " + what +
                     " (not a checkpoint drogue wrote, or damaged; delete the folder and rerun)");
  }
  std::string Word() {
    std::string w;
    if (!(in_ >> w)) Fail("a field is missing");
    return w;
  }
  std::uint64_t Count() {
    const std::string w = Word();
    if (w.empty() || w.size() > 18 || w.find_first_not_of("0123456789") != std::string::npos) {
      Fail("'" + io::Excerpt(w) + "' is not a count");
    }
    return std::stoull(w);
  }
  bool Flag() {
    const std::string w = Word();
    if (w != "0" && w != "1") Fail("'" + io::Excerpt(w) + "' is not 0 or 1");
    return w == "1";
  }
  double Double() {
    const std::string w = Word();
    std::uint64_t bits = 0;
    unsigned d = 0;
    if (w.size() != 16) Fail("'" + io::Excerpt(w) + "' is not a value (16 hex digits)");
    for (const char c : w) {
      if (!HexDigit(c, &d)) Fail("'" + io::Excerpt(w) + "' is not a value (16 hex digits)");
      bits = bits << 4 | d;
    }
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  std::string Text() {
    const std::string w = Word();
    if (w.empty() || w[0] != '=') Fail("a text field does not start with '='");
    std::string out;
    for (std::size_t i = 1; i < w.size(); ++i) {
      unsigned hi = 0, lo = 0;
      if (w[i] != '%') {
        out += w[i];
      } else if (i + 2 < w.size() && HexDigit(w[i + 1], &hi) && HexDigit(w[i + 2], &lo)) {
        out += static_cast<char>(hi * 16 + lo);
        i += 2;
      } else {
        Fail("a bad %XX escape in a text field");
      }
    }
    return out;
  }
  void End() {
    std::string w;
    if (in_ >> w) Fail("unexpected '" + io::Excerpt(w) + "' at the end");
  }

 private:
  const std::string& path_;
  std::istringstream in_;
  std::size_t number_;
};

template <typename Values>
std::optional<std::vector<double>> ArrayOf(const std::optional<Values>& v) {
  if (!v) return std::nullopt;
  return std::vector<double>(v->begin(), v->end());
}

template <typename Values>
std::optional<Values> FixedOf(const std::optional<std::vector<double>>& a, const char* what) {
  if (!a) return std::nullopt;
  Values v{};
  if (a->size() != v.size()) {
    throw InputError(std::string("checkpoint: the ") + what + " metrics are " +
                     std::to_string(a->size()) + " values, expected " + std::to_string(v.size()));
  }
  std::copy(a->begin(), a->end(), v.begin());
  return v;
}

}  // namespace

std::string TextHash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64: offset basis and prime
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return Hex64(h);
}

void WriteCheckpoint(const std::string& path, const CheckpointKey& key,
                     const std::vector<StoredSample>& samples) {
  const std::string temporary = path + ".part";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(temporary + ": cannot be opened for writing");
    out << kMagic << '\n';
    for (const auto& [name, value] : key) out << "key " << EncodeText(name) << ' ' << EncodeText(value) << '\n';
    out << "samples " << samples.size() << '\n';
    for (const StoredSample& s : samples) {
      out << (s.ok ? '1' : '0') << ' ' << EncodeText(s.error) << ' ' << s.arrays.size();
      for (const auto& a : s.arrays) {
        out << ' ' << (a ? '1' : '0') << ' ' << (a ? a->size() : 0);
        if (!a) continue;
        for (const double v : *a) {
          std::uint64_t bits = 0;
          std::memcpy(&bits, &v, sizeof bits);
          out << ' ' << Hex64(bits);
        }
      }
      out << '\n';
    }
    out.close();  // flushes: a full disk shows here
    if (!out) throw OutputError(temporary + ": write failed (disk full or I/O error)");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw OutputError(path + ": cannot be written (" + ec.message() + ")");
}

std::vector<StoredSample> ReadCheckpoint(const std::string& path, const CheckpointKey& key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot be read: the folder holds no interrupted sweep to resume");
  }
  std::string line;
  std::size_t number = 0;
  const auto next = [&]() {
    if (!std::getline(in, line)) {
      throw InputError(path + ": ends at line " + std::to_string(number) +
                       " (not a checkpoint drogue wrote, or damaged; delete the folder and rerun)");
    }
    return LineReader(path, line, ++number);
  };
  if (next(), line != kMagic) LineReader(path, line, number).Fail("not a drogue sweep checkpoint");
  for (const auto& [name, value] : key) {
    LineReader r = next();
    if (r.Word() != "key") r.Fail("expected the key item " + name);
    const std::string stored_name = r.Text();
    const std::string stored_value = r.Text();
    r.End();
    if (stored_name != name) r.Fail("expected the key item " + name + ", found " + io::Excerpt(stored_name));
    if (stored_value != value) {
      throw InputError("--resume: " + path + ": " + name + " differs: the folder's samples ran with " +
                       io::Excerpt(stored_value) + ", this sweep has " + value +
                       " (resume with the same spec, base case and options, or use another -o)");
    }
  }
  LineReader head = next();
  if (head.Word() != "samples") head.Fail("expected 'samples K' after the key");
  const std::uint64_t count = head.Count();
  head.End();
  std::vector<StoredSample> samples;
  for (std::uint64_t k = 0; k < count; ++k) {
    LineReader r = next();
    StoredSample s;
    s.ok = r.Flag();
    s.error = r.Text();
    const std::uint64_t arrays = r.Count();
    if (arrays > 16) r.Fail("too many arrays");
    for (std::uint64_t a = 0; a < arrays; ++a) {
      const bool present = r.Flag();
      const std::uint64_t length = r.Count();
      if (!present) {
        if (length != 0) r.Fail("an absent array with values");
        s.arrays.emplace_back(std::nullopt);
        continue;
      }
      std::vector<double> values;
      for (std::uint64_t i = 0; i < length; ++i) values.push_back(r.Double());
      s.arrays.emplace_back(std::move(values));
    }
    r.End();
    samples.push_back(std::move(s));
  }
  if (std::getline(in, line)) LineReader(path, line, number + 1).Fail("more lines than its samples");
  return samples;
}

StoredSample StoreSample(const SampleResult& r) {
  StoredSample s;
  s.ok = r.ok;
  s.error = r.error;
  s.arrays.push_back(ArrayOf(r.quaternion));
  s.arrays.push_back(ArrayOf(r.legacy));
  s.arrays.push_back(ArrayOf(r.divergence));
  s.arrays.emplace_back(r.envelope.values());
  return s;
}

SampleResult RestoreSample(const StoredSample& s, const SweepRunOptions& run) {
  if (s.arrays.size() != 4 || !s.arrays[3]) {
    throw InputError("checkpoint: a pair-case sample holds 4 arrays (is it a sequence sweep's?)");
  }
  SampleResult r;
  r.ok = s.ok;
  r.error = s.error;
  r.quaternion = FixedOf<MetricValues>(s.arrays[0], "quaternion");
  r.legacy = FixedOf<MetricValues>(s.arrays[1], "legacy");
  r.divergence = FixedOf<DivergenceValues>(s.arrays[2], "divergence");
  if (!run.envelope_columns.empty()) {
    r.envelope = EnvelopeTrace(run.envelope_grid, run.envelope_columns, *s.arrays[3]);
  } else if (!s.arrays[3]->empty()) {
    throw InputError("checkpoint: a sample holds an envelope trace; this sweep has no envelopes");
  }
  return r;
}

StoredSample StoreSample(const SequenceSampleResult& r) {
  StoredSample s;
  s.ok = r.ok;
  s.error = r.error;
  s.arrays.push_back(r.metrics);
  // A sweep with envelopes: the trace as a second array (a sweep without has one array).
  if (!r.envelope.values().empty()) s.arrays.emplace_back(r.envelope.values());
  return s;
}

SequenceSampleResult RestoreSequenceSample(const StoredSample& s, std::size_t metric_count,
                                           const SequenceSweepOptions& run,
                                           std::size_t envelope_columns) {
  SequenceSampleResult r = RestoreSequenceSample(
      s.arrays.size() == 2 ? StoredSample{s.ok, s.error, {s.arrays[0]}} : s, metric_count);
  if (s.arrays.size() == 2) {
    if (!run.envelopes || !s.arrays[1]) {
      throw InputError("checkpoint: a sequence sample holds an envelope trace; this sweep has no envelopes");
    }
    r.envelope = EnvelopeTrace(run.envelope_grid, std::vector<std::size_t>(envelope_columns), *s.arrays[1]);
  }
  return r;
}

SequenceSampleResult RestoreSequenceSample(const StoredSample& s, std::size_t metric_count) {
  if (s.arrays.size() != 1 || (s.arrays[0] && s.arrays[0]->size() != metric_count)) {
    throw InputError("checkpoint: a sequence sample holds its " + std::to_string(metric_count) +
                     " metrics (is it a pair-case sweep's?)");
  }
  SequenceSampleResult r;
  r.ok = s.ok;
  r.error = s.error;
  r.metrics = s.arrays[0];
  return r;
}

}  // namespace drogue::core::sweep
