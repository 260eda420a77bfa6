#include "core/io/toml_sequence.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include <toml++/toml.h>

#include "core/io/case_fields.h"
#include "core/io/input_file.h"
#include "core/io/toml_bodies.h"
#include "core/io/toml_environment.h"
#include "core/io/toml_case_parts.h"
#include "core/io/toml_gravity.h"
#include "core/io/toml_parse.h"
#include "core/io/toml_table.h"
#include "core/models/added_mass.h"
#include "core/models/case.h"
#include "core/models/environment.h"
#include "core/models/parachute_inflation.h"
#include "core/multibody/canopy_1974_schedule.h"
#include "core/multibody/multibody_system.h"
#include "core/quaternion/quaternion_model.h"

using drogue::core::models::BodyInitialData;
using drogue::core::models::Case;
using drogue::core::quaternion::CaseMultibodyIndex;
using drogue::core::models::DeceleratorMassParams;
using drogue::core::models::ForebodyAeroTables;
using drogue::core::models::InflationMode;
using drogue::core::models::InflationParams;
using drogue::core::quaternion::MakeCaseMultibodyModel;
using drogue::core::models::MakeEnvironment;
using drogue::core::models::MakeForebodyAeroParams;
using drogue::core::models::MakeForebodyAeroTables;
using drogue::core::quaternion::MakeQuaternionModel;
using drogue::core::multibody::QuaternionModel;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::models::kListingG0;
using drogue::core::models::kReefingBoundaryCount;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;
namespace mb = multibody;
using units::Dimension;
using units::UnitSystem;

/// The top-level tables that make a file a sequence case.
constexpr const char* kSequenceTables[] = {"sequence", "bodies", "links", "risers", "events"};  // [case_1974] only with them

/// The longest name of a body, link or event: it heads CSV columns ("NAME.px").
constexpr std::size_t kMaxNameChars = 40;

/// The largest bead count of one riser: far beyond the 20 of issue 14's benchmark, and small
/// enough that a typo (1e9) is refused before it allocates.
constexpr double kMaxBeads = 1000;

std::string Number(double v) { return FormatNumber(v); }

class Reader {
 public:
  Reader(const toml::table& root, const Context& context) : top_(&root, "", context), context_(context) {}

  SequenceCaseFile Read() {
    SequenceCaseFile out;
    sequence::SequenceCase& s = out.sequence;
    s.title = top_.String("title");
    if (const std::string why = CheckTitle(s.title); !why.empty()) {
      top_.Fail("title", "= " + QuotedExcerpt(s.title) + " " + why, top_.Get("title"));
    }
    const std::string units = top_.String("units");
    if (units == "english") units_ = UnitSystem::kEnglish;
    else if (units == "metric") units_ = UnitSystem::kMetric;
    else top_.Fail("units", "= " + QuotedExcerpt(units) + " must be \"english\" or \"metric\"", top_.Get("units"));
    out.units = units_;

    ReadEnvironmentTable(s.initial);
    ReadSequenceTable(s);
    ReadCase1974(s);
    out.case_1974 = pair_case_;

    std::vector<Table> bodies = ArrayOfTables(top_, "bodies");
    if (bodies.empty()) context_.Fail("bodies", "is missing (a sequence case starts with at least one [[bodies]])");
    for (Table& b : bodies) {
      mb::NodeInitialState initial;
      const int index = static_cast<int>(s.initial.nodes.size());
      s.initial.nodes.push_back(b.Has("law_1974") ? ReadPairBody(b, index, &initial) : ReadNode(b, &initial));
      s.initial_state.push_back(initial);
    }
    for (Table& l : ArrayOfTables(top_, "links")) {
      if (l.Has("law_1974")) {
        s.initial.links.push_back(ReadPairLink(l));
        continue;
      }
      std::string end_a, end_b;
      mb::Link link = ReadLink(l, &end_a, &end_b);
      link.a.node = InitialNode(l, "a", end_a, s.initial);
      link.b.node = InitialNode(l, "b", end_b, s.initial);
      s.initial.links.push_back(std::move(link));
    }
    FinishCase1974(s);
    for (Table& r : ArrayOfTables(top_, "risers")) {
      std::string end_a, end_b;
      mb::Riser riser = ReadRiser(r, &end_a, &end_b);
      riser.a.node = InitialNode(r, "a", end_a, s.initial);
      riser.b.node = InitialNode(r, "b", end_b, s.initial);
      // The run expands them (ExpandRiser) and knows them as risers (release as a whole).
      s.initial_risers.push_back(std::move(riser));
    }
    std::vector<Table> events = ArrayOfTables(top_, "events");
    for (Table& e : events) s.events.push_back(ReadEvent(e));
    CheckReferences(s, events);
    top_.Finish();
    return out;
  }

 private:
  // ---- small readers -------------------------------------------------------------------

  double Factor(Dimension d) const { return units::ToSiFactor(d, units_); }

