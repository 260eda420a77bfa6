#pragma once
/// @file
/// Where a sweep parameter's value goes in a Case: a scalar field (converted from the base
/// case's units to SI by the field's dimension) or a scale factor on a table or a law. A
/// sample's Case is a copy of the immutable base with each parameter's value applied.

#include <string>
#include <vector>

#include "core/io/case_fields.h"
#include "core/models/case.h"

namespace drogue::core::sweep {

/// One parameter key resolved against the base case.
class CaseOverlayTarget {
 public:
  /// Resolves `key` (checked for form by io::CheckParameterKey) against `base`; throws
  /// InputError "KEY: …" when the base has no such quantity (e.g. a decelerator key on a
  /// single-body case, a scale on an empty table).
  static CaseOverlayTarget Resolve(const std::string& key, const models::Case& base);

  const std::string& key() const { return key_; }

  /// Sets the value (case units; a factor for scale keys) in `c`, a copy of the base.
  /// Throws InputError "KEY = VALUE: must be positive" when the field's check rejects it,
  /// and when the value, or an entry it scales, is beyond io::kMaxCaseMagnitude in the
  /// case's units: a sample is always a case that a case file could hold.
  void Apply(models::Case& c, double value) const;

  /// The base case's own value in case units (1 for a scale factor).
  double BaseValue(const models::Case& base) const;

 private:
  enum class Kind {
    kScalar, kForebodyTable, kDeceleratorTable, kTetherLoad, kLinesLoad, kTetherSpring
  };
  std::string key_;
  Kind kind_ = Kind::kScalar;
  const io::ScalarField* field_ = nullptr;  ///< kScalar
  double to_si_ = 1;                        ///< kScalar: SI = to_si_ × case units
  std::string table_;                       ///< table name ("CCA", "CCAP" …)
};

/// Resolves every key; the errors name the spec entry.
std::vector<CaseOverlayTarget> ResolveTargets(const std::vector<std::string>& keys,
                                              const models::Case& base);

}  // namespace drogue::core::sweep
