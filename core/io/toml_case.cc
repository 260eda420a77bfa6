#include "core/io/toml_case.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "core/models/error.h"
#include "core/io/case_fields.h"
#include "core/io/input_file.h"
#include "core/io/toml_parse.h"

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;
using units::Dimension;
using units::UnitSystem;

constexpr std::size_t kLoadStrainEntries = 8;   // PS, PT, EPL, EPT
constexpr std::size_t kInflationNodes = 16;     // TTIP(16), SSP(16)
constexpr double kLsclCoefficient = 0.10176;    // listing LSCLO = SQRT(LS*LS − .10176*DP*DP)
constexpr int kWrittenDigits = 15;              // hides the ~1e-16 noise of SI round trips

/// A TOML basic string: quotes, backslashes and control characters escaped, so that any
/// title reads back as written (other characters are UTF-8, which TOML allows as is).
std::string Quote(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04X", static_cast<unsigned>(byte));
      out += escaped;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

/// Input text as a message quotes it: a short printable excerpt in double quotes.
std::string QuotedExcerpt(std::string_view s) { return "\"" + Excerpt(s) + "\""; }

/// A TOML node as messages show it.
std::string Show(const toml::node& node) {
  if (const auto* s = node.as_string()) return QuotedExcerpt((s->get()));
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return FormatNumber(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_array()) return "an array";
  if (node.is_table()) return "a table";
  return "a date/time";
}

/// Builds and throws the messages; knows the file name and the CSV base directory.
class Context {
 public:
  Context(std::string source, std::string base_dir, bool allow_any_table_path)
      : source_(std::move(source)),
        base_dir_(std::move(base_dir)),
        allow_any_table_path_(allow_any_table_path) {}
  [[noreturn]] void Fail(const std::string& key, const std::string& what,
                         const toml::node* node = nullptr) const {
    // "key[2] has …", "key: file …" attach to the key; anything else follows a blank.
    const bool attached = !what.empty() && (what.front() == '[' || what.front() == ':');
    std::string message = (source_.empty() ? "" : source_ + ": ") + key + (attached || what.empty() ? "" : " ") + what;
    if (node != nullptr && node->source().begin.line > 0) {
      message += " (line " + std::to_string(node->source().begin.line) + ")";
    }
    throw InputError(message);
  }
  const std::string& base_dir() const { return base_dir_; }
  bool allow_any_table_path() const { return allow_any_table_path_; }

 private:
  std::string source_;
  std::string base_dir_;
  bool allow_any_table_path_;
};

/// One TOML table: typed getters that mark keys used, and a final check for unknown keys.
class Table {
 public:
  Table(const toml::table* table, std::string path, const Context& context)
      : table_(table), path_(std::move(path)), context_(context) {}

  bool present() const { return table_ != nullptr; }
  const std::string& path() const { return path_; }
  std::string Key(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  bool Has(std::string_view key) const { return table_ != nullptr && table_->contains(key); }

  const toml::node* Get(std::string_view key) {
    used_.insert(std::string(key));
    return table_ == nullptr ? nullptr : table_->get(key);
  }
  const toml::node& Require(std::string_view key) {
    const toml::node* node = Get(key);
    if (node == nullptr) context_.Fail(Key(key), "is missing" + Where());
    return *node;
  }
  [[noreturn]] void Fail(std::string_view key, const std::string& what, const toml::node* node) const {
    context_.Fail(Key(key), what, node);
  }

  double ToNumber(std::string_view key, const toml::node& node) const {
    double v = 0;
    if (const auto* i = node.as_integer()) v = static_cast<double>(i->get());
    else if (const auto* f = node.as_floating_point()) v = f->get();
    else Fail(key, "= " + Show(node) + " is not a number", &node);
    if (!std::isfinite(v)) Fail(key, "= " + Show(node) + " is not a finite number", &node);
    if (const std::string why = CheckMagnitude(v); !why.empty()) Fail(key, "= " + Show(node) + " " + why, &node);
    return v;
  }
  double Number(std::string_view key) { return ToNumber(key, Require(key)); }

  bool Bool(std::string_view key, std::optional<bool> fallback) {
    const toml::node* node = fallback ? Get(key) : &Require(key);
    if (node == nullptr) return *fallback;
    if (const auto* b = node->as_boolean()) return b->get();
    // 0/1 as in a deck
    if (node->is_integer() || node->is_floating_point()) {
      const double v = ToNumber(key, *node);
      if (v == 0.0 || v == 1.0) return v == 1.0;
    }
    Fail(key, "= " + Show(*node) + " must be true or false (or 0 or 1)", node);
  }

  std::string String(std::string_view key) {
    const toml::node& node = Require(key);
    if (const auto* s = node.as_string()) return s->get();
    Fail(key, "= " + Show(node) + " must be a string", &node);
  }

  std::vector<double> Numbers(std::string_view key, const toml::node& node) const {
    const toml::array* array = node.as_array();
    if (array == nullptr) Fail(key, "= " + Show(node) + " must be an array of numbers", &node);
    std::vector<double> out;
    for (std::size_t i = 0; i < array->size(); ++i) {
      out.push_back(ToNumber(std::string(key) + "[" + std::to_string(i + 1) + "]", (*array)[i]));
    }
    return out;
  }
  std::vector<double> Numbers(std::string_view key) { return Numbers(key, Require(key)); }

  /// A key that an option switches off must not be given.
  void Forbid(std::string_view key, const std::string& reason) {
    if (const toml::node* node = Get(key)) Fail(key, "is not used " + reason, node);
  }

  Table Sub(std::string_view key) {
    const toml::node* node = Get(key);
    if (node == nullptr) return Table(nullptr, Key(key), context_);
    if (!node->is_table()) Fail(key, "must be a table, not " + Show(*node), node);
    return Table(node->as_table(), Key(key), context_);
  }

  /// Unknown keys are errors (typos).
  void Finish() const {
    if (table_ == nullptr) return;
    for (auto&& [key, node] : *table_) {
      if (used_.count(std::string(key.str())) == 0) {
        Fail(key.str(), "is not a known key" + Where(), &node);
      }
    }
  }
  const Context& context() const { return context_; }

 private:
  std::string Where() const { return path_.empty() ? "" : " in [" + path_ + "]"; }
  const toml::table* table_;
  std::string path_;
  const Context& context_;
  std::set<std::string> used_;
};

/// Reads a scalar quantity of the field table into `c` (boundary units), with its check.
enum class Need { kRequired, kOptional, kForbidden };
void ReadScalar(Table& t, std::string_view name, Case& c, Need need, const std::string& reason = "") {
  const ScalarField& field = *FindScalarField(name);
  if (need == Need::kForbidden) {
    t.Forbid(name, reason);
    return;
  }
  const toml::node* node = need == Need::kRequired ? &t.Require(name) : t.Get(name);
  if (node == nullptr) return;
  const double v = t.ToNumber(name, *node);
  const std::string problem = CheckMessage(v, field.check);
  if (!problem.empty()) t.Fail(name, "= " + FormatNumber(v) + " " + problem, node);
  *field.ref(c) = v;
}

void ReadSectionScalars(Table& t, Section section, Case& c, const std::set<std::string_view>& skip) {
  for (const ScalarField& f : ScalarFields()) {
    if (f.section != section || skip.count(f.name) > 0) continue;
    ReadScalar(t, f.name, c, f.required ? Need::kRequired : Need::kOptional);
  }
}

std::vector<double> Axis(Table& t, std::string_view key) {
  const toml::node& node = t.Require(key);
  std::vector<double> v = t.Numbers(key, node);
  if (v.size() < 2) t.Fail(key, "has " + std::to_string(v.size()) + " entries; an axis needs at least 2", &node);
  const std::size_t bad = FirstNotIncreasing(v);
  if (bad < v.size()) {
    t.Fail(key, "not increasing at entry " + std::to_string(bad + 1) + " (" + FormatNumber(v[bad]) +
                    " after " + FormatNumber(v[bad - 1]) + ")", &node);
  }
  return v;
}

/// Rows of numbers from a CSV file (blank and '#' lines skipped).
std::vector<std::vector<double>> ReadCsv(const Table& t, std::string_view key, const toml::node& node,
                                         const std::string& relative, std::vector<int>* line_numbers) {
  std::string path;
  const std::string refused =
      ResolveTablePath(t.context().base_dir(), relative, t.context().allow_any_table_path(), &path);
  if (!refused.empty()) t.Fail(key, "= " + QuotedExcerpt((relative)) + ": refused: " + refused, &node);
  std::string text_of_file;
  try {
    text_of_file = ReadInputFile(path, "the table file");
  } catch (const InputError& e) {
    t.Fail(key, "= " + QuotedExcerpt((relative)) + ": " + e.what(), &node);
  }
  std::istringstream in(text_of_file);
  std::vector<std::vector<double>> rows;
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<double> row;
    std::stringstream cells(line);
    std::size_t column = 0;
    for (std::string cell; std::getline(cells, cell, ',');) {
      ++column;
      const std::size_t b = cell.find_first_not_of(" \t");
      const std::size_t e = cell.find_last_not_of(" \t");
      const std::string text = b == std::string::npos ? "" : cell.substr(b, e - b + 1);
      double v = 0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
      if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v)) {
        t.Fail(key, ": " + Excerpt(relative) + " line " + std::to_string(line_number) + ", column " +
                        std::to_string(column) + ": '" + Excerpt(text) + "' is not a finite number", &node);
      }
      row.push_back(v);
    }
    rows.push_back(std::move(row));
    line_numbers->push_back(line_number);
  }
  return rows;
}

