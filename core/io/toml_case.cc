#include "core/io/toml_case.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "core/models/error.h"
#include "core/io/case_fields.h"
#include "core/io/case_relations.h"
#include "core/io/input_file.h"
#include "core/io/toml_bodies.h"
#include "core/io/toml_case_parts.h"
#include "core/io/toml_gravity.h"
#include "core/io/toml_environment.h"
#include "core/io/toml_screen.h"
#include "core/io/toml_table.h"
#include "core/io/toml_parse.h"

using drogue::core::models::Case;
using drogue::core::models::DeceleratorAeroData;
using drogue::core::models::ForebodyAeroData;
using drogue::core::models::InflationData;
using drogue::core::models::InputError;
using drogue::core::models::Table2;
using drogue::core::models::Table3;
using drogue::core::models::TetherData;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;
using units::Dimension;
using units::UnitSystem;

constexpr std::size_t kLoadStrainEntries = 8;   // PS, PT, EPL, EPT
constexpr std::size_t kInflationNodes = 16;     // TTIP(16), SSP(16)
/// TOML's options are booleans.
constexpr OptionSpelling kTomlOptions{"true", "false"};

/// Fails at the key of `t` that a broken relation points at.
[[noreturn]] void FailAt(Table& t, const BrokenRelation& broken) {
  t.Fail(broken.field, broken.what, t.Get(broken.field));
}

/// Reads a scalar quantity of the field table into `c` (boundary units), with its check.
enum class Need { kRequired, kOptional, kForbidden };
void ReadScalar(Table& t, std::string_view name, Case& c, Need need, const std::string& reason = "") {
  const ScalarField& field = *FindScalarField(name);
  if (need == Need::kForbidden) {
    t.Forbid(name, reason);
    return;
  }
  const toml::node* node = need == Need::kRequired ? &t.Require(name) : t.Get(name);
  if (node == nullptr) return;
  const double v = t.ToNumber(name, *node);
  const std::string problem = CheckMessage(v, field.check);
  if (!problem.empty()) t.Fail(name, "= " + FormatNumber(v) + " " + problem, node);
  *field.ref(c) = v;
}

void ReadSectionScalars(Table& t, Section section, Case& c, const std::set<std::string_view>& skip) {
  for (const ScalarField& f : ScalarFields()) {
    if (f.section != section || skip.count(f.name) > 0) continue;
    ReadScalar(t, f.name, c, f.required ? Need::kRequired : Need::kOptional);
  }
}

std::vector<double> Axis(Table& t, std::string_view key) {
  const toml::node& node = t.Require(key);
  std::vector<double> v = t.Numbers(key, node);
  if (v.size() < 2) t.Fail(key, "has " + std::to_string(v.size()) + " entries; an axis needs at least 2", &node);
  const std::size_t bad = FirstNotIncreasing(v);
  if (bad < v.size()) {
    t.Fail(key, "not increasing at entry " + std::to_string(bad + 1) + " (" + FormatNumber(v[bad]) +
                    " after " + FormatNumber(v[bad - 1]) + ")", &node);
  }
  return v;
}


