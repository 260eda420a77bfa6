// Tests core/io/deck.h: F10.0 fields, the report's sample deck against its printed input
// listing, round trips, stacked cases and broken decks.
#include "core/io/deck.h"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/toml_case.h"
#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::Case;
using drogue::core::models::DeceleratorAeroData;
using drogue::core::models::ForebodyAeroData;
using drogue::core::models::InputError;
using drogue::core::models::Table3;
using drogue::core::models::TetherData;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

using units::Dimension;
using units::FromSi;
using units::UnitSystem;

/// English → SI → English multiplies and divides by the same factor: a few ulps.
constexpr double kRoundTripRel = 1e-13;

const std::string kSamplePath = std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck";

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

/// The sample deck with field `field` (1-based) of card `card` (1-based) replaced by `text`
/// (right-justified in 10 columns).
std::string WithField(int card, int field, const std::string& text) {
  std::vector<std::string> lines = Lines(ReadText(kSamplePath));
  std::string& line = lines.at(static_cast<std::size_t>(card - 1));
  line.resize(80, ' ');
  const std::size_t begin = static_cast<std::size_t>(field - 1) * 10;
  line.replace(begin, 10, std::string(10 - text.size(), ' ') + text);
  return Join(lines);
}

void ExpectError(const std::string& deck, std::initializer_list<const char*> parts) {
  try {
    ParseDeck(deck, "broken.deck");
    ADD_FAILURE() << "no error; expected one mentioning " << *parts.begin();
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const char* part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  }
}

double English(double si, Dimension d) { return FromSi(si, d, UnitSystem::kEnglish); }

// Card numbers of the sample deck (see docs/legacy-reconstruction.md).
constexpr int kCardAalpfe = 3, kCardCcaRow1b = 9, kCardEpl = 178, kCardY = 180, kCardZ = 181,
              kCardAa = 182, kCardEe = 186, kCardLl = 191;

TEST(FortranReal, F10Semantics) {
  double v = -1;
  std::string why;
  ASSERT_TRUE(ParseFortranReal("          ", &v, &why));
  EXPECT_EQ(v, 0.0);
  ASSERT_TRUE(ParseFortranReal("        15", &v, &why));  // no decimal point: still 15, no shift
  EXPECT_EQ(v, 15.0);
  ASSERT_TRUE(ParseFortranReal("  -.5     ", &v, &why));
  EXPECT_EQ(v, -0.5);
  ASSERT_TRUE(ParseFortranReal("    1.5E3 ", &v, &why));
  EXPECT_EQ(v, 1500.0);
  ASSERT_TRUE(ParseFortranReal("    1.5D+3", &v, &why));
  EXPECT_EQ(v, 1500.0);
  ASSERT_TRUE(ParseFortranReal("     1.5-3", &v, &why));  // bare-sign exponent
  EXPECT_EQ(v, 0.0015);
  ASSERT_TRUE(ParseFortranReal("     +2.e1", &v, &why));
  EXPECT_EQ(v, 20.0);
  EXPECT_FALSE(ParseFortranReal("abc", &v, &why));
  EXPECT_FALSE(ParseFortranReal(".", &v, &why));
  EXPECT_FALSE(ParseFortranReal("1 5", &v, &why));
  EXPECT_NE(why.find("embedded blank"), std::string::npos);
  EXPECT_FALSE(ParseFortranReal("1E999", &v, &why));
  EXPECT_FALSE(ParseFortranReal("NaN", &v, &why));
  EXPECT_FALSE(ParseFortranReal("1.5E", &v, &why));
}

TEST(FortranReal, WritesShortestTextThatFits) {
  EXPECT_EQ(FormatFortranReal(143300.0), "143300.");
  EXPECT_EQ(FormatFortranReal(0.0000061), ".0000061");
  EXPECT_EQ(FormatFortranReal(-2.0), "-2.");
  EXPECT_EQ(FormatFortranReal(0.0), "0.");
  EXPECT_EQ(FormatFortranReal(2290.203), "2290.203");
  EXPECT_EQ(FormatFortranReal(1e20), "1.E20");
  EXPECT_EQ(FormatFortranReal(-1.5e-12), "-1.5E-12");
  for (double v : {1.0 / 3.0, -123456.789e7, 6.02214076e23, 1.96, 0.1 + 0.2}) {
    const std::string s = FormatFortranReal(v);
    EXPECT_LE(s.size(), 10u) << s;
    double back = 0;
    std::string why;
    ASSERT_TRUE(ParseFortranReal(s, &back, &why)) << s;
    // Lossy only where 10 columns cannot hold the digits; the worst case, a negative number
    // with a negative two-digit exponent ("-1.235E-12"), keeps 4 significant digits.
    constexpr double kTenColumnRel = 5e-4;
    EXPECT_NEAR(back, v, std::abs(v) * kTenColumnRel) << s;
  }
}

