#include "core/io/toml_table.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace drogue::core::io::toml_reading {

std::string QuotedExcerpt(std::string_view s) { return "\"" + Excerpt(s) + "\""; }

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

}  // namespace drogue::core::io::toml_reading
