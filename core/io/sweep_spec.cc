#include "core/io/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "core/io/case_fields.h"
#include "core/io/input_file.h"
#include "core/io/toml_parse.h"
#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::io {
namespace {

namespace fs = std::filesystem;

/// The tables a scale key may name, by prefix.
constexpr std::string_view kForebodyTables[] = {"CCA",   "CCN",   "CCLM",  "CCY",  "CCLL",
                                                "CCLN",  "CCLLP", "CCLMQ", "CCLNR"};
constexpr std::string_view kDeceleratorTables[] = {"CCAP", "CCNP", "CCMP"};
constexpr std::string_view kLaws[] = {"tether.load", "lines.load", "tether.spring"};

/// Upper bound on a spec's sample count: beyond, the result table (one row per sample in
/// memory) is no longer a small thing and the spec is more likely a typo.
constexpr std::int64_t kMaxSamples = 10'000'000;

/// A TOML integer or float as a double; nullopt for any other node.
std::optional<double> AsNumber(const toml::node& node) {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) return f->get();
  return std::nullopt;
}

/// Throws the spec's errors with its file name in front.
class Reporter {
 public:
  explicit Reporter(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError((source_.empty() ? "" : source_ + ": ") + key + " " + what);
  }
  [[noreturn]] void FailValue(const std::string& key, double value,
                              const std::string& what) const {
    Fail(key, "= " + FormatNumber(value) + ": " + what);
  }
  /// The finite number `node` holds, or the error naming `key`.
  double Finite(const toml::node& node, const std::string& key) const {
    const std::optional<double> v = AsNumber(node);
    if (!v) Fail(key, "must be a number");
    if (!std::isfinite(*v)) FailValue(key, *v, "must be finite");
    return *v;
  }

 private:
  std::string source_;
};

/// One TOML table whose keys are consumed; the rest are reported as unknown.
class Keys {
 public:
  Keys(const toml::table& table, std::string path, const Reporter& reporter)
      : table_(table), path_(std::move(path)), reporter_(reporter) {}

  std::string Name(std::string_view key) const { return path_ + "." + std::string(key); }
  bool Has(std::string_view key) const { return table_.contains(key); }
  const toml::node* Get(std::string_view key) {
    used_.insert(std::string(key));
    return table_.get(key);
  }
  std::optional<double> Number(std::string_view key) {
    const toml::node* n = Get(key);
    if (n == nullptr) return std::nullopt;
    return reporter_.Finite(*n, Name(key));
  }
  double RequiredNumber(std::string_view key, std::string_view why) {
    std::optional<double> v = Number(key);
    if (!v) reporter_.Fail(Name(key), "is missing (" + std::string(why) + ")");
    return *v;
  }
  std::optional<std::string> String(std::string_view key) {
    const toml::node* n = Get(key);
    if (n == nullptr) return std::nullopt;
    if (const auto* s = n->as_string()) return s->get();
    reporter_.Fail(Name(key), "must be a string");
  }
  std::optional<std::vector<double>> Numbers(std::string_view key) {
    const toml::node* n = Get(key);
    if (n == nullptr) return std::nullopt;
    const toml::array* a = n->as_array();
    if (a == nullptr) reporter_.Fail(Name(key), "must be an array of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string where = Name(key) + "[" + std::to_string(i + 1) + "]";
      out.push_back(reporter_.Finite((*a)[i], where));
    }
    return out;
  }
  void RejectUnknown() const {
    for (const auto& [k, v] : table_) {
      if (used_.count(std::string(k.str())) == 0) {
        reporter_.Fail(Name(k.str()), "is not a known key");
      }
    }
  }

 private:
  const toml::table& table_;
  std::string path_;
  const Reporter& reporter_;
  std::set<std::string> used_;
};