/// A table of `n_rows` rows of `n_cols` values, inline (array of arrays, or for a 3-D table
/// array of blocks of rows) or from CSV; returned row-major.
std::vector<double> Grid(Table& t, std::string_view key, bool blocked, std::size_t n_blocks,
                         std::size_t n_rows_per_block, std::size_t n_cols, const std::string& shape) {
  const toml::node& node = t.Require(key);
  const std::size_t n_rows = n_blocks * n_rows_per_block;
  std::vector<double> out;
  auto check_row = [&](const std::vector<double>& row, const std::string& where) {
    if (row.size() != n_cols) {
      t.Fail(key, where + " has " + std::to_string(row.size()) + " values, expected " +
                      std::to_string(n_cols) + " (" + shape + ")", &node);
    }
    out.insert(out.end(), row.begin(), row.end());
  };
  if (const auto* s = node.as_string()) {
    std::vector<int> lines;
    const std::vector<std::vector<double>> rows = ReadCsv(t, key, node, s->get(), &lines);
    if (rows.size() != n_rows) {
      t.Fail(key, ": " + Excerpt(s->get()) + " has " + std::to_string(rows.size()) + " rows of values, expected " +
                      std::to_string(n_rows) + " (" + shape + ")", &node);
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      check_row(rows[r], ": " + Excerpt(s->get()) + " line " + std::to_string(lines[r]));
    }
    return out;
  }
  const toml::array* outer = node.as_array();
  if (outer == nullptr) t.Fail(key, "= " + Show(node) + " must be an array or a CSV file name", &node);
  const std::size_t expected_outer = blocked ? n_blocks : n_rows;
  if (outer->size() != expected_outer) {
    t.Fail(key, "has " + std::to_string(outer->size()) + " entries, expected " +
                    std::to_string(expected_outer) + " (" + shape + ")", &node);
  }
  for (std::size_t b = 0; b < outer->size(); ++b) {
    const std::string where_b = "[" + std::to_string(b + 1) + "]";
    if (!blocked) {
      check_row(t.Numbers(std::string(key) + where_b, (*outer)[b]), where_b);
      continue;
    }
    const toml::array* block = (*outer)[b].as_array();
    if (block == nullptr || block->size() != n_rows_per_block) {
      t.Fail(key, where_b + " must hold " + std::to_string(n_rows_per_block) + " rows (" + shape + ")", &node);
    }
    for (std::size_t r = 0; r < block->size(); ++r) {
      const std::string where = where_b + "[" + std::to_string(r + 1) + "]";
      check_row(t.Numbers(std::string(key) + where, (*block)[r]), where);
    }
  }
  return out;
}

Table3 ReadTable3(Table& t, std::string_view key, const std::vector<double>& roll, std::string_view roll_name,
                  const std::vector<double>& alpha, std::string_view alpha_name,
                  const std::vector<double>& mach, std::string_view mach_name) {
  Table3 out;
  out.roll = roll;
  out.alpha = alpha;
  out.mach = mach;
  const std::string shape = std::to_string(mach.size()) + " " + std::string(mach_name) + " × " +
                            std::to_string(roll.size()) + " " + std::string(roll_name) + " rows of " +
                            std::to_string(alpha.size()) + " " + std::string(alpha_name) + " values";
  // Row-major [k][i][j] → Table3 layout [(k, j), i].
  const std::vector<double> grid = Grid(t, key, true, mach.size(), roll.size(), alpha.size(), shape);
  out.values.assign(grid.size(), 0.0);
  for (std::size_t k = 0; k < mach.size(); ++k) {
    for (std::size_t i = 0; i < roll.size(); ++i) {
      for (std::size_t j = 0; j < alpha.size(); ++j) {
        out.values[(k * alpha.size() + j) * roll.size() + i] = grid[(k * roll.size() + i) * alpha.size() + j];
      }
    }
  }
  return out;
}

Table2 ReadTable2(Table& t, std::string_view key, const std::vector<double>& mach,
                  const std::vector<double>& alpha) {
  Table2 out;
  out.mach = mach;
  out.alpha = alpha;
  const std::string shape = std::to_string(alpha.size()) + " AALPPE rows of " +
                            std::to_string(mach.size()) + " AAMP values";
  out.values = Grid(t, key, false, 1, alpha.size(), mach.size(), shape);  // [j][i] = Table2 layout
  return out;
}

