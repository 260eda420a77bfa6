#pragma once
/// @file
/// Helpers shared by the quaternion-formulation tests: a small CSV reader for the validation
/// tables (header row + numeric rows) and attitude error measures.

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace drogue::core::test {

/// A numeric table read from a CSV with one header row.
class CsvTable {
 public:
  explicit CsvTable(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string line;
    std::getline(in, line);
    std::stringstream header(line);
    std::string name;
    int index = 0;
    while (std::getline(header, name, ',')) {
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      if (columns_.count(name) == 0) columns_[name] = index;  // first of duplicate names
      ++index;
    }
    while (std::getline(in, line)) {
      if (line.empty() || line == "\r") continue;
      std::stringstream row(line);
      std::string cell;
      std::vector<double> values;
      while (std::getline(row, cell, ',')) {
        values.push_back(cell.empty() || cell == "\r" ? std::nan("") : std::stod(cell));
      }
      rows_.push_back(std::move(values));
    }
  }
  std::size_t rows() const { return rows_.size(); }
  double operator()(std::size_t row, const std::string& column) const {
    const auto it = columns_.find(column);
    if (it == columns_.end()) throw std::runtime_error("no column " + column);
    return rows_.at(row).at(static_cast<std::size_t>(it->second));
  }
  bool has(const std::string& column) const { return columns_.count(column) != 0; }

 private:
  std::map<std::string, int> columns_;
  std::vector<std::vector<double>> rows_;
};

/// Rotation angle [rad] between two attitudes (sign of q irrelevant); no sqrt of zero: the
/// angle comes from atan2 of the vector and scalar parts of the relative quaternion.
inline double AttitudeErrorAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

/// A reference file of data/validation/reference/ ("torque_free_rigid_body/x.csv"): the trimmed
/// in-repository copies of the shared validation data (provenance in that folder's README.md).
inline std::string ReferencePath(const std::string& relative) {
  return std::string(DROGUE_DATA_DIR) + "/validation/reference/" + relative;
}

/// Row `row` of a NESC simulation's file, checked to lie at time t: the trimmed files of one
/// check case share one 0.1 s grid (data/validation/reference/README.md), so the row index of
/// the case's first simulation is every simulation's.
constexpr double kNescTimeMatch = 1e-6;  // [s] SIM 05 writes single-precision times
inline std::size_t NescSimRow(const CsvTable& sim, std::size_t row, double t) {
  EXPECT_NEAR(sim(row, "time"), t, kNescTimeMatch);
  return row;
}

}  // namespace drogue::core::test