Distribution ReadDistribution(Keys& p, const std::string& kind_name, const Reporter& r) {
  Distribution d;
  const auto positive = [&](const char* key) {
    const double v = p.RequiredNumber(key, "needed by distribution = \"" + kind_name + "\"");
    if (!(v > 0)) r.FailValue(p.Name(key), v, "must be positive");
    return v;
  };
  const auto bounds = [&]() {
    d.min = p.RequiredNumber("min", "needed by distribution = \"" + kind_name + "\"");
    d.max = p.RequiredNumber("max", "needed by distribution = \"" + kind_name + "\"");
    if (!(d.max > d.min)) r.FailValue(p.Name("max"), d.max, "must exceed min = " + FormatNumber(d.min));
  };
  if (kind_name == "uniform") {
    d.kind = Distribution::Kind::kUniform;
    bounds();
  } else if (kind_name == "normal") {
    d.kind = Distribution::Kind::kNormal;
    d.mean = p.RequiredNumber("mean", "needed by distribution = \"normal\"");
    d.sigma = positive("sigma");
  } else if (kind_name == "truncated-normal") {
    d.kind = Distribution::Kind::kTruncatedNormal;
    d.mean = p.RequiredNumber("mean", "needed by distribution = \"truncated-normal\"");
    d.sigma = positive("sigma");
    bounds();
  } else if (kind_name == "lognormal") {
    d.kind = Distribution::Kind::kLognormal;
    const std::optional<double> median = p.Number("median");
    const std::optional<double> mu = p.Number("mu");
    if (median && mu) r.Fail(p.Name("mu"), "and median are both given: give one");
    if (!median && !mu) r.Fail(p.Name("median"), "is missing (or mu): needed by distribution = \"lognormal\"");
    if (median) {
      if (!(*median > 0)) r.FailValue(p.Name("median"), *median, "must be positive");
      d.mu = std::log(*median);
    } else {
      d.mu = *mu;
    }
    d.sigma = positive("sigma");
  } else if (kind_name == "choice") {
    d.kind = Distribution::Kind::kChoice;
    std::optional<std::vector<double>> values = p.Numbers("values");
    if (!values || values->empty()) r.Fail(p.Name("values"), "must list at least one value (distribution = \"choice\")");
    d.values = *values;
    if (std::optional<std::vector<double>> w = p.Numbers("weights")) {
      if (w->size() != d.values.size()) {
        r.Fail(p.Name("weights"), "has " + std::to_string(w->size()) + " entries for " +
                                      std::to_string(d.values.size()) + " values");
      }
      double total = 0;
      for (std::size_t i = 0; i < w->size(); ++i) {
        if (!((*w)[i] >= 0)) {
          r.FailValue(p.Name("weights") + "[" + std::to_string(i + 1) + "]", (*w)[i], "must not be negative");
        }
        total += (*w)[i];
      }
      if (!(total > 0)) r.Fail(p.Name("weights"), "sum to 0: at least one must be positive");
      d.weights = *w;
    }
  } else {
    r.Fail(p.Name("distribution"), "= \"" + kind_name +
                                       "\": expected uniform, normal, truncated-normal, "
                                       "lognormal or choice");
  }
  return d;
}

}  // namespace

std::string_view DistributionName(Distribution::Kind kind) {
  switch (kind) {
    case Distribution::Kind::kUniform: return "uniform";
    case Distribution::Kind::kNormal: return "normal";
    case Distribution::Kind::kTruncatedNormal: return "truncated-normal";
    case Distribution::Kind::kLognormal: return "lognormal";
    case Distribution::Kind::kChoice: return "choice";
  }
  return "";
}

const std::vector<std::string_view>& SequenceKeyFields(std::string_view table) {
  static const std::vector<std::string_view> kBodies = {
      "mass", "drag_area", "diameter", "initial_drag_area", "fill_constant", "opening_exponent",
      "overinflation", "overinflation_time", "cutter_time", "apparent_mass_coefficient",
      // a canopy on the 1974 law (canopy.law = "1974"): its items, named as the case file does
      "CCAP0", "TR0", "TR1", "TR2", "TR3", "SPR0", "SPR1", "SPR2", "SPR3", "PCT01", "PCT02",
      "PCT03", "POROS", "AMAX1", "AMAX2", "DSX1", "DSX2", "AMAY1", "AMAY2", "DSY1", "DSY2",
      "WTC", "WTL", "LS", "DP"};
  static const std::vector<std::string_view> kLinks = {"stiffness", "damping", "rest_length"};
  static const std::vector<std::string_view> kRisers = {"mass_per_length", "stiffness", "damping",
                                                        "rest_length"};
  static const std::vector<std::string_view> kEvents = {"value", "delay", "drag_area", "fill_time"};
  static const std::vector<std::string_view> kNone;
  if (table == "bodies") return kBodies;
  if (table == "links") return kLinks;
  if (table == "risers") return kRisers;
  if (table == "events") return kEvents;
  return kNone;
}

