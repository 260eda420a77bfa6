#pragma once
/// @file
/// `drogue sweep --keep K --keep-index I,J` of a recovery-sequence spec: the sequence CSVs
/// (core/io/sequence_csv.h, as `drogue run -o`) of chosen samples, rerun after the sweep one
/// after another from their own SequenceCase (SampleSequence), so a kept trajectory is the
/// same whatever the thread count. The K chosen are those with the largest peak link
/// tension: the largest of the sample's peak_tension.* metrics (every link and riser).

#include <cstdint>
#include <string>
#include <vector>

#include "core/sweep/sequence_sweep.h"

namespace drogue::core::sweep {

/// The largest peak_tension.* of each sample's metrics [N] (NaN: none, a failed sample).
std::vector<double> LargestLinkPeaks(const PreparedSequenceSweep& prepared,
                                     const std::vector<SequenceSampleResult>& results);

/// The K samples with the largest LargestLinkPeaks, then `indices` (kept_trajectories.h's
/// SelectHighest). InputError for an index outside the sweep.
std::vector<std::int64_t> SelectKeptSequenceSamples(const PreparedSequenceSweep& prepared,
                                                    const std::vector<SequenceSampleResult>& results,
                                                    std::int64_t k,
                                                    const std::vector<std::int64_t>& indices);

/// Reruns each chosen sample with options.run and writes `dir`/sample_<index>_sequence.csv
/// (and its .units); returns the paths. A sample whose case is refused is skipped (its error
/// is in the sweep's outputs); a run failing part-way keeps its rows. OutputError naming a
/// file that could not be written.
std::vector<std::string> WriteKeptSequenceTrajectories(const PreparedSequenceSweep& prepared,
                                                       const SequenceSweepOptions& options,
                                                       const std::vector<std::int64_t>& samples,
                                                       const std::string& dir);

}  // namespace drogue::core::sweep
