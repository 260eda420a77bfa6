#include "core/sweep/sequence_overlay.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/io/case_fields.h"
#include "core/io/sweep_spec.h"
#include "core/models/case.h"
#include "core/models/error.h"

using drogue::core::models::InputError;
using drogue::core::models::kListingG0;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;
using units::Dimension;

std::string Quoted(const std::string& name) { return "\"" + name + "\""; }

/// The spring's stiffness k [N/m] of `law`: a linear law's own, a table's first-segment slope
/// load₁ / (strain₁ · L0).
double Stiffness(const mb::LinkLaw& law) {
  if (law.form == mb::LinkLaw::Form::kLinear) return law.stiffness_N_per_m;
  if (law.strain.size() < 2 || !(law.strain[1] > 0) || !(law.rest_length_m > 0)) return 0;
  return law.load_N[1] / (law.strain[1] * law.rest_length_m);
}

/// Where an item an event adds sits: (event, action), or nullopt.
struct ActionAt {
  std::size_t event = 0, action = 0;
};
template <typename Match>
std::optional<ActionAt> FindAction(const sequence::SequenceCase& c, Match match) {
  for (std::size_t e = 0; e < c.events.size(); ++e) {
    for (std::size_t a = 0; a < c.events[e].actions.size(); ++a) {
      if (match(c.events[e].actions[a])) return ActionAt{e, a};
    }
  }
  return std::nullopt;
}

template <typename Items>
std::optional<std::size_t> FindByName(const Items& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return i;
  }
  return std::nullopt;
}

/// Where the body, link or riser named `name` sits: `index` in the base's initial items, or
/// (added) the action `index` of event `event` of `kind` whose item, `item_of(action)`, has
/// that name.
struct Location {
  bool added = false;
  std::size_t event = 0, index = 0;
};
template <typename Items, typename ItemOf>
std::optional<Location> Locate(const sequence::SequenceCase& c, const Items& initial,
                               sequence::Action::Kind kind, ItemOf item_of, const std::string& name) {
  if (const auto i = FindByName(initial, name)) return Location{false, 0, *i};
  if (const auto at = FindAction(c, [&](const sequence::Action& a) {
        return a.kind == kind && item_of(a).name == name;
      })) {
    return Location{true, at->event, at->action};
  }
  return std::nullopt;
}

/// A 1974 canopy item's key: its dimension in the case file, its sign check (> 0, else ≥ 0),
/// whether it is an OPAM mass item.
struct Item1974Key {
  Dimension dimension = Dimension::kNone;
  bool positive = false, mass = false;
};
std::optional<Item1974Key> FindItem1974(const std::string& f) {
  const auto is = [&](std::string_view stem, int from, int to) {
    for (int i = from; i <= to; ++i) {
      if (f == std::string(stem) + std::to_string(i)) return true;
    }
    return false;
  };
  // As the reader's Quantity checks (core/io/toml_sequence.cc, ReadCanopy1974).
  if (f == "CCAP0" || f == "POROS") return Item1974Key{Dimension::kNone, true, false};
  if (is("TR", 0, 3)) return Item1974Key{Dimension::kTime, false, false};
  if (is("SPR", 0, 3)) return Item1974Key{Dimension::kArea, false, false};
  if (is("PCT0", 1, 3)) return Item1974Key{Dimension::kNone, false, false};
  if (is("AMAX", 1, 2) || is("AMAY", 1, 2)) return Item1974Key{Dimension::kMass, true, true};
  if (is("DSX", 1, 2) || is("DSY", 1, 2) || f == "LS" || f == "DP") return Item1974Key{Dimension::kLength, true, true};
  if (f == "WTC" || f == "WTL") return Item1974Key{Dimension::kForce, true, true};
  return std::nullopt;
}