void ReadForebodyAero(Table& a, Case& c) {
  ForebodyAeroData& aero = c.forebody_aero.emplace();
  aero.symmetric = a.Bool("OPSYM", std::nullopt);
  aero.tabulated_damping = a.Bool("OPDA", std::nullopt);
  const std::vector<double> roll = Axis(a, "PPHIE");
  const std::vector<double> alpha_f = Axis(a, "AALPFE");
  const std::vector<double> alpha_m = Axis(a, "AALPME");
  const std::vector<double> mach = Axis(a, "AAM");
  aero.ca = ReadTable3(a, "CCA", roll, "PPHIE", alpha_f, "AALPFE", mach, "AAM");
  aero.cn = ReadTable3(a, "CCN", roll, "PPHIE", alpha_f, "AALPFE", mach, "AAM");
  aero.clm = ReadTable3(a, "CCLM", roll, "PPHIE", alpha_m, "AALPME", mach, "AAM");
  if (aero.symmetric) {
    for (const char* key : {"CCY", "CCLL", "CCLN"}) a.Forbid(key, "with OPSYM = true (CY = CLL = CLN = 0)");
  } else {
    aero.cy = ReadTable3(a, "CCY", roll, "PPHIE", alpha_f, "AALPFE", mach, "AAM");
    aero.cll = ReadTable3(a, "CCLL", roll, "PPHIE", alpha_m, "AALPME", mach, "AAM");
    aero.cln = ReadTable3(a, "CCLN", roll, "PPHIE", alpha_m, "AALPME", mach, "AAM");
  }
  const std::string with_tables = "with OPDA = true (damping from tables)";
  const std::string with_constants = "with OPDA = false (constant damping CLLP, CLMQ, CLNR)";
  for (const char* key : {"CLLP", "CLMQ", "CLNR"}) {
    ReadScalar(a, key, c, aero.tabulated_damping ? Need::kForbidden : Need::kRequired, with_tables);
  }
  if (aero.tabulated_damping) {
    const std::vector<double> roll_d = Axis(a, "PPHIDE");
    const std::vector<double> alpha_d = Axis(a, "AALPDE");
    const std::vector<double> mach_d = Axis(a, "AAMD");
    aero.cllp_table = ReadTable3(a, "CCLLP", roll_d, "PPHIDE", alpha_d, "AALPDE", mach_d, "AAMD");
    aero.clmq_table = ReadTable3(a, "CCLMQ", roll_d, "PPHIDE", alpha_d, "AALPDE", mach_d, "AAMD");
    aero.clnr_table = ReadTable3(a, "CCLNR", roll_d, "PPHIDE", alpha_d, "AALPDE", mach_d, "AAMD");
  } else {
    for (const char* key : {"PPHIDE", "AALPDE", "AAMD", "CCLLP", "CCLMQ", "CCLNR"}) a.Forbid(key, with_constants);
  }
  a.Finish();
}

void ReadLoadStrain(Table& t, std::string_view load_key, std::array<double, 8>& load,
                    std::string_view strain_key, std::array<double, 8>& strain) {
  for (auto [key, target, is_strain] : {std::tuple{load_key, &load, false}, std::tuple{strain_key, &strain, true}}) {
    const toml::node& node = t.Require(key);
    const std::vector<double> v = t.Numbers(key, node);
    if (v.size() != kLoadStrainEntries) {
      t.Fail(key, "has " + std::to_string(v.size()) + " entries, expected 8", &node);
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!is_strain && v[i] < 0) {
        t.Fail(std::string(key) + "[" + std::to_string(i + 1) + "]", "= " + FormatNumber(v[i]) + " must not be negative", &node);
      }
    }
    const std::size_t bad = FirstNotIncreasing(v);
    if (is_strain && bad < v.size()) {
      t.Fail(key, "not increasing at entry " + std::to_string(bad + 1) + " (" + FormatNumber(v[bad]) +
                      " after " + FormatNumber(v[bad - 1]) + ")", &node);
    }
    std::copy(v.begin(), v.end(), target->begin());
  }
}

void ReadTether(Table& t, Case& c) {
  TetherData& tether = c.decelerator->tether;
  ReadScalar(t, "LTO", c, Need::kRequired);
  const bool direct = c.bodies.decelerator.has_value();
  const std::string direct_reason = "with a decelerator given directly (its initial state places it)";
  ReadScalar(t, "DLTO", c, direct ? Need::kForbidden : Need::kRequired, direct_reason);
  if (direct && !(t.Has("KS") && t.Has("CS"))) {
    t.Fail(t.Has("KS") ? "CS" : "KS", "is missing: a decelerator given directly needs the constant tether (KS, CS)",
           nullptr);
  }
  if (t.Has("KS") || t.Has("CS")) {
    const std::string reason = "with a constant tether (KS, CS)";
    TetherData::Constant k;
    for (auto [key, target] : {std::pair{"KS", &k.stiffness}, std::pair{"CS", &k.damping}}) {
      const toml::node& node = t.Require(key);
      *target = t.ToNumber(key, node);
      if (*target < 0) t.Fail(key, "= " + FormatNumber(*target) + " must not be negative", &node);
    }
    tether.constant = k;
    tether.nt = 1;  // the constant spring is the whole tether
    ReadScalar(t, "NT", c, Need::kOptional);
    for (const char* key : {"CCRIT", "PS", "PT", "EPL", "EPT"}) t.Forbid(key, reason);
  } else {
    ReadScalar(t, "NT", c, Need::kRequired);
    ReadScalar(t, "CCRIT", c, Need::kRequired);
    ReadLoadStrain(t, "PS", tether.ps, "EPL", tether.epl);
    ReadLoadStrain(t, "PT", tether.pt, "EPT", tether.ept);
  }
  t.Finish();
}