/// A table of `n_rows` rows of `n_cols` values, inline (array of arrays, or for a 3-D table
/// array of blocks of rows) or from CSV; returned row-major.
std::vector<double> Grid(Table& t, std::string_view key, bool blocked, std::size_t n_blocks,
                         std::size_t n_rows_per_block, std::size_t n_cols, const std::string& shape) {
  const toml::node& node = t.Require(key);
  const std::size_t n_rows = n_blocks * n_rows_per_block;
  std::vector<double> out;
  auto check_row = [&](const std::vector<double>& row, const std::string& where) {
    if (row.size() != n_cols) {
      t.Fail(key, where + " has " + std::to_string(row.size()) + " values, expected " +
                      std::to_string(n_cols) + " (" + shape + ")", &node);
    }
    out.insert(out.end(), row.begin(), row.end());
  };
  if (const auto* s = node.as_string()) {
    std::vector<int> lines;
    const std::vector<std::vector<double>> rows = ReadCsv(t, key, node, s->get(), &lines);
    if (rows.size() != n_rows) {
      t.Fail(key, ": " + Excerpt(s->get()) + " has " + std::to_string(rows.size()) + " rows of values, expected " +
                      std::to_string(n_rows) + " (" + shape + ")", &node);
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      check_row(rows[r], ": " + Excerpt(s->get()) + " line " + std::to_string(lines[r]));
    }
    return out;
  }
  const toml::array* outer = node.as_array();
  if (outer == nullptr) t.Fail(key, "= " + Show(node) + " must be an array or a CSV file name", &node);
  const std::size_t expected_outer = blocked ? n_blocks : n_rows;
  if (outer->size() != expected_outer) {
    t.Fail(key, "has " + std::to_string(outer->size()) + " entries, expected " +
                    std::to_string(expected_outer) + " (" + shape + ")", &node);
  }
  for (std::size_t b = 0; b < outer->size(); ++b) {
    const std::string where_b = "[" + std::to_string(b + 1) + "]";
    if (!blocked) {
      check_row(t.Numbers(std::string(key) + where_b, (*outer)[b]), where_b);
      continue;
    }
    const toml::array* block = (*outer)[b].as_array();
    if (block == nullptr || block->size() != n_rows_per_block) {
      t.Fail(key, where_b + " must hold " + std::to_string(n_rows_per_block) + " rows (" + shape + ")", &node);
    }
    for (std::size_t r = 0; r < block->size(); ++r) {
      const std::string where = where_b + "[" + std::to_string(r + 1) + "]";
      check_row(t.Numbers(std::string(key) + where, (*block)[r]), where);
    }
  }
  return out;
}

