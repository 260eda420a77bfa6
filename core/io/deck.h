#pragma once
/// @file
/// 1974 card decks (NASA-CR-120261 Ch. III §2): items a–nn, 8 fields of 10 columns a card
/// (FORTRAN 8F10.0), item nn the 80-column title COM. Items a–x (the aerodynamic tables and
/// the load–strain arrays) are read once; each case is items y–nn, and further cases follow
/// again from item y, reusing the tables ("stacking of design cases").
///
/// Card layout as read (one card = one line of the file; a blank line is a card of zeros):
///
/// | item | cards | contents |
/// | --- | --- | --- |
/// | a | 1 | AIPHI AIPHID AJALPF AJALPM AKAM AKAMD OPSYM OPDA |
/// | b | 1 | PPHIE(1..8): the first AIPHI entries used |
/// | c, d | AJALPF/8, AJALPM/8 | AALPFE, AALPME: the strictly increasing prefix used |
/// | e | 1 | AAM(1..8): the first AKAM entries used |
/// | f, g, h | AKAM·AIPHI·AJALPF/8 | CCA, CCN (α of AALPFE), CCLM (α of AALPME): for each Mach k, for each roll i, the α values |
/// | i, j, k | same | CCY (AALPFE), CCLL, CCLN (AALPME); absent when OPSYM = 1 |
/// | l | 1 | CLLP CLMQ CLNR; only when OPDA = 0 |
/// | m, n, o | 1 each | PPHIDE (AIPHID used), AALPDE (8 slots, prefix used), AAMD (AKAMD used); OPDA = 1 |
/// | p, q, r | AKAMD·AIPHID | CCLLP, CCLMQ, CCLNR (1 card of 8 α per roll and Mach); OPDA = 1 |
/// | s, t | 1 each | AALPPE, AAMP: strictly increasing prefixes used |
/// | u, v, w | one per used AALPPE entry | CCAP, CCNP, CCMP: a card of 8 Mach values per α |
/// | x | 4 | PS(1..8), PT(1..8), EPL(1..8), EPT(1..8) |
/// | y … ff | 1 each | see the report; per case |
/// | gg | 1 | WTC WTL OPSP OPDT |
/// | hh, jj | 1 each | TR0…TR3; SPR0…SPR3 PCT01…PCT03 POROS; only when OPSP = 1 |
/// | kk | 4 | TTIP(1..16), SSP(1..16); only when OPSP = 0 |
/// | ll | 1 | GLOAD FSULT AERATO TO DTP1 TTT HHH; when OPDT = 1 |
/// | mm | 1 | DT1 TO DTP1 TTT HHH; when OPDT = 0 |
/// | nn | 1 | COM, the title (columns 1–80, trailing blanks dropped) |
///
/// Numbers follow FORTRAN F10.0 input: a blank field is 0; a number may have a decimal point
/// or not (no implied decimal shift) and an exponent (E, D, or a bare sign: "1.5-3"); leading
/// and trailing blanks are ignored (BN); an embedded blank is an error, not a zero. Axis
/// padding must be zero, and so must table values beyond the used axis entries. Fields a
/// card does not use must be blank. Trailing blank cards end the deck. Every malformed
/// input throws core::InputError naming the card, the item and the variable.

#include <string>
#include <string_view>
#include <vector>

#include "core/models/case.h"

namespace drogue::core::io {

/// Parses one F10.0 field (blank → 0). Returns false with `why` set when the text is not a
/// finite number.
bool ParseFortranReal(std::string_view field, double* value, std::string* why);

/// Formats a value for a 10-column F10.0 field (right-justified): the shortest text that
/// reads back the value to 15 significant digits, or the closest that fits in 10 columns.
std::string FormatFortranReal(double value);

/// Reads every case of a deck's text. `source` (a file name) prefixes error messages.
std::vector<models::Case> ParseDeck(std::string_view text, const std::string& source = "");

/// Reads every case of a deck file.
std::vector<models::Case> ReadDeckFile(const std::string& path);

/// Writes cases as one deck. Stacked cases must share items a–x (tables, load–strain
/// arrays, OPSYM/OPDA); a case a deck cannot express (no decelerator, no aerodynamic
/// tables, a constant-stiffness tether) throws InputError.
std::string WriteDeck(const std::vector<models::Case>& cases);

}  // namespace drogue::core::io