TEST(FortranReal, WritesTheNumbersThatFillTheFieldExactly) {
  // The usual spellings need an 11th column here ("1111111111.", "-1.23456789E8",
  // "1.234567E-14"); the writer used to fall back to fewer digits ("1.11111E9").
  EXPECT_EQ(FormatFortranReal(1111111111.0), "1111111111");
  EXPECT_EQ(FormatFortranReal(-123456789.0), "-123456789");
  EXPECT_EQ(FormatFortranReal(1234567800.0), "1234567800");
  EXPECT_EQ(FormatFortranReal(1.234567e-14), "1234567-20");
  EXPECT_EQ(FormatFortranReal(-1.23456e-14), "-123456-19");
}

/// Every text a 10-column field can hold, by shape: an optional sign, digits, an optional
/// '.', digits, an optional exponent (E, e, D, d or a bare sign; its own sign; digits).
/// Each shape is filled with all 9s, all 1s and seeded random digits.
std::vector<std::string> FieldTexts() {
  std::vector<std::string> texts;
  std::mt19937 random(20261215);
  std::uniform_int_distribution<int> digit(0, 9);
  const auto digits = [&](int n, int fill) {
    std::string d;
    for (int i = 0; i < n; ++i) d += static_cast<char>('0' + (fill >= 0 ? fill : digit(random)));
    return d;
  };
  const std::vector<std::string> signs = {"", "+", "-"};
  const std::vector<std::string> markers = {"", "E", "e", "D", "d", "E+", "E-", "+", "-"};
  for (const std::string& sign : signs) {
    for (int before = 0; before <= 10; ++before) {
      for (int point = 0; point <= 1; ++point) {
        for (int after = 0; after <= (point ? 10 : 0); ++after) {
          if (before + after == 0) continue;
          for (const std::string& marker : markers) {
            for (int exp_digits = marker.empty() ? 0 : 1; exp_digits <= (marker.empty() ? 0 : 3);
                 ++exp_digits) {
              const std::size_t size = sign.size() + static_cast<std::size_t>(before + point + after) +
                                       marker.size() + static_cast<std::size_t>(exp_digits);
              if (size > 10) continue;
              for (int fill : {9, 1, -1, -1, -1}) {
                texts.push_back(sign + digits(before, fill) + (point ? "." : "") +
                                digits(after, fill) + marker + digits(exp_digits, fill));
              }
            }
          }
        }
      }
    }
  }
  return texts;
}

TEST(FortranReal, EveryNumberAFieldHoldsIsWrittenBackExactly) {
  std::size_t accepted = 0;
  for (const std::string& text : FieldTexts()) {
    double v = 0;
    std::string why;
    if (!ParseFortranReal(text, &v, &why)) continue;  // e.g. "9E999": not finite
    ++accepted;
    const std::string written = FormatFortranReal(v);
    EXPECT_LE(written.size(), 10u) << text << " → " << written;
    double back = 0;
    ASSERT_TRUE(ParseFortranReal(written, &back, &why)) << text << " → " << written;
    EXPECT_TRUE(back == v && std::signbit(back) == std::signbit(v))
        << text << " → " << written << " → " << back;
  }
  EXPECT_GT(accepted, 5000u);  // the shapes above (~9 200 accepted), not a handful
}

TEST(DeckWriter, FieldsThatFillTenColumnsReadBackTheSame) {
  // The deck fuzzer's finding (tests/fuzz/corpus/deck/ten_digit_whole_number.deck): a table
  // value 1111111111 came back as 1.11111E9.
  const std::vector<std::string> fields = {"1111111111", "-123456789", "1234567-20"};
  for (const std::string& field : fields) {
    const std::vector<Case> cases = ParseDeck(WithField(52, 3, field), "wide_field.deck");
    const std::vector<Case> back = ParseDeck(WriteDeck(cases), "written.deck");
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(WriteTomlCase(back[0]).toml, WriteTomlCase(cases[0]).toml) << field;
  }
}

