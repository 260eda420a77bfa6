#pragma once
/// @file
/// The 1974 columns of a row (core/output/output_schema.h's OutputRow: the 1974 CSV's view of
/// a row of the one run loop, core/sequence/sequence_runner.h): the forebody's and, with one,
/// the decelerator's and the tether's columns of the row's state, for any run whose model
/// binds the pair's laws (Model::case_1974) — a 1974 deck or pair case (RunQuaternion), or a
/// sequence case whose bodies and link have law_1974 (the pair's bodies anywhere in its
/// state). The quaternion formulation re-evaluates the derivative and the load breakdown.

#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_options.h"
#include "core/sequence/sequence_runner.h"

namespace drogue::core::quaternion {

/// What the rows of one run carry from row to row: KS kept while the tether is slack, and the
/// last row's Euler angles of each body (EulerBranch::kContinuous takes the next row's
/// nearest them; the case's initial angles before the first row).
struct PairRowState {
  double reported_stiffness = 0;  ///< [N/m]
  models::EulerAngles1974 row_euler;
  models::DeceleratorAngles1974 row_decelerator_angles;
};

/// The 1974 columns of the rows of one run, in row order. State: the type the derivative is
/// evaluated in (the pair's fixed-size 26 or 13, or Eigen::VectorXd); instantiated for those.
template <class State>
class PairRows {
 public:
  /// `m`: the model the run's laws bind; o.row_columns, o.euler_branch are read.
  PairRows(const multibody::QuaternionModel& m, const QuaternionOptions& o);
  /// Fills the columns of o.row_columns that the state defines; the rest are NaN.
  void Fill(const sequence::SequenceRow& row, output::OutputRow* out);
  /// Z (of O) and TENS of the row without assembling it (the same arithmetic as Fill's).
  void SummaryValues(const sequence::SequenceRow& row, double* z, double* tens) const;

 private:
  const multibody::QuaternionModel& m_;
  const QuaternionOptions& o_;
  PairRowState state_;
};

}  // namespace drogue::core::quaternion
