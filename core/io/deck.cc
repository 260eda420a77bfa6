#include "core/io/toml_environment.h"
#include "core/io/deck.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/models/error.h"
#include "core/io/case_fields.h"
#include "core/io/case_relations.h"
#include "core/io/input_file.h"

using drogue::core::models::Case;
using drogue::core::models::DeceleratorAeroData;
using drogue::core::models::ForebodyAeroData;
using drogue::core::models::GravityData;
using drogue::core::models::InputError;
using drogue::core::models::Table2;
using drogue::core::models::Table3;
using drogue::core::models::TetherData;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

constexpr std::size_t kFieldsPerCard = 8;   // 8F10.0
constexpr std::size_t kFieldWidth = 10;
constexpr std::size_t kCardColumns = 80;
constexpr std::size_t kMaxAxisEntries = 8;  // PPHIE, AAM, AALPDE, AALPPE, AAMP … (8 slots)
constexpr std::size_t kDampingAlphaSlots = 8;  // AJALPD is fixed at 8 (nomenclature)
constexpr std::size_t kInflationNodes = 16;    // TTIP(16), SSP(16)
/// A deck's options are 0 and 1.
constexpr OptionSpelling kDeckOptions{"1", "0"};
/// Significant digits a written number keeps: enough for any 10-column field, and few enough
/// that the ~1e-16 relative noise of an SI round trip (× factor ÷ factor) disappears.
constexpr int kWrittenDigits = 15;

std::string_view Trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

bool IsDigit(char ch) { return ch >= '0' && ch <= '9'; }

/// A broken relation as a deck message says it: "TTT = 0 must be greater than TO = 0".
std::string Said(const BrokenRelation& broken) { return broken.field + " " + broken.what; }

std::string Index1(std::string_view name, std::size_t i) {
  return std::string(name) + "(" + std::to_string(i + 1) + ")";
}

struct Card {
  int number = 0;
  std::string text;
};

/// The cards of a deck and a cursor; builds the messages that name card and item.
class Deck {
 public:
  Deck(std::string_view text, std::string source) : source_(std::move(source)) {
    std::size_t start = 0;
    int number = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      std::string line(text.substr(start, end - start));
      if (!line.empty() && line.back() == '\r') line.pop_back();
      cards_.push_back({++number, std::move(line)});
      start = end + 1;
    }
    for (const Card& card : cards_) CheckCard(card);
  }

  /// The next card, read for `item`; throws when the deck has ended.
  const Card& Next(std::string_view item) {
    if (next_ >= cards_.size()) {
      throw InputError(Prefix() + "deck ends at card " + std::to_string(cards_.size()) +
                       " while reading item " + std::string(item));
    }
    return cards_[next_++];
  }

  /// True when only blank cards (or none) remain.
  bool Exhausted() const {
    return std::all_of(cards_.begin() + static_cast<std::ptrdiff_t>(next_), cards_.end(),
                       [](const Card& c) { return Trim(c.text).empty(); });
  }

  std::string Where(const Card& card, std::string_view item) const {
    return Prefix() + "card " + std::to_string(card.number) + ", item " + std::string(item);
  }
  std::string Where(const Card& card, std::string_view item, std::size_t field) const {
    return Where(card, item) + ", field " + std::to_string(field + 1);
  }
  [[noreturn]] void Fail(const Card& card, std::string_view item, const std::string& what) const {
    throw InputError(Where(card, item) + ": " + what);
  }
  [[noreturn]] void Fail(const Card& card, std::string_view item, std::size_t field,
                         const std::string& what) const {
    throw InputError(Where(card, item, field) + ": " + what);
  }

  static std::string_view FieldText(const Card& card, std::size_t field) {
    const std::size_t begin = field * kFieldWidth;
    if (begin >= card.text.size()) return {};
    return std::string_view(card.text).substr(begin, kFieldWidth);
  }

  /// Field `field` (0-based) of `card` as a number; `name` is the variable it holds.
  double Number(const Card& card, std::string_view item, std::size_t field,
                std::string_view name) const {
    double value = 0;
    std::string why;
    const std::string_view text = FieldText(card, field);
    if (!ParseFortranReal(text, &value, &why)) {
      throw InputError(Where(card, item, field) + " (" + std::string(name) + "): '" +
                       std::string(Trim(text)) + "' " + why);
    }
    if (const std::string large = CheckMagnitude(value); !large.empty()) {
      throw InputError(Where(card, item, field) + " (" + std::string(name) + "): '" +
                       std::string(Trim(text)) + "' " + large);
    }
    return value;
  }

  /// Fields from `used` on must be blank.
  void RequireBlankFrom(const Card& card, std::string_view item, std::size_t used) const {
    for (std::size_t f = used; f < kFieldsPerCard; ++f) {
      const std::string_view text = Trim(FieldText(card, f));
      if (!text.empty()) {
        Fail(card, item, f, "unexpected '" + std::string(text) + "' (item " + std::string(item) +
                                " has " + std::to_string(used) + " fields; the rest must be blank)");
      }
    }
  }

 private:
  std::string Prefix() const { return source_.empty() ? std::string{} : source_ + ": "; }

  void CheckCard(const Card& card) const {
    for (std::size_t i = 0; i < card.text.size(); ++i) {
      const auto byte = static_cast<unsigned char>(card.text[i]);
      if (byte != '\t' && (byte < 0x20 || byte > 0x7e)) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(byte));
        throw InputError(Prefix() + "card " + std::to_string(card.number) + ", column " +
                         std::to_string(i + 1) + ": byte " + hex +
                         "; a card holds printable ASCII only");
      }
    }
    if (card.text.find('\t') != std::string::npos) {
      throw InputError(Prefix() + "card " + std::to_string(card.number) +
                       ": tab character; a card is 80 columns of text, fields padded with blanks");
    }
    if (Trim(card.text.size() > kCardColumns ? std::string_view(card.text).substr(kCardColumns)
                                             : std::string_view{}).size() > 0) {
      throw InputError(Prefix() + "card " + std::to_string(card.number) + " has text beyond column 80");
    }
  }

  std::string source_;
  std::vector<Card> cards_;
  std::size_t next_ = 0;
};

