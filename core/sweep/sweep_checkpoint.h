#pragma once
/// @file
/// The samples an interrupted sweep completed, kept in its output folder so that a rerun
/// (`drogue sweep SPEC -o DIR --resume`) runs only the rest: a text file holding each
/// sample's outcome bit-exactly (every double as its 64-bit pattern in hex) and the key of
/// what the samples depend on besides their index (the spec, the base case, the model, the
/// options). A sample depends only on that key and its index (sampling.h), so the resumed
/// sweep's outputs are byte-identical to an uninterrupted one's.
///
/// Format (one record a line, fields separated by one space):
///   drogue-sweep-checkpoint 1
///   key NAME VALUE            (one per key item, in order)
///   samples K
///   OK ERROR N [P LEN HEX…]×N (K lines: OK 0|1, ERROR percent-encoded after '=', N arrays,
///                              each P 0|1 present and LEN values)
/// Whatever reads a block of completed samples back (a resume, a sweep extended by blocks)
/// goes through ReadCheckpoint.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/sweep/sequence_sweep.h"
#include "core/sweep/sweep_runner.h"

namespace drogue::core::sweep {

/// The checkpoint's file name in a sweep's output folder.
inline constexpr const char* kCheckpointFileName = "sweep_checkpoint.txt";

/// What a sweep's samples depend on besides their index, as (name, value) pairs named as the
/// user knows them ("spec", "--model", …): a resume refuses a folder whose key differs.
using CheckpointKey = std::vector<std::pair<std::string, std::string>>;

/// FNV-1a (64-bit) of `text` in 16 hex digits: a key item for a file's contents.
std::string TextHash(std::string_view text);

/// One sample's outcome as stored: the arrays of doubles a result holds (nullopt: absent).
struct StoredSample {
  bool ok = true;
  std::string error;
  std::vector<std::optional<std::vector<double>>> arrays;
};

/// Writes `samples` (samples 0 … K − 1) to `path` through a temporary beside it, renamed
/// once complete (an interrupted write leaves any previous checkpoint whole). Throws
/// OutputError naming the path when a write fails.
void WriteCheckpoint(const std::string& path, const CheckpointKey& key,
                     const std::vector<StoredSample>& samples);

/// Reads the checkpoint at `path`. Throws InputError naming the path: it cannot be read or
/// is malformed (naming the line), or its key differs from `key` (naming the item and both
/// values, e.g. "--model: the folder's samples ran with legacy, this sweep has quaternion").
std::vector<StoredSample> ReadCheckpoint(const std::string& path, const CheckpointKey& key);

/// A pair-case sample as stored: quaternion, legacy, divergence metrics and envelope trace.
StoredSample StoreSample(const SampleResult& r);
/// Back; the trace on `run`'s envelope grid and columns. InputError when the arrays do not
/// fit the run (a checkpoint edited by hand).
SampleResult RestoreSample(const StoredSample& s, const SweepRunOptions& run);

/// A sequence sample as stored: its metrics.
StoredSample StoreSample(const SequenceSampleResult& r);
/// Back; InputError unless the metrics are `metric_count` values.
SequenceSampleResult RestoreSequenceSample(const StoredSample& s, std::size_t metric_count);
/// As above for a sweep run with `run` (its envelope grid) over `envelope_columns` columns: a
/// stored trace (a second array) is restored on that grid; InputError when the sweep has no
/// envelopes or the trace's size does not fit.
SequenceSampleResult RestoreSequenceSample(const StoredSample& s, std::size_t metric_count,
                                           const SequenceSweepOptions& run,
                                           std::size_t envelope_columns);

}  // namespace drogue::core::sweep