TEST(SampleDeck, OneEnglishCaseWithTheTitle) {
  const std::vector<Case> cases = ReadDeckFile(kSamplePath);
  ASSERT_EQ(cases.size(), 1u);
  const Case& c = cases[0];
  EXPECT_EQ(c.title, "54-FT. DROGUE DEPLOYMENT");
  EXPECT_EQ(c.units, UnitSystem::kEnglish);
  EXPECT_TRUE(c.print_tables);     // OPPRIN 1.
  EXPECT_FALSE(c.plot);            // OPPLOT 0.
  EXPECT_TRUE(c.forebody.general); // OPOS 1.
  ASSERT_TRUE(c.forebody_aero.has_value());
  ASSERT_TRUE(c.decelerator.has_value());
  EXPECT_FALSE(c.forebody_aero->symmetric);          // OPSYM 0.
  EXPECT_FALSE(c.forebody_aero->tabulated_damping);  // OPDA 0.
  EXPECT_TRUE(c.decelerator->body.added_mass);       // OPAM 1.
  EXPECT_TRUE(c.decelerator->inflation.automatic);   // OPSP 1.
  EXPECT_TRUE(c.control.automatic_step);             // OPDT 1.
}

// The printed header lines 2–8 of the sample output (seed lines 3870–3888).
TEST(SampleDeck, MatchesThePrintedInputListing) {
  const Case c = ReadDeckFile(kSamplePath).at(0);
  const auto& fb = c.forebody;
  struct Row { const char* name; double si; Dimension d; double printed; };
  const Case::Decelerator& d = *c.decelerator;
  const Row rows[] = {
      {"IXB", fb.ixb, Dimension::kInertia, 171149.0},
      {"IYB", fb.iyb, Dimension::kInertia, 8539000.0},
      {"IZB", fb.izb, Dimension::kInertia, 8539000.0},
      {"XBAR", fb.p_BoBcm_B[0], Dimension::kLength, -2.0},
      {"S", fb.ref_area, Dimension::kArea, 116.26},
      {"D", fb.ref_length, Dimension::kLength, 12.167},
      // Printed echo (OCR) reads 143300; the printed FZ, FREQP and accelerations give 163300.
      {"WT", fb.weight, Dimension::kForce, 163300.0},
      {"A", fb.p_BoBt_B[0], Dimension::kLength, 83.8},
      {"LTO", d.tether.lto, Dimension::kLength, 6.5},
      {"LS", d.body.ls, Dimension::kLength, 100.0},
      {"AMAX1", d.body.amax1, Dimension::kMass, 660.0},
      {"AMAX2", d.body.amax2, Dimension::kMass, 16.5},
      {"AMAY1", d.body.amay1, Dimension::kMass, 720.0},
      {"AMAY2", d.body.amay2, Dimension::kMass, 11.5},
      {"NT", d.tether.nt, Dimension::kNone, 3.0},
      {"NS", d.body.ns, Dimension::kNone, 56.0},
      {"DSX1", d.body.dsx1, Dimension::kLength, 150.0},
      {"DSX2", d.body.dsx2, Dimension::kLength, 43.0},
      {"DSY1", d.body.dsy1, Dimension::kLength, 210.0},
      {"DSY2", d.body.dsy2, Dimension::kLength, 52.0},
      {"DLTO", d.tether.dlto, Dimension::kLength, 0.01},
      {"DP", d.body.dp, Dimension::kLength, 54.0},
      {"WTC", d.body.wtc, Dimension::kForce, 219.0},
      {"WTL", d.body.wtl, Dimension::kForce, 651.0},
      {"VP", c.initial.vp, Dimension::kVelocity, 552.303},
      {"CHIPE", c.initial.chi_p, Dimension::kAngle, 0.0},
      {"GLOAD", c.control.gload, Dimension::kNone, 3.0},
      {"FSULT", c.control.fsult, Dimension::kNone, 3.0},
      {"AERATO", c.control.aerato, Dimension::kNone, 1.0},
      {"POROS", d.inflation.poros, Dimension::kNone, 0.1},
      {"PCT01", d.inflation.pct0[0], Dimension::kNone, 0.1},
      {"TO", c.control.t0, Dimension::kTime, 0.0},
      {"TTT", c.control.ttt, Dimension::kTime, 5.0},
      {"HHH", c.control.hhh, Dimension::kLength, 10000.0},
      {"ETA1", c.control.eta1, Dimension::kNone, 0.00061},
      {"TR1", d.inflation.tr[1], Dimension::kTime, 13.0},
      {"TR2", d.inflation.tr[2], Dimension::kTime, 100.0},
      {"TR3", d.inflation.tr[3], Dimension::kTime, 100.0},
      {"SPR0", d.inflation.spr[0], Dimension::kArea, 8.0},
      {"SPR1", d.inflation.spr[1], Dimension::kArea, 1879.1},
      {"SPR2", d.inflation.spr[2], Dimension::kArea, 2290.203},
  };
  for (const Row& r : rows) {
    EXPECT_NEAR(English(r.si, r.d), r.printed, std::abs(r.printed) * kRoundTripRel + 1e-15) << r.name;
  }
  // Reconstructed (not printed as such): docs/legacy-reconstruction.md.
  EXPECT_DOUBLE_EQ(d.tether.ccrit, 0.06);     // printed .000; nomenclature 0.06 (flagged)
  EXPECT_DOUBLE_EQ(c.control.epsi, 0.0000061); // printed ".0000084" (OCR)
  EXPECT_NEAR(English(c.initial.p_IBo_I[2], Dimension::kLength), 19000.0, 19000.0 * kRoundTripRel);
  EXPECT_NEAR(English(c.initial.v, Dimension::kVelocity), 553.0, 553.0 * kRoundTripRel);
  EXPECT_NEAR(c.initial.gam * units::kDegreePerRadian, -85.0, 85.0 * kRoundTripRel);
  EXPECT_NEAR(c.initial.theta * units::kDegreePerRadian, 5.0, 5.0 * kRoundTripRel);
  EXPECT_NEAR(c.initial.w_IB_B[1] * units::kDegreePerRadian, -1.0, kRoundTripRel);
  EXPECT_NEAR(c.initial.theta_p * units::kDegreePerRadian, 275.0, 275.0 * kRoundTripRel);
  EXPECT_NEAR(c.initial.gam_p * units::kDegreePerRadian, -85.0, 85.0 * kRoundTripRel);
  // Load–strain arrays (printed lines 9–12).
  EXPECT_NEAR(English(d.tether.ps[7], Dimension::kForce), 12900.0, 12900.0 * kRoundTripRel);
  EXPECT_NEAR(English(d.tether.pt[7], Dimension::kForce), 200000.0, 200000.0 * kRoundTripRel);
  EXPECT_DOUBLE_EQ(d.tether.epl[7], 0.18);
  EXPECT_DOUBLE_EQ(d.tether.ept[7], 0.137);
}