/// The values of one card of named scalars.
struct CardValues {
  const Card* card = nullptr;
  std::vector<std::string_view> names;
  std::vector<double> values;
  double Get(std::string_view name) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return values[i];
    }
    return 0;
  }
  bool Option(std::string_view name) const { return Get(name) == 1.0; }
  std::size_t FieldOf(std::string_view name) const {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  }
};

/// Reads a card of named scalars for `item`, checks each and stores the scalar fields in `c`
/// (boundary units). Options must be 0 or 1.
CardValues ReadScalars(Deck& deck, std::string_view item, std::vector<std::string_view> names,
                       Case& c) {
  CardValues out;
  out.card = &deck.Next(item);
  out.names = std::move(names);
  const Card& card = *out.card;
  deck.RequireBlankFrom(card, item, out.names.size());
  for (std::size_t f = 0; f < out.names.size(); ++f) {
    const std::string_view name = out.names[f];
    const double value = deck.Number(card, item, f, name);
    out.values.push_back(value);
    const std::string shown = std::string(name) + " = " + FormatNumber(value);
    if (IsOptionName(name)) {
      if (value != 0.0 && value != 1.0) deck.Fail(card, item, f, shown + " must be 0 or 1");
      continue;
    }
    if (const ScalarField* field = FindScalarField(name)) {
      const std::string problem = CheckMessage(value, field->check);
      if (!problem.empty()) deck.Fail(card, item, f, shown + " " + problem);
      *field->ref(c) = value;
    }
  }
  return out;
}

/// Reads `n_cards` cards of 8 values, the array `name`.
std::vector<double> ReadArray(Deck& deck, std::string_view item, std::string_view name,
                              std::size_t n_cards, std::vector<const Card*>* cards) {
  std::vector<double> values;
  for (std::size_t k = 0; k < n_cards; ++k) {
    const Card& card = deck.Next(item);
    cards->push_back(&card);
    for (std::size_t f = 0; f < kFieldsPerCard; ++f) {
      values.push_back(deck.Number(card, item, f, Index1(name, values.size())));
    }
  }
  return values;
}

/// The used entries of an axis given in `slots`. With `count` > 0 (from item a) the first
/// `count` entries are used; otherwise the strictly increasing prefix. Used entries must
/// strictly increase (at least 2); the rest must be zero padding.
std::vector<double> UsedAxis(const Deck& deck, std::string_view item, std::string_view name,
                             const std::vector<double>& slots, const std::vector<const Card*>& cards,
                             std::size_t count, std::string_view count_name) {
  auto card_of = [&](std::size_t j) -> const Card& { return *cards[j / kFieldsPerCard]; };
  auto field_of = [](std::size_t j) { return j % kFieldsPerCard; };
  const std::size_t prefix = FirstNotIncreasing(slots);
  const std::size_t used = count > 0 ? count : prefix;
  if (count > 0 && prefix < count) {
    deck.Fail(card_of(prefix), item, std::string(name) + " not increasing at entry " +
                                         std::to_string(prefix + 1) + " (" + FormatNumber(slots[prefix]) +
                                         " after " + FormatNumber(slots[prefix - 1]) + ")");
  }
  for (std::size_t j = used; j < slots.size(); ++j) {
    if (slots[j] == 0.0) continue;
    if (count > 0) {
      deck.Fail(card_of(j), item, field_of(j),
                Index1(name, j) + " = " + FormatNumber(slots[j]) + " lies beyond the " +
                    std::string(count_name) + " = " + std::to_string(count) +
                    " used entries and must be zero (padding)");
    }
    if (j == used) {
      deck.Fail(card_of(j), item, std::string(name) + " not increasing at entry " +
                                      std::to_string(j + 1) + " (" + FormatNumber(slots[j]) + " after " +
                                      FormatNumber(slots[j - 1]) + ")");
    }
    deck.Fail(card_of(j), item, field_of(j),
              Index1(name, j) + " = " + FormatNumber(slots[j]) + " follows the zero padding that starts at entry " +
                  std::to_string(used + 1) + "; padding must be all zero");
  }
  if (used < 2) {
    deck.Fail(card_of(0), item, std::string(name) + " has " + std::to_string(used) +
                                    " used entry; at least 2 are needed");
  }
  return {slots.begin(), slots.begin() + static_cast<std::ptrdiff_t>(used)};
}

/// A count from item a: a whole number in [lo, hi] (or one of two values when `exact`).
std::size_t Count(const Deck& deck, const CardValues& a, std::string_view name, double lo, double hi,
                  bool either) {
  const double v = a.Get(name);
  const bool ok = either ? (v == lo || v == hi) : (v >= lo && v <= hi && v == std::floor(v));
  if (!ok) {
    const std::string range = either ? FormatNumber(lo) + " or " + FormatNumber(hi)
                                     : "a whole number from " + FormatNumber(lo) + " to " + FormatNumber(hi);
    deck.Fail(*a.card, "a", a.FieldOf(name), std::string(name) + " = " + FormatNumber(v) + " must be " + range);
  }
  return static_cast<std::size_t>(v);
}

