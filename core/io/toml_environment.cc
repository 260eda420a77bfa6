#include "core/io/toml_environment.h"

#include <array>
#include <sstream>
#include <vector>

#include "core/io/case_fields.h"
#include "core/io/input_file.h"
#include "core/io/toml_table.h"

using drogue::core::models::AtmosphereData;
using drogue::core::models::AtmosphereModel;
using drogue::core::models::Case;
using drogue::core::models::WindData;
using drogue::core::models::WindModel;

namespace drogue::core::io {
namespace {


constexpr std::size_t kAtmosphereColumns = 5;  // altitude, T, p, ρ, a
constexpr std::size_t kWindColumns = 4;        // altitude, w_x, w_y, w_z
constexpr std::size_t kMinTableRows = 2;       // one segment to interpolate on

/// The rows of a table key: a CSV file name or an inline array of rows, each of `columns`
/// numbers, at least kMinTableRows, the first column strictly increasing. `what` names the
/// columns for messages.
std::vector<std::vector<double>> ReadRows(Table& t, std::string_view key, std::size_t columns,
                                          const std::string& what, std::string* name) {
  const toml::node& node = t.Require(key);
  std::vector<std::vector<double>> rows;
  std::vector<std::string> where;  // each row's place, for messages
  if (const auto* s = node.as_string()) {
    *name = s->get();
    std::vector<int> lines;
    rows = ReadCsv(t, key, node, s->get(), &lines);
    for (int line : lines) where.push_back(": " + Excerpt(s->get()) + " line " + std::to_string(line));
  } else if (const toml::array* array = node.as_array()) {
    *name = "(inline)";
    for (std::size_t r = 0; r < array->size(); ++r) {
      const std::string at = "[" + std::to_string(r + 1) + "]";
      rows.push_back(t.Numbers(std::string(key) + at, (*array)[r]));
      where.push_back(at);
    }
  } else {
    t.Fail(key, "= " + Show(node) + " must be a CSV file name or an array of rows", &node);
  }
  if (rows.size() < kMinTableRows) {
    t.Fail(key, "has " + std::to_string(rows.size()) + " rows; a table needs at least " +
                    std::to_string(kMinTableRows) + " (" + what + ")", &node);
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != columns) {
      t.Fail(key, where[r] + " has " + std::to_string(rows[r].size()) + " values, expected " +
                      std::to_string(columns) + " (" + what + ")", &node);
    }
    if (r > 0 && !(rows[r][0] > rows[r - 1][0])) {
      t.Fail(key, where[r] + ": altitude " + FormatNumber(rows[r][0]) + " after " +
                      FormatNumber(rows[r - 1][0]) + " is not strictly increasing", &node);
    }
  }
  return rows;
}

void ReadAtmosphereTable(Table& t, Case& c) {
  static constexpr std::array<const char*, kAtmosphereColumns> kNames = {
      "altitude", "temperature", "pressure", "density", "speed of sound"};
  AtmosphereData& a = c.atmosphere;
  const std::vector<std::vector<double>> rows =
      ReadRows(t, "atmosphere_table", kAtmosphereColumns,
               "altitude, temperature [K], pressure, density, speed of sound", &a.table_name);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t k = 1; k < kAtmosphereColumns; ++k) {
      if (!(rows[r][k] > 0)) {
        t.Fail("atmosphere_table", ": row " + std::to_string(r + 1) + ": " + kNames[k] + " = " +
                                       FormatNumber(rows[r][k]) + " must be positive",
               t.Get("atmosphere_table"));
      }
    }
    a.altitude.push_back(rows[r][0]);
    a.temperature.push_back(rows[r][1]);
    a.pressure.push_back(rows[r][2]);
    a.density.push_back(rows[r][3]);
    a.speed_of_sound.push_back(rows[r][4]);
  }
}

std::array<double, 3> Vector(Table& t, std::string_view key) {
  const toml::node& node = t.Require(key);
  const std::vector<double> v = t.Numbers(key, node);
  if (v.size() != 3) {
    t.Fail(key, "has " + std::to_string(v.size()) + " entries; expected 3 ([x, y, z], inertial axes)", &node);
  }
  return {v[0], v[1], v[2]};
}

