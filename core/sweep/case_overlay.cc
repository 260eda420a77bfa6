#include "core/sweep/case_overlay.h"

#include <array>

#include "core/io/sweep_spec.h"
#include "core/models/error.h"
#include "core/models/units.h"

using drogue::core::models::Case;
using drogue::core::models::DeceleratorAeroData;
using drogue::core::models::ForebodyAeroData;
using drogue::core::models::InputError;
using drogue::core::models::Table2;
using drogue::core::models::Table3;
using drogue::core::models::TetherData;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

Table3* ForebodyTable(Case& c, const std::string& name) {
  if (!c.forebody_aero) return nullptr;
  ForebodyAeroData& a = *c.forebody_aero;
  if (name == "CCA") return &a.ca;
  if (name == "CCN") return &a.cn;
  if (name == "CCLM") return &a.clm;
  if (name == "CCY") return &a.cy;
  if (name == "CCLL") return &a.cll;
  if (name == "CCLN") return &a.cln;
  if (name == "CCLLP") return &a.cllp_table;
  if (name == "CCLMQ") return &a.clmq_table;
  if (name == "CCLNR") return &a.clnr_table;
  return nullptr;
}

Table2* DeceleratorTable(Case& c, const std::string& name) {
  if (!c.decelerator || !c.decelerator->aero) return nullptr;
  DeceleratorAeroData& a = *c.decelerator->aero;
  if (name == "CCAP") return &a.cap;
  if (name == "CCNP") return &a.cnp;
  if (name == "CCMP") return &a.cmp;
  return nullptr;
}

/// Scales `values` (SI; `to_si` converts the case's units to SI) by `factor`, refusing a
/// result that a case file could not hold: a scaled entry beyond kMaxCaseMagnitude in the
/// case's units (the readers' cap on every number), so a sweep runs no case that no case
/// file could hold.
template <typename Container>
void Scale(Container& values, double factor, double to_si, const std::string& key) {
  for (double& v : values) {
    const double scaled = v * factor;
    if (const std::string why = io::CheckMagnitude(scaled / to_si); !why.empty()) {
      throw InputError(key + " = " + io::FormatNumber(factor) + ": makes an entry " +
                       io::FormatNumber(scaled / to_si) + ", which " + why);
    }
  }
  for (double& v : values) v *= factor;
}

/// Scale of one SI value, checked as Scale checks each entry.
void ScaleOne(double& value, double factor, double to_si, const std::string& key) {
  std::array<double, 1> one{value};
  Scale(one, factor, to_si, key);
  value = one[0];
}

/// The table a lookup found; a target resolved against the base can meet a case without it
/// only by misuse, but the check also tells the compiler the pointer is not null (GCC's
/// -Wnull-dereference traced the unchecked `->values` into vector::begin()).
template <typename Table>
Table& Found(Table* table, const std::string& key) {
  if (table == nullptr) throw InputError(key + ": the case has no such table");
  return *table;
}

}  // namespace

