#pragma once
/// @file
/// `drogue sweep --keep K --keep-index I,J`: the full trajectories of chosen samples. The
/// sweep keeps no rows; the chosen samples are rerun after it, one after another, from
/// their own Case (SampleCase), so a kept trajectory is the same whatever thread ran the
/// sample in the sweep and whatever the thread count (a run depends only on its Case).

#include <cstdint>
#include <string>
#include <vector>

#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

namespace drogue::core::sweep {

/// Throws InputError "--keep-index I: the sweep has samples 0..N−1" for an index outside a
/// sweep of `samples` samples (checked before the sweep runs, and by SelectKeptSamples).
void CheckKeptIndices(const std::vector<std::int64_t>& indices, std::int64_t samples);

/// The K samples with the highest `peaks` (one per sample; NaN: the sample has none and is
/// skipped; ties by index), then `indices` not already chosen, in that order. Throws
/// InputError for an index outside the sweep. Both kinds of sweep select by it.
std::vector<std::int64_t> SelectHighest(const std::vector<double>& peaks, std::int64_t k,
                                        const std::vector<std::int64_t>& indices);

/// The K samples with the highest peak TENS (the quaternion run's when it ran, else the
/// legacy's; ties by index; samples without it skipped), then `indices` not already chosen,
/// in that order. Throws InputError for an index outside the sweep.
std::vector<std::int64_t> SelectKeptSamples(const std::vector<SampleResult>& results,
                                            SweepModel model, std::int64_t k,
                                            const std::vector<std::int64_t>& indices);

/// Reruns each chosen sample with every model of `options.model` and writes its rows to
/// `dir`/sample_<index>_<model>.csv (case units, as `drogue run -o`); returns the paths.
/// Throws OutputError naming a file that could not be written.
/// A sample whose case is rejected is skipped (its error is in the sweep's outputs).
std::vector<std::string> WriteKeptTrajectories(const PreparedSweep& prepared,
                                               const SweepRunOptions& options,
                                               const std::vector<std::int64_t>& samples,
                                               const std::string& dir);

}  // namespace drogue::core::sweep