Table3 ReadTable3(Table& t, std::string_view key, const std::vector<double>& roll, std::string_view roll_name,
                  const std::vector<double>& alpha, std::string_view alpha_name,
                  const std::vector<double>& mach, std::string_view mach_name) {
  Table3 out;
  out.roll = roll;
  out.alpha = alpha;
  out.mach = mach;
  const std::string shape = std::to_string(mach.size()) + " " + std::string(mach_name) + " × " +
                            std::to_string(roll.size()) + " " + std::string(roll_name) + " rows of " +
                            std::to_string(alpha.size()) + " " + std::string(alpha_name) + " values";
  // Row-major [k][i][j] → Table3 layout [(k, j), i].
  const std::vector<double> grid = Grid(t, key, true, mach.size(), roll.size(), alpha.size(), shape);
  out.values.assign(grid.size(), 0.0);
  for (std::size_t k = 0; k < mach.size(); ++k) {
    for (std::size_t i = 0; i < roll.size(); ++i) {
      for (std::size_t j = 0; j < alpha.size(); ++j) {
        out.values[(k * alpha.size() + j) * roll.size() + i] = grid[(k * roll.size() + i) * alpha.size() + j];
      }
    }
  }
  return out;
}

Table2 ReadTable2(Table& t, std::string_view key, const std::vector<double>& mach,
                  const std::vector<double>& alpha) {
  Table2 out;
  out.mach = mach;
  out.alpha = alpha;
  const std::string shape = std::to_string(alpha.size()) + " AALPPE rows of " +
                            std::to_string(mach.size()) + " AAMP values";
  out.values = Grid(t, key, false, 1, alpha.size(), mach.size(), shape);  // [j][i] = Table2 layout
  return out;
}