CaseOverlayTarget CaseOverlayTarget::Resolve(const std::string& key, const Case& base) {
  if (io::ParseSequenceKey(key)) {
    throw InputError(key + ": a key of a sequence case; the base is a 1974 pair case (keys "
                           "\"<table>.<1974 name>\" as in its TOML file, e.g. \"forebody.WT\")");
  }
  CaseOverlayTarget t;
  t.key_ = key;
  Case probe = base;  // the accessors take a mutable Case; only addresses are looked at
  const std::string scale = "scale.";
  if (key.compare(0, scale.size(), scale) != 0) {
    t.kind_ = Kind::kScalar;
    t.field_ = io::FindScalarField(key.substr(key.rfind('.') + 1));
    if (t.field_ == nullptr) throw InputError(key + ": not a scalar of a case");
    if (!io::SectionPresent(base, t.field_->section)) {
      throw InputError(key + ": the base case has no [" +
                       std::string(io::SectionName(t.field_->section)) +
                       (t.field_->section == io::Section::kInitialDecel ? "] decelerator state"
                                                                        : "]"));
    }
    t.to_si_ = units::ToSiFactor(t.field_->dimension, base.units);
    return t;
  }
  const std::string rest = key.substr(scale.size());
  if (rest == "tether.load" || rest == "lines.load" || rest == "tether.spring") {
    if (!base.decelerator) throw InputError(key + ": the base case has no tether");
    if (rest == "lines.load" && base.decelerator->tether.constant) {
      throw InputError(key + ": the base case's tether is a constant spring (KS, CS): no PS");
    }
    t.kind_ = rest == "tether.load"   ? Kind::kTetherLoad
              : rest == "lines.load"  ? Kind::kLinesLoad
                                      : Kind::kTetherSpring;
    return t;
  }
  const std::string fore = "forebody.";
  if (rest.compare(0, fore.size(), fore) == 0) {
    t.kind_ = Kind::kForebodyTable;
    t.table_ = rest.substr(fore.size());
    const Table3* table = ForebodyTable(probe, t.table_);
    if (table == nullptr || table->values.empty()) {
      throw InputError(key + ": the base case has no forebody table " + t.table_);
    }
    return t;
  }
  t.kind_ = Kind::kDeceleratorTable;
  t.table_ = rest.substr(rest.find('.') + 1);
  const Table2* table = DeceleratorTable(probe, t.table_);
  if (table == nullptr || table->values.empty()) {
    throw InputError(key + ": the base case has no decelerator table " + t.table_);
  }
  return t;
}

void CaseOverlayTarget::Apply(Case& c, double value) const {
  if (kind_ == Kind::kScalar) {
    std::string why = io::CheckMagnitude(value);  // as the readers check every number
    if (why.empty()) why = io::CheckMessage(value, field_->check);
    if (!why.empty()) throw InputError(key_ + " = " + io::FormatNumber(value) + ": " + why);
    *field_->ref(c) = value * to_si_;
    return;
  }
  // A scale factor is a magnitude: a negative one would flip a load's sign.
  if (!(value >= 0)) {
    throw InputError(key_ + " = " + io::FormatNumber(value) + ": must not be negative");
  }
  const auto to_si = [&](units::Dimension d) { return units::ToSiFactor(d, c.units); };
  const double force = to_si(units::Dimension::kForce);
  switch (kind_) {
    case Kind::kForebodyTable:
      Scale(Found(ForebodyTable(c, table_), key_).values, value, 1.0, key_);
      break;
    case Kind::kDeceleratorTable:
      Scale(Found(DeceleratorTable(c, table_), key_).values, value, 1.0, key_);
      break;
    case Kind::kTetherLoad: {
      TetherData& tether = c.decelerator->tether;
      if (tether.constant) {
        ScaleOne(tether.constant->stiffness, value, to_si(units::Dimension::kStiffness), key_);
        ScaleOne(tether.constant->damping, value, to_si(units::Dimension::kDamping), key_);
      } else {
        Scale(tether.pt, value, force, key_);
      }
      break;
    }
    case Kind::kLinesLoad: Scale(c.decelerator->tether.ps, value, force, key_); break;
    case Kind::kTetherSpring: {  // the composite spring's load: both laws alike, no damping
      TetherData& tether = c.decelerator->tether;
      if (tether.constant) {
        ScaleOne(tether.constant->stiffness, value, to_si(units::Dimension::kStiffness), key_);
      } else {
        Scale(tether.pt, value, force, key_);
        Scale(tether.ps, value, force, key_);
      }
      break;
    }
    case Kind::kScalar: break;
  }
}

double CaseOverlayTarget::BaseValue(const Case& base) const {
  if (kind_ != Kind::kScalar) return 1.0;
  Case probe = base;
  return *field_->ref(probe) / to_si_;
}

std::vector<CaseOverlayTarget> ResolveTargets(const std::vector<std::string>& keys,
                                              const Case& base) {
  std::vector<CaseOverlayTarget> targets;
  targets.reserve(keys.size());
  for (const std::string& key : keys) targets.push_back(CaseOverlayTarget::Resolve(key, base));
  return targets;
}

}  // namespace drogue::core::sweep
