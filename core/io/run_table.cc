#include "core/io/run_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/models/error.h"

namespace drogue::core::io {
namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();  // a trailing empty field
  return fields;
}

std::string StripCr(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

double ParseField(const std::string& text, const std::string& path, std::size_t line_no,
                  const std::string& column) {
  if (text.empty()) return std::numeric_limits<double>::quiet_NaN();  // documented as empty
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) {
    throw InputError(path + ":" + std::to_string(line_no) + ": column " + column + ": '" +
                     text + "' is not a number");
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

std::map<std::string, std::string> ReadUnits(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the units file of the run");
  std::map<std::string, std::string> units;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    line = StripCr(line);
    if (line_no == 1 || line.empty()) continue;  // "column,unit"
    const std::size_t comma = line.find(',');
    if (comma == std::string::npos) {
      throw InputError(path + ":" + std::to_string(line_no) + ": expected 'column,unit'");
    }
    units[line.substr(0, comma)] = line.substr(comma + 1);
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

RunTable ReadRunTable(const std::string& path) {
  RunTable t;
  t.path = path;
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the run CSV");
  std::string line;
  if (!std::getline(in, line) || StripCr(line).empty()) {
    throw InputError(path + ": empty file (expected a header row of column names)");
  }
  t.names = SplitFields(StripCr(line));
  for (std::size_t i = 0; i < t.names.size(); ++i) {
    if (t.names[i].empty()) {
      throw InputError(path + ":1: empty column name (field " + std::to_string(i + 1) + ")");
    }
    if (std::find(t.names.begin(), t.names.begin() + static_cast<std::ptrdiff_t>(i),
                  t.names[i]) != t.names.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw InputError(path + ":1: column " + t.names[i] + " appears twice");
    }
  }
  t.columns.assign(t.names.size(), {});
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    line = StripCr(line);
    if (line.empty()) continue;
    const std::vector<std::string> fields = SplitFields(line);
    if (fields.size() != t.names.size()) {
      throw InputError(path + ":" + std::to_string(line_no) + ": " +
                       std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(t.names.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      t.columns[i].push_back(ParseField(fields[i], path, line_no, t.names[i]));
    }
  }
  if (t.rows() == 0) throw InputError(path + ": no data row after the header");

  const std::string units_path = path + ".units";
  const std::map<std::string, std::string> units = ReadUnits(units_path);
  for (const std::string& name : t.names) {
    const auto it = units.find(name);
    if (it == units.end()) {
      throw InputError(units_path + ": no unit for column " + name + " of " + path);
    }
    t.units.push_back(it->second);
  }
  return t;
}

}  // namespace drogue::core::io