void ReadForebodyAero(Table& a, Case& c) {
  ForebodyAeroData& aero = c.forebody_aero.emplace();
  aero.symmetric = a.Bool("OPSYM", std::nullopt);
  aero.tabulated_damping = a.Bool("OPDA", std::nullopt);
  const std::vector<double> roll = Axis(a, "PPHIE");
  const std::vector<double> alpha_f = Axis(a, "AALPFE");
  const std::vector<double> alpha_m = Axis(a, "AALPME");
  const std::vector<double> mach = Axis(a, "AAM");
  aero.ca = ReadTable3(a, "CCA", roll, "PPHIE", alpha_f, "AALPFE", mach, "AAM");
  aero.cn = ReadTable3(a, "CCN", roll, "PPHIE", alpha_f, "AALPFE", mach, "AAM");
  aero.clm = ReadTable3(a, "CCLM", roll, "PPHIE", alpha_m, "AALPME", mach, "AAM");
  if (aero.symmetric) {
    for (const char* key : {"CCY", "CCLL", "CCLN"}) a.Forbid(key, "with OPSYM = true (CY = CLL = CLN = 0)");
  } else {
    aero.cy = ReadTable3(a, "CCY", roll, "PPHIE", alpha_f, "AALPFE", mach, "AAM");
    aero.cll = ReadTable3(a, "CCLL", roll, "PPHIE", alpha_m, "AALPME", mach, "AAM");
    aero.cln = ReadTable3(a, "CCLN", roll, "PPHIE", alpha_m, "AALPME", mach, "AAM");
  }
  const std::string with_tables = "with OPDA = true (damping from tables)";
  const std::string with_constants = "with OPDA = false (constant damping CLLP, CLMQ, CLNR)";
  for (const char* key : {"CLLP", "CLMQ", "CLNR"}) {
    ReadScalar(a, key, c, aero.tabulated_damping ? Need::kForbidden : Need::kRequired, with_tables);
  }
  if (aero.tabulated_damping) {
    const std::vector<double> roll_d = Axis(a, "PPHIDE");
    const std::vector<double> alpha_d = Axis(a, "AALPDE");
    const std::vector<double> mach_d = Axis(a, "AAMD");
    aero.cllp_table = ReadTable3(a, "CCLLP", roll_d, "PPHIDE", alpha_d, "AALPDE", mach_d, "AAMD");
    aero.clmq_table = ReadTable3(a, "CCLMQ", roll_d, "PPHIDE", alpha_d, "AALPDE", mach_d, "AAMD");
    aero.clnr_table = ReadTable3(a, "CCLNR", roll_d, "PPHIDE", alpha_d, "AALPDE", mach_d, "AAMD");
  } else {
    for (const char* key : {"PPHIDE", "AALPDE", "AAMD", "CCLLP", "CCLMQ", "CCLNR"}) a.Forbid(key, with_constants);
  }
  a.Finish();
}

void RequireWhole(Table& t, std::string_view key, double v) {
  if (v != std::floor(v)) t.Fail(key, "= " + FormatNumber(v) + " must be a whole number", t.Get(key));
}

void ReadLoadStrain(Table& t, std::string_view load_key, std::array<double, 8>& load,
                    std::string_view strain_key, std::array<double, 8>& strain) {
  for (auto [key, target, is_strain] : {std::tuple{load_key, &load, false}, std::tuple{strain_key, &strain, true}}) {
    const toml::node& node = t.Require(key);
    const std::vector<double> v = t.Numbers(key, node);
    if (v.size() != kLoadStrainEntries) {
      t.Fail(key, "has " + std::to_string(v.size()) + " entries, expected 8", &node);
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!is_strain && v[i] < 0) {
        t.Fail(std::string(key) + "[" + std::to_string(i + 1) + "]", "= " + FormatNumber(v[i]) + " must not be negative", &node);
      }
    }
    const std::size_t bad = FirstNotIncreasing(v);
    if (is_strain && bad < v.size()) {
      t.Fail(key, "not increasing at entry " + std::to_string(bad + 1) + " (" + FormatNumber(v[bad]) +
                      " after " + FormatNumber(v[bad - 1]) + ")", &node);
    }
    std::copy(v.begin(), v.end(), target->begin());
  }
}

