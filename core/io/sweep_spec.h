#pragma once
/// @file
/// Dispersion specs for `drogue sweep`: a base case, the parameters to disperse (each by its
/// key in the TOML case, or a scale factor on a table or a load–strain law) and how.
///
/// ```toml
/// # What this sweep answers (one line).
/// [sweep]
/// base = "../sample/sample_54ft_drogue.toml"  # deck or TOML case, relative to this file
/// method = "monte-carlo"       # | "full-factorial" | "one-at-a-time" (grids)
/// samples = 1000               # monte-carlo only
/// seed = 20240611              # monte-carlo only (non-negative integer)
/// latin_hypercube = false      # monte-carlo only, optional
/// sensitivities = ["tether.CCRIT"]  # optional: --sensitivities differentiates these
///
/// [sweep.set]                  # optional fixed overrides of the base, case units
/// "control.TTT" = 1.0
///
/// [[sweep.parameters]]
/// key = "inflation.PCT01"      # a scalar of the case: "<section>.<1974 name>"
/// distribution = "normal"      # uniform | normal | truncated-normal | lognormal | choice
/// mean = 0.1
/// sigma = 0.02
///
/// [[sweep.parameters]]
/// key = "scale.decelerator.CCAP"  # a factor on a table (or "scale.tether.load")
/// distribution = "uniform"
/// min = 0.9
/// max = 1.1
/// ```
///
/// Distributions and their keys: uniform {min, max}; normal {mean, sigma}; truncated-normal
/// {mean, sigma, min, max}; lognormal {median or mu, sigma} (ln X ~ N(mu, sigma²), median
/// = e^mu); choice {values, optional weights}. Grid methods give each parameter `values`
/// instead of a distribution: full-factorial runs every combination (the last parameter
/// varying fastest); one-at-a-time runs the base (sample 0), then each parameter's values in
/// turn with the others at the base.
///
/// Keys: a scalar's key is its TOML table and name, as core/io/case_fields.h lists them
/// ("forebody.WT", "forebody.aero.CLMQ", "control.TO", "initial.OMYBE", "inflation.TR1");
/// values are in the base case's units like the case file (angles in degrees). Scale keys
/// multiply every entry of a table or law by a dimensionless factor: "scale.forebody.CCA"
/// (CCN, CCLM, CCY, CCLL, CCLN, CCLLP, CCLMQ, CCLNR), "scale.decelerator.CCAP" (CCNP,
/// CCMP), "scale.tether.load" (the tether's load array PT, or KS and CS of a constant
/// tether), "scale.lines.load" (the suspension lines' PS), "scale.tether.spring" (the spring
/// part of the whole tether: PT and PS alike, or KS alone of a constant tether — what the
/// quaternion model's tether_stiffness_scale is, so the one sensitivities differentiate).
///
/// A base that is a sequence case (core/io/toml_sequence.h) takes keys of the form
/// "<table>.<NAME>.<field>" instead, NAME a body, link, riser or event of the case, values in
/// the case's units (core/sweep/sequence_overlay.h gives each field's meaning):
/// "bodies.NAME.mass", "bodies.NAME.drag_area", a canopy's "bodies.NAME.diameter",
/// "initial_drag_area", "fill_constant", "opening_exponent", "overinflation",
/// "overinflation_time", "apparent_mass_coefficient" and its reefed stages' "bodies.NAME.reefingK.drag_area" (and
/// .fill_constant … .cutter_time), "links.NAME.stiffness", "links.NAME.damping",
/// "links.NAME.rest_length", "risers.NAME.mass_per_length" (and the riser's stiffness,
/// damping, rest_length), "events.NAME.value" (the trigger's time, altitude or dynamic
/// pressure), "events.NAME.delay", "events.NAME.drag_area", "events.NAME.fill_time".
///
/// Every key is checked; errors are InputError naming the spec file, the key and the value
/// ("sweep.parameters[2].sigma = -1: must be positive"). Parameters are numbered from 1.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace drogue::core::io {

/// A distribution of one dispersed parameter (boundary units of the base case).
struct Distribution {
  enum class Kind { kUniform, kNormal, kTruncatedNormal, kLognormal, kChoice };
  Kind kind = Kind::kUniform;
  double min = 0, max = 0;      ///< uniform, truncated-normal bounds
  double mean = 0, sigma = 0;   ///< normal, truncated-normal; lognormal: sigma of ln X
  double mu = 0;                ///< lognormal: mean of ln X (median = e^mu)
  std::vector<double> values;   ///< choice: the values
  std::vector<double> weights;  ///< choice: relative weights (empty: equal)
};

/// The name of a distribution kind as the spec writes it ("truncated-normal").
std::string_view DistributionName(Distribution::Kind kind);

/// One dispersed (or gridded) parameter.
struct SweepParameter {
  std::string key;              ///< "forebody.WT", "scale.decelerator.CCAP" …
  Distribution distribution;    ///< monte-carlo
  std::vector<double> grid;     ///< full-factorial, one-at-a-time: the values
};

/// How samples are formed.
enum class SweepMethod { kMonteCarlo, kFullFactorial, kOneAtATime };

/// A fixed override of the base case (spec table [sweep.set]).
struct SweepSetting {
  std::string key;
  double value = 0;  ///< case units
};

/// A dispersion spec as read; keys are checked for form here, against the base case later
/// (core/sweep/case_overlay.h).
struct SweepSpec {
  std::string source;           ///< the spec file (for messages)
  std::string base_case_path;   ///< resolved against the spec file's directory
  SweepMethod method = SweepMethod::kMonteCarlo;
  std::int64_t samples = 0;     ///< monte-carlo: count; grids: derived
  std::uint64_t seed = 0;
  bool latin_hypercube = false;
  std::vector<SweepSetting> settings;
  std::vector<SweepParameter> parameters;
  /// Parameters whose exact derivatives `drogue sweep --sensitivities` takes at the base
  /// (core/sweep/sensitivity.h lists the keys it can differentiate); empty: all of them.
  std::vector<std::string> sensitivities;
};

/// Reads a spec file; throws InputError naming the key and value.
SweepSpec ReadSweepSpec(const std::string& path);

/// Parses spec text; `base_dir` resolves `base`, `source` prefixes messages.
SweepSpec ParseSweepSpec(std::string_view text, const std::string& base_dir,
                         const std::string& source = "");

/// Whether `key` has the form of a dispersible key (a known scalar field under its section,
/// a known scale key, or a sequence-case key); the reason it does not otherwise ("" when it
/// does).
std::string CheckParameterKey(std::string_view key);

/// A sequence-case key split: "links.riser_1.stiffness" → {"links", "riser_1", "stiffness"}.
struct SequenceKey {
  std::string table;  ///< bodies | links | risers | events
  std::string name;   ///< the item's name in the case
  std::string field;  ///< one of SequenceKeyFields(table)
};

/// The fields a sequence-case table's items take as sweep keys (empty for another table).
const std::vector<std::string_view>& SequenceKeyFields(std::string_view table);

/// `key` split when it has the form of a sequence-case key (a known table and field, a
/// non-empty name without '.'); nullopt otherwise.
std::optional<SequenceKey> ParseSequenceKey(std::string_view key);

}  // namespace drogue::core::io
