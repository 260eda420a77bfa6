#pragma once
/// @file
/// The kinds of failure drogue reports. Messages name the card, item, field or table
/// and the offending value, so that a user can find and fix the input.

#include <limits>
#include <stdexcept>
#include <string>

namespace drogue::core::models {

/// Malformed or non-physical input: a deck card, a TOML key, a table axis, an array size.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A failure during a run: NaN in the state, a singular system, a lookup the model cannot
/// serve. Rows written before the failure are kept.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
  /// A failure that bounds the tether tension: it had passed `tension_exceeded`.
  RunError(const std::string& what, double passed)
      : std::runtime_error(what), tension_exceeded(passed) {}
  /// [N] With a load–strain table overrun, the table's last load, which TENS had passed
  /// (a sweep counts the failed sample's peak tension as at least this); NaN otherwise.
  double tension_exceeded = std::numeric_limits<double>::quiet_NaN();
};

/// An output that could not be written (a full disk, a directory that cannot be created, an
/// output that would overwrite an input). Messages name the path.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace drogue::core::models