/// A forebody table: for each Mach k, for each roll i, `alpha_slots`/8 cards of α values.
Table3 ReadTable3(Deck& deck, std::string_view item, std::string_view name,
                  const std::vector<double>& roll, const std::vector<double>& alpha,
                  std::string_view alpha_name, const std::vector<double>& mach, std::size_t alpha_slots) {
  Table3 t;
  t.roll = roll;
  t.alpha = alpha;
  t.mach = mach;
  t.values.assign(roll.size() * alpha.size() * mach.size(), 0.0);
  for (std::size_t k = 0; k < mach.size(); ++k) {
    for (std::size_t i = 0; i < roll.size(); ++i) {
      for (std::size_t c = 0; c < alpha_slots / kFieldsPerCard; ++c) {
        const Card& card = deck.Next(item);
        for (std::size_t f = 0; f < kFieldsPerCard; ++f) {
          const std::size_t j = c * kFieldsPerCard + f;
          const std::string label = std::string(name) + "(" + std::to_string(i + 1) + "," +
                                    std::to_string(j + 1) + "," + std::to_string(k + 1) + ")";
          const double v = deck.Number(card, item, f, label);
          if (j < alpha.size()) {
            t.values[(k * alpha.size() + j) * roll.size() + i] = v;
          } else if (v != 0.0) {
            deck.Fail(card, item, f, label + " = " + FormatNumber(v) + " lies beyond the " +
                                         std::to_string(alpha.size()) + " used " + std::string(alpha_name) +
                                         " entries and must be zero (padding)");
          }
        }
      }
    }
  }
  return t;
}

/// A decelerator table: one card of 8 Mach values per used α.
Table2 ReadTable2(Deck& deck, std::string_view item, std::string_view name,
                  const std::vector<double>& mach, const std::vector<double>& alpha) {
  Table2 t;
  t.mach = mach;
  t.alpha = alpha;
  t.values.assign(mach.size() * alpha.size(), 0.0);
  for (std::size_t j = 0; j < alpha.size(); ++j) {
    const Card& card = deck.Next(item);
    for (std::size_t i = 0; i < kFieldsPerCard; ++i) {
      const std::string label =
          std::string(name) + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
      const double v = deck.Number(card, item, i, label);
      if (i < mach.size()) {
        t.values[j * mach.size() + i] = v;
      } else if (v != 0.0) {
        deck.Fail(card, item, i, label + " = " + FormatNumber(v) + " lies beyond the " +
                                     std::to_string(mach.size()) + " used AAMP entries and must be zero (padding)");
      }
    }
  }
  return t;
}

/// Load (≥ 0) and strain (strictly increasing) arrays of item x.
void CheckLoadStrain(const Deck& deck, const std::vector<double>& load, std::string_view load_name,
                     const Card& load_card, const std::vector<double>& strain,
                     std::string_view strain_name, const Card& strain_card) {
  for (std::size_t i = 0; i < load.size(); ++i) {
    if (load[i] < 0) {
      deck.Fail(load_card, "x", i, Index1(load_name, i) + " = " + FormatNumber(load[i]) + " must not be negative");
    }
  }
  const std::size_t bad = FirstNotIncreasing(strain);
  if (bad < strain.size()) {
    deck.Fail(strain_card, "x", std::string(strain_name) + " not increasing at entry " +
                                    std::to_string(bad + 1) + " (" + FormatNumber(strain[bad]) + " after " +
                                    FormatNumber(strain[bad - 1]) + ")");
  }
}

