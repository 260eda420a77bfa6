#pragma once
/// @file
/// The two kinds of failure drogue reports. Messages name the card, item, field or table
/// and the offending value, so that a user can find and fix the input.

#include <stdexcept>

namespace drogue::core {

/// Malformed or non-physical input: a deck card, a TOML key, a table axis, an array size.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A failure during a run: NaN in the state, a singular system, a lookup the model cannot
/// serve. Rows written before the failure are kept.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace drogue::core
