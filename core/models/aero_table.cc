#include "core/models/aero_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/models/error.h"

namespace drogue::core::models {

AeroAxis::AeroAxis(const std::string& table, std::string axis_name, std::vector<double> nodes)
    : name_(std::move(axis_name)), nodes_(std::move(nodes)) {
  std::ostringstream where;
  where << "aerodynamic table " << table << ", axis " << name_ << ": ";
  if (nodes_.size() < 2) {
    throw InputError(where.str() + "needs at least 2 nodes, has " +
                     std::to_string(nodes_.size()));
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (!std::isfinite(nodes_[i])) {
      std::ostringstream m;
      m << where.str() << "node " << i + 1 << " is not finite (" << nodes_[i] << ")";
      throw InputError(m.str());
    }
    if (i > 0 && !(nodes_[i] > nodes_[i - 1])) {
      std::ostringstream m;
      m.precision(10);
      m << where.str() << "node " << i + 1 << " (value " << nodes_[i]
        << ") is not greater than node " << i << " (value " << nodes_[i - 1]
        << "); the axis must be strictly increasing";
      throw InputError(m.str());
    }
  }
}

void ClampLog::Record(const std::string& table, const AeroAxis& axis, double value) {
  auto it = std::find_if(records_.begin(), records_.end(), [&](const ClampRecord& r) {
    return r.table == table && r.axis == axis.name();
  });
  if (it == records_.end()) {
    ClampRecord r;
    r.table = table;
    r.axis = axis.name();
    r.axis_front = axis.front();
    r.axis_back = axis.back();
    r.lowest = axis.front();
    r.highest = axis.back();
    records_.push_back(r);
    it = records_.end() - 1;
  }
  if (value < axis.front()) {
    ++it->count_below;
    it->lowest = std::min(it->lowest, value);
  } else {
    ++it->count_above;
    it->highest = std::max(it->highest, value);
  }
}

std::string ClampLog::Summary() const {
  std::ostringstream out;
  for (const ClampRecord& r : records_) {
    out << r.table << " " << r.axis << " [" << r.axis_front << ", " << r.axis_back
        << "]: clamped " << r.count_below << " times below (lowest " << r.lowest << "), "
        << r.count_above << " times above (highest " << r.highest << ")\n";
  }
  return out.str();
}

void ThrowNanLookup(const std::string& table, const AeroAxis& axis) {
  throw RunError("aerodynamic table " + table + ": lookup with NaN " + axis.name());
}

namespace {
void CheckSize(const std::string& table, std::size_t expected, std::size_t got) {
  if (expected != got) {
    throw InputError("aerodynamic table " + table + ": " + std::to_string(got) +
                     " values for " + std::to_string(expected) + " grid nodes");
  }
}
}  // namespace

AeroTable3::AeroTable3(std::string name, const Table3& data)
    : name_(std::move(name)),
      roll_(name_, "roll", data.roll),
      alpha_(name_, "alpha", data.alpha),
      mach_(name_, "mach", data.mach),
      values_(data.values) {
  CheckSize(name_, roll_.size() * alpha_.size() * mach_.size(), values_.size());
}

AeroTable2::AeroTable2(std::string name, const Table2& data)
    : name_(std::move(name)),
      mach_(name_, "mach", data.mach),
      alpha_(name_, "alpha", data.alpha),
      values_(data.values) {
  CheckSize(name_, mach_.size() * alpha_.size(), values_.size());
}

}  // namespace drogue::core::models