TEST(SampleDeck, AerodynamicTablesHaveTheUsedAxes) {
  const Case c = ReadDeckFile(kSamplePath).at(0);
  const ForebodyAeroData& a = *c.forebody_aero;
  ASSERT_EQ(a.ca.roll.size(), 2u);
  EXPECT_NEAR(a.ca.roll[1], 2 * units::kPi, 1e-15);
  ASSERT_EQ(a.ca.alpha.size(), 11u);  // AJALPF = 16 slots, 11 used
  ASSERT_EQ(a.clm.alpha.size(), 11u);
  ASSERT_EQ(a.ca.mach.size(), 6u);
  EXPECT_DOUBLE_EQ(a.ca.mach[5], 1.96);
  EXPECT_NEAR(a.ca.alpha[10] * units::kDegreePerRadian, 180.0, 1e-12);
  ASSERT_EQ(a.cy.values.size(), 2u * 11u * 6u);
  EXPECT_DOUBLE_EQ(a.ca.at(0, 6, 2), -0.1);   // Mach .6, 95°: lost in the OCR, reconstructed
  EXPECT_DOUBLE_EQ(a.ca.at(1, 6, 2), -0.1);   // roll 360° = roll 0°
  EXPECT_DOUBLE_EQ(a.cn.at(0, 5, 4), 21.0);   // Mach 1.2, 90°
  EXPECT_DOUBLE_EQ(a.clm.at(1, 9, 3), -3.3);  // Mach .9, 150°
  const DeceleratorAeroData& p = *c.decelerator->aero;
  ASSERT_EQ(p.cap.alpha.size(), 7u);  // AALPPE: 7 increasing entries → 7 cards per table
  ASSERT_EQ(p.cap.mach.size(), 2u);
  EXPECT_DOUBLE_EQ(p.cap.at(1, 6), -0.55);
  EXPECT_DOUBLE_EQ(p.cnp.at(0, 3), 1.0);
  EXPECT_DOUBLE_EQ(p.cmp.at(1, 2), -0.32);
}