std::optional<SequenceKey> ParseSequenceKey(std::string_view key) {
  const std::size_t first = key.find('.');
  const std::size_t last = key.rfind('.');
  if (first == std::string_view::npos || last <= first + 1) return std::nullopt;
  SequenceKey k{std::string(key.substr(0, first)), std::string(key.substr(first + 1, last - first - 1)),
                std::string(key.substr(last + 1))};
  const std::vector<std::string_view>& fields = SequenceKeyFields(k.table);
  if (std::find(fields.begin(), fields.end(), k.field) == fields.end()) return std::nullopt;
  return k;
}

std::string CheckParameterKey(std::string_view key) {
  if (ParseSequenceKey(key)) return {};
  constexpr std::string_view kScale = "scale.";
  if (key.substr(0, kScale.size()) == kScale) {
    const std::string_view rest = key.substr(kScale.size());
    for (std::string_view law : kLaws) {
      if (rest == law) return {};
    }
    constexpr std::string_view kForebody = "forebody.";
    constexpr std::string_view kDecelerator = "decelerator.";
    if (rest.substr(0, kForebody.size()) == kForebody) {
      for (std::string_view t : kForebodyTables) {
        if (rest.substr(kForebody.size()) == t) return {};
      }
    }
    if (rest.substr(0, kDecelerator.size()) == kDecelerator) {
      for (std::string_view t : kDeceleratorTables) {
        if (rest.substr(kDecelerator.size()) == t) return {};
      }
    }
    return "is not a known scale key (scale.forebody.CCA … CCLNR, scale.decelerator.CCAP, "
           "CCNP, CCMP, scale.tether.load, scale.lines.load, scale.tether.spring)";
  }
  const std::size_t dot = key.rfind('.');
  const ScalarField* field =
      dot == std::string_view::npos ? nullptr : FindScalarField(key.substr(dot + 1));
  if (field == nullptr || SectionName(field->section) != key.substr(0, dot)) {
    std::string hint;
    if (field != nullptr) {
      hint = " (did you mean \"" + std::string(SectionName(field->section)) + "." +
             std::string(field->name) + "\"?)";
    }
    return "is not a scalar of a case: expected \"<table>.<name>\" as in the TOML case, e.g. "
           "\"forebody.WT\"" + hint;
  }
  return {};
}