void ReadInflation(Table& t, Case& c) {
  InflationData& inf = c.decelerator->inflation;
  inf.automatic = t.Bool("OPSP", std::nullopt);
  const std::string reason = inf.automatic ? "with OPSP = true (automatic reefed inflation)"
                                           : "with OPSP = false (tabulated TTIP, SSP)";
  for (const ScalarField& f : ScalarFields()) {
    if (f.section != Section::kInflation) continue;
    ReadScalar(t, f.name, c, inf.automatic ? Need::kRequired : Need::kForbidden, reason);
  }
  if (inf.automatic) {
    t.Forbid("TTIP", reason);
    t.Forbid("SSP", reason);
  } else {
    const std::vector<double> ttip = Axis(t, "TTIP");
    const toml::node& ssp_node = t.Require("SSP");
    const std::vector<double> ssp = t.Numbers("SSP", ssp_node);
    if (ttip.size() > kInflationNodes) t.Fail("TTIP", "has " + std::to_string(ttip.size()) + " entries; at most 16", t.Get("TTIP"));
    if (ssp.size() != ttip.size()) {
      t.Fail("SSP", "has " + std::to_string(ssp.size()) + " entries, expected " +
                        std::to_string(ttip.size()) + " (one per TTIP)", &ssp_node);
    }
    for (std::size_t j = 0; j < ssp.size(); ++j) {
      if (ssp[j] < 0) t.Fail("SSP[" + std::to_string(j + 1) + "]", "= " + FormatNumber(ssp[j]) + " must not be negative", &ssp_node);
      inf.ttip[j] = ttip[j];
      inf.ssp[j] = ssp[j];
    }
  }
  t.Finish();
}

void ReadDecelerator(Table& d, Table& tether, Table& inflation, Case& c) {
  Case::Decelerator& dec = c.decelerator.emplace();
  if (GivesBodyDirectly(d)) {
    ReadDirectDecelerator(d, c);
    d.Finish();
    if (!tether.present()) tether.context().Fail("tether", "is missing (a case with a [decelerator] needs a [tether])");
    ReadTether(tether, c);
    if (inflation.present()) {
      inflation.context().Fail("inflation", "is given but the decelerator is given directly (constant drag_area or none)");
    }
    return;
  }
  dec.body.added_mass = d.Bool("OPAM", std::nullopt);
  ReadSectionScalars(d, Section::kDecelerator, c, {});
  if (const auto broken = CheckLineLength(dec.body)) FailAt(d, *broken);
  if (dec.body.added_mass) {
    for (const char* key : {"AMAX1", "AMAX2", "DSX1", "DSX2", "AMAY1", "AMAY2", "DSY1", "DSY2"}) {
      if (d.Get(key) == nullptr) d.Fail(key, "is missing (needed with OPAM = true)", nullptr);
    }
  }
  if (const auto broken = CheckAddedMassFit(dec.body, kTomlOptions)) FailAt(d, *broken);
  Table aero = d.Sub("aero");
  if (aero.present()) {
    const std::vector<double> alpha = Axis(aero, "AALPPE");
    const std::vector<double> mach = Axis(aero, "AAMP");
    DeceleratorAeroData& a = dec.aero.emplace();
    a.cap = ReadTable2(aero, "CCAP", mach, alpha);
    a.cnp = ReadTable2(aero, "CCNP", mach, alpha);
    a.cmp = ReadTable2(aero, "CCMP", mach, alpha);
    aero.Finish();
  }
  d.Finish();
  if (!tether.present()) tether.context().Fail("tether", "is missing (a case with a [decelerator] needs a [tether])");
  ReadTether(tether, c);
  if (!inflation.present()) inflation.context().Fail("inflation", "is missing (a case with a [decelerator] needs [inflation])");
  ReadInflation(inflation, c);
}

void ReadControl(Table& t, Case& c) {
  c.control.automatic_step = t.Bool("OPDT", std::nullopt);
  const std::string reason = c.control.automatic_step ? "with OPDT = true (DT1 from the system frequency)"
                                                      : "with OPDT = false (fixed DT1)";
  for (const char* key : {"GLOAD", "FSULT", "AERATO"}) {
    ReadScalar(t, key, c, c.control.automatic_step ? Need::kRequired : Need::kForbidden, reason);
  }
  ReadScalar(t, "DT1", c, c.control.automatic_step ? Need::kForbidden : Need::kRequired, reason);
  ReadSectionScalars(t, Section::kControl, c, {"GLOAD", "FSULT", "AERATO", "DT1"});
  if (const auto broken = CheckRunInterval(c.control)) FailAt(t, *broken);
  t.Finish();
}