void ReadWind(Table& w, Case& c) {
  WindData& wind = c.wind;
  const std::string model = w.String("model");
  if (model == "steady") {
    wind.model = WindModel::kSteady;
    wind.velocity = Vector(w, "velocity");
  } else if (model == "shear") {
    wind.model = WindModel::kShear;
    wind.velocity = Vector(w, "velocity");
    wind.altitude = w.Number("altitude");
    wind.gradient = Vector(w, "gradient");
  } else if (model == "table") {
    wind.model = WindModel::kTable;
    for (const std::vector<double>& row :
         ReadRows(w, "table", kWindColumns, "altitude, w_x, w_y, w_z", &wind.table_name)) {
      wind.table_altitude.push_back(row[0]);
      wind.table_velocity.push_back({row[1], row[2], row[3]});
    }
  } else {
    w.Fail("model", "= " + QuotedExcerpt(model) + " must be \"steady\", \"shear\" or \"table\"",
           w.Get("model"));
  }
  const std::string reason = "with model = " + QuotedExcerpt(model);
  if (wind.model != WindModel::kShear) {
    w.Forbid("altitude", reason);
    w.Forbid("gradient", reason);
  }
  if (wind.model == WindModel::kTable) w.Forbid("velocity", reason);
  if (wind.model != WindModel::kTable) w.Forbid("table", reason);
  w.Finish();
}

std::string Vec(const std::array<double, 3>& v, const std::function<std::string(double)>& number) {
  return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

}  // namespace

void ReadEnvironment(Table& environment, Case& c) {
  Table& e = environment;
  if (e.Has("atmosphere")) {
    const std::string name = e.String("atmosphere");
    if (name == "1962") c.atmosphere.model = AtmosphereModel::k1962;
    else if (name == "1976") c.atmosphere.model = AtmosphereModel::k1976;
    else if (name == "table") c.atmosphere.model = AtmosphereModel::kTable;
    else e.Fail("atmosphere", "= " + QuotedExcerpt(name) + " must be \"1962\", \"1976\" or \"table\"", e.Get("atmosphere"));
  }
  if (c.atmosphere.model == AtmosphereModel::kTable) {
    ReadAtmosphereTable(e, c);
  } else {
    e.Forbid("atmosphere_table", "unless atmosphere = \"table\"");
  }
  Table wind = e.Sub("wind");
  if (wind.present()) ReadWind(wind, c);
}

std::string WriteEnvironmentLines(const Case& c,
                                  const std::function<std::string(double)>& number) {
  if (EnvironmentKeyNotInDeck(c).empty()) return "";
  std::ostringstream out;
  const AtmosphereData& a = c.atmosphere;
  switch (a.model) {
    case AtmosphereModel::k1962: out << "atmosphere = \"1962\"\n"; break;
    case AtmosphereModel::k1976: out << "atmosphere = \"1976\"\n"; break;
    case AtmosphereModel::kTable:
      out << "atmosphere = \"table\"\n";
      out << "atmosphere_table = [  # altitude, temperature [K], pressure, density, speed of sound\n";
      for (std::size_t r = 0; r < a.altitude.size(); ++r) {
        out << "  [" << number(a.altitude[r]) << ", " << number(a.temperature[r]) << ", "
            << number(a.pressure[r]) << ", " << number(a.density[r]) << ", "
            << number(a.speed_of_sound[r]) << "],\n";
      }
      out << "]\n";
      break;
  }
  const WindData& w = c.wind;
  if (w.model == WindModel::kNone) return out.str();
  out << "\n[environment.wind]\n";
  switch (w.model) {
    case WindModel::kNone: break;
    case WindModel::kSteady:
      out << "model = \"steady\"\nvelocity = " << Vec(w.velocity, number) << '\n';
      break;
    case WindModel::kShear:
      out << "model = \"shear\"\nvelocity = " << Vec(w.velocity, number)
          << "\naltitude = " << number(w.altitude) << "\ngradient = " << Vec(w.gradient, number) << '\n';
      break;
    case WindModel::kTable:
      out << "model = \"table\"\ntable = [  # altitude, w_x, w_y, w_z\n";
      for (std::size_t r = 0; r < w.table_altitude.size(); ++r) {
        out << "  [" << number(w.table_altitude[r]) << ", "
            << Vec(w.table_velocity[r], number).substr(1) << ",\n";
      }
      out << "]\n";
      break;
  }
  return out.str();
}

std::string EnvironmentKeyNotInDeck(const Case& c) {
  switch (c.atmosphere.model) {
    case AtmosphereModel::k1962: break;
    case AtmosphereModel::k1976: return "environment.atmosphere = \"1976\"";
    case AtmosphereModel::kTable:
      return "environment.atmosphere = \"table\" (" + Excerpt(c.atmosphere.table_name) + ")";
  }
  switch (c.wind.model) {
    case WindModel::kNone: return "";
    case WindModel::kSteady: return "environment.wind.model = \"steady\"";
    case WindModel::kShear: return "environment.wind.model = \"shear\"";
    case WindModel::kTable: return "environment.wind.model = \"table\"";
  }
  return "";
}

}  // namespace drogue::core::io