  /// Every element of the array of tables `key` ([[key]] or an inline array of tables).
  std::vector<Table> ArrayOfTables(Table& parent, std::string_view key) {
    std::vector<Table> out;
    const toml::node* node = parent.Get(key);
    if (node == nullptr) return out;
    const toml::array* array = node->as_array();
    if (array == nullptr) parent.Fail(key, "= " + Show(*node) + " must be an array of tables ([[" + std::string(key) + "]])", node);
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::table* t = (*array)[i].as_table();
      const std::string path = parent.Key(key) + "[" + std::to_string(i + 1) + "]";
      if (t == nullptr) context_.Fail(path, "= " + Show((*array)[i]) + " must be a table", &(*array)[i]);
      out.emplace_back(t, path, context_);
    }
    return out;
  }

  /// A required sub-table (inline or not).
  Table RequireSub(Table& t, std::string_view key, const std::string& what) {
    Table sub = t.Sub(key);
    if (!sub.present()) context_.Fail(t.Key(key), "is missing (" + what + ")");
    return sub;
  }

  /// A number of dimension `d` in SI; `minimum` with `strict` (> minimum) or not (≥).
  double Quantity(Table& t, std::string_view key, Dimension d, double minimum, bool strict) {
    const toml::node& node = t.Require(key);
    return CheckedQuantity(t, key, node, d, minimum, strict);
  }
  std::optional<double> OptionalQuantity(Table& t, std::string_view key, Dimension d, double minimum,
                                         bool strict) {
    const toml::node* node = t.Get(key);
    if (node == nullptr) return std::nullopt;
    return CheckedQuantity(t, key, *node, d, minimum, strict);
  }
  double CheckedQuantity(Table& t, std::string_view key, const toml::node& node, Dimension d, double minimum,
                         bool strict) {
    const double v = t.ToNumber(key, node);
    if (strict ? !(v > minimum) : !(v >= minimum)) {
      t.Fail(key, "= " + Number(v) + (strict ? " must be greater than " : " must not be less than ") + Number(minimum),
             &node);
    }
    return v * Factor(d);
  }

  /// A name of a body, link or event: 1–40 characters of letters, digits, '_' and '-' (it
  /// heads CSV columns and the summary's lines).
  std::string Name(Table& t, std::string_view key) {
    const std::string name = t.String(key);
    const bool ok = !name.empty() && name.size() <= kMaxNameChars &&
                    std::all_of(name.begin(), name.end(), [](char ch) {
                      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
                    });
    if (!ok) {
      t.Fail(key, "= " + QuotedExcerpt(name) + " must be 1 to " + std::to_string(kMaxNameChars) +
                      " letters, digits, '_' or '-'", t.Get(key));
    }
    return name;
  }

  /// One of `choices` (for messages: "rigid" | "point").
  std::string Choice(Table& t, std::string_view key, std::initializer_list<const char*> choices) {
    const std::string v = t.String(key);
    std::string list;
    for (const char* c : choices) {
      if (v == c) return v;
      list += std::string(list.empty() ? "" : " | ") + "\"" + c + "\"";
    }
    t.Fail(key, "= " + QuotedExcerpt(v) + " must be " + list, t.Get(key));
  }

  Eigen::Vector3d Vector(Table& t, std::string_view key, bool required, Dimension d) {
    const std::array<double, 3> v = ReadVector3(t, key, required, d, units_);
    return {v[0], v[1], v[2]};
  }

  // ---- tables --------------------------------------------------------------------------

  void ReadEnvironmentTable(mb::Model& model) {
    Case scratch;  // the environment readers fill a Case (its other fields stay unused)
    scratch.units = units_;
    Table environment = top_.Sub("environment");
    ReadGravity(environment, scratch);
    ReadEnvironment(environment, scratch);
    environment.Finish();
    ConvertCase(scratch, units_, Direction::kToSi);
    model.environment = MakeEnvironment(scratch);
    model.gravity = scratch.gravity;
    environment_ = scratch;
  }

  void ReadSequenceTable(sequence::SequenceCase& s) {
    Table t = RequireSub(top_, "sequence", "t_end, output_interval");
    s.t0_s = OptionalQuantity(t, "t_start", Dimension::kTime, -kMaxCaseMagnitude, false).value_or(0.0);
    s.t_end_s = Quantity(t, "t_end", Dimension::kTime, s.t0_s, true);
    s.output_interval_s = Quantity(t, "output_interval", Dimension::kTime, 0.0, true);
    if (auto floor = OptionalQuantity(t, "floor_altitude", Dimension::kLength, -kMaxCaseMagnitude, false)) {
      s.floor_altitude_m = *floor;
    }
    t.Finish();
  }

  // ---- the 1974 pair's laws ([case_1974], law_1974) -----------------------------------

  /// [case_1974]: the 1974 pair's items as a pair TOML case has them (ReadEmbeddedPairCase),
  /// with this case's units, [environment] and times; its model, whose laws the bodies and
  /// the link marked law_1974 take.
  void ReadCase1974(const sequence::SequenceCase& s) {
    const toml::node* node = top_.Get("case_1974");
    if (node == nullptr) return;
    if (!node->is_table()) top_.Fail("case_1974", "must be a table, not " + Show(*node), node);
    Case c = ReadEmbeddedPairCase(*node->as_table(), "case_1974", context_, units_);
    c.title = "case_1974";
    c.gravity = environment_.gravity;  // SI, as c after ReadEmbeddedPairCase
    c.atmosphere = environment_.atmosphere;
    c.wind = environment_.wind;
    // The schedule is the sequence's: DT1 the output interval (the RK4 step of a run that
    // asks for one, and DP5(4)'s first step), no altitude stop (the floor is the sequence's).
    c.control.t0 = s.t0_s;
    c.control.ttt = s.t_end_s;
    c.control.dt1 = s.output_interval_s;
    c.control.dtp = 1;
    c.control.hhh = -kMaxCaseMagnitude;
    pair_case_ = c;
    auto model = std::make_shared<QuaternionModel>(MakeQuaternionModel(c, QuaternionOptions{}));
    pair_model_ = model;
    pair_ = MakeCaseMultibodyModel(*model);
    pair_initial_ = mb::MultibodySystem(pair_).UnpackState(model->initial_state);
  }

  /// A body with law_1974 = "forebody" | "decelerator": the pair's body of [case_1974], its
  /// mass, inertia, aerodynamics and initial state all from there.
  mb::Node ReadPairBody(Table& b, int index, mb::NodeInitialState* initial) {
    if (!pair_model_) {
      b.Fail("law_1974", "is given but the case has no [case_1974] (the 1974 items)", b.Get("law_1974"));
    }
    const std::string name = Name(b, "name");
    const bool forebody = Choice(b, "law_1974", {"forebody", "decelerator"}) == "forebody";
    int& slot = forebody ? pair_forebody_ : pair_decelerator_;
    if (slot >= 0) b.Fail("law_1974", "= " + Show(*b.Get("law_1974")) + " is given to two bodies", b.Get("law_1974"));
    if (!forebody && !pair_model_->has_decelerator) {
      b.Fail("law_1974", "= \"decelerator\" but [case_1974] has no [decelerator]", b.Get("law_1974"));
    }
    slot = index;
    const int pair_index = forebody ? CaseMultibodyIndex::kForebody : CaseMultibodyIndex::kDecelerator;
    mb::Node n = pair_.nodes[static_cast<std::size_t>(pair_index)];
    n.name = name;
    *initial = pair_initial_[static_cast<std::size_t>(pair_index)];
    b.Finish();  // every other key is [case_1974]'s
    if (!kind_.emplace(n.name, n.kind).second) b.Fail("name", "= " + QuotedExcerpt(n.name) + " is already the name of a body", b.Get("name"));
    return n;
  }

  /// A link with law_1974 = "tether": the pair's quasilinear lines + tether (or constant
  /// spring) of [case_1974], from the forebody's attachment to the decelerator's confluence.
  mb::Link ReadPairLink(Table& l) {
    const std::string name = LinkName(l);
    Choice(l, "law_1974", {"tether"});
    if (pair_forebody_ < 0 || pair_decelerator_ < 0) {
      l.Fail("law_1974", "= \"tether\" needs the bodies with law_1974 = \"forebody\" and \"decelerator\"", l.Get("law_1974"));
    }
    if (pair_tether_) l.Fail("law_1974", "= \"tether\" is given to two links", l.Get("law_1974"));
    pair_tether_ = true;
    mb::Link link = pair_.links[CaseMultibodyIndex::kTether];
    link.name = name;
    link.a.node = pair_forebody_;
    link.b.node = pair_decelerator_;
    l.Finish();  // the ends and the law are [case_1974]'s
    return link;
  }

  /// The pair's laws bound to this case's bodies (Model::case_1974); every body and link of
  /// [case_1974] must be given.
  void FinishCase1974(sequence::SequenceCase& s) {
    if (!pair_model_) return;
    if (pair_forebody_ < 0) context_.Fail("case_1974", "is given but no [[bodies]] has law_1974 = \"forebody\"");
    if (pair_model_->has_decelerator && pair_decelerator_ < 0) {
      context_.Fail("case_1974", "has a [decelerator] but no [[bodies]] has law_1974 = \"decelerator\"");
    }
    if (pair_model_->has_decelerator && !pair_tether_) {
      context_.Fail("case_1974", "has a [tether] but no [[links]] has law_1974 = \"tether\"");
    }
    mb::Case1974Binding b = *pair_.case_1974;
    b.forebody = pair_forebody_;
    b.decelerator = pair_decelerator_;
    s.initial.case_1974 = b;
    s.case_1974_model = pair_model_;
  }

  /// A body: [[bodies]] (with `initial`) or an add_body action's `body` (without).
  mb::Node ReadNode(Table& b, mb::NodeInitialState* initial) {
    mb::Node n;
    n.name = Name(b, "name");
    const bool rigid = Choice(b, "kind", {"rigid", "point"}) == "rigid";
    n.kind = rigid ? mb::Node::Kind::kRigidBody : mb::Node::Kind::kPointMass;
    n.mass_kg = ReadBodyMass(b, units_);
    if (rigid) {
      const auto I = ReadBodyInertia(b, units_);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) n.I_Bcm_B(i, j) = I[i][j];
      }
    } else {
      b.Forbid("inertia", "for a point mass");
    }
    ReadAero(b, rigid, &n);
    if (initial != nullptr) {
      const BodyInitialData in = ReadBodyInitial(b, units_, rigid);
      initial->p_IBcm_I = {in.p_IBcm_I[0], in.p_IBcm_I[1], in.p_IBcm_I[2]};
      initial->v_IBcm_I = {in.v_IBcm_I[0], in.v_IBcm_I[1], in.v_IBcm_I[2]};
      initial->q_IB = Eigen::Quaterniond(in.q_IB[0], in.q_IB[1], in.q_IB[2], in.q_IB[3]);
      initial->w_IB_B = {in.w_IB_B[0], in.w_IB_B[1], in.w_IB_B[2]};
    } else {
      b.Forbid("initial", "for a body an event adds (it starts at its host's point, moving with it)");
    }
    b.Finish();
    if (!kind_.emplace(n.name, n.kind).second) b.Fail("name", "= " + QuotedExcerpt(n.name) + " is already the name of a body", b.Get("name"));
    return n;
  }

  /// drag_area [reefed_drag_area] | [forebody_aero] | neither (no aerodynamic load).
  void ReadAero(Table& b, bool rigid, mb::Node* n) {
    if (b.Has("drag_area") && b.Has("forebody_aero")) {
      b.Fail("drag_area", "and " + b.Key("forebody_aero") + " are both given; a body has one aerodynamic model",
             b.Get("drag_area"));
    }
    if (auto full = OptionalQuantity(b, "drag_area", Dimension::kArea, 0.0, false)) {
      double start = *full;
      if (const toml::node* node = b.Get("reefed_drag_area")) {
        start = CheckedQuantity(b, "reefed_drag_area", *node, Dimension::kArea, 0.0, false);
        if (start > *full) {
          b.Fail("reefed_drag_area", "= " + Show(*node) + " exceeds drag_area = " + Number(*full / Factor(Dimension::kArea)),
                 node);
        }
      }
      n->aero.kind = mb::NodeAero::Kind::kDragArea;
      n->aero.drag_area = {start, start, 0.0, 0.0};
      full_drag_area_[n->name] = *full;
      Table canopy = b.Sub("canopy");
      if (canopy.present()) {
        if (const toml::node* reefed = b.Get("reefed_drag_area")) {
          b.Fail("reefed_drag_area", "and " + b.Key("canopy") + " are both given; a canopy's reefed stages are its canopy.reefing",
                 reefed);
        }
        const double initial = ReadCanopy(canopy, *full, &n->aero.canopy);
        n->aero.drag_area = {initial, initial, 0.0, 0.0};
        canopies_.insert(n->name);
      }
      return;
    }
    b.Forbid("reefed_drag_area", "without drag_area");
    b.Forbid("canopy", "without drag_area (the full-open CdS)");
    Table aero = b.Sub("forebody_aero");
    if (!aero.present()) return;
    if (!rigid) b.Fail("forebody_aero", "is given for a point mass (the tables need an attitude)", b.Get("forebody_aero"));
    Case scratch;  // the [forebody.aero] reader fills a Case; S, D and the tables are taken
    scratch.units = units_;
    const Eigen::Vector3d p_BcmBo_B = Vector(aero, "reference_point", false, Dimension::kLength);
    ReadForebodyAeroWithReference(aero, scratch);
    ConvertCase(scratch, units_, Direction::kToSi);
    n->aero.kind = mb::NodeAero::Kind::kForebodyTables;
    n->aero.forebody.params = MakeForebodyAeroParams(*scratch.forebody_aero, scratch.forebody.ref_area,
                                                     scratch.forebody.ref_length);
    n->aero.forebody.tables = std::make_shared<const ForebodyAeroTables>(MakeForebodyAeroTables(*scratch.forebody_aero));
    n->aero.forebody.p_BcmBo_B = p_BcmBo_B;
  }

  /// One stage's opening keys (fill_constant, opening_exponent, overinflation,
  /// overinflation_time) into `stage`.
  void ReadOpening(Table& t, mb::CanopyStage* stage) {
    stage->fill_constant = Quantity(t, "fill_constant", Dimension::kNone, 0.0, false);
    stage->exponent = OptionalQuantity(t, "opening_exponent", Dimension::kNone, 0.0, true).value_or(1.0);
    const toml::node* k = t.Get("overinflation");
    stage->overinflation = k ? CheckedQuantity(t, "overinflation", *k, Dimension::kNone, 1.0, false) : 1.0;
    const toml::node* fraction = t.Get("overinflation_time");
    if (stage->overinflation > 1.0) {
      if (fraction == nullptr) {
        t.Fail("overinflation", "= " + Show(*k) + " needs " + t.Key("overinflation_time") +
                                    " (the peak's time, a fraction of the fill time in (0, 1))", k);
      }
      const double f = t.ToNumber("overinflation_time", *fraction);
      if (!(f > 0.0 && f < 1.0)) {
        t.Fail("overinflation_time", "= " + Show(*fraction) + " must lie between 0 and 1 (a fraction of the fill time: "
                                     "the peak, then back to the stage's drag_area at the fill time)", fraction);
      }
      stage->overinflation_fraction = f;
    } else if (fraction != nullptr) {
      t.Fail("overinflation_time", "is not used without overinflation > 1", fraction);
    }
  }

  /// [bodies.canopy] of a body whose drag_area is `full_m2`: its stages into `canopy`;
  /// returns the CdS before line stretch (initial_drag_area).
  double ReadCanopy(Table& c, double full_m2, mb::CanopyInflation* canopy) {
    if (const toml::node* law = c.Get("law")) {
      const std::string name = c.String("law");
      if (name == "1974") return ReadCanopy1974(c, full_m2, canopy);
      if (name != "opening_profile") {
        c.Fail("law", "= " + QuotedExcerpt(name) + " must be \"opening_profile\" (the default) or \"1974\"", law);
      }
    }
    canopy->diameter_m = Quantity(c, "diameter", Dimension::kLength, 0.0, true);
    const double initial = OptionalQuantity(c, "initial_drag_area", Dimension::kArea, 0.0, false).value_or(0.0);
    const double area = Factor(Dimension::kArea);
    if (initial > full_m2) {
      c.Fail("initial_drag_area", "= " + Number(initial / area) + " exceeds drag_area = " + Number(full_m2 / area),
             c.Get("initial_drag_area"));
    }
    for (Table& r : ArrayOfTables(c, "reefing")) {
      mb::CanopyStage stage;
      stage.drag_area_m2 = Quantity(r, "drag_area", Dimension::kArea, 0.0, false);
      if (stage.drag_area_m2 > full_m2) {
        r.Fail("drag_area", "= " + Number(stage.drag_area_m2 / area) + " exceeds the canopy's drag_area = " +
                                Number(full_m2 / area) + " (a reefed stage opens less than the full canopy)",
               r.Get("drag_area"));
      }
      stage.cutter_time_s = Quantity(r, "cutter_time", Dimension::kTime, 0.0, false);
      ReadOpening(r, &stage);
      r.Finish();
      canopy->stages.push_back(stage);
    }
    mb::CanopyStage full;  // the full-open stage: the canopy table's own opening keys
    full.drag_area_m2 = full_m2;
    ReadOpening(c, &full);
    canopy->stages.push_back(full);
    // k_a of the air the canopy carries (core/multibody/canopy_apparent_mass.h); 0: none.
    if (const toml::node* k = c.Get("apparent_mass_coefficient")) {
      canopy->apparent_mass_coefficient =
          CheckedQuantity(c, "apparent_mass_coefficient", *k, Dimension::kNone, 0.0, false);
      if (canopy->apparent_mass_coefficient > 0.0) {
        if (!(full_m2 > 0.0)) {
          c.Fail("apparent_mass_coefficient", "= " + Show(*k) + " needs drag_area > 0 (the apparent mass's "
                 "volume scales as (CdS/drag_area)^(3/2))", k);
        }
        for (std::size_t i = 0; i < canopy->stages.size(); ++i) {
          const mb::CanopyStage& st = canopy->stages[i];
          if (st.fill_constant > 0.0 && st.exponent < 1.0) {
            const bool last = i + 1 == canopy->stages.size();
            c.Fail("apparent_mass_coefficient", "= " + Show(*k) + " needs opening_exponent >= 1 (" +
                   (last ? c.Key("opening_exponent") : c.Key("reefing") + "[" + std::to_string(i + 1) + "].opening_exponent") +
                   " = " + Number(st.exponent) + ": dCdS/dt, and so dm_a/dt, is unbounded at the stage's start)", k);
          }
        }
      }
    }
    c.Finish();
    return initial;
  }

  /// [bodies.canopy] with law = "1974": the 1974 decelerator's inflation items (the pair's
  /// [inflation] keys TR0–TR3, SPR0–SPR3, PCT01–PCT03, POROS), CCAP0 (CCAP at α = 0:
  /// CdS = CCAP0·SP) and, with OPAM, its mass items (the pair's [decelerator] keys) for the
  /// apparent mass MPAL. Stages from line stretch: SPR0 until TR0, then each stage k whose
  /// interval (TR(k−1), TRk] is not empty; returns the CdS before line stretch (the bag's,
  /// initial_drag_area, default 0).
  double ReadCanopy1974(Table& c, double full_m2, mb::CanopyInflation* canopy) {
    canopy->law = mb::CanopyInflation::Law::k1974;
    mb::Canopy1974& l = canopy->law_1974.emplace();
    l.drag_coefficient = Quantity(c, "CCAP0", Dimension::kNone, 0.0, true);
    const double initial = OptionalQuantity(c, "initial_drag_area", Dimension::kArea, 0.0, false).value_or(0.0);
    InflationParams& p = l.schedule;
    p.mode = InflationMode::kAutomatic;
    for (int k = 0; k < kReefingBoundaryCount; ++k) {
      const std::string i = std::to_string(k);
      p.stage_offset[k] = Quantity(c, "TR" + i, Dimension::kTime, 0.0, false);
      p.stage_area[k] = Quantity(c, "SPR" + i, Dimension::kArea, 0.0, false);
      if (k > 0) p.overinflation[k - 1] = Quantity(c, "PCT0" + i, Dimension::kNone, 0.0, false);
    }
    p.porosity = Quantity(c, "POROS", Dimension::kNone, 0.0, true);
    const double area = Factor(Dimension::kArea);
    if (initial > full_m2) {
      c.Fail("initial_drag_area", "= " + Number(initial / area) + " exceeds drag_area = " + Number(full_m2 / area),
             c.Get("initial_drag_area"));
    }
    if (c.Bool("OPAM", false)) {
      DeceleratorMassParams m;
      m.added_mass = true;
      m.amax1 = Quantity(c, "AMAX1", Dimension::kMass, 0.0, true);
      m.amax2 = Quantity(c, "AMAX2", Dimension::kMass, 0.0, true);
      m.dsx1 = Quantity(c, "DSX1", Dimension::kLength, 0.0, true);
      m.dsx2 = Quantity(c, "DSX2", Dimension::kLength, 0.0, true);
      m.amay1 = Quantity(c, "AMAY1", Dimension::kMass, 0.0, true);
      m.amay2 = Quantity(c, "AMAY2", Dimension::kMass, 0.0, true);
      m.dsy1 = Quantity(c, "DSY1", Dimension::kLength, 0.0, true);
      m.dsy2 = Quantity(c, "DSY2", Dimension::kLength, 0.0, true);
      m.canopy_mass = Quantity(c, "WTC", Dimension::kForce, 0.0, true) / kListingG0;
      m.line_mass = Quantity(c, "WTL", Dimension::kForce, 0.0, true) / kListingG0;
      m.line_length = Quantity(c, "LS", Dimension::kLength, 0.0, true);
      m.nominal_diameter = Quantity(c, "DP", Dimension::kLength, 0.0, true);
      l.mass_model.emplace().params = m;  // derived by BuildStages1974
    }
    // The checks and stages a sweep of these items applies too (canopy_1974_schedule.h).
    if (const std::optional<mb::Canopy1974Refusal> no = mb::BuildStages1974(canopy, initial)) {
      const toml::node* at = c.Get(no->item);
      c.Fail(no->item, (at ? "= " + Show(*at) + ": " : std::string()) + no->why, at);
    }
    const double full_1974 = canopy->stages.back().drag_area_m2;
    if (std::abs(full_1974 - full_m2) > 1e-9 * full_m2) {
      c.Fail("CCAP0", "times the last stage's SPR gives the full-open CdS " + Number(full_1974 / area) +
             ", not the body's drag_area = " + Number(full_m2 / area), c.Get("CCAP0"));
    }
    c.Finish();
    return initial;
  }

  /// An end { body = NAME, point = [x, y, z] } (point from the body's c.g., its axes).
  mb::LinkEnd ReadEnd(Table& t, std::string_view key, std::string* body) {
    Table e = RequireSub(t, key, "the end: { body = \"NAME\", point = [x, y, z] }");
    *body = e.String("body");
    mb::LinkEnd end;
    end.p_BcmQ_B = Vector(e, "point", false, Dimension::kLength);
    e.Finish();
    ends_.push_back({e.path(), *body, end.p_BcmQ_B});
    return end;
  }

  /// stiffness | strain + load, with rest_length and damping.
  mb::LinkLaw ReadLaw(Table& t) {
    mb::LinkLaw law;
    law.rest_length_m = Quantity(t, "rest_length", Dimension::kLength, 0.0, true);
    law.damping_Ns_per_m = OptionalQuantity(t, "damping", Dimension::kDamping, 0.0, false).value_or(0.0);
    const bool linear = t.Has("stiffness"), table = t.Has("strain") || t.Has("load");
    if (linear == table) {
      context_.Fail(t.Key("stiffness"), linear ? "and " + t.Key("strain") + "/load are both given; give one law"
                                               : "or " + t.Key("strain") + " and load is missing (the link's law)",
                    linear ? t.Get("strain") : nullptr);
    }
    if (linear) {
      if (t.Has("extrapolate")) {
        t.Fail("extrapolate", "applies to a strain/load table only (a stiffness has no last point)",
               t.Get("extrapolate"));
      }
      // k [N/m] between the ends: T = k·(L − L0) + c·L̇.
      law.form = mb::LinkLaw::Form::kLinear;
      law.stiffness_N_per_m = Quantity(t, "stiffness", Dimension::kStiffness, 0.0, true);
      return law;
    }
    for (std::string_view key : {"strain", "load"}) {
      const toml::node& node = t.Require(key);
      std::vector<double> v = t.Numbers(key, node);
      if (v.size() < 2) t.Fail(key, "has " + std::to_string(v.size()) + " entries; the law needs at least 2, from 0", &node);
      if (v.front() != 0.0) t.Fail(key, "[1] = " + Number(v.front()) + " must be 0 (the law starts at the rest length, unloaded)", &node);
      const std::size_t bad = FirstNotIncreasing(v);
      if (bad < v.size()) {
        t.Fail(key, "not increasing at entry " + std::to_string(bad + 1) + " (" + Number(v[bad]) + " after " +
                        Number(v[bad - 1]) + ")", &node);
      }
      const double f = key == "load" ? Factor(Dimension::kForce) : 1.0;
      for (double& x : v) x *= f;
      (key == "load" ? law.load_N : law.strain) = std::move(v);
    }
    if (law.strain.size() != law.load_N.size()) {
      t.Fail("load", "has " + std::to_string(law.load_N.size()) + " entries but strain has " +
                         std::to_string(law.strain.size()), t.Get("load"));
    }
    // Past the last point the run stops unless the case asks for the last slope (issue 22).
    law.extrapolate = t.Bool("extrapolate", false);
    return law;
  }

  mb::Link ReadLink(Table& l, std::string* end_a, std::string* end_b) {
    mb::Link link;
    link.name = LinkName(l);
    link.a = ReadEnd(l, "a", end_a);
    link.b = ReadEnd(l, "b", end_b);
    link.law = ReadLaw(l);
    l.Finish();
    return link;
  }

  mb::Riser ReadRiser(Table& r, std::string* end_a, std::string* end_b) {
    mb::Riser riser;
    riser.name = LinkName(r);
    riser.a = ReadEnd(r, "a", end_a);
    riser.b = ReadEnd(r, "b", end_b);
    riser.law = ReadLaw(r);
    riser.mass_per_length_kg_per_m =
        Quantity(r, "mass_per_length", Dimension::kNone, 0.0, false) * Factor(Dimension::kMass) / Factor(Dimension::kLength);
    const toml::node& beads = r.Require("beads");
    const double n = r.ToNumber("beads", beads);
    if (!(n >= 0 && n <= kMaxBeads && n == std::floor(n))) {
      r.Fail("beads", "= " + Show(beads) + " must be a whole number from 0 to " + Number(kMaxBeads), &beads);
    }
    riser.bead_count = static_cast<int>(n);
    if (riser.bead_count > 0 && !(riser.mass_per_length_kg_per_m > 0)) {
      r.Fail("mass_per_length", "= 0 but beads = " + Show(beads) + ": beads need a riser with mass", r.Get("mass_per_length"));
    }
    const bool drag = r.Has("drag_coefficient") || r.Has("diameter");
    if (drag) {
      riser.drag_coefficient = Quantity(r, "drag_coefficient", Dimension::kNone, 0.0, false);
      riser.diameter_m = Quantity(r, "diameter", Dimension::kLength, 0.0, false);
      if (riser.bead_count == 0 && riser.drag_coefficient * riser.diameter_m > 0) {
        r.Fail("drag_coefficient", "is given but beads = 0: the riser's drag acts on its beads", r.Get("drag_coefficient"));
      }
    }
    r.Finish();
    return riser;
  }

  std::string LinkName(Table& t) {
    const std::string name = Name(t, "name");
    if (!link_names_.insert(name).second) {
      t.Fail("name", "= " + QuotedExcerpt(name) + " is already the name of a link or riser", t.Get("name"));
    }
    return name;
  }

  /// The index of initial node `name` (an end of an initial link or riser).
  int InitialNode(Table& t, std::string_view end, const std::string& name, const mb::Model& model) {
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
      if (model.nodes[i].name == name) return static_cast<int>(i);
    }
    context_.Fail(t.Key(end) + ".body", "= " + QuotedExcerpt(name) + " is not one of the [[bodies]]" +
                                            (kind_.count(name) ? " (an event adds it: add the link in an event)" : ""));
  }

  // ---- events --------------------------------------------------------------------------

  sequence::Event ReadEvent(Table& e) {
    sequence::Event event;
    event.name = Name(e, "name");
    if (!event_names_.insert(event.name).second) {
      e.Fail("name", "= " + QuotedExcerpt(event.name) + " is already the name of an event", e.Get("name"));
    }
    Table trigger = RequireSub(e, "trigger", "one of time, altitude, dynamic_pressure, line_stretch, after");
    event.trigger = ReadTrigger(trigger);
    std::vector<Table> actions = ArrayOfTables(e, "actions");
    if (actions.empty()) context_.Fail(e.Key("actions"), "is missing (an event does something: [[events.actions]])");
    for (Table& a : actions) event.actions.push_back(ReadAction(a));
    e.Finish();
    return event;
  }

  sequence::Trigger ReadTrigger(Table& t) {
    sequence::Trigger tr;
    constexpr const char* kKinds[] = {"time", "altitude", "dynamic_pressure", "line_stretch", "after"};
    std::vector<std::string> given;
    for (const char* k : kKinds) {
      if (t.Has(k)) given.push_back(k);
    }
    if (given.size() != 1) {
      context_.Fail(t.path(), given.empty() ? "has none of time, altitude, dynamic_pressure, line_stretch, after"
                                            : "has both " + given[0] + " and " + given[1] + "; give one trigger");
    }
    const std::string& kind = given.front();
    if (kind == "time") {
      tr.kind = sequence::Trigger::Kind::kTime;
      tr.value = Quantity(t, "time", Dimension::kTime, -kMaxCaseMagnitude, false);
    } else if (kind == "altitude") {
      tr.kind = sequence::Trigger::Kind::kAltitude;
      tr.value = Quantity(t, "altitude", Dimension::kLength, -kMaxCaseMagnitude, false);
      tr.node = t.String("body");
      body_refs_.push_back({t.Key("body"), tr.node});
    } else if (kind == "dynamic_pressure") {
      tr.kind = sequence::Trigger::Kind::kDynamicPressure;
      tr.value = Quantity(t, "dynamic_pressure", Dimension::kPressure, 0.0, true);
      tr.node = t.String("body");
      body_refs_.push_back({t.Key("body"), tr.node});
      tr.direction = Choice(t, "direction", {"rising", "falling"}) == "rising" ? +1 : -1;
    } else if (kind == "line_stretch") {
      tr.kind = sequence::Trigger::Kind::kLinkStretch;
      tr.link = t.String("line_stretch");
      link_refs_.push_back({t.Key("line_stretch"), tr.link});
    } else {
      tr.kind = sequence::Trigger::Kind::kAfterEvent;
      tr.event = t.String("after");
      tr.delay_s = OptionalQuantity(t, "delay", Dimension::kTime, 0.0, false).value_or(0.0);
    }
    t.Finish();
    return tr;
  }

  sequence::Action ReadAction(Table& a) {
    sequence::Action act;
    const std::string type =
        Choice(a, "type", {"add_body", "add_link", "add_riser", "release_link", "remove_body", "set_drag_area",
                           "start_inflation"});
    if (type == "add_body") {
      act.kind = sequence::Action::Kind::kAddNode;
      Table body = RequireSub(a, "body", "the body an event adds, as a [[bodies]] entry without initial");
      act.node = ReadNode(body, nullptr);
      act.name = act.node.name;
      std::string host;
      act.at_point_B = ReadEnd(a, "at", &host).p_BcmQ_B;
      act.at_node = host;
      act.offset_I = Vector(a, "offset", false, Dimension::kLength);
      // A pack: its mass leaves the host at the point it appears at (core/sequence/apply_actions.h).
      act.carried = a.Bool("carried", false);
      if (act.node.kind == mb::Node::Kind::kPointMass) {
        for (const char* key : {"quaternion", "euler"}) a.Forbid(key, "for a point mass (it has no attitude)");
      }
      BodyInitialData attitude;
      act.attitude_from_host = !ReadAttitude(a, units_, false, &attitude);
      act.q_IB = Eigen::Quaterniond(attitude.q_IB[0], attitude.q_IB[1], attitude.q_IB[2], attitude.q_IB[3]);
    } else if (type == "add_link" || type == "add_riser") {
      const bool riser = type == "add_riser";
      act.kind = riser ? sequence::Action::Kind::kAddRiser : sequence::Action::Kind::kAddLink;
      Table t = RequireSub(a, riser ? "riser" : "link", riser ? "a [[risers]] entry" : "a [[links]] entry");
      if (riser) {
        act.riser = ReadRiser(t, &act.end_a_node, &act.end_b_node);
        act.name = act.riser.name;
        if (a.Has("carried_by")) {  // the body the riser was stowed in: its beads' mass leaves it
          act.carried_by = a.String("carried_by");
          body_refs_.push_back({a.Key("carried_by"), act.carried_by});
        }
      } else {
        act.link = ReadLink(t, &act.end_a_node, &act.end_b_node);
        act.name = act.link.name;
      }
    } else if (type == "release_link") {
      act.kind = sequence::Action::Kind::kRemoveLink;
      act.name = a.String("link");
      link_refs_.push_back({a.Key("link"), act.name});
      if (a.Has("kept_by")) {  // a riser with beads: the end body that keeps it (default end b)
        act.kept_by = a.String("kept_by");
        body_refs_.push_back({a.Key("kept_by"), act.kept_by});
      }
    } else if (type == "remove_body") {
      act.kind = sequence::Action::Kind::kRemoveNode;
      act.name = a.String("body");
      body_refs_.push_back({a.Key("body"), act.name});
    } else if (type == "start_inflation") {
      act.kind = sequence::Action::Kind::kStartInflation;
      act.name = a.String("body");
      inflation_refs_.push_back({a.Key("body"), act.name});
    } else {
      act.kind = sequence::Action::Kind::kSetDragArea;
      act.name = a.String("body");
      act.fill_s = OptionalQuantity(a, "fill_time", Dimension::kTime, 0.0, false).value_or(0.0);
      const toml::node* given = a.Get("drag_area");
      if (given != nullptr) {
        act.drag_area_m2 = CheckedQuantity(a, "drag_area", *given, Dimension::kArea, 0.0, false);
      }
      drag_refs_.push_back({a.Key("body"), act.name, given == nullptr});
    }
    a.Finish();
    return act;
  }

  /// Every name a trigger or action gives exists; set_drag_area without a value takes the
  /// body's full drag_area; `after` chains have no cycle.
  void CheckReferences(sequence::SequenceCase& s, std::vector<Table>& events) {
    for (const auto& [key, name] : body_refs_) {
      if (kind_.count(name) == 0) context_.Fail(key, "= " + QuotedExcerpt(name) + " is not the name of any body");
    }
    for (const auto& [key, name] : link_refs_) {
      if (link_names_.count(name) == 0) context_.Fail(key, "= " + QuotedExcerpt(name) + " is not the name of any link or riser");
    }
    for (const End& end : ends_) {
      const auto kind = kind_.find(end.body);
      if (kind == kind_.end()) context_.Fail(end.path + ".body", "= " + QuotedExcerpt(end.body) + " is not the name of any body");
      if (kind->second == mb::Node::Kind::kPointMass && !end.point.isZero(0.0)) {
        context_.Fail(end.path + ".point", "must be [0, 0, 0] (or absent): " + end.body + " is a point mass");
      }
    }
    for (const auto& [key, name] : inflation_refs_) {
      if (canopies_.count(name) == 0) {
        context_.Fail(key, "= " + QuotedExcerpt(name) + " is not the name of a body with a [canopy] table");
      }
    }
    // drag_refs_ hold pointers into actions since moved into s.events: resolve by position.
    std::size_t k = 0;
    for (sequence::Event& e : s.events) {
      for (sequence::Action& a : e.actions) {
        if (a.kind != sequence::Action::Kind::kSetDragArea) continue;
        const DragRef& ref = drag_refs_[k++];
        const auto full = full_drag_area_.find(a.name);
        if (full == full_drag_area_.end()) {
          context_.Fail(ref.key, "= " + QuotedExcerpt(a.name) + " is not the name of a body with a drag_area");
        }
        if (canopies_.count(a.name)) {
          context_.Fail(ref.key, "= " + QuotedExcerpt(a.name) + " is a canopy with a [canopy] table: its reefing "
                                 "cutters open it (start_inflation at line stretch), not set_drag_area");
        }
        if (ref.to_full) a.drag_area_m2 = full->second;
      }
    }
    // Every 'after' name first: a chain is followed only through events that exist (one
    // listed earlier may lead to an unknown name listed later).
    for (std::size_t i = 0; i < s.events.size(); ++i) {
      const sequence::Trigger& tr = s.events[i].trigger;
      if (tr.kind == sequence::Trigger::Kind::kAfterEvent && event_names_.count(tr.event) == 0) {
        context_.Fail(events[i].Key("trigger.after"), "= " + QuotedExcerpt(tr.event) + " is not the name of any event");
      }
    }
    for (std::size_t i = 0; i < s.events.size(); ++i) {
      const sequence::Trigger& tr = s.events[i].trigger;
      if (tr.kind != sequence::Trigger::Kind::kAfterEvent) continue;
      const std::string key = events[i].Key("trigger.after");
      // Follow the chain: it must end at an event with another trigger.
      std::string at = tr.event;
      for (std::size_t steps = 0;; ++steps) {
        if (at == s.events[i].name || steps > s.events.size()) {
          context_.Fail(key, "= " + QuotedExcerpt(tr.event) + " makes a cycle of 'after' triggers (no event of it can fire)");
        }
        const auto next = std::find_if(s.events.begin(), s.events.end(), [&](const sequence::Event& e) { return e.name == at; });
        if (next->trigger.kind != sequence::Trigger::Kind::kAfterEvent) break;
        at = next->trigger.event;
      }
    }
  }

  struct End {
    std::string path, body;
    Eigen::Vector3d point;
  };
  struct DragRef {
    std::string key, body;
    bool to_full;
  };

  Table top_;
  const Context& context_;
  UnitSystem units_ = UnitSystem::kMetric;
  std::map<std::string, mb::Node::Kind> kind_;     ///< every body, initial or added
  std::map<std::string, double> full_drag_area_;   ///< [m²] drag_area of each body with one
  std::set<std::string> link_names_, event_names_;
  std::set<std::string> canopies_;  ///< bodies with a [canopy] table
  Case environment_;  ///< [environment] as read (SI), for [case_1974]
  std::optional<Case> pair_case_;  ///< [case_1974] on the sequence's schedule
  std::shared_ptr<const QuaternionModel> pair_model_;  ///< [case_1974]'s model, if given
  mb::Model pair_;  ///< its bodies and link (MakeCaseMultibodyModel, unbound)
  std::vector<mb::NodeInitialState> pair_initial_;
  int pair_forebody_ = -1, pair_decelerator_ = -1;  ///< node indices of the law_1974 bodies
  bool pair_tether_ = false;
  std::vector<std::pair<std::string, std::string>> body_refs_, link_refs_, inflation_refs_;  ///< (key, name)
  std::vector<End> ends_;
  std::vector<DragRef> drag_refs_;
};

}  // namespace

bool IsSequenceCaseRoot(const toml::table& root) {
  return std::any_of(std::begin(kSequenceTables), std::end(kSequenceTables),
                     [&](const char* key) { return root.contains(key); });
}

bool IsSequenceCaseFile(const std::string& path) {
  if (fs::path(path).extension() != ".toml") return false;
  return IsSequenceCaseRoot(ParseScreenedToml(ReadInputFile(path, "a TOML case"), path));
}

SequenceCaseFile ParseSequenceCase(std::string_view text, const std::string& base_dir, const std::string& source,
                                   const TomlReadOptions& options) {
  const Context context(source, base_dir, options.allow_any_table_path);
  const toml::table root = ParseScreenedToml(text, source);
  if (!IsSequenceCaseRoot(root)) {
    context.Fail("sequence", "is missing: not a sequence case (no [sequence], [[bodies]], [[links]], [[risers]] or [[events]])");
  }
  return Reader(root, context).Read();
}

SequenceCaseFile ReadSequenceFile(const std::string& path, const TomlReadOptions& options) {
  const std::string text = ReadInputFile(path, "a TOML case");
  return ParseSequenceCase(text, fs::path(path).parent_path().string(), path, options);
}

}  // namespace drogue::core::io