/// Items a–x into `base` (boundary units).
void ReadTables(Deck& deck, Case& base) {
  ForebodyAeroData& aero = base.forebody_aero.emplace();
  Case::Decelerator& dec = base.decelerator.emplace();
  const CardValues a = ReadScalars(
      deck, "a", {"AIPHI", "AIPHID", "AJALPF", "AJALPM", "AKAM", "AKAMD", "OPSYM", "OPDA"}, base);
  aero.symmetric = a.Option("OPSYM");
  aero.tabulated_damping = a.Option("OPDA");
  const std::size_t n_roll = Count(deck, a, "AIPHI", 2, kMaxAxisEntries, false);
  const std::size_t alpha_f_slots = Count(deck, a, "AJALPF", 8, 16, true);
  const std::size_t alpha_m_slots = Count(deck, a, "AJALPM", 8, 16, true);
  const std::size_t n_mach = Count(deck, a, "AKAM", 2, kMaxAxisEntries, false);
  std::size_t n_roll_d = 0, n_mach_d = 0;
  if (aero.tabulated_damping) {
    n_roll_d = Count(deck, a, "AIPHID", 2, kMaxAxisEntries, false);
    n_mach_d = Count(deck, a, "AKAMD", 2, kMaxAxisEntries, false);
  }

  auto axis = [&](std::string_view item, std::string_view name, std::size_t n_cards,
                  std::size_t count, std::string_view count_name) {
    std::vector<const Card*> cards;
    const std::vector<double> slots = ReadArray(deck, item, name, n_cards, &cards);
    return UsedAxis(deck, item, name, slots, cards, count, count_name);
  };
  const std::vector<double> roll = axis("b", "PPHIE", 1, n_roll, "AIPHI");
  const std::vector<double> alpha_f = axis("c", "AALPFE", alpha_f_slots / kFieldsPerCard, 0, "");
  const std::vector<double> alpha_m = axis("d", "AALPME", alpha_m_slots / kFieldsPerCard, 0, "");
  const std::vector<double> mach = axis("e", "AAM", 1, n_mach, "AKAM");

  aero.ca = ReadTable3(deck, "f", "CCA", roll, alpha_f, "AALPFE", mach, alpha_f_slots);
  aero.cn = ReadTable3(deck, "g", "CCN", roll, alpha_f, "AALPFE", mach, alpha_f_slots);
  aero.clm = ReadTable3(deck, "h", "CCLM", roll, alpha_m, "AALPME", mach, alpha_m_slots);
  if (!aero.symmetric) {
    aero.cy = ReadTable3(deck, "i", "CCY", roll, alpha_f, "AALPFE", mach, alpha_f_slots);
    aero.cll = ReadTable3(deck, "j", "CCLL", roll, alpha_m, "AALPME", mach, alpha_m_slots);
    aero.cln = ReadTable3(deck, "k", "CCLN", roll, alpha_m, "AALPME", mach, alpha_m_slots);
  }
  if (!aero.tabulated_damping) {
    ReadScalars(deck, "l", {"CLLP", "CLMQ", "CLNR"}, base);
  } else {
    const std::vector<double> roll_d = axis("m", "PPHIDE", 1, n_roll_d, "AIPHID");
    const std::vector<double> alpha_d = axis("n", "AALPDE", 1, 0, "");
    const std::vector<double> mach_d = axis("o", "AAMD", 1, n_mach_d, "AKAMD");
    aero.cllp_table = ReadTable3(deck, "p", "CCLLP", roll_d, alpha_d, "AALPDE", mach_d, kDampingAlphaSlots);
    aero.clmq_table = ReadTable3(deck, "q", "CCLMQ", roll_d, alpha_d, "AALPDE", mach_d, kDampingAlphaSlots);
    aero.clnr_table = ReadTable3(deck, "r", "CCLNR", roll_d, alpha_d, "AALPDE", mach_d, kDampingAlphaSlots);
  }

  const std::vector<double> alpha_p = axis("s", "AALPPE", 1, 0, "");
  const std::vector<double> mach_p = axis("t", "AAMP", 1, 0, "");
  DeceleratorAeroData& daero = dec.aero.emplace();
  daero.cap = ReadTable2(deck, "u", "CCAP", mach_p, alpha_p);
  daero.cnp = ReadTable2(deck, "v", "CCNP", mach_p, alpha_p);
  daero.cmp = ReadTable2(deck, "w", "CCMP", mach_p, alpha_p);

  std::vector<const Card*> cards;
  const std::vector<double> ps = ReadArray(deck, "x", "PS", 1, &cards);
  const std::vector<double> pt = ReadArray(deck, "x", "PT", 1, &cards);
  const std::vector<double> epl = ReadArray(deck, "x", "EPL", 1, &cards);
  const std::vector<double> ept = ReadArray(deck, "x", "EPT", 1, &cards);
  CheckLoadStrain(deck, ps, "PS", *cards[0], epl, "EPL", *cards[2]);
  CheckLoadStrain(deck, pt, "PT", *cards[1], ept, "EPT", *cards[3]);
  std::copy(ps.begin(), ps.end(), dec.tether.ps.begin());
  std::copy(pt.begin(), pt.end(), dec.tether.pt.begin());
  std::copy(epl.begin(), epl.end(), dec.tether.epl.begin());
  std::copy(ept.begin(), ept.end(), dec.tether.ept.begin());
}

/// Items y–nn of one case into `c` (boundary units).
void ReadCaseItems(Deck& deck, Case& c) {
  Case::Decelerator& dec = *c.decelerator;
  ReadScalars(deck, "y", {"X", "Y", "Z", "V", "GAME", "CHIE", "EPSI", "ETA1"}, c);
  const CardValues z = ReadScalars(deck, "z", {"WT", "IXB", "IYB", "IZB", "IXYB", "IXZB", "IYZB"}, c);
  if (const auto broken = CheckForebodyInertia(c.forebody)) {
    deck.Fail(*z.card, "z", z.FieldOf(broken->field), Said(*broken));
  }
  const CardValues aa =
      ReadScalars(deck, "aa", {"S", "D", "XBAR", "YBAR", "ZBAR", "OPPRIN", "OPPLOT", "OPOS"}, c);
  c.print_tables = aa.Option("OPPRIN");
  c.plot = aa.Option("OPPLOT");
  c.forebody.general = aa.Option("OPOS");
  if (const auto broken = CheckSimplifiedForebody(c.forebody, kDeckOptions)) {
    deck.Fail(*aa.card, "aa", aa.FieldOf(broken->field), Said(*broken));
  }
  ReadScalars(deck, "bb", {"PSIE", "THEE", "PHIE", "OMXBE", "OMYBE", "OMZBE"}, c);
  const CardValues cc = ReadScalars(deck, "cc", {"A", "B", "C", "OPAM", "OMETRC"}, c);
  dec.body.added_mass = cc.Option("OPAM");
  c.units = cc.Option("OMETRC") ? units::UnitSystem::kMetric : units::UnitSystem::kEnglish;
  ReadScalars(deck, "dd", {"PSIPE", "THEPE", "PSIPDE", "THEPDE", "VP", "GAMPE", "CHIPE"}, c);
  const CardValues ee = ReadScalars(deck, "ee", {"LS", "LTO", "DLTO", "NS", "NT", "DP", "CCRIT"}, c);
  if (const auto broken = CheckLineLength(dec.body)) {
    deck.Fail(*ee.card, "ee", ee.FieldOf(broken->field), Said(*broken));
  }
  const CardValues ff = ReadScalars(
      deck, "ff", {"AMAX1", "AMAX2", "DSX1", "DSX2", "AMAY1", "AMAY2", "DSY1", "DSY2"}, c);
  if (const auto broken = CheckAddedMassFit(dec.body, kDeckOptions)) {
    deck.Fail(*ff.card, "ff", ff.FieldOf(broken->field), Said(*broken));
  }
  const CardValues gg = ReadScalars(deck, "gg", {"WTC", "WTL", "OPSP", "OPDT"}, c);
  dec.inflation.automatic = gg.Option("OPSP");
  c.control.automatic_step = gg.Option("OPDT");
  if (dec.inflation.automatic) {
    ReadScalars(deck, "hh", {"TR0", "TR1", "TR2", "TR3"}, c);
    ReadScalars(deck, "jj", {"SPR0", "SPR1", "SPR2", "SPR3", "PCT01", "PCT02", "PCT03", "POROS"}, c);
  } else {
    std::vector<const Card*> cards;
    const std::vector<double> ttip = ReadArray(deck, "kk", "TTIP", 2, &cards);
    const std::vector<double> ssp = ReadArray(deck, "kk", "SSP", 2, &cards);
    const std::vector<double> used = UsedAxis(deck, "kk", "TTIP", ttip,
                                              {cards[0], cards[1]}, 0, "");
    for (std::size_t j = 0; j < kInflationNodes; ++j) {
      const Card& card = *cards[2 + j / kFieldsPerCard];
      if (ssp[j] < 0) deck.Fail(card, "kk", j % kFieldsPerCard, Index1("SSP", j) + " = " + FormatNumber(ssp[j]) + " must not be negative");
      if (j >= used.size() && ssp[j] != 0.0) {
        deck.Fail(card, "kk", j % kFieldsPerCard,
                  Index1("SSP", j) + " = " + FormatNumber(ssp[j]) + " lies beyond the " +
                      std::to_string(used.size()) + " used TTIP entries and must be zero (padding)");
      }
      dec.inflation.ttip[j] = ttip[j];
      dec.inflation.ssp[j] = ssp[j];
    }
  }
  const CardValues step =
      c.control.automatic_step
          ? ReadScalars(deck, "ll", {"GLOAD", "FSULT", "AERATO", "TO", "DTP1", "TTT", "HHH"}, c)
          : ReadScalars(deck, "mm", {"DT1", "TO", "DTP1", "TTT", "HHH"}, c);
  const std::string_view step_item = c.control.automatic_step ? "ll" : "mm";
  if (const auto broken = CheckRunInterval(c.control)) {
    deck.Fail(*step.card, step_item, step.FieldOf(broken->field), Said(*broken));
  }
  const Card& com = deck.Next("nn");
  std::string_view title = com.text;
  while (!title.empty() && title.back() == ' ') title.remove_suffix(1);
  c.title = std::string(title);
}

