#pragma once
/// @file
/// The fixed-step run on an output grid: rows on the absolute grid t0 + k·interval, `per_row`
/// steps of h between rows, the i-th step of row k starting at t0 + ((k − 1)·per_row + i)·h
/// (absolute: no sum of steps drifts). One loop for the 1974 pair's plain fixed-step run
/// (sequence::Runner's kRk4) and the exact-sensitivity Jet run (core/sweep/sensitivity.cc),
/// so that the two take the same steps at the same times and write rows at the same times.

namespace drogue::core::numerics {

/// Calls row(0, t0); then for k = 1 … last_row: per_row times step_start(ts, h) (e.g. a latch
/// read at step starts) and step(ts, h), then row(k, t0 + k·interval). A row returning true
/// stops the run there. Returns whether a row stopped it.
template <class StepStart, class Step, class Row>
bool RunFixedStepGrid(double t0, double h, double interval, long per_row, long last_row,
                      StepStart&& step_start, Step&& step, Row&& row) {
  if (row(0L, t0)) return true;
  for (long k = 1; k <= last_row; ++k) {
    for (long i = 0; i < per_row; ++i) {
      const double ts = t0 + static_cast<double>((k - 1) * per_row + i) * h;
      step_start(ts, h);
      step(ts, h);
    }
    if (row(k, t0 + static_cast<double>(k) * interval)) return true;
  }
  return false;
}

}  // namespace drogue::core::numerics