void ReadTether(Table& t, Case& c) {
  TetherData& tether = c.decelerator->tether;
  ReadScalar(t, "LTO", c, Need::kRequired);
  ReadScalar(t, "DLTO", c, Need::kRequired);
  if (t.Has("KS") || t.Has("CS")) {
    const std::string reason = "with a constant tether (KS, CS)";
    TetherData::Constant k;
    for (auto [key, target] : {std::pair{"KS", &k.stiffness}, std::pair{"CS", &k.damping}}) {
      const toml::node& node = t.Require(key);
      *target = t.ToNumber(key, node);
      if (*target < 0) t.Fail(key, "= " + FormatNumber(*target) + " must not be negative", &node);
    }
    tether.constant = k;
    tether.nt = 1;  // the constant spring is the whole tether
    ReadScalar(t, "NT", c, Need::kOptional);
    for (const char* key : {"CCRIT", "PS", "PT", "EPL", "EPT"}) t.Forbid(key, reason);
  } else {
    ReadScalar(t, "NT", c, Need::kRequired);
    ReadScalar(t, "CCRIT", c, Need::kRequired);
    ReadLoadStrain(t, "PS", tether.ps, "EPL", tether.epl);
    ReadLoadStrain(t, "PT", tether.pt, "EPT", tether.ept);
  }
  RequireWhole(t, "NT", tether.nt);
  t.Finish();
}

void ReadInflation(Table& t, Case& c) {
  InflationData& inf = c.decelerator->inflation;
  inf.automatic = t.Bool("OPSP", std::nullopt);
  const std::string reason = inf.automatic ? "with OPSP = true (automatic reefed inflation)"
                                           : "with OPSP = false (tabulated TTIP, SSP)";
  for (const ScalarField& f : ScalarFields()) {
    if (f.section != Section::kInflation) continue;
    ReadScalar(t, f.name, c, inf.automatic ? Need::kRequired : Need::kForbidden, reason);
  }
  if (inf.automatic) {
    t.Forbid("TTIP", reason);
    t.Forbid("SSP", reason);
  } else {
    const std::vector<double> ttip = Axis(t, "TTIP");
    const toml::node& ssp_node = t.Require("SSP");
    const std::vector<double> ssp = t.Numbers("SSP", ssp_node);
    if (ttip.size() > kInflationNodes) t.Fail("TTIP", "has " + std::to_string(ttip.size()) + " entries; at most 16", t.Get("TTIP"));
    if (ssp.size() != ttip.size()) {
      t.Fail("SSP", "has " + std::to_string(ssp.size()) + " entries, expected " +
                        std::to_string(ttip.size()) + " (one per TTIP)", &ssp_node);
    }
    for (std::size_t j = 0; j < ssp.size(); ++j) {
      if (ssp[j] < 0) t.Fail("SSP[" + std::to_string(j + 1) + "]", "= " + FormatNumber(ssp[j]) + " must not be negative", &ssp_node);
      inf.ttip[j] = ttip[j];
      inf.ssp[j] = ssp[j];
    }
  }
  t.Finish();
}

void ReadDecelerator(Table& d, Table& tether, Table& inflation, Case& c) {
  Case::Decelerator& dec = c.decelerator.emplace();
  dec.body.added_mass = d.Bool("OPAM", std::nullopt);
  ReadSectionScalars(d, Section::kDecelerator, c, {});
  RequireWhole(d, "NS", dec.body.ns);
  if (dec.body.ls * dec.body.ls <= kLsclCoefficient * dec.body.dp * dec.body.dp) {
    d.Fail("LS", "= " + FormatNumber(dec.body.ls) + " is too short for DP = " + FormatNumber(dec.body.dp) +
                     " (the listing's LSCLO = sqrt(LS² − 0.10176 DP²))", d.Get("LS"));
  }
  if (dec.body.added_mass) {
    for (const char* key : {"AMAX1", "AMAX2", "DSX1", "DSX2", "AMAY1", "AMAY2", "DSY1", "DSY2"}) {
      const toml::node* node = d.Get(key);
      if (node == nullptr) d.Fail(key, "is missing (needed with OPAM = true)", nullptr);
      if (!(*FindScalarField(key)->ref(c) > 0)) {
        d.Fail(key, "= " + FormatNumber(*FindScalarField(key)->ref(c)) +
                        " must be positive with OPAM = true (log–log added-mass fit)", node);
      }
    }
    if (dec.body.dsx1 == dec.body.dsx2 || dec.body.dsy1 == dec.body.dsy2) {
      d.Fail("DSX1", "and DSX2 (DSY1 and DSY2) must differ with OPAM = true", d.Get("DSX1"));
    }
  }
  Table aero = d.Sub("aero");
  if (aero.present()) {
    const std::vector<double> alpha = Axis(aero, "AALPPE");
    const std::vector<double> mach = Axis(aero, "AAMP");
    DeceleratorAeroData& a = dec.aero.emplace();
    a.cap = ReadTable2(aero, "CCAP", mach, alpha);
    a.cnp = ReadTable2(aero, "CCNP", mach, alpha);
    a.cmp = ReadTable2(aero, "CCMP", mach, alpha);
    aero.Finish();
  }
  d.Finish();
  if (!tether.present()) tether.context().Fail("tether", "is missing (a case with a [decelerator] needs a [tether])");
  ReadTether(tether, c);
  if (!inflation.present()) inflation.context().Fail("inflation", "is missing (a case with a [decelerator] needs [inflation])");
  ReadInflation(inflation, c);
}

