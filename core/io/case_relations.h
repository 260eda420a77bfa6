#pragma once
/// @file
/// The relations between a case's fields that both case readers check (each number alone is
/// checked by core/io/case_fields.h): TTT after TO, the 1974 forebody inertia items a
/// physical tensor, the simplified forebody's zero offsets,
/// LS long enough for DP, the added-mass fit's positive, distinct points. One copy, used by
/// the deck and TOML readers (each points the message at its own card or key) and by a
/// sweep's samples (core/sweep), so a sample that breaks one is refused as the readers
/// would refuse a case file holding it.
///
/// Values in boundary units, as the readers hold them before ConvertCase: the messages
/// quote the numbers a case file shows.

#include <optional>
#include <string>
#include <string_view>

#include "core/models/case.h"

namespace drogue::core::io {

/// How a format writes an option's two values in messages: "1"/"0" (a deck), "true"/"false".
struct OptionSpelling {
  std::string_view on;
  std::string_view off;
};

/// A broken relation: the field a message points at, and what is wrong, starting after the
/// field's name ("= 0 must be greater than TO = 0"), so `field + " " + what` reads whole.
struct BrokenRelation {
  std::string field;
  std::string what;
};

/// TTT > TO (a run needs time to run).
std::optional<BrokenRelation> CheckRunInterval(const models::RunControl& control);

/// With OPOS off, zero c.g. offsets and products of inertia (the simplified equations
/// assume them). Points at OPOS.
std::optional<BrokenRelation> CheckSimplifiedForebody(const models::ForebodyData& forebody,
                                                      OptionSpelling spelling);

/// The 1974 items IXB IYB IZB IXYB IXZB IYZB (tensor [[IXB, −IXYB, −IXZB], …]) positive
/// definite with principal moments obeying the triangle inequality: the check of a tensor
/// given directly (core/models/inertia_check.h). Points at the largest moment when the
/// triangle inequality fails, at the largest product when the tensor is not positive definite
/// (the moments alone are positive: case_fields.h), and quotes all six items.
std::optional<BrokenRelation> CheckForebodyInertia(const models::ForebodyData& forebody);

/// LS² > 0.10176 DP², the listing's LSCLO = SQRT(LS*LS − .10176*DP*DP) (line 2180).
std::optional<BrokenRelation> CheckLineLength(const models::DeceleratorData& body);

/// With OPAM on, the log–log added-mass fit's points: AMAX1 … DSY2 positive, DSX1 ≠ DSX2
/// and DSY1 ≠ DSY2.
std::optional<BrokenRelation> CheckAddedMassFit(const models::DeceleratorData& body,
                                                OptionSpelling spelling);

/// The first of the relations above that `c` breaks (those of its 1974 bodies; a body given
/// directly has no such items), in the readers' order; nullopt when it breaks none.
std::optional<BrokenRelation> FirstBrokenRelation(const models::Case& c, OptionSpelling spelling);

/// For a case changed after it was read (a sweep's sample, drogue's Case.override): throws
/// InputError "FIELD WHAT" when `si_case` (SI, as the readers return it) breaks one of the
/// relations, quoting its numbers in the case's units, as a case file holding it would be
/// refused.
void CheckRelationsOfSiCase(const models::Case& si_case);

}  // namespace drogue::core::io