// ---- writing ---------------------------------------------------------------------------

/// Compacts a printf %g/%f result for a card: "0.5" → ".5", "1e-06" → "1.E-6", "2" → "2.".
std::string Compact(std::string s) {
  std::string exponent;
  const std::size_t e = s.find_first_of("eE");
  if (e != std::string::npos) {
    std::string_view ex = std::string_view(s).substr(e + 1);
    std::string sign;
    if (!ex.empty() && (ex.front() == '+' || ex.front() == '-')) {
      if (ex.front() == '-') sign = "-";
      ex.remove_prefix(1);
    }
    while (ex.size() > 1 && ex.front() == '0') ex.remove_prefix(1);
    exponent = "E" + sign + std::string(ex);
    s.resize(e);
  }
  if (s.find('.') == std::string::npos) s += '.';
  if (s.rfind("0.", 0) == 0 && s.size() > 2) s.erase(0, 1);
  if (s.rfind("-0.", 0) == 0 && s.size() > 3) s.erase(1, 1);
  return s + exponent;
}

double ParseBack(const std::string& s) {
  double v = 0;
  std::string why;
  ParseFortranReal(s, &v, &why);
  return v;
}

/// Every spelling a field may hold of the number printf's "%e" text `scientific` gives
/// (sign, digits d.ddd, exponent), the shortest of them: with or without a '.', anywhere in
/// the digits, an exponent after E or as a bare sign ("1234567-20" = 1.234567E-14), or none.
/// Ties go to the first found: a '.' and an E before the bare forms.
std::string ShortestSpelling(std::string_view scientific) {
  const std::size_t e = scientific.find('e');
  const bool negative = scientific.front() == '-';
  std::string digits;
  for (char ch : scientific.substr(0, e)) {
    if (IsDigit(ch)) digits += ch;
  }
  // value = ±digits × 10^scale, digits without trailing zeros (they only lengthen a spelling)
  long scale = std::atol(scientific.data() + e + 1) - static_cast<long>(digits.size()) + 1;
  while (digits.size() > 1 && digits.back() == '0') {
    digits.pop_back();
    ++scale;
  }
  const std::string sign = negative ? "-" : "";
  const long n = static_cast<long>(digits.size());
  std::string best;
  const auto consider = [&best](std::string text) {
    if (best.empty() || text.size() < best.size()) best = std::move(text);
  };
  if (scale >= 0) {  // a whole number: its digits, then zeros, no '.'
    consider(sign + digits + std::string(static_cast<std::size_t>(scale), '0'));
  } else if (n + scale > 0) {
    const std::size_t point = static_cast<std::size_t>(n + scale);
    consider(sign + digits.substr(0, point) + "." + digits.substr(point));
  } else {
    consider(sign + "." + std::string(static_cast<std::size_t>(-(n + scale)), '0') + digits);
  }
  // digits[0, k) before a '.' (or all of them with no '.'), then the exponent x
  for (long k = 0; k <= n; ++k) {
    for (bool point : {true, false}) {
      if (!point && k < n) continue;
      const long x = scale + (n - k);
      if (x == 0) continue;  // the fixed spellings above
      const std::string mantissa =
          sign + digits.substr(0, static_cast<std::size_t>(k)) + (point ? "." : "") +
          digits.substr(static_cast<std::size_t>(k));
      const std::string magnitude = std::to_string(x < 0 ? -x : x);
      consider(mantissa + "E" + (x < 0 ? "-" : "") + magnitude);
      consider(mantissa + (x < 0 ? "-" : "+") + magnitude);
    }
  }
  return best;
}