void ReadControl(Table& t, Case& c) {
  c.control.automatic_step = t.Bool("OPDT", std::nullopt);
  const std::string reason = c.control.automatic_step ? "with OPDT = true (DT1 from the system frequency)"
                                                      : "with OPDT = false (fixed DT1)";
  for (const char* key : {"GLOAD", "FSULT", "AERATO"}) {
    ReadScalar(t, key, c, c.control.automatic_step ? Need::kRequired : Need::kForbidden, reason);
  }
  ReadScalar(t, "DT1", c, c.control.automatic_step ? Need::kForbidden : Need::kRequired, reason);
  ReadSectionScalars(t, Section::kControl, c, {"GLOAD", "FSULT", "AERATO", "DT1"});
  if (!(c.control.ttt > c.control.t0)) {
    t.Fail("TTT", "= " + FormatNumber(c.control.ttt) + " must be greater than TO = " + FormatNumber(c.control.t0), t.Get("TTT"));
  }
  t.Finish();
}

Case ParseTable(const toml::table& root, const Context& context) {
  Case c;
  Table top(&root, "", context);
  c.title = top.String("title");
  if (const std::string why = CheckTitle(c.title); !why.empty()) {
    top.Fail("title", "= " + QuotedExcerpt((c.title)) + " " + why, top.Get("title"));
  }
  const std::string units = top.String("units");
  if (units == "english") c.units = UnitSystem::kEnglish;
  else if (units == "metric") c.units = UnitSystem::kMetric;
  else top.Fail("units", "= " + QuotedExcerpt((units)) + " must be \"english\" or \"metric\"", top.Get("units"));
  c.print_tables = top.Bool("OPPRIN", false);
  c.plot = top.Bool("OPPLOT", false);

  Table forebody = top.Sub("forebody");
  if (!forebody.present()) context.Fail("forebody", "is missing (every case has a forebody)");
  ReadSectionScalars(forebody, Section::kForebody, c, {});
  const auto& fb = c.forebody;
  const std::pair<const char*, double> offsets[] = {
      {"XBAR", fb.p_BoBcm_B[0]}, {"YBAR", fb.p_BoBcm_B[1]}, {"ZBAR", fb.p_BoBcm_B[2]},
      {"IXYB", fb.ixyb},         {"IXZB", fb.ixzb},         {"IYZB", fb.iyzb}};
  const bool any_offset = std::any_of(std::begin(offsets), std::end(offsets),
                                      [](const auto& o) { return o.second != 0.0; });
  c.forebody.general = forebody.Bool("OPOS", any_offset);
  if (!c.forebody.general) {
    for (const auto& [name, value] : offsets) {
      if (value != 0.0) {
        forebody.Fail("OPOS", "= false but " + std::string(name) + " = " + FormatNumber(value) +
                                  "; the simplified equations need zero c.g. offsets and products of inertia",
                      forebody.Get("OPOS"));
      }
    }
  }
  Table aero = forebody.Sub("aero");
  if (aero.present()) ReadForebodyAero(aero, c);
  forebody.Finish();

  Table decelerator = top.Sub("decelerator");
  Table tether = top.Sub("tether");
  Table inflation = top.Sub("inflation");
  if (decelerator.present()) {
    ReadDecelerator(decelerator, tether, inflation, c);
  } else {
    for (const Table* t : {&tether, &inflation}) {
      if (t->present()) context.Fail(t->path(), "is given but the case has no [decelerator]");
    }
  }

  Table control = top.Sub("control");
  if (!control.present()) context.Fail("control", "is missing");
  ReadControl(control, c);

  Table initial = top.Sub("initial");
  if (!initial.present()) context.Fail("initial", "is missing");
  ReadSectionScalars(initial, Section::kInitial, c, {});
  for (const ScalarField& f : ScalarFields()) {
    if (f.section != Section::kInitialDecel) continue;
    ReadScalar(initial, f.name, c, c.decelerator ? Need::kRequired : Need::kForbidden,
               "without a [decelerator]");
  }
  initial.Finish();
  top.Finish();
  ConvertCase(c, c.units, Direction::kToSi);
  return c;
}

// ---- writing ---------------------------------------------------------------------------

