#include "core/io/toml_table.h"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <sstream>

#include "core/io/input_file.h"

using drogue::core::models::InputError;

namespace drogue::core::io {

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

std::vector<std::vector<double>> ReadCsv(const Table& t, std::string_view key, const toml::node& node,
                                         const std::string& relative, std::vector<int>* line_numbers) {
  std::string path;
  const std::string refused =
      ResolveTablePath(t.context().base_dir(), relative, t.context().allow_any_table_path(), &path);
  if (!refused.empty()) t.Fail(key, "= " + QuotedExcerpt((relative)) + ": refused: " + refused, &node);
  std::string text_of_file;
  try {
    // --allow-any-table-path reads a device too (bounded by the cap).
    text_of_file = ReadInputFile(path, "the table file", kCaseFileLimit,
                                 !t.context().allow_any_table_path());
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

namespace {
constexpr int kWrittenDigits = 15;  // hides the ~1e-16 noise of SI round trips
}  // namespace

std::string TomlQuote(std::string_view s) {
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

std::string TomlNumber(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", kWrittenDigits, v);
  std::string s = buffer;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string TomlNumbers(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + TomlNumber(v[i]);
  return s + "]";
}

}  // namespace drogue::core::io
