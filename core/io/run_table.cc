#include "core/io/run_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

#include "core/io/input_file.h"
#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::io {
namespace {

constexpr InputFileLimit kRunCsvLimit{kMaxRunCsvBytes, "a run CSV"};
constexpr InputFileLimit kRunUnitsLimit{kMaxRunUnitsBytes, "a run's units file"};

/// The lines of a text one by one, without their '\n' or '\r\n', numbered from 1.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool Next(std::string_view* line) {
    if (at_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', at_);
    if (end == std::string_view::npos) end = text_.size();
    *line = text_.substr(at_, end - at_);
    if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
    at_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t at_ = 0;
  std::size_t number_ = 0;
};

std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t from = 0;;) {
    const std::size_t comma = line.find(',', from);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(from));
      return fields;
    }
    fields.push_back(line.substr(from, comma - from));
    from = comma + 1;
  }
}

std::string Where(const std::string& path, std::size_t line_no) {
  return path + ":" + std::to_string(line_no) + ": ";
}

double ParseField(std::string_view text, const std::string& path, std::size_t line_no,
                  const std::string& column) {
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();  // documented as empty
  const std::string field(text);  // strtod needs the terminating NUL
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(field.c_str(), &end);
  if (end != field.c_str() + field.size() || errno == ERANGE) {
    throw InputError(Where(path, line_no) + "column " + Excerpt(column) + ": '" + Excerpt(text) +
                     "' is not a number");
  }
  return value;
}

std::size_t IndexOf(const RunTable& t, const std::string& name) {
  const auto it = std::find(t.names.begin(), t.names.end(), name);
  if (it == t.names.end()) {
    throw InputError(t.path + ": no column " + name + " in the header");
  }
  return static_cast<std::size_t>(it - t.names.begin());
}

/// A unit reaches messages, the viewer's page and its JSON: printable ASCII only (the
/// writer's units are "ft/s2", "slug*ft2" …), so no byte can break the page or the JSON.
bool IsPrintableAscii(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char ch) { return ch >= 0x20 && ch < 0x7f; });
}

std::map<std::string, std::string> ParseUnits(std::string_view text, const std::string& path) {
  std::map<std::string, std::string> units;
  Lines lines(text);
  for (std::string_view line; lines.Next(&line);) {
    if (lines.number() == 1 || line.empty()) continue;  // "column,unit"
    const std::size_t comma = line.find(',');
    if (comma == std::string_view::npos) {
      throw InputError(Where(path, lines.number()) + "expected 'column,unit', got '" +
                       Excerpt(line) + "'");
    }
    const std::string_view unit = line.substr(comma + 1);
    if (!IsPrintableAscii(unit)) {
      throw InputError(Where(path, lines.number()) + "the unit of column " +
                       Excerpt(line.substr(0, comma)) + " is '" + Excerpt(unit) +
                       "': a unit is printable ASCII");
    }
    units[std::string(line.substr(0, comma))] = std::string(unit);
  }
  return units;
}

}  // namespace

bool RunTable::Has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& RunTable::Column(const std::string& name) const {
  return columns[IndexOf(*this, name)];
}

const std::string& RunTable::Unit(const std::string& name) const {
  return units[IndexOf(*this, name)];
}

RunTable ParseRunTable(std::string_view csv, std::string_view units_text, const std::string& path,
                       const std::string& units_path) {
  RunTable t;
  t.path = path;
  Lines lines(csv);
  std::string_view line;
  if (!lines.Next(&line) || line.empty()) {
    throw InputError(path + ": empty file (expected a header row of column names)");
  }
  std::set<std::string_view> seen;
  for (const std::string_view name : SplitFields(line)) {
    if (name.empty()) {
      throw InputError(path + ":1: empty column name (field " + std::to_string(t.names.size() + 1) +
                       ")");
    }
    if (!seen.insert(name).second) {
      throw InputError(path + ":1: column " + Excerpt(name) + " appears twice");
    }
    t.names.emplace_back(name);
  }
  t.columns.assign(t.names.size(), {});
  while (lines.Next(&line)) {
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    if (fields.size() != t.names.size()) {
      throw InputError(Where(path, lines.number()) + std::to_string(fields.size()) +
                       " fields, the header has " + std::to_string(t.names.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      t.columns[i].push_back(ParseField(fields[i], path, lines.number(), t.names[i]));
    }
  }
  if (t.rows() == 0) throw InputError(path + ": no data row after the header");

  const std::map<std::string, std::string> units = ParseUnits(units_text, units_path);
  for (const std::string& name : t.names) {
    const auto it = units.find(name);
    if (it == units.end()) {
      throw InputError(units_path + ": no unit for column " + Excerpt(name) + " of " + path);
    }
    t.units.push_back(it->second);
  }
  return t;
}

RunTable ReadRunTable(const std::string& path) {
  const std::string csv = ReadInputFile(path, "the run CSV", kRunCsvLimit);
  const std::string units_path = path + ".units";
  const std::string units = ReadInputFile(units_path, "the units file of the run", kRunUnitsLimit);
  return ParseRunTable(csv, units, path, units_path);
}

}  // namespace drogue::core::io