std::string FieldText(double v) {
  std::string s = FormatFortranReal(v);
  return std::string(kFieldWidth - std::min(kFieldWidth, s.size()), ' ') + s;
}

/// Writes `values` on cards of 8 fields; entries from `explicit_count` on are padding and
/// written blank when zero.
void AddCards(std::ostringstream& out, const std::vector<double>& values, std::size_t slots,
              std::size_t explicit_count) {
  for (std::size_t start = 0; start < slots; start += kFieldsPerCard) {
    std::string line;
    for (std::size_t j = start; j < start + kFieldsPerCard && j < slots; ++j) {
      const double v = j < values.size() ? values[j] : 0.0;
      line += (j >= explicit_count && v == 0.0) ? std::string(kFieldWidth, ' ') : FieldText(v);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  }
}

void AddCard(std::ostringstream& out, const std::vector<double>& values) {
  AddCards(out, values, values.size(), values.size());
}

std::size_t AlphaSlots(std::size_t n, std::string_view name) {
  if (n <= 8) return 8;
  if (n <= 16) return 16;
  throw InputError("deck writer: " + std::string(name) + " has " + std::to_string(n) +
                   " entries; a deck holds at most 16");
}

void CheckAxisSize(std::size_t n, std::size_t max, std::string_view name) {
  if (n < 2 || n > max) {
    throw InputError("deck writer: " + std::string(name) + " has " + std::to_string(n) +
                     " entries; a deck holds 2 to " + std::to_string(max));
  }
}

void WriteTable3(std::ostringstream& out, const Table3& t, std::size_t alpha_slots) {
  for (std::size_t k = 0; k < t.mach.size(); ++k) {
    for (std::size_t i = 0; i < t.roll.size(); ++i) {
      std::vector<double> row;
      for (std::size_t j = 0; j < t.alpha.size(); ++j) row.push_back(t.at(i, j, k));
      AddCards(out, row, alpha_slots, row.size());
    }
  }
}

void WriteTable2(std::ostringstream& out, const Table2& t) {
  for (std::size_t j = 0; j < t.alpha.size(); ++j) {
    std::vector<double> row;
    for (std::size_t i = 0; i < t.mach.size(); ++i) row.push_back(t.at(i, j));
    AddCards(out, row, kFieldsPerCard, row.size());
  }
}

bool SameTable(const Table3& a, const Table3& b) {
  return a.roll == b.roll && a.alpha == b.alpha && a.mach == b.mach && a.values == b.values;
}
bool SameTable(const Table2& a, const Table2& b) {
  return a.mach == b.mach && a.alpha == b.alpha && a.values == b.values;
}

/// Items a–x of two cases (boundary units) are the same.
bool SameTables(const Case& a, const Case& b) {
  const ForebodyAeroData& x = *a.forebody_aero;
  const ForebodyAeroData& y = *b.forebody_aero;
  const DeceleratorAeroData& p = *a.decelerator->aero;
  const DeceleratorAeroData& q = *b.decelerator->aero;
  const TetherData& s = a.decelerator->tether;
  const TetherData& t = b.decelerator->tether;
  return x.symmetric == y.symmetric && x.tabulated_damping == y.tabulated_damping &&
         SameTable(x.ca, y.ca) && SameTable(x.cn, y.cn) && SameTable(x.clm, y.clm) &&
         SameTable(x.cy, y.cy) && SameTable(x.cll, y.cll) && SameTable(x.cln, y.cln) &&
         x.cllp == y.cllp && x.clmq == y.clmq && x.clnr == y.clnr &&
         SameTable(x.cllp_table, y.cllp_table) && SameTable(x.clmq_table, y.clmq_table) &&
         SameTable(x.clnr_table, y.clnr_table) && SameTable(p.cap, q.cap) &&
         SameTable(p.cnp, q.cnp) && SameTable(p.cmp, q.cmp) && s.ps == t.ps && s.pt == t.pt &&
         s.epl == t.epl && s.ept == t.ept;
}

void CheckDeckable(const Case& c, std::size_t index) {
  const std::string which = "deck writer: case " + std::to_string(index + 1) + " (" + c.title + ")";
  if (c.bodies.forebody) {
    throw InputError(which + " gives the forebody directly (forebody.mass, inertia, cg, attachment); "
                             "a deck describes it by WT, IXB … XBAR … A, B, C (items z, aa, cc)");
  }
  if (c.bodies.decelerator) {
    throw InputError(which + " gives the decelerator directly (decelerator.mass, inertia, attachment, "
                             "drag_area); a deck describes it by its canopy and lines (items ee–kk)");
  }
  if (c.gravity.law != GravityData::Law::kInverseSquare) {
    throw InputError(which + " has environment.gravity = \"" +
                     (c.gravity.law == GravityData::Law::kConstant ? "constant" : "table") +
                     "\"; a deck always has the 1974 inverse-square gravity");
  }
  if (!c.decelerator) throw InputError(which + " has no decelerator; a deck always describes one");
  if (!c.forebody_aero) throw InputError(which + " has no forebody aerodynamic tables; a deck always has them");
  if (!c.decelerator->aero) throw InputError(which + " has no decelerator aerodynamic tables; a deck always has them");
  if (c.decelerator->tether.constant) {
    throw InputError(which + " has a constant-stiffness tether (KS, CS); a deck gives load–strain arrays");
  }
  if (const std::string why = CheckTitle(c.title); !why.empty()) {
    throw InputError(which + ": the title " + why);
  }
  if (const std::string key = EnvironmentKeyNotInDeck(c); !key.empty()) {
    throw InputError(which + " has " + key + "; a 1974 deck has the 1962 atmosphere and no wind");
  }
}

std::vector<double> Values(Case& c, std::initializer_list<std::string_view> names) {
  std::vector<double> v;
  for (std::string_view name : names) v.push_back(*FindScalarField(name)->ref(c));
  return v;
}

void WriteTablesItems(std::ostringstream& out, Case& c) {
  const ForebodyAeroData& a = *c.forebody_aero;
  const Table3& cf = a.ca;
  CheckAxisSize(cf.roll.size(), kMaxAxisEntries, "PPHIE");
  CheckAxisSize(cf.mach.size(), kMaxAxisEntries, "AAM");
  const std::size_t slots_f = AlphaSlots(cf.alpha.size(), "AALPFE");
  const std::size_t slots_m = AlphaSlots(a.clm.alpha.size(), "AALPME");
  double roll_d = 2, mach_d = 2;  // AIPHID, AKAMD are unused with OPDA = 0: the minimum
  if (a.tabulated_damping) {
    roll_d = static_cast<double>(a.cllp_table.roll.size());
    mach_d = static_cast<double>(a.cllp_table.mach.size());
    CheckAxisSize(a.cllp_table.roll.size(), kMaxAxisEntries, "PPHIDE");
    CheckAxisSize(a.cllp_table.mach.size(), kMaxAxisEntries, "AAMD");
    CheckAxisSize(a.cllp_table.alpha.size(), kDampingAlphaSlots, "AALPDE");
  }
  AddCard(out, {static_cast<double>(cf.roll.size()), roll_d, static_cast<double>(slots_f),
                static_cast<double>(slots_m), static_cast<double>(cf.mach.size()), mach_d,
                a.symmetric ? 1.0 : 0.0, a.tabulated_damping ? 1.0 : 0.0});
  AddCards(out, cf.roll, kFieldsPerCard, cf.roll.size());
  AddCards(out, cf.alpha, slots_f, cf.alpha.size());
  AddCards(out, a.clm.alpha, slots_m, a.clm.alpha.size());
  AddCards(out, cf.mach, kFieldsPerCard, cf.mach.size());
  WriteTable3(out, a.ca, slots_f);
  WriteTable3(out, a.cn, slots_f);
  WriteTable3(out, a.clm, slots_m);
  if (!a.symmetric) {
    WriteTable3(out, a.cy, slots_f);
    WriteTable3(out, a.cll, slots_m);
    WriteTable3(out, a.cln, slots_m);
  }
  if (!a.tabulated_damping) {
    AddCard(out, Values(c, {"CLLP", "CLMQ", "CLNR"}));
  } else {
    const Table3& d = a.cllp_table;
    AddCards(out, d.roll, kFieldsPerCard, d.roll.size());
    AddCards(out, d.alpha, kFieldsPerCard, d.alpha.size());
    AddCards(out, d.mach, kFieldsPerCard, d.mach.size());
    WriteTable3(out, a.cllp_table, kDampingAlphaSlots);
    WriteTable3(out, a.clmq_table, kDampingAlphaSlots);
    WriteTable3(out, a.clnr_table, kDampingAlphaSlots);
  }
  const DeceleratorAeroData& p = *c.decelerator->aero;
  CheckAxisSize(p.cap.alpha.size(), kMaxAxisEntries, "AALPPE");
  CheckAxisSize(p.cap.mach.size(), kMaxAxisEntries, "AAMP");
  AddCards(out, p.cap.alpha, kFieldsPerCard, p.cap.alpha.size());
  AddCards(out, p.cap.mach, kFieldsPerCard, p.cap.mach.size());
  WriteTable2(out, p.cap);
  WriteTable2(out, p.cnp);
  WriteTable2(out, p.cmp);
  const TetherData& t = c.decelerator->tether;
  AddCard(out, {t.ps.begin(), t.ps.end()});
  AddCard(out, {t.pt.begin(), t.pt.end()});
  AddCard(out, {t.epl.begin(), t.epl.end()});
  AddCard(out, {t.ept.begin(), t.ept.end()});
}

void WriteCaseItems(std::ostringstream& out, Case& c) {
  const Case::Decelerator& d = *c.decelerator;
  auto opt = [](bool b) { return b ? 1.0 : 0.0; };
  AddCard(out, Values(c, {"X", "Y", "Z", "V", "GAME", "CHIE", "EPSI", "ETA1"}));
  AddCard(out, Values(c, {"WT", "IXB", "IYB", "IZB", "IXYB", "IXZB", "IYZB"}));
  std::vector<double> aa = Values(c, {"S", "D", "XBAR", "YBAR", "ZBAR"});
  aa.insert(aa.end(), {opt(c.print_tables), opt(c.plot), opt(c.forebody.general)});
  AddCard(out, aa);
  AddCard(out, Values(c, {"PSIE", "THEE", "PHIE", "OMXBE", "OMYBE", "OMZBE"}));
  std::vector<double> cc = Values(c, {"A", "B", "C"});
  cc.insert(cc.end(), {opt(d.body.added_mass), opt(c.units == units::UnitSystem::kMetric)});
  AddCard(out, cc);
  AddCard(out, Values(c, {"PSIPE", "THEPE", "PSIPDE", "THEPDE", "VP", "GAMPE", "CHIPE"}));
  AddCard(out, Values(c, {"LS", "LTO", "DLTO", "NS", "NT", "DP", "CCRIT"}));
  AddCard(out, Values(c, {"AMAX1", "AMAX2", "DSX1", "DSX2", "AMAY1", "AMAY2", "DSY1", "DSY2"}));
  std::vector<double> gg = Values(c, {"WTC", "WTL"});
  gg.insert(gg.end(), {opt(d.inflation.automatic), opt(c.control.automatic_step)});
  AddCard(out, gg);
  if (d.inflation.automatic) {
    AddCard(out, Values(c, {"TR0", "TR1", "TR2", "TR3"}));
    AddCard(out, Values(c, {"SPR0", "SPR1", "SPR2", "SPR3", "PCT01", "PCT02", "PCT03", "POROS"}));
  } else {
    const std::vector<double> ttip(d.inflation.ttip.begin(), d.inflation.ttip.end());
    const std::size_t used = FirstNotIncreasing(ttip);
    AddCards(out, ttip, kInflationNodes, used);
    AddCards(out, {d.inflation.ssp.begin(), d.inflation.ssp.end()}, kInflationNodes, used);
  }
  if (c.control.automatic_step) {
    AddCard(out, Values(c, {"GLOAD", "FSULT", "AERATO", "TO", "DTP1", "TTT", "HHH"}));
  } else {
    AddCard(out, Values(c, {"DT1", "TO", "DTP1", "TTT", "HHH"}));
  }
  out << c.title << '\n';
}

}  // namespace