/// A pair case at `root` (named `path` in messages; "" the file's top). `embedded`: the pair
/// inside another case (a sequence's [case_1974]) in that case's units, without the title,
/// units, options, [environment] and [control] that case has itself.
Case ParseTable(const toml::table& root, const Context& context, const std::string& path = "",
                const UnitSystem* embedded = nullptr) {
  Case c;
  Table top(&root, path, context);
  if (embedded != nullptr) {
    c.units = *embedded;
  } else {
    c.title = top.String("title");
    if (const std::string why = CheckTitle(c.title); !why.empty()) {
      top.Fail("title", "= " + QuotedExcerpt((c.title)) + " " + why, top.Get("title"));
    }
    const std::string units = top.String("units");
    if (units == "english") c.units = UnitSystem::kEnglish;
    else if (units == "metric") c.units = UnitSystem::kMetric;
    else top.Fail("units", "= " + QuotedExcerpt((units)) + " must be \"english\" or \"metric\"", top.Get("units"));
    c.print_tables = top.Bool("OPPRIN", false);
    c.plot = top.Bool("OPPLOT", false);
  }

  Table forebody = top.Sub("forebody");
  if (!forebody.present()) context.Fail(top.Key("forebody"), "is missing (every case has a forebody)");
  if (embedded == nullptr) {
    Table environment = top.Sub("environment");
    ReadGravity(environment, c);
    ReadEnvironment(environment, c);
    environment.Finish();
  }
  if (GivesBodyDirectly(forebody)) {
    ReadDirectForebody(forebody, top.Has("decelerator"), c);
    // S and D: the aerodynamic reference, needed only by [forebody.aero].
    const Need reference = forebody.Has("aero") ? Need::kRequired : Need::kOptional;
    ReadScalar(forebody, "S", c, reference);
    ReadScalar(forebody, "D", c, reference);
    Table aero = forebody.Sub("aero");
    if (aero.present()) ReadForebodyAero(aero, c);
    forebody.Finish();
  } else {
    ReadSectionScalars(forebody, Section::kForebody, c, {});
    const auto& fb = c.forebody;
    const std::pair<const char*, double> offsets[] = {
        {"XBAR", fb.p_BoBcm_B[0]}, {"YBAR", fb.p_BoBcm_B[1]}, {"ZBAR", fb.p_BoBcm_B[2]},
        {"IXYB", fb.ixyb},         {"IXZB", fb.ixzb},         {"IYZB", fb.iyzb}};
    const bool any_offset = std::any_of(std::begin(offsets), std::end(offsets),
                                        [](const auto& o) { return o.second != 0.0; });
    c.forebody.general = forebody.Bool("OPOS", any_offset);
    if (const auto broken = CheckForebodyInertia(c.forebody)) FailAt(forebody, *broken);
    if (const auto broken = CheckSimplifiedForebody(c.forebody, kTomlOptions)) {
      FailAt(forebody, *broken);
    }
    Table aero = forebody.Sub("aero");
    if (aero.present()) ReadForebodyAero(aero, c);
    forebody.Finish();
  }

  Table decelerator = top.Sub("decelerator");
  Table tether = top.Sub("tether");
  Table inflation = top.Sub("inflation");
  if (decelerator.present()) {
    ReadDecelerator(decelerator, tether, inflation, c);
  } else {
    for (const Table* t : {&tether, &inflation}) {
      if (t->present()) context.Fail(t->path(), "is given but the case has no [decelerator]");
    }
  }

  if (embedded == nullptr) {
    Table control = top.Sub("control");
    if (!control.present()) context.Fail("control", "is missing");
    ReadControl(control, c);
    if (c.control.automatic_step && (c.bodies.forebody || c.bodies.decelerator)) {
      control.Fail("OPDT", "= true needs the 1974 items of both bodies (WT, LS, WTC, WTL); a body is given directly",
                   control.Get("OPDT"));
    }
  }

  // Each body given directly has its own initial table; [initial] holds the others'.
  const bool forebody_in_initial = !c.bodies.forebody;
  const bool decelerator_in_initial = c.decelerator && !c.bodies.decelerator;
  Table initial = top.Sub("initial");
  if (!initial.present() && (forebody_in_initial || decelerator_in_initial)) context.Fail(top.Key("initial"), "is missing");
  for (const ScalarField& f : ScalarFields()) {
    if (f.section != Section::kInitial) continue;
    ReadScalar(initial, f.name, c, forebody_in_initial ? Need::kRequired : Need::kForbidden,
               "with the forebody given directly (see [forebody.initial])");
  }
  for (const ScalarField& f : ScalarFields()) {
    if (f.section != Section::kInitialDecel) continue;
    ReadScalar(initial, f.name, c, decelerator_in_initial ? Need::kRequired : Need::kForbidden,
               c.decelerator ? "with the decelerator given directly (see [decelerator.initial])"
                             : "without a [decelerator]");
  }
  initial.Finish();

  top.Finish();
  ConvertCase(c, c.units, Direction::kToSi);
  return c;
}