std::string Num(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", kWrittenDigits, v);
  std::string s = buffer;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string NumList(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Num(v[i]);
  return s + "]";
}

class Writer {
 public:
  explicit Writer(Case c, const TomlWriteOptions& options) : c_(std::move(c)), options_(options) {}

  void Line(const std::string& s = "") { out_ << s << '\n'; }
  void Header(std::string_view name) { out_ << '\n' << '[' << name << "]\n"; }
  void Scalar(std::string_view name) {
    const ScalarField& f = *FindScalarField(name);
    out_ << name << " = " << Num(*f.ref(c_));
    const std::string_view unit = units::UnitSymbol(f.dimension, c_.units);
    if (!unit.empty()) out_ << "  # [" << unit << "]";
    out_ << '\n';
  }
  void Scalars(Section section, const std::set<std::string_view>& skip = {}) {
    for (const ScalarField& f : ScalarFields()) {
      if (f.section == section && skip.count(f.name) == 0) Scalar(f.name);
    }
  }
  void Bool(std::string_view name, bool v) { out_ << name << " = " << (v ? "true" : "false") << '\n'; }
  void Array(std::string_view name, const std::vector<double>& v, std::string_view unit = "") {
    out_ << name << " = " << NumList(v);
    if (!unit.empty()) out_ << "  # [" << unit << "]";
    out_ << '\n';
  }

  void Table3Value(std::string_view name, const Table3& t, std::string_view roll_name, std::string_view alpha_name,
                   std::string_view mach_name) {
    if (!options_.table_dir.empty()) {
      std::ostringstream csv;
      csv << "# " << name << ": one row per (" << mach_name << " k, " << roll_name << " i), Mach-major; columns "
          << alpha_name << " j (" << t.alpha.size() << " values)\n";
      for (std::size_t k = 0; k < t.mach.size(); ++k) {
        for (std::size_t i = 0; i < t.roll.size(); ++i) {
          csv << "# " << mach_name << " = " << Num(t.mach[k]) << ", " << roll_name << " = " << Num(t.roll[i]) << "\n";
          for (std::size_t j = 0; j < t.alpha.size(); ++j) csv << (j ? "," : "") << Num(t.at(i, j, k));
          csv << '\n';
        }
      }
      const std::string path = options_.table_dir + "/" + options_.table_prefix + std::string(name) + ".csv";
      csv_.push_back({path, csv.str()});
      out_ << name << " = " << Quote(path) << '\n';
      return;
    }
    out_ << name << " = [  # [" << mach_name << "][" << roll_name << "][" << alpha_name << "]\n";
    for (std::size_t k = 0; k < t.mach.size(); ++k) {
      out_ << "  [  # " << mach_name << " = " << Num(t.mach[k]) << '\n';
      for (std::size_t i = 0; i < t.roll.size(); ++i) {
        std::vector<double> row;
        for (std::size_t j = 0; j < t.alpha.size(); ++j) row.push_back(t.at(i, j, k));
        out_ << "    " << NumList(row) << ",\n";
      }
      out_ << "  ],\n";
    }
    out_ << "]\n";
  }

  void Table2Value(std::string_view name, const Table2& t) {
    out_ << name << " = [  # [AALPPE][AAMP]\n";
    for (std::size_t j = 0; j < t.alpha.size(); ++j) {
      std::vector<double> row;
      for (std::size_t i = 0; i < t.mach.size(); ++i) row.push_back(t.at(i, j));
      out_ << "  " << NumList(row) << ",\n";
    }
    out_ << "]\n";
  }

  TomlOutput Write() {
    Case& c = c_;
    Line("# drogue case (NASA-CR-120261 input items a-nn under their 1974 names)");
    Line("title = " + Quote(c.title));
    Line(std::string("units = ") + (c.units == UnitSystem::kMetric ? "\"metric\"" : "\"english\""));
    Bool("OPPRIN", c.print_tables);
    Bool("OPPLOT", c.plot);

    Header("forebody");
    Scalars(Section::kForebody);
    Bool("OPOS", c.forebody.general);
    if (c.forebody_aero) {
      const ForebodyAeroData& a = *c.forebody_aero;
      Header("forebody.aero");
      Bool("OPSYM", a.symmetric);
      Bool("OPDA", a.tabulated_damping);
      Array("PPHIE", a.ca.roll, "deg");
      Array("AALPFE", a.ca.alpha, "deg");
      Array("AALPME", a.clm.alpha, "deg");
      Array("AAM", a.ca.mach);
      if (!a.tabulated_damping) {
        Scalar("CLLP");
        Scalar("CLMQ");
        Scalar("CLNR");
      } else {
        Array("PPHIDE", a.cllp_table.roll, "deg");
        Array("AALPDE", a.cllp_table.alpha, "deg");
        Array("AAMD", a.cllp_table.mach);
      }
      Table3Value("CCA", a.ca, "PPHIE", "AALPFE", "AAM");
      Table3Value("CCN", a.cn, "PPHIE", "AALPFE", "AAM");
      Table3Value("CCLM", a.clm, "PPHIE", "AALPME", "AAM");
      if (!a.symmetric) {
        Table3Value("CCY", a.cy, "PPHIE", "AALPFE", "AAM");
        Table3Value("CCLL", a.cll, "PPHIE", "AALPME", "AAM");
        Table3Value("CCLN", a.cln, "PPHIE", "AALPME", "AAM");
      }
      if (a.tabulated_damping) {
        Table3Value("CCLLP", a.cllp_table, "PPHIDE", "AALPDE", "AAMD");
        Table3Value("CCLMQ", a.clmq_table, "PPHIDE", "AALPDE", "AAMD");
        Table3Value("CCLNR", a.clnr_table, "PPHIDE", "AALPDE", "AAMD");
      }
    }
    if (c.decelerator) {
      const Case::Decelerator& d = *c.decelerator;
      Header("decelerator");
      Bool("OPAM", d.body.added_mass);
      Scalars(Section::kDecelerator);
      if (d.aero) {
        Header("decelerator.aero");
        Array("AALPPE", d.aero->cap.alpha, "deg");
        Array("AAMP", d.aero->cap.mach);
        Table2Value("CCAP", d.aero->cap);
        Table2Value("CCNP", d.aero->cnp);
        Table2Value("CCMP", d.aero->cmp);
      }
      Header("tether");
      Scalar("LTO");
      Scalar("DLTO");
      Scalar("NT");
      if (d.tether.constant) {
        out_ << "KS = " << Num(d.tether.constant->stiffness) << "  # ["
             << units::UnitSymbol(Dimension::kStiffness, c.units) << "]\n";
        out_ << "CS = " << Num(d.tether.constant->damping) << "  # ["
             << units::UnitSymbol(Dimension::kDamping, c.units) << "]\n";
      } else {
        Scalar("CCRIT");
        const std::string_view force = units::UnitSymbol(Dimension::kForce, c.units);
        Array("PS", {d.tether.ps.begin(), d.tether.ps.end()}, force);
        Array("EPL", {d.tether.epl.begin(), d.tether.epl.end()});
        Array("PT", {d.tether.pt.begin(), d.tether.pt.end()}, force);
        Array("EPT", {d.tether.ept.begin(), d.tether.ept.end()});
      }
      Header("inflation");
      Bool("OPSP", d.inflation.automatic);
      if (d.inflation.automatic) {
        Scalars(Section::kInflation);
      } else {
        const std::vector<double> ttip(d.inflation.ttip.begin(), d.inflation.ttip.end());
        const std::size_t used = FirstNotIncreasing(ttip);
        Array("TTIP", {ttip.begin(), ttip.begin() + static_cast<std::ptrdiff_t>(used)}, "s");
        Array("SSP", {d.inflation.ssp.begin(), d.inflation.ssp.begin() + static_cast<std::ptrdiff_t>(used)},
              units::UnitSymbol(Dimension::kArea, c.units));
      }
    }
    Header("control");
    Bool("OPDT", c.control.automatic_step);
    if (c.control.automatic_step) {
      Scalars(Section::kControl, {"DT1"});
    } else {
      Scalars(Section::kControl, {"GLOAD", "FSULT", "AERATO"});
    }
    Header("initial");
    Scalars(Section::kInitial);
    if (c.decelerator) Scalars(Section::kInitialDecel);
    return {out_.str(), csv_};
  }

 private:
  Case c_;
  TomlWriteOptions options_;
  std::ostringstream out_;
  std::vector<CsvFile> csv_;
};

}  // namespace

Case ParseTomlCase(std::string_view text, const std::string& base_dir, const std::string& source,
                   const TomlReadOptions& options) {
  const Context context(source, base_dir, options.allow_any_table_path);
  const toml::table root = ParseScreenedToml(text, source);
  return ParseTable(root, context);
}

Case ReadTomlFile(const std::string& path, const TomlReadOptions& options) {
  const std::string text = ReadInputFile(path, "a TOML case");
  return ParseTomlCase(text, fs::path(path).parent_path().string(), path, options);
}

TomlOutput WriteTomlCase(const Case& c, const TomlWriteOptions& options) {
  Case boundary = c;
  ConvertCase(boundary, c.units, Direction::kFromSi);
  return Writer(std::move(boundary), options).Write();
}

}  // namespace drogue::core::io