bool ParseFortranReal(std::string_view field, double* value, std::string* why) {
  const std::string_view s = Trim(field);
  *value = 0;
  if (s.empty()) return true;  // a blank field reads as zero
  std::string normal;
  std::size_t i = 0;
  if (s[i] == '+' || s[i] == '-') normal += s[i++];
  std::size_t digits = 0;
  while (i < s.size() && IsDigit(s[i])) { normal += s[i++]; ++digits; }
  if (i < s.size() && s[i] == '.') {
    normal += s[i++];
    while (i < s.size() && IsDigit(s[i])) { normal += s[i++]; ++digits; }
  }
  if (digits == 0) {
    *why = "is not a number";
    return false;
  }
  if (i < s.size()) {
    // Exponent: E, D (either case) with optional sign, or a bare sign ("1.5-3" = 1.5E-3).
    const char ch = s[i];
    std::string exponent;
    if (ch == 'E' || ch == 'e' || ch == 'D' || ch == 'd') ++i;
    else if (ch != '+' && ch != '-') {
      *why = s.find(' ') != std::string_view::npos ? "has an embedded blank (blanks are not zeros here)"
                                                   : "is not a number";
      return false;
    }
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) exponent += s[i++];
    std::size_t exp_digits = 0;
    while (i < s.size() && IsDigit(s[i])) { exponent += s[i++]; ++exp_digits; }
    if (exp_digits == 0 || i < s.size()) {
      *why = s.find(' ') != std::string_view::npos ? "has an embedded blank (blanks are not zeros here)"
                                                   : "is not a number";
      return false;
    }
    normal += "e" + exponent;
  }
  if (normal.front() == '+') normal.erase(0, 1);
  double parsed = 0;
  const auto result = std::from_chars(normal.data(), normal.data() + normal.size(), parsed);
  if (result.ec != std::errc() || !std::isfinite(parsed)) {
    *why = "is not a finite number";
    return false;
  }
  *value = parsed;
  return true;
}