// ---- writing ---------------------------------------------------------------------------

class Writer {
 public:
  explicit Writer(Case c, const TomlWriteOptions& options) : c_(std::move(c)), options_(options) {}

  void Line(const std::string& s = "") { out_ << s << '\n'; }
  void Header(std::string_view name) { out_ << '\n' << '[' << name << "]\n"; }
  void Scalar(std::string_view name) {
    const ScalarField& f = *FindScalarField(name);
    out_ << name << " = " << TomlNumber(*f.ref(c_));
    const std::string_view unit = units::UnitSymbol(f.dimension, c_.units);
    if (!unit.empty()) out_ << "  # [" << unit << "]";
    out_ << '\n';
  }
  void Scalars(Section section, const std::set<std::string_view>& skip = {}) {
    for (const ScalarField& f : ScalarFields()) {
      if (f.section == section && skip.count(f.name) == 0) Scalar(f.name);
    }
  }
  void Bool(std::string_view name, bool v) { out_ << name << " = " << (v ? "true" : "false") << '\n'; }
  void Array(std::string_view name, const std::vector<double>& v, std::string_view unit = "") {
    out_ << name << " = " << TomlNumbers(v);
    if (!unit.empty()) out_ << "  # [" << unit << "]";
    out_ << '\n';
  }

  void Table3Value(std::string_view name, const Table3& t, std::string_view roll_name, std::string_view alpha_name,
                   std::string_view mach_name) {
    if (!options_.table_dir.empty()) {
      std::ostringstream csv;
      csv << "# " << name << ": one row per (" << mach_name << " k, " << roll_name << " i), Mach-major; columns "
          << alpha_name << " j (" << t.alpha.size() << " values)\n";
      for (std::size_t k = 0; k < t.mach.size(); ++k) {
        for (std::size_t i = 0; i < t.roll.size(); ++i) {
          csv << "# " << mach_name << " = " << TomlNumber(t.mach[k]) << ", " << roll_name << " = " << TomlNumber(t.roll[i]) << "\n";
          for (std::size_t j = 0; j < t.alpha.size(); ++j) csv << (j ? "," : "") << TomlNumber(t.at(i, j, k));
          csv << '\n';
        }
      }
      const std::string path = options_.table_dir + "/" + options_.table_prefix + std::string(name) + ".csv";
      csv_.push_back({path, csv.str()});
      out_ << name << " = " << TomlQuote(path) << '\n';
      return;
    }
    out_ << name << " = [  # [" << mach_name << "][" << roll_name << "][" << alpha_name << "]\n";
    for (std::size_t k = 0; k < t.mach.size(); ++k) {
      out_ << "  [  # " << mach_name << " = " << TomlNumber(t.mach[k]) << '\n';
      for (std::size_t i = 0; i < t.roll.size(); ++i) {
        std::vector<double> row;
        for (std::size_t j = 0; j < t.alpha.size(); ++j) row.push_back(t.at(i, j, k));
        out_ << "    " << TomlNumbers(row) << ",\n";
      }
      out_ << "  ],\n";
    }
    out_ << "]\n";
  }

  void Table2Value(std::string_view name, const Table2& t) {
    out_ << name << " = [  # [AALPPE][AAMP]\n";
    for (std::size_t j = 0; j < t.alpha.size(); ++j) {
      std::vector<double> row;
      for (std::size_t i = 0; i < t.mach.size(); ++i) row.push_back(t.at(i, j));
      out_ << "  " << TomlNumbers(row) << ",\n";
    }
    out_ << "]\n";
  }

