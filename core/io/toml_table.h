#pragma once
/// @file
/// The TOML reading helpers of the case readers (internal to drogue::io: toml++ is private
/// to it): messages naming the key and value, typed getters that mark keys used (unknown
/// keys are errors), and CSV table files. Shared by core/io/toml_case.cc and the readers of
/// its newer tables (core/io/toml_bodies.cc, core/io/toml_gravity.cc).

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/io/case_fields.h"
#include "core/models/error.h"

namespace drogue::core::io {

/// Input text as a message quotes it: a short printable excerpt in double quotes.
std::string QuotedExcerpt(std::string_view s);

/// A TOML node as messages show it.
std::string Show(const toml::node& node);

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
    throw models::InputError(message);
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

/// A TOML basic string: quotes, backslashes and control characters escaped, so that any
/// title reads back as written (other characters are UTF-8, which TOML allows as is).
std::string TomlQuote(std::string_view s);

/// A number as the TOML writer prints it: 15 significant digits (which hide the ~1e-16
/// noise of SI round trips), always with a '.', 'e' or "nan" so that it reads as a float.
std::string TomlNumber(double v);
/// An inline TOML array of numbers, "[1.0, 2.5]".
std::string TomlNumbers(const std::vector<double>& v);

/// Rows of numbers from a CSV file (blank and '#' lines skipped), path relative to the
/// case's folder (refused outside it unless allowed); `line_numbers` gets each row's line.
std::vector<std::vector<double>> ReadCsv(const Table& t, std::string_view key, const toml::node& node,
                                         const std::string& relative, std::vector<int>* line_numbers);

}  // namespace drogue::core::io