/// Bilinear interpolation in (α, Mach) at roll index 0, as the 1974 INTERP does.
double Interp(const Table3& t, double alpha, double mach) {
  auto seg = [](const std::vector<double>& x, double v) {
    std::size_t i = 0;
    while (i + 2 < x.size() && v > x[i + 1]) ++i;
    return std::pair<std::size_t, double>{i, (v - x[i]) / (x[i + 1] - x[i])};
  };
  // Plain variables, not structured bindings: a lambda may capture those only from C++20.
  std::size_t j = 0, k = 0;
  double fa = 0, fm = 0;
  std::tie(j, fa) = seg(t.alpha, alpha);
  std::tie(k, fm) = seg(t.mach, mach);
  auto at_mach = [&](std::size_t kk) { return t.at(0, j, kk) * (1 - fa) + t.at(0, j + 1, kk) * fa; };
  return at_mach(k) * (1 - fm) + at_mach(k + 1) * fm;
}

// Evidence for the reconstructed CA(Mach .6) row: the printed T = 0.42 … 0.47 rows give
// (ALPE, CN, CA, CLM); the Mach number is recovered from CN (AM prints 3 digits only).
TEST(SampleDeck, ReconstructedAxialRowReproducesPrintedCoefficients) {
  const Case c = ReadDeckFile(kSamplePath).at(0);
  const ForebodyAeroData& a = *c.forebody_aero;
  struct Printed { double alpe, cn, ca, clm; };
  const Printed rows[] = {{92.710, 8.749, .049, 4.123}, {92.876, 8.739, .043, 4.041},
                          {93.051, 8.728, .036, 3.954}, {93.235, 8.716, .029, 3.863},
                          {93.429, 8.704, .021, 3.767}, {93.632, 8.692, .014, 3.666}};
  // Printed to 3 decimals: ±0.0005, plus the Mach recovered from a 3-decimal CN.
  constexpr double kPrintedCoefficientTol = 0.0015;
  for (const Printed& r : rows) {
    const double alpha = r.alpe * units::kRadianPerDegree;
    double lo = 0.4, hi = 0.6;  // bisection on Mach for CN
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (Interp(a.cn, alpha, mid) < r.cn ? lo : hi) = mid;
    }
    const double mach = 0.5 * (lo + hi);
    EXPECT_NEAR(mach, 0.522, 0.002);  // printed AM .523 … .521
    EXPECT_NEAR(Interp(a.ca, alpha, mach), r.ca, kPrintedCoefficientTol) << r.alpe;
    EXPECT_NEAR(Interp(a.clm, alpha, mach), r.clm, kPrintedCoefficientTol) << r.alpe;
  }
}

TEST(SampleDeck, WriterReproducesTheDeckText) {
  const std::string text = ReadText(kSamplePath);
  EXPECT_EQ(WriteDeck(ParseDeck(text)), text);
}

std::string SecondCase() {
  // Items y–nn again: a different altitude, speed and title; OPDT = 0 with item mm.
  return "        0.        0.    25000.      600.      -80.        0.  .0000061    .00061\n"
         "   143300.   171149.  8539000.  8539000.        0.        0.        0.\n"
         "    116.26    12.167       -2.        0.        0.        0.        0.        1.\n"
         "        0.       10.        0.        0.        2.        0.\n"
         "      83.8        0.        0.        0.        0.\n"
         "        0.      280.        0.        0.      600.      -80.        0.\n"
         "      100.       6.5       .01       56.        3.       54.       .06\n"
         "      660.      16.5      150.       43.      720.      11.5      210.       52.\n"
         "      219.      651.        0.        0.\n"
         "        0.        .1        .2        .4\n"
         "\n"
         "        8.      100.     1000.     2000.\n"
         "\n"
         "       .01        0.        5.        2.     5000.\n"
         "SECOND CASE: STACKED AFTER THE SAMPLE\n";
}