  TomlOutput Write() {
    Case& c = c_;
    Line("# drogue case (NASA-CR-120261 input items a-nn under their 1974 names)");
    Line("title = " + TomlQuote(c.title));
    Line(std::string("units = ") + (c.units == UnitSystem::kMetric ? "\"metric\"" : "\"english\""));
    Bool("OPPRIN", c.print_tables);
    Bool("OPPLOT", c.plot);
    std::string gravity_csv;
    const std::string gravity = WriteGravityLines(c, &gravity_csv);
    const std::string environment = WriteEnvironmentLines(c, TomlNumber);
    if (!gravity.empty() || !environment.empty()) {
      Header("environment");
      out_ << gravity << environment;
      if (!gravity_csv.empty()) csv_.push_back({c.gravity.table_file, gravity_csv});
    }

    Header("forebody");
    if (c.bodies.forebody) {
      out_ << WriteDirectBodyLines(*c.bodies.forebody, true, c.units);
      if (c.forebody_aero) {
        Scalar("S");
        Scalar("D");
      }
    } else {
      Scalars(Section::kForebody);
      Bool("OPOS", c.forebody.general);
    }
    if (c.forebody_aero) {
      const ForebodyAeroData& a = *c.forebody_aero;
      Header("forebody.aero");
      Bool("OPSYM", a.symmetric);
      Bool("OPDA", a.tabulated_damping);
      Array("PPHIE", a.ca.roll, "deg");
      Array("AALPFE", a.ca.alpha, "deg");
      Array("AALPME", a.clm.alpha, "deg");
      Array("AAM", a.ca.mach);
      if (!a.tabulated_damping) {
        Scalar("CLLP");
        Scalar("CLMQ");
        Scalar("CLNR");
      } else {
        Array("PPHIDE", a.cllp_table.roll, "deg");
        Array("AALPDE", a.cllp_table.alpha, "deg");
        Array("AAMD", a.cllp_table.mach);
      }
      Table3Value("CCA", a.ca, "PPHIE", "AALPFE", "AAM");
      Table3Value("CCN", a.cn, "PPHIE", "AALPFE", "AAM");
      Table3Value("CCLM", a.clm, "PPHIE", "AALPME", "AAM");
      if (!a.symmetric) {
        Table3Value("CCY", a.cy, "PPHIE", "AALPFE", "AAM");
        Table3Value("CCLL", a.cll, "PPHIE", "AALPME", "AAM");
        Table3Value("CCLN", a.cln, "PPHIE", "AALPME", "AAM");
      }
      if (a.tabulated_damping) {
        Table3Value("CCLLP", a.cllp_table, "PPHIDE", "AALPDE", "AAMD");
        Table3Value("CCLMQ", a.clmq_table, "PPHIDE", "AALPDE", "AAMD");
        Table3Value("CCLNR", a.clnr_table, "PPHIDE", "AALPDE", "AAMD");
      }
    }
    if (c.bodies.forebody) {
      Header("forebody.initial");
      out_ << WriteBodyInitialLines(c.bodies.forebody->initial, c.units);
    }
    if (c.bodies.decelerator) {
      const TetherData::Constant& k = c.decelerator->tether.constant.value();
      Header("decelerator");
      out_ << WriteDirectBodyLines(*c.bodies.decelerator, false, c.units);
      if (c.bodies.decelerator_drag_area) {
        out_ << "drag_area = "
             << TomlNumber(*c.bodies.decelerator_drag_area / units::ToSiFactor(Dimension::kArea, c.units))
             << "  # [" << units::UnitSymbol(Dimension::kArea, c.units) << "]\n";
      }
      Header("decelerator.initial");
      out_ << WriteBodyInitialLines(c.bodies.decelerator->initial, c.units);
      Header("tether");
      Scalar("LTO");
      Scalar("NT");
      ConstantTether(k);
    } else if (c.decelerator) {
      const Case::Decelerator& d = *c.decelerator;
      Header("decelerator");
      Bool("OPAM", d.body.added_mass);
      Scalars(Section::kDecelerator);
      if (d.aero) {
        Header("decelerator.aero");
        Array("AALPPE", d.aero->cap.alpha, "deg");
        Array("AAMP", d.aero->cap.mach);
        Table2Value("CCAP", d.aero->cap);
        Table2Value("CCNP", d.aero->cnp);
        Table2Value("CCMP", d.aero->cmp);
      }
      Header("tether");
      Scalar("LTO");
      Scalar("DLTO");
      Scalar("NT");
      if (d.tether.constant) {
        ConstantTether(*d.tether.constant);
      } else {
        Scalar("CCRIT");
        const std::string_view force = units::UnitSymbol(Dimension::kForce, c.units);
        Array("PS", {d.tether.ps.begin(), d.tether.ps.end()}, force);
        Array("EPL", {d.tether.epl.begin(), d.tether.epl.end()});
        Array("PT", {d.tether.pt.begin(), d.tether.pt.end()}, force);
        Array("EPT", {d.tether.ept.begin(), d.tether.ept.end()});
      }
      Header("inflation");
      Bool("OPSP", d.inflation.automatic);
      if (d.inflation.automatic) {
        Scalars(Section::kInflation);
      } else {
        const std::vector<double> ttip(d.inflation.ttip.begin(), d.inflation.ttip.end());
        const std::size_t used = FirstNotIncreasing(ttip);
        Array("TTIP", {ttip.begin(), ttip.begin() + static_cast<std::ptrdiff_t>(used)}, "s");
        Array("SSP", {d.inflation.ssp.begin(), d.inflation.ssp.begin() + static_cast<std::ptrdiff_t>(used)},
              units::UnitSymbol(Dimension::kArea, c.units));
      }
    }
    Header("control");
    Bool("OPDT", c.control.automatic_step);
    if (c.control.automatic_step) {
      Scalars(Section::kControl, {"DT1"});
    } else {
      Scalars(Section::kControl, {"GLOAD", "FSULT", "AERATO"});
    }
    const bool forebody_initial = !c.bodies.forebody;
    const bool decelerator_initial = c.decelerator && !c.bodies.decelerator;
    if (forebody_initial || decelerator_initial) Header("initial");
    if (forebody_initial) Scalars(Section::kInitial);
    if (decelerator_initial) Scalars(Section::kInitialDecel);
    return {out_.str(), csv_};
  }