std::string FormatFortranReal(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", kWrittenDigits, value);
  const double target = ParseBack(buffer);
  std::string best;
  for (int precision = 1; precision <= kWrittenDigits; ++precision) {
    char scientific[64];
    std::snprintf(scientific, sizeof scientific, "%.*e", precision - 1, target);
    const int exponent = std::atoi(std::strchr(scientific, 'e') + 1);
    // Fixed notation when it fits, else exponent notation.
    const int decimals = std::max(0, precision - 1 - exponent);
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, target);
    std::string text = Compact(buffer);
    if (text.size() > kFieldWidth) text = Compact(scientific);
    // Both are a column too wide for some numbers the reader takes from a field
    // ("1111111111", "-123456789", "1234567-20"): then the shortest spelling of the digits.
    if (text.size() > kFieldWidth) text = ShortestSpelling(scientific);
    if (text.size() > kFieldWidth) continue;  // these digits do not fit; fewer did
    best = text;
    if (ParseBack(text) == target) break;
  }
  return best;
}

std::vector<Case> ParseDeck(std::string_view text, const std::string& source) {
  Deck deck(text, source);
  Case base;
  ReadTables(deck, base);
  std::vector<Case> cases;
  do {
    Case c = base;
    ReadCaseItems(deck, c);
    ConvertCase(c, c.units, Direction::kToSi);
    cases.push_back(std::move(c));
  } while (!deck.Exhausted());
  return cases;
}

std::vector<Case> ReadDeckFile(const std::string& path) {
  return ParseDeck(ReadInputFile(path, "a deck"), path);
}

std::string WriteDeck(const std::vector<Case>& cases) {
  if (cases.empty()) throw InputError("deck writer: no cases to write");
  std::vector<Case> boundary;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    CheckDeckable(cases[i], i);
    Case c = cases[i];
    ConvertCase(c, c.units, Direction::kFromSi);
    if (i > 0 && !SameTables(boundary.front(), c)) {
      throw InputError("deck writer: case " + std::to_string(i + 1) +
                       " cannot be stacked after case 1: its items a–x (tables, damping constants, "
                       "load–strain arrays, in case units) differ; write it to its own deck");
    }
    boundary.push_back(std::move(c));
  }
  std::ostringstream out;
  WriteTablesItems(out, boundary.front());
  for (Case& c : boundary) WriteCaseItems(out, c);
  return out.str();
}

}  // namespace drogue::core::io