TEST(StackedDeck, LaterCasesStartAtItemYAndReuseTheTables) {
  const std::string text = ReadText(kSamplePath) + SecondCase() + "\n\n";
  const std::vector<Case> cases = ParseDeck(text, "stacked.deck");
  ASSERT_EQ(cases.size(), 2u);
  const Case& second = cases[1];
  EXPECT_EQ(second.title, "SECOND CASE: STACKED AFTER THE SAMPLE");
  EXPECT_NEAR(English(second.initial.p_IBo_I[2], Dimension::kLength), 25000.0, 25000 * kRoundTripRel);
  EXPECT_FALSE(second.decelerator->inflation.automatic);
  EXPECT_FALSE(second.control.automatic_step);
  EXPECT_DOUBLE_EQ(second.control.dt1, 0.01);
  EXPECT_DOUBLE_EQ(second.decelerator->inflation.ttip[3], 0.4);
  EXPECT_NEAR(English(second.decelerator->inflation.ssp[3], Dimension::kArea), 2000.0, 2000 * kRoundTripRel);
  EXPECT_EQ(second.forebody_aero->ca.values, cases[0].forebody_aero->ca.values);
  EXPECT_EQ(second.decelerator->tether.pt, cases[0].decelerator->tether.pt);
  // And back: the writer stacks them again.
  EXPECT_EQ(ParseDeck(WriteDeck(cases)).size(), 2u);
}

TEST(StackedDeck, WriterRefusesCasesWithDifferentTables) {
  std::vector<Case> cases = ParseDeck(ReadText(kSamplePath) + SecondCase());
  cases[1].forebody_aero->cn.values[3] += 1.0;
  try {
    WriteDeck(cases);
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case 2 cannot be stacked"), std::string::npos) << e.what();
  }
}

TEST(DeckWriter, RefusesWhatADeckCannotSay) {
  Case c = ReadDeckFile(kSamplePath).at(0);
  c.decelerator->tether.constant = TetherData::Constant{1000.0, 10.0};
  EXPECT_THROW(WriteDeck({c}), InputError);
  c.decelerator.reset();
  EXPECT_THROW(WriteDeck({c}), InputError);
}

// ---- broken decks: each message names the card, item, variable and value -----------------

