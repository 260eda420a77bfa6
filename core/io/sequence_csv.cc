#include "core/io/sequence_csv.h"

#include <cerrno>
#include <cmath>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>

#include "core/io/decimal_format.h"
#include "core/models/error.h"
#include "core/multibody/state_layout.h"
#include "core/sequence/sequence_validation.h"

using drogue::core::output::OutputColumn;
using drogue::core::output::OutputColumns;
using drogue::core::models::OutputError;
using drogue::core::output::OutputRow;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace mb = multibody;
using units::Dimension;

/// Whether node `name` of `sequence` is a rigid body: an initial node or one an event adds
/// (a riser's beads are point masses).
bool IsRigid(const sequence::SequenceCase& sequence, const std::string& name) {
  for (const mb::Node& n : sequence.initial.nodes) {
    if (n.name == name) return n.kind == mb::Node::Kind::kRigidBody;
  }
  for (const sequence::Event& e : sequence.events) {
    for (const sequence::Action& a : e.actions) {
      if (a.kind == sequence::Action::Kind::kAddNode && a.node.name == name) {
        return a.node.kind == mb::Node::Kind::kRigidBody;
      }
    }
  }
  return false;
}

constexpr const char* kPositionVelocity[] = {"x", "y", "z", "vx", "vy", "vz"};
constexpr const char* kAttitudeRates[] = {"q0", "q1", "q2", "q3", "wx", "wy", "wz"};
constexpr int kRigidColumns = 13;  // as RigidBodyStateIndex: p, v, q, ω
constexpr int kPointColumns = mb::PointMassStateIndex::kSize;

}  // namespace

std::vector<SequenceColumn> SequenceCsvColumns(const sequence::SequenceCase& sequence) {
  std::vector<SequenceColumn> columns{{"t", Dimension::kTime}, {"event", Dimension::kNone}};
  const sequence::SequenceNames names = sequence::ListSequenceNames(sequence);
  for (const std::string& node : names.nodes) {
    for (int i = 0; i < 6; ++i) {
      columns.push_back({node + "." + kPositionVelocity[i], i < 3 ? Dimension::kLength : Dimension::kVelocity});
    }
    if (!IsRigid(sequence, node)) continue;
    for (int i = 0; i < 7; ++i) {
      columns.push_back({node + "." + kAttitudeRates[i], i < 4 ? Dimension::kNone : Dimension::kAngularRate});
    }
  }
  for (const std::string& link : names.links) columns.push_back({link + ".T", Dimension::kForce});
  if (sequence.case_1974_model) {
    for (const OutputColumn& c : OutputColumns()) columns.push_back({"1974." + std::string(c.name), c.dimension});
  }
  return columns;
}

std::string SequenceEventField(const sequence::SequenceRow& row) {
  switch (row.kind) {
    case sequence::SequenceRow::Kind::kBeforeEvent:
      return "before:" + row.event;
    case sequence::SequenceRow::Kind::kEvent:
      return row.event;
    default:
      return "";
  }
}

SequenceCsvWriter::SequenceCsvWriter(const std::string& path, const sequence::SequenceCase& sequence,
                                     units::UnitSystem system)
    : path_(path), columns_(SequenceCsvColumns(sequence)) {
  const sequence::SequenceNames names = sequence::ListSequenceNames(sequence);
  int column = 2;
  for (const std::string& node : names.nodes) {
    node_column_[node] = column;
    column += IsRigid(sequence, node) ? kRigidColumns : kPointColumns;
  }
  for (const std::string& link : names.links) link_column_[link] = column++;
  if (sequence.case_1974_model) {
    pair_column_ = column;
    pair_rows_.emplace(*sequence.case_1974_model, pair_options_);
  }
  for (const SequenceColumn& c : columns_) si_per_case_unit_.push_back(units::ToSiFactor(c.dimension, system));
  values_.assign(columns_.size(), 0.0);

  std::ofstream units_file(path + ".units");
  units_file << "column,unit\n";
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    header += (i ? "," : "") + columns_[i].name;
    units_file << columns_[i].name << ',' << units::UnitSymbol(columns_[i].dimension, system) << '\n';
  }
  units_file.flush();
  if (!units_file) throw OutputError(path + ".units: cannot write the units file");
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw OutputError(path + ": cannot write the output CSV: " + std::strerror(errno));
  header += '\n';
  if (std::fputs(header.c_str(), file_) == EOF) throw OutputError(path + ": write failed: " + std::strerror(errno));
}

SequenceCsvWriter::~SequenceCsvWriter() {
  try {
    Close();
  } catch (const OutputError&) {
    // Reported only to a caller of Close; a destructor must not throw.
  }
}

void SequenceCsvWriter::Write(const sequence::SequenceRow& row) {
  if (file_ == nullptr) throw OutputError(path_ + ": the output CSV is closed");
  std::fill(values_.begin(), values_.end(), std::numeric_limits<double>::quiet_NaN());
  values_[0] = row.t_s;
  const mb::Model& model = row.system->model();
  const mb::StateLayout& layout = row.system->layout();
  const Eigen::VectorXd& x = *row.x;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const auto at = node_column_.find(model.nodes[n].name);
    if (at == node_column_.end()) continue;  // not in the case's names: cannot happen
    const int size = model.nodes[n].kind == mb::Node::Kind::kRigidBody ? kRigidColumns : kPointColumns;
    const int offset = layout.offset(static_cast<int>(n));
    for (int i = 0; i < size; ++i) values_[static_cast<std::size_t>(at->second + i)] = x(offset + i);
  }
  for (std::size_t l = 0; l < model.links.size() && l < row.links.size(); ++l) {
    const auto at = link_column_.find(model.links[l].name);
    if (at != link_column_.end()) values_[static_cast<std::size_t>(at->second)] = row.links[l].tension_N;
  }
  if (pair_rows_ && model.case_1974) {
    OutputRow r{};
    pair_rows_->Fill(row, &r);
    std::copy(r.begin(), r.end(), values_.begin() + pair_column_);
  }
  line_.clear();
  char number[kG10RoomChars];
  for (std::size_t i = 0; i < values_.size(); ++i) {
    if (i > 0) line_ += ',';
    if (i == 1) {
      line_ += SequenceEventField(row);
      continue;
    }
    if (std::isnan(values_[i])) continue;  // the node or link is absent in this phase
    const char* end = FormatG10(values_[i] / si_per_case_unit_[i], number);
    line_.append(number, static_cast<std::size_t>(end - number));
  }
  line_ += '\n';
  if (std::fwrite(line_.data(), 1, line_.size(), file_) != line_.size()) {
    throw OutputError(path_ + ": write failed: " + std::strerror(errno));
  }
}

void SequenceCsvWriter::Close() {
  if (file_ == nullptr) return;
  const bool failed = std::ferror(file_) != 0;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (failed || closed != 0) throw OutputError(path_ + ": cannot write the output CSV: " + std::strerror(errno));
}

}  // namespace drogue::core::io