  /// KS and CS of the constant tether (boundary units: ConvertCase converted them).
  void ConstantTether(const TetherData::Constant& k) {
    out_ << "KS = " << TomlNumber(k.stiffness) << "  # ["
         << units::UnitSymbol(Dimension::kStiffness, c_.units) << "]\n";
    out_ << "CS = " << TomlNumber(k.damping) << "  # ["
         << units::UnitSymbol(Dimension::kDamping, c_.units) << "]\n";
  }

 private:
  Case c_;
  TomlWriteOptions options_;
  std::ostringstream out_;
  std::vector<CsvFile> csv_;
};

}  // namespace

Case ReadEmbeddedPairCase(const toml::table& table, const std::string& path, const Context& context,
                          UnitSystem units) {
  return ParseTable(table, context, path, &units);
}

void ReadForebodyAeroWithReference(Table& aero, Case& c) {
  ReadScalar(aero, "S", c, Need::kRequired);
  ReadScalar(aero, "D", c, Need::kRequired);
  ReadForebodyAero(aero, c);
}

Case ParseTomlCase(std::string_view text, const std::string& base_dir, const std::string& source,
                   const TomlReadOptions& options) {
  const Context context(source, base_dir, options.allow_any_table_path);
  const toml::table root = ParseScreenedToml(text, source);
  if (IsSequenceCaseRoot(root)) {
    throw InputError((source.empty() ? "" : source + ": ") +
                     "is a sequence case ([sequence], [[bodies]], [[events]] …), not a forebody-"
                     "decelerator pair: only `drogue run` runs it, in the multibody formulation");
  }
  return ParseTable(root, context);
}

Case ReadTomlFile(const std::string& path, const TomlReadOptions& options) {
  const std::string text = ReadInputFile(path, "a TOML case");
  return ParseTomlCase(text, fs::path(path).parent_path().string(), path, options);
}

TomlOutput WriteTomlCase(const Case& c, const TomlWriteOptions& options) {
  Case boundary = c;
  ConvertCase(boundary, c.units, Direction::kFromSi);
  return Writer(std::move(boundary), options).Write();
}

}  // namespace drogue::core::io