SweepSpec ParseSweepSpec(std::string_view text, const std::string& base_dir,
                         const std::string& source) {
  const Reporter r(source);
  const toml::table root = ParseScreenedToml(text, source);
  for (const auto& [k, v] : root) {
    if (k.str() != "sweep") r.Fail(std::string(k.str()), "is not a known key (a spec holds one [sweep] table)");
  }
  const toml::table* sweep_table = root["sweep"].as_table();
  if (sweep_table == nullptr) r.Fail("sweep", "is missing: a spec is a [sweep] table");
  Keys s(*sweep_table, "sweep", r);

  SweepSpec spec;
  spec.source = source;
  const std::optional<std::string> base = s.String("base");
  if (!base || base->empty()) r.Fail("sweep.base", "is missing: the base case (a .deck or .toml file)");
  spec.base_case_path = (fs::path(base_dir) / *base).lexically_normal().string();

  const std::string method = s.String("method").value_or("monte-carlo");
  if (method == "monte-carlo") {
    spec.method = SweepMethod::kMonteCarlo;
  } else if (method == "full-factorial") {
    spec.method = SweepMethod::kFullFactorial;
  } else if (method == "one-at-a-time") {
    spec.method = SweepMethod::kOneAtATime;
  } else {
    r.Fail("sweep.method", "= \"" + method + "\": expected monte-carlo, full-factorial or one-at-a-time");
  }
  const bool monte_carlo = spec.method == SweepMethod::kMonteCarlo;

  const auto integer = [&](std::string_view key) -> std::optional<std::int64_t> {
    const toml::node* n = s.Get(key);
    if (n == nullptr) return std::nullopt;
    if (!monte_carlo) r.Fail(s.Name(key), "is for method = \"monte-carlo\" only");
    const auto* i = n->as_integer();
    if (i == nullptr) r.Fail(s.Name(key), "must be an integer");
    return i->get();
  };
  if (std::optional<std::int64_t> n = integer("samples")) {
    if (*n < 1 || *n > kMaxSamples) {
      r.Fail("sweep.samples", "= " + std::to_string(*n) + ": must be in 1 … " + std::to_string(kMaxSamples));
    }
    spec.samples = *n;
  } else if (monte_carlo) {
    r.Fail("sweep.samples", "is missing (method = \"monte-carlo\")");
  }
  if (std::optional<std::int64_t> seed = integer("seed")) {
    if (*seed < 0) r.Fail("sweep.seed", "= " + std::to_string(*seed) + ": must not be negative");
    spec.seed = static_cast<std::uint64_t>(*seed);
  } else if (monte_carlo) {
    r.Fail("sweep.seed", "is missing (method = \"monte-carlo\")");
  }
  if (const toml::node* lhs = s.Get("latin_hypercube")) {
    if (!monte_carlo) r.Fail("sweep.latin_hypercube", "is for method = \"monte-carlo\" only");
    const auto* b = lhs->as_boolean();
    if (b == nullptr) r.Fail("sweep.latin_hypercube", "must be true or false");
    spec.latin_hypercube = b->get();
  }

  if (const toml::node* sens = s.Get("sensitivities")) {
    const toml::array* a = sens->as_array();
    if (a == nullptr) r.Fail("sweep.sensitivities", "must be an array of keys ([\"tether.CCRIT\"])");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto* key = (*a)[i].as_string();
      if (key == nullptr) {
        r.Fail("sweep.sensitivities[" + std::to_string(i + 1) + "]", "must be a key (a string)");
      }
      spec.sensitivities.push_back(key->get());
    }
  }

  if (const toml::node* set = s.Get("set")) {
    const toml::table* t = set->as_table();
    if (t == nullptr) r.Fail("sweep.set", "must be a table of \"<key>\" = value");
    for (const auto& [k, v] : *t) {
      const std::string key(k.str());
      const std::string name = "sweep.set.\"" + key + "\"";
      if (std::string why = CheckParameterKey(key); !why.empty()) r.Fail(name, why);
      spec.settings.push_back({key, r.Finite(v, name)});
    }
  }

  const toml::node* params = s.Get("parameters");
  const toml::array* list = params == nullptr ? nullptr : params->as_array();
  if (list == nullptr || list->empty()) {
    r.Fail("sweep.parameters", "is missing: list the dispersed parameters as [[sweep.parameters]]");
  }
  std::set<std::string> seen;
  std::int64_t grid_count = monte_carlo ? 0 : 1;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = "sweep.parameters[" + std::to_string(i + 1) + "]";
    const toml::table* t = (*list)[i].as_table();
    if (t == nullptr) r.Fail(path, "must be a table");
    Keys p(*t, path, r);
    SweepParameter parameter;
    const std::optional<std::string> key = p.String("key");
    if (!key) r.Fail(path + ".key", "is missing");
    if (std::string why = CheckParameterKey(*key); !why.empty()) r.Fail(path + ".key = \"" + *key + "\"", why);
    if (!seen.insert(*key).second) r.Fail(path + ".key = \"" + *key + "\"", "is dispersed twice");
    parameter.key = *key;
    if (monte_carlo) {
      const std::optional<std::string> kind = p.String("distribution");
      if (!kind) r.Fail(path + ".distribution", "is missing (method = \"monte-carlo\")");
      parameter.distribution = ReadDistribution(p, *kind, r);
    } else {
      if (p.Has("distribution")) r.Fail(path + ".distribution", "is for method = \"monte-carlo\"; a grid lists values");
      std::optional<std::vector<double>> values = p.Numbers("values");
      if (!values || values->empty()) r.Fail(path + ".values", "must list at least one value (a grid method)");
      parameter.grid = *values;
      const auto n = static_cast<std::int64_t>(values->size());
      if (spec.method == SweepMethod::kFullFactorial) {
        if (grid_count > kMaxSamples / n) r.Fail(path + ".values", "make the full factorial larger than " + std::to_string(kMaxSamples) + " samples");
        grid_count *= n;
      } else {
        grid_count += n;
      }
    }
    p.RejectUnknown();
    spec.parameters.push_back(std::move(parameter));
  }
  s.RejectUnknown();
  if (!monte_carlo) spec.samples = grid_count;
  return spec;
}

SweepSpec ReadSweepSpec(const std::string& path) {
  return ParseSweepSpec(ReadInputFile(path, "a sweep spec"), fs::path(path).parent_path().string(),
                        path);
}

}  // namespace drogue::core::io