/// The SI value of the 1974 item `f` (FindItem1974's) in `l`.
template <typename L>
auto& Item1974(L& l, const std::string& f) {
  const int i = f.back() - '0';
  if (f == "CCAP0") return l.drag_coefficient;
  if (f == "POROS") return l.schedule.porosity;
  if (f.rfind("TR", 0) == 0) return l.schedule.stage_offset[i];
  if (f.rfind("SPR", 0) == 0) return l.schedule.stage_area[i];
  if (f.rfind("PCT0", 0) == 0) return l.schedule.overinflation[i - 1];
  auto& m = l.mass_model->params;
  if (f == "AMAX1") return m.amax1;
  if (f == "AMAX2") return m.amax2;
  if (f == "DSX1") return m.dsx1;
  if (f == "DSX2") return m.dsx2;
  if (f == "AMAY1") return m.amay1;
  if (f == "AMAY2") return m.amay2;
  if (f == "DSY1") return m.dsy1;
  if (f == "DSY2") return m.dsy2;
  if (f == "WTC") return m.canopy_mass;
  if (f == "WTL") return m.line_mass;
  if (f == "LS") return m.line_length;
  return m.nominal_diameter;  // DP
}

}  // namespace

SequenceOverlayTarget SequenceOverlayTarget::Resolve(const std::string& key,
                                                     const sequence::SequenceCase& base,
                                                     units::UnitSystem units) {
  const std::optional<io::SequenceKey> k = io::ParseSequenceKey(key);
  if (!k) {
    throw InputError(key + ": not a key of a sequence case (\"bodies.NAME.mass\", "
                           "\"links.NAME.stiffness\", \"events.NAME.value\" …: the base is a "
                           "sequence case)");
  }
  SequenceOverlayTarget t;
  t.key_ = key;
  t.force_to_si_ = units::ToSiFactor(Dimension::kForce, units);
  const auto factor = [&](Dimension d) { return units::ToSiFactor(d, units); };
  const auto fail = [&](const std::string& why) -> void { throw InputError(key + ": " + why); };

  const auto place = [&](const Location& at, Item initial, Item added) {
    t.item_ = at.added ? added : initial;
    t.event_ = at.event;
    t.index_ = at.index;
  };

  if (k->table == "bodies") {
    // "NAME" or "NAME.reefingK": the body, or its canopy's reefed stage K (from 1).
    const std::size_t dot = k->name.find('.');
    const std::string body = k->name.substr(0, dot);
    const std::string stage = dot == std::string::npos ? std::string() : k->name.substr(dot + 1);
    const auto at = Locate(base, base.initial.nodes, sequence::Action::Kind::kAddNode,
                           [](const sequence::Action& a) -> const mb::Node& { return a.node; }, body);
    if (!at) fail("the base case has no body " + Quoted(body));
    place(*at, Item::kInitialNode, Item::kAddedNode);
    const mb::Node& node = at->added ? base.events[at->event].actions[at->index].node
                                     : base.initial.nodes[at->index];
    if (node.aero.kind == mb::NodeAero::Kind::kForebody1974 ||
        node.aero.kind == mb::NodeAero::Kind::kDecelerator1974) {
      fail("body " + Quoted(body) + " has the 1974 laws (law_1974): its items are [case_1974]'s, "
           "which a sweep does not reach");
    }
    const mb::CanopyInflation& canopy = node.aero.canopy;
    const std::string& f = k->field;
    const std::optional<Item1974Key> item = FindItem1974(f);
    if (canopy.law == mb::CanopyInflation::Law::k1974) {
      if (!stage.empty()) {
        fail("body " + Quoted(body) + " is a canopy on the 1974 law (canopy.law = \"1974\"): it has no "
             "reefed-stage keys (its stages follow TR0–TR3, SPR0–SPR3: \"bodies." + body + ".SPR1\" …)");
      }
      if (f == "mass") {
        t.field_ = Field::kMass;
        t.to_si_ = factor(Dimension::kMass);
        t.positive_ = true;
        return t;
      }
      t.canopy_1974_ = true;
      if (f == "initial_drag_area") {  // the bag's CdS, at most the full-open CCAP0·SPR
        t.field_ = Field::kInitialDragArea;
        t.item_1974_ = f;
        t.to_si_ = factor(Dimension::kArea);
        return t;
      }
      if (!item) {
        fail("body " + Quoted(body) + " is a canopy on the 1974 law (canopy.law = \"1974\"): " + Quoted(f) +
             " is the other law's; its keys are its items CCAP0, TR0–TR3, SPR0–SPR3, PCT01–PCT03, POROS, "
             "initial_drag_area and, with OPAM, AMAX1 … DP");
      }
      if (item->mass && !canopy.law_1974->mass_model) {
        fail("body " + Quoted(body) + "'s 1974 canopy has no OPAM mass model: no " + f);
      }
      t.field_ = Field::kItem1974;
      t.item_1974_ = f;
      t.to_si_ = factor(item->dimension) / (f == "WTC" || f == "WTL" ? kListingG0 : 1.0);  // weights → WTCM, WTLM
      t.positive_ = item->positive;
      return t;
    }
    if (item) {
      fail("body " + Quoted(body) + " is not a canopy on the 1974 law (canopy.law = \"1974\"): no " + f);
    }
    const bool is_canopy = node.aero.kind == mb::NodeAero::Kind::kDragArea && canopy.scheduled();
    if (!stage.empty()) {
      constexpr std::string_view kReefing = "reefing";
      const std::string number = stage.substr(std::min(stage.size(), kReefing.size()));
      const bool digits = !number.empty() && number.size() <= 4 &&
                          std::all_of(number.begin(), number.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
      const std::size_t reefed = is_canopy ? canopy.stages.size() - 1 : 0;
      const int kth = digits ? std::stoi(number) : 0;
      if (stage.compare(0, kReefing.size(), kReefing) != 0 || kth < 1 || static_cast<std::size_t>(kth) > reefed) {
        fail("body " + Quoted(body) + " has no reefed stage " + Quoted(stage) + " (it has " + std::to_string(reefed) +
             ": \"reefing1\" … in the order of its canopy.reefing)");
      }
      t.stage_ = static_cast<std::size_t>(kth - 1);
    } else if (is_canopy) {
      t.stage_ = canopy.stages.size() - 1;  // the full-open stage
    }
    const auto canopy_field = [&](Field field, Dimension d, bool positive) {
      if (!is_canopy) fail("body " + Quoted(body) + " has no canopy table (no inflation stages)");
      t.field_ = field;
      t.to_si_ = factor(d);
      t.positive_ = positive;
    };
    if (f == "mass" || f == "diameter" || f == "initial_drag_area" || f == "apparent_mass_coefficient") {
      if (!stage.empty()) fail("a reefed stage has no " + f + " (the body's: \"bodies." + body + "." + f + "\")");
    }
    if (f == "cutter_time" && stage.empty()) {
      fail("the full-open stage has no cutter (a reefed stage's: \"bodies." + body + ".reefing1.cutter_time\")");
    }
    if (f == "mass") {
      t.field_ = Field::kMass;
      t.to_si_ = factor(Dimension::kMass);
      t.positive_ = true;
    } else if (f == "drag_area" && !is_canopy) {
      if (node.aero.kind != mb::NodeAero::Kind::kDragArea) {
        fail("body " + Quoted(body) + " has no drag_area");
      }
      t.field_ = Field::kDragArea;
      t.to_si_ = factor(Dimension::kArea);
    } else if (f == "drag_area") {
      canopy_field(Field::kStageDragArea, Dimension::kArea, false);
    } else if (f == "diameter") {
      canopy_field(Field::kDiameter, Dimension::kLength, true);
    } else if (f == "initial_drag_area") {
      canopy_field(Field::kInitialDragArea, Dimension::kArea, false);
    } else if (f == "fill_constant") {
      canopy_field(Field::kFillConstant, Dimension::kNone, false);
    } else if (f == "opening_exponent") {
      canopy_field(Field::kOpeningExponent, Dimension::kNone, true);
    } else if (f == "overinflation") {
      canopy_field(Field::kOverinflation, Dimension::kNone, true);
    } else if (f == "overinflation_time") {
      canopy_field(Field::kOverinflationTime, Dimension::kNone, true);
    } else if (f == "apparent_mass_coefficient") {
      canopy_field(Field::kApparentMass, Dimension::kNone, false);
    } else {
      canopy_field(Field::kCutterTime, Dimension::kTime, false);
    }
    return t;
  }

  if (k->table == "links" || k->table == "risers") {
    const auto find_riser = [&] {
      return Locate(base, base.initial_risers, sequence::Action::Kind::kAddRiser,
                    [](const sequence::Action& a) -> const mb::Riser& { return a.riser; }, k->name);
    };
    if (k->table == "risers") {
      const auto at = find_riser();
      if (!at) fail("the base case has no riser " + Quoted(k->name));
      place(*at, Item::kInitialRiser, Item::kAddedRiser);
    } else {
      const auto at = Locate(base, base.initial.links, sequence::Action::Kind::kAddLink,
                             [](const sequence::Action& a) -> const mb::Link& { return a.link; }, k->name);
      if (!at) {
        fail("the base case has no link " + Quoted(k->name) +
             (find_riser() ? " (it is a riser: \"risers." + k->name + "." + k->field + "\")" : ""));
      }
      place(*at, Item::kInitialLink, Item::kAddedLink);
      if (!at->added && base.initial.links[at->index].law.form == mb::LinkLaw::Form::kCase1974) {
        fail("link " + Quoted(k->name) + " has the 1974 laws (law_1974): its items are "
             "[case_1974]'s, which a sweep does not reach");
      }
    }
    if (k->field == "stiffness") {
      t.field_ = Field::kStiffness;
      t.to_si_ = factor(Dimension::kStiffness);
      t.positive_ = true;
    } else if (k->field == "damping") {
      t.field_ = Field::kDamping;
      t.to_si_ = factor(Dimension::kDamping);
    } else if (k->field == "rest_length") {
      t.field_ = Field::kRestLength;
      t.to_si_ = factor(Dimension::kLength);
      t.positive_ = true;
    } else {
      t.field_ = Field::kMassPerLength;
      t.to_si_ = factor(Dimension::kMass) / factor(Dimension::kLength);
    }
    return t;
  }

  // events
  const auto e = FindByName(base.events, k->name);
  if (!e) fail("the base case has no event " + Quoted(k->name));
  t.item_ = Item::kEvent;
  t.event_ = *e;
  const sequence::Event& event = base.events[*e];
  using TK = sequence::Trigger::Kind;
  const TK kind = event.trigger.kind;
  if (k->field == "value") {
    t.field_ = Field::kTriggerValue;
    if (kind == TK::kTime) {
      t.to_si_ = factor(Dimension::kTime);
      t.signed_ = true;
    } else if (kind == TK::kAltitude) {
      t.to_si_ = factor(Dimension::kLength);
      t.signed_ = true;
    } else if (kind == TK::kDynamicPressure) {
      t.to_si_ = factor(Dimension::kPressure);
      t.positive_ = true;
    } else {
      fail("event " + Quoted(k->name) + "'s trigger (" +
           (kind == TK::kLinkStretch ? "line_stretch" : "after") +
           ") has no value" + (kind == TK::kAfterEvent ? " (its delay: \"events." + k->name + ".delay\")" : ""));
    }
    return t;
  }
  if (k->field == "delay") {
    if (kind != TK::kAfterEvent) fail("event " + Quoted(k->name) + "'s trigger is not `after` an event: no delay");
    t.field_ = Field::kDelay;
    t.to_si_ = factor(Dimension::kTime);
    return t;
  }
  // drag_area, fill_time: of the event's one set_drag_area action.
  std::size_t found = 0;
  for (std::size_t a = 0; a < event.actions.size(); ++a) {
    if (event.actions[a].kind != sequence::Action::Kind::kSetDragArea) continue;
    if (found++ == 0) t.index_ = a;
  }
  if (found != 1) {
    fail("event " + Quoted(k->name) + " has " + std::to_string(found) +
         " set_drag_area actions: the key needs exactly one");
  }
  t.field_ = k->field == "drag_area" ? Field::kSetDragArea : Field::kFillTime;
  t.to_si_ = factor(k->field == "drag_area" ? Dimension::kArea : Dimension::kTime);
  return t;
}

template <typename C>
auto& SequenceOverlayTarget::NodeIn(C& c) const {
  return item_ == Item::kInitialNode ? c.initial.nodes[index_] : ActionIn(c).node;
}

template <typename C>
auto& SequenceOverlayTarget::RiserIn(C& c) const {
  return item_ == Item::kInitialRiser ? c.initial_risers[index_] : ActionIn(c).riser;
}

template <typename C>
auto& SequenceOverlayTarget::LawIn(C& c) const {
  if (item_ == Item::kInitialLink) return c.initial.links[index_].law;
  if (item_ == Item::kAddedLink) return ActionIn(c).link.law;
  return RiserIn(c).law;
}

template <typename C>
auto& SequenceOverlayTarget::Item1974In(C& c) const {
  return Item1974(*NodeIn(c).aero.canopy.law_1974, item_1974_);
}

std::optional<mb::Canopy1974Refusal> SequenceOverlayTarget::RebuildCanopy1974(sequence::SequenceCase& c) const {
  mb::Node& node = NodeIn(c);
  return mb::BuildStages1974(&node.aero.canopy, node.aero.drag_area.from_m2);
}

void SequenceOverlayTarget::Apply(sequence::SequenceCase& c, double value) const {
  Set(c, value);
  if (!canopy_1974_) return;
  if (const std::optional<mb::Canopy1974Refusal> no = RebuildCanopy1974(c)) {
    throw InputError(key_ + " = " + io::FormatNumber(value) + ": " + no->why);
  }
}

void SequenceOverlayTarget::Set(sequence::SequenceCase& c, double value) const {
  std::string why = io::CheckMagnitude(value);  // as the case reader checks every number
  if (why.empty() && !signed_) {
    why = io::CheckMessage(value, positive_ ? io::Check::kPositive : io::Check::kNonNegative);
  }
  if (why.empty() && field_ == Field::kOverinflation && !(value >= 1.0)) {
    why = "must not be less than 1 (the peak CdS is overinflation × the stage's)";
  }
  if (why.empty() && field_ == Field::kOverinflationTime && !(value < 1.0)) {
    why = "must be less than 1 (a fraction of the fill time)";
  }
  if (!why.empty()) throw InputError(key_ + " = " + io::FormatNumber(value) + ": " + why);
  const double si = value * to_si_;
  switch (field_) {
    case Field::kMass: NodeIn(c).mass_kg = si; return;
    case Field::kDiameter: NodeIn(c).aero.canopy.diameter_m = si; return;
    case Field::kApparentMass: NodeIn(c).aero.canopy.apparent_mass_coefficient = si; return;
    case Field::kItem1974: Item1974In(c) = si; return;
    case Field::kInitialDragArea: NodeIn(c).aero.drag_area = {si, si, 0.0, 0.0}; return;
    case Field::kStageDragArea: StageIn(c).drag_area_m2 = si; return;
    case Field::kFillConstant: StageIn(c).fill_constant = si; return;
    case Field::kOpeningExponent: StageIn(c).exponent = si; return;
    case Field::kOverinflation: StageIn(c).overinflation = si; return;
    case Field::kOverinflationTime: StageIn(c).overinflation_fraction = si; return;
    case Field::kCutterTime: StageIn(c).cutter_time_s = si; return;
    case Field::kDragArea: NodeIn(c).aero.drag_area = {si, si, 0.0, 0.0}; return;
    case Field::kTriggerValue: EventIn(c).trigger.value = si; return;
    case Field::kDelay: EventIn(c).trigger.delay_s = si; return;
    case Field::kSetDragArea: ActionIn(c).drag_area_m2 = si; return;
    case Field::kFillTime: ActionIn(c).fill_s = si; return;
    case Field::kMassPerLength: RiserIn(c).mass_per_length_kg_per_m = si; return;
    case Field::kDamping: LawIn(c).damping_Ns_per_m = si; return;
    case Field::kRestLength: LawIn(c).rest_length_m = si; return;
    case Field::kStiffness: break;
  }
  mb::LinkLaw& law = LawIn(c);
  if (law.form == mb::LinkLaw::Form::kLinear) {
    law.stiffness_N_per_m = si;
    return;
  }
  const double k = Stiffness(law);
  if (!(k > 0)) throw InputError(key_ + ": the link's law has no positive first-segment slope to scale");
  const double scale = si / k;
  for (const double load : law.load_N) {
    // A scaled load past the cap in case units is a law no case file could hold.
    if (const std::string big = io::CheckMagnitude(load * scale / force_to_si_); !big.empty()) {
      throw InputError(key_ + " = " + io::FormatNumber(value) + ": makes a load " +
                       io::FormatNumber(load * scale / force_to_si_) + ", which " + big);
    }
  }
  for (double& load : law.load_N) load *= scale;
}

double SequenceOverlayTarget::BaseValue(const sequence::SequenceCase& base) const {
  double si = 0;
  switch (field_) {
    case Field::kMass: si = NodeIn(base).mass_kg; break;
    case Field::kDiameter: si = NodeIn(base).aero.canopy.diameter_m; break;
    case Field::kApparentMass: si = NodeIn(base).aero.canopy.apparent_mass_coefficient; break;
    case Field::kItem1974: si = Item1974In(base); break;
    case Field::kInitialDragArea: si = NodeIn(base).aero.drag_area.from_m2; break;
    case Field::kStageDragArea: si = StageIn(base).drag_area_m2; break;
    case Field::kFillConstant: si = StageIn(base).fill_constant; break;
    case Field::kOpeningExponent: si = StageIn(base).exponent; break;
    case Field::kOverinflation: si = StageIn(base).overinflation; break;
    case Field::kOverinflationTime: si = StageIn(base).overinflation_fraction; break;
    case Field::kCutterTime: si = StageIn(base).cutter_time_s; break;
    case Field::kDragArea: si = NodeIn(base).aero.drag_area.from_m2; break;
    case Field::kTriggerValue: si = EventIn(base).trigger.value; break;
    case Field::kDelay: si = EventIn(base).trigger.delay_s; break;
    case Field::kSetDragArea: si = ActionIn(base).drag_area_m2; break;
    case Field::kFillTime: si = ActionIn(base).fill_s; break;
    case Field::kMassPerLength: si = RiserIn(base).mass_per_length_kg_per_m; break;
    case Field::kDamping: si = LawIn(base).damping_Ns_per_m; break;
    case Field::kRestLength: si = LawIn(base).rest_length_m; break;
    case Field::kStiffness: si = Stiffness(LawIn(base)); break;
  }
  return si / to_si_;
}

std::vector<SequenceOverlayTarget> ResolveSequenceTargets(const std::vector<std::string>& keys,
                                                          const sequence::SequenceCase& base,
                                                          units::UnitSystem units) {
  std::vector<SequenceOverlayTarget> targets;
  targets.reserve(keys.size());
  for (const std::string& key : keys) targets.push_back(SequenceOverlayTarget::Resolve(key, base, units));
  return targets;
}

sequence::SequenceCase ApplySequenceTargets(const sequence::SequenceCase& base,
                                      const std::vector<SequenceOverlayTarget>& targets,
                                      const std::vector<double>& values) {
  sequence::SequenceCase c = base;
  const auto drawn = [&](std::size_t p) { return !std::isnan(values[p]); };
  for (const bool first : {true, false}) {
    for (std::size_t p = 0; p < targets.size(); ++p) {
      if (targets[p].first_pass() != first || !drawn(p)) continue;
      if (targets[p].sets_canopy_1974()) {
        targets[p].Set(c, values[p]);  // its stages below, once every item is set
      } else {
        targets[p].Apply(c, values[p]);
      }
    }
  }
  // A 1974 canopy's stages from all its drawn items; a refusal names the key of the item it
  // blames when that item is drawn, else the canopy's first drawn key.
  for (std::size_t p = 0; p < targets.size(); ++p) {
    if (!targets[p].sets_canopy_1974() || !drawn(p)) continue;
    const std::optional<mb::Canopy1974Refusal> no = targets[p].RebuildCanopy1974(c);
    if (!no) continue;
    std::size_t blamed = p;
    for (std::size_t q = p; q < targets.size(); ++q) {
      if (drawn(q) && targets[q].same_body(targets[p]) && targets[q].item_1974() == no->item) blamed = q;
    }
    throw InputError(targets[blamed].key() + " = " + io::FormatNumber(values[blamed]) + ": " + no->why);
  }
  return c;
}

}  // namespace drogue::core::sweep
