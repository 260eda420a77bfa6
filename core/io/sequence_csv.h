#pragma once
/// @file
/// The CSV of a sequence run (`drogue run` on a sequence case, docs/multibody-case.md): one
/// row per SequenceRow, with a fixed column set known before the run — `t`, `event`, then for
/// every node that can exist in the run (ListSequenceNames: the initial ones, then those the
/// events add, riser beads included) its c.g. position and velocity, inertial
/// (`NAME.x … NAME.vz`), and for a rigid body its quaternion body→inertial and body rates
/// (`NAME.q0 … NAME.wz`); then every link's tension (`LINK.T`). A field is empty where the
/// node or link does not exist in that row's phase. Values in the case's units (rates in
/// deg/s), printed as "%.10g" (FormatG10); `<csv>.units` names each column's unit.
///
/// With the 1974 pair's laws (SequenceCase::case_1974_model: [case_1974] and its law_1974
/// bodies and tether) the columns end with the 1974 row of those bodies, `1974.NAME` for every
/// column of the 1974 CSV (core/output/output_schema.h: T, X, … FROZEN, Q0 … QP3), filled by the
/// same view of a row as a pair run's CSV (core/quaternion/pair_rows.h), in the same units:
/// the two CSVs are two views of one row.
///
/// The event column: on the two rows at an event (core/sequence/sequence_runner.h), the row
/// with the old phase's loads holds "before:NAME", the row with the new phase's "NAME";
/// otherwise it is empty.

#include <cstdio>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/models/units.h"
#include "core/quaternion/pair_rows.h"
#include "core/sequence/sequence_case.h"
#include "core/sequence/sequence_runner.h"

namespace drogue::core::io {

/// One column of a sequence CSV.
struct SequenceColumn {
  std::string name;
  models::units::Dimension dimension = models::units::Dimension::kNone;
};

/// The fixed columns of a run of `sequence` (t and event first; event has kNone).
std::vector<SequenceColumn> SequenceCsvColumns(const sequence::SequenceCase& sequence);

/// The event column's text for `row`.
std::string SequenceEventField(const sequence::SequenceRow& row);

/// Writes the rows of one sequence run.
class SequenceCsvWriter {
 public:
  /// Opens `path` and writes `path`.units and the header; OutputError naming the path when
  /// either cannot be written.
  SequenceCsvWriter(const std::string& path, const sequence::SequenceCase& sequence,
                    models::units::UnitSystem system);
  ~SequenceCsvWriter();
  SequenceCsvWriter(const SequenceCsvWriter&) = delete;
  SequenceCsvWriter& operator=(const SequenceCsvWriter&) = delete;

  /// Appends one row (SI in, case units out); OutputError naming the path on failure.
  void Write(const sequence::SequenceRow& row);
  /// Writes what is buffered and closes the file (OutputError on failure). Idempotent.
  void Close();

 private:
  std::string path_;
  std::vector<SequenceColumn> columns_;
  std::vector<double> si_per_case_unit_;              ///< per column
  std::unordered_map<std::string, int> node_column_;  ///< first column of each node
  std::unordered_map<std::string, int> link_column_;
  std::vector<double> values_;                        ///< the row being written, SI
  quaternion::QuaternionOptions pair_options_;                    ///< the 1974 columns' (defaults: all)
  std::optional<quaternion::PairRows<Eigen::VectorXd>> pair_rows_;  ///< with the 1974 pair's laws
  int pair_column_ = -1;                              ///< first 1974 column
  std::string line_;
  std::FILE* file_ = nullptr;
};

}  // namespace drogue::core::io
