#include "core/io/toml_gravity.h"

#include <sstream>

#include "core/io/input_file.h"
#include "core/models/units.h"

using drogue::core::models::Case;
using drogue::core::models::GravityData;
namespace units = drogue::core::models::units;

namespace drogue::core::io {

void ReadGravity(Table& environment, Case& c) {
  GravityData& g = c.gravity;
  g = GravityData{};
  const toml::node* law_node = environment.Get("gravity");
  const std::string reason_default = "with gravity = \"inverse-square\" (the default)";
  std::string law = "inverse-square";
  if (law_node != nullptr) law = environment.String("gravity");
  const double acceleration = units::ToSiFactor(units::Dimension::kAcceleration, c.units);
  const double length = units::ToSiFactor(units::Dimension::kLength, c.units);
  if (law == "inverse-square") {
    environment.Forbid("g", reason_default);
    environment.Forbid("gravity_table", reason_default);
    return;
  }
  if (law == "constant") {
    g.law = GravityData::Law::kConstant;
    environment.Forbid("gravity_table", "with gravity = \"constant\" (give g)");
    const toml::node& node = environment.Require("g");
    const double value = environment.ToNumber("g", node);
    if (!(value > 0)) {
      environment.Fail("g", "= " + FormatNumber(value) +
                                " must be positive (the magnitude; gravity acts along -Z)", &node);
    }
    g.g = value * acceleration;
    return;
  }
  if (law != "table") {
    environment.Fail("gravity", "= " + QuotedExcerpt(law) +
                                    " must be \"inverse-square\", \"constant\" or \"table\"",
                     law_node);
  }
  g.law = GravityData::Law::kTable;
  environment.Forbid("g", "with gravity = \"table\" (give gravity_table)");
  const toml::node& node = environment.Require("gravity_table");
  const auto* file = node.as_string();
  if (file == nullptr) {
    environment.Fail("gravity_table", "= " + Show(node) + " must be a CSV file name", &node);
  }
  g.table_file = file->get();
  std::vector<int> lines;
  const std::vector<std::vector<double>> rows =
      ReadCsv(environment, "gravity_table", node, g.table_file, &lines);
  if (rows.size() < 2) {
    environment.Fail("gravity_table", ": " + Excerpt(g.table_file) + " has " +
                                          std::to_string(rows.size()) +
                                          " rows; a table needs at least 2 (altitude, g)", &node);
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::string where = ": " + Excerpt(g.table_file) + " line " + std::to_string(lines[r]);
    if (rows[r].size() != 2) {
      environment.Fail("gravity_table", where + " has " + std::to_string(rows[r].size()) +
                                            " values, expected 2 (altitude, g)", &node);
    }
    if (r > 0 && !(rows[r][0] > rows[r - 1][0])) {
      environment.Fail("gravity_table", where + ": altitude " + FormatNumber(rows[r][0]) +
                                            " is not above the previous row's " +
                                            FormatNumber(rows[r - 1][0]) +
                                            " (altitudes must strictly increase)", &node);
    }
    if (!(rows[r][1] > 0)) {
      environment.Fail("gravity_table", where + ": g = " + FormatNumber(rows[r][1]) +
                                            " must be positive", &node);
    }
    g.altitude.push_back(rows[r][0] * length);
    g.g_table.push_back(rows[r][1] * acceleration);
  }
}

std::string WriteGravityLines(const Case& c, std::string* csv_text) {
  const GravityData& g = c.gravity;
  const double acceleration = units::ToSiFactor(units::Dimension::kAcceleration, c.units);
  const double length = units::ToSiFactor(units::Dimension::kLength, c.units);
  const std::string unit(units::UnitSymbol(units::Dimension::kAcceleration, c.units));
  std::ostringstream out;
  switch (g.law) {
    case GravityData::Law::kInverseSquare:
      return "";
    case GravityData::Law::kConstant:
      out << "gravity = \"constant\"\ng = " << TomlNumber(g.g / acceleration) << "  # [" << unit
          << "]\n";
      return out.str();
    case GravityData::Law::kTable:
      break;
  }
  std::ostringstream csv;
  csv << "# altitude [" << units::UnitSymbol(units::Dimension::kLength, c.units) << "], g ["
      << unit << "]\n";
  for (std::size_t i = 0; i < g.altitude.size(); ++i) {
    csv << TomlNumber(g.altitude[i] / length) << "," << TomlNumber(g.g_table[i] / acceleration)
        << "\n";
  }
  *csv_text = csv.str();
  out << "gravity = \"table\"\ngravity_table = " << TomlQuote(g.table_file) << "\n";
  return out.str();
}

}  // namespace drogue::core::io