TEST(BrokenDeck, BadNumber) {
  ExpectError(WithField(kCardY, 4, "abc"), {"broken.deck", "card 180", "item y", "field 4 (V)", "'abc' is not a number"});
}
TEST(BrokenDeck, NaNIsNotANumber) {
  ExpectError(WithField(kCardZ, 2, "NaN"), {"card 181", "item z", "(IXB)", "'NaN' is not a number"});
}
TEST(BrokenDeck, EmbeddedBlank) {
  ExpectError(WithField(kCardZ, 1, "1433 00."), {"card 181", "item z", "(WT)", "embedded blank"});
}
TEST(BrokenDeck, ShortDeck) {
  std::vector<std::string> lines = Lines(ReadText(kSamplePath));
  lines.resize(kCardEe);
  ExpectError(Join(lines), {"deck ends at card 186 while reading item ff"});
}
TEST(BrokenDeck, ShortStackedCase) {
  std::vector<std::string> second = Lines(SecondCase());
  second.resize(3);
  ExpectError(ReadText(kSamplePath) + Join(second), {"deck ends at card 195 while reading item bb"});
}
TEST(BrokenDeck, ControlByteInTheTitle) {
  // Was accepted, and `drogue convert` wrote it into TOML unescaped (unreadable).
  std::string text = ReadText(kSamplePath);
  text.replace(text.find("54-FT."), 1, "\x01");
  ExpectError(text, {"column 1: byte 0x01; a card holds printable ASCII only"});
}
TEST(BrokenDeck, NonAsciiByteInAField) {
  std::string text = ReadText(kSamplePath);
  text.replace(text.find("   163300."), 1, "\xff");
  ExpectError(text, {"byte 0xFF"});
}
TEST(BrokenDeck, HugeNumber) {
  std::string text = ReadText(kSamplePath);
  text.replace(text.find("   163300."), 10, "    1.E300");
  ExpectError(text, {"(WT): '1.E300' is beyond ±10000000000"});
}
TEST(DeckWriter, RefusesATitleItCannotHold) {
  Case c = ReadDeckFile(kSamplePath).at(0);
  c.title = "TRAILING BLANK ";
  EXPECT_THROW(WriteDeck({c}), InputError);
  c.title = "NON-ASCII \xd0\x98";
  EXPECT_THROW(WriteDeck({c}), InputError);
}
TEST(BrokenDeck, EmptyDeck) { ExpectError("", {"deck ends at card 0 while reading item a"}); }
TEST(BrokenDeck, AlphaSlotsNot8Or16) {
  ExpectError(WithField(1, 3, "12."), {"card 1", "item a", "AJALPF = 12 must be 8 or 16"});
}
TEST(BrokenDeck, RollCountOutOfRange) {
  ExpectError(WithField(1, 1, "9."), {"card 1", "item a", "AIPHI = 9 must be a whole number from 2 to 8"});
}
TEST(BrokenDeck, NonMonotonicAxis) {
  ExpectError(WithField(kCardAalpfe, 5, "30."), {"card 3", "item c", "AALPFE not increasing at entry 5 (30 after 80)"});
}
TEST(BrokenDeck, AxisPaddingNotZero) {
  ExpectError(WithField(2, 3, "720."), {"card 2", "item b", "PPHIE(3) = 720", "AIPHI = 2"});
}
TEST(BrokenDeck, ZeroInsideAnAxis) {
  // AALPFE 0 30 60 80 85 90 95 100 | 0 150 180: the zero starts padding, 150 follows it.
  ExpectError(WithField(kCardAalpfe + 1, 1, "0."), {"item c", "AALPFE(10) = 150 follows the zero padding"});
}
TEST(BrokenDeck, TableValueBeyondTheUsedAxis) {
  ExpectError(WithField(kCardCcaRow1b, 4, ".5"), {"card 9", "item f", "CCA(1,12,1) = 0.5", "11 used AALPFE"});
}
TEST(BrokenDeck, NegativeWeight) {
  ExpectError(WithField(kCardZ, 1, "-5."), {"card 181", "item z", "WT = -5 must be positive"});
}
TEST(BrokenDeck, NegativeInertia) {
  ExpectError(WithField(kCardZ, 3, "-8539000."), {"item z", "IYB = -8539000 must be positive"});
}
// Issue 22 item 9: the 1974 items get the checks of a tensor given directly (one copy,
// core/models/inertia_check.h). IXB = 2e7 > IYB + IZB = 1.7078e7: no mass distribution.
TEST(BrokenDeck, InertiaBreaksTheTriangleInequality) {
  ExpectError(WithField(kCardZ, 2, "20000000."),
              {"card 181", "item z", "IXB = 20000000", "IYB = 8539000", "the largest exceeds the sum"});
}
// IXB·IZB − IXZB² = 171149·8539000 − 9e6² < 0: not positive definite, though every moment is.
TEST(BrokenDeck, InertiaNotPositiveDefinite) {
  ExpectError(WithField(kCardZ, 6, "9000000."),
              {"card 181", "item z", "IXZB = 9000000", "is not positive definite"});
}
TEST(BrokenDeck, OptionNotZeroOrOne) {
  ExpectError(WithField(kCardAa, 6, "2."), {"card 182", "item aa", "OPPRIN = 2 must be 0 or 1"});
}
TEST(BrokenDeck, SimplifiedEquationsWithOffsets) {
  ExpectError(WithField(kCardAa, 8, "0."), {"item aa", "OPOS = 0 but XBAR = -2"});
}
TEST(BrokenDeck, ValueInAnUnusedField) {
  ExpectError(WithField(kCardZ, 8, "5."), {"card 181", "item z", "field 8", "unexpected '5.'"});
}
TEST(BrokenDeck, StrainNotIncreasing) {
  ExpectError(WithField(kCardEpl, 5, ".05"), {"card 178", "item x", "EPL not increasing at entry 5 (0.05 after 0.089)"});
}
TEST(BrokenDeck, FractionalLineCount) {
  ExpectError(WithField(kCardEe, 4, "56.5"), {"card 186", "item ee", "NS = 56.5 must be a whole number"});
}
TEST(BrokenDeck, EndTimeBeforeStart) {
  ExpectError(WithField(kCardLl, 6, "0."), {"card 191", "item ll", "TTT = 0 must be greater than TO = 0"});
}
TEST(BrokenDeck, TabCharacter) {
  std::vector<std::string> lines = Lines(ReadText(kSamplePath));
  lines[kCardZ - 1] = "143300.\t171149.";
  ExpectError(Join(lines), {"card 181", "tab character"});
}

}  // namespace
}  // namespace drogue::core::io
