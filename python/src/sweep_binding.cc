// Sweeps: the C++ sweep engine on a range of sample indices (a chunk: what one Dask task
// runs), chunks that pickle bit-exactly (metrics and envelope traces as raw doubles), and
// the outputs of `drogue sweep` (samples.csv, summary.json, summary.txt, envelopes.csv, the
// kept trajectories) from gathered chunks, made by the CLI's own code
// (core/sweep/sweep_outputs.h). The GIL is released while samples run.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "core/app/sweep_request.h"
#include "core/io/sweep_spec.h"
#include "core/models/error.h"
#include "core/sweep/kept_trajectories.h"
#include "core/sweep/sweep_outputs.h"
#include "core/sweep/sweep_report.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace drogue::python {
namespace {

using core::sweep::DivergenceValues;
using core::sweep::MetricValues;
using core::sweep::SampleResult;
using core::sweep::SweepModel;

/// Messages name the options as drogue.sweep's keywords.
constexpr core::app::OptionStyle kStyle = core::app::OptionStyle::kPython;

SweepModel ModelByName(const std::string& name) { return core::app::SweepModelOf(name, kStyle); }

/// Samples first … first + results.size() − 1 of a sweep, and the envelope grid and columns
/// their traces are on (none: no envelopes).
struct SweepChunk {
  std::int64_t first = 0;
  std::vector<SampleResult> results;
  core::sweep::EnvelopeGrid grid;
  std::vector<std::size_t> columns;
};

/// The values of one optional array over a chunk as raw bytes and the presence flags.
template <typename Values>
py::bytes PackOptional(const SweepChunk& c, std::optional<Values> SampleResult::*values,
                       std::vector<bool>* present) {
  std::string bytes(c.results.size() * sizeof(Values), '\0');
  for (std::size_t i = 0; i < c.results.size(); ++i) {
    const std::optional<Values>& v = c.results[i].*values;
    present->push_back(v.has_value());
    if (v) std::memcpy(&bytes[i * sizeof(Values)], v->data(), sizeof(Values));
  }
  return py::bytes(bytes);
}

[[noreturn]] void Corrupt() { throw std::runtime_error("SweepChunk: corrupt pickled state"); }

template <typename Values>
void UnpackOptional(const std::string& bytes, const std::vector<bool>& present,
                    std::optional<Values> SampleResult::*values, SweepChunk* c) {
  if (bytes.size() != c->results.size() * sizeof(Values) || present.size() != c->results.size()) {
    Corrupt();
  }
  for (std::size_t i = 0; i < c->results.size(); ++i) {
    if (!present[i]) continue;
    Values v;
    std::memcpy(v.data(), &bytes[i * sizeof(Values)], sizeof(Values));
    c->results[i].*values = v;
  }
}

/// (first, ok, errors, has_q, q, has_l, l, has_d, d, (t0, interval, points), columns,
/// trace lengths, traces): every double as its bytes.
py::tuple ChunkState(const SweepChunk& c) {
  std::vector<bool> ok, has_q, has_l, has_d;
  std::vector<std::string> errors;
  std::vector<std::size_t> lengths;
  std::string traces;
  for (const SampleResult& r : c.results) {
    ok.push_back(r.ok);
    errors.push_back(r.error);
    const std::vector<double>& v = r.envelope.values();
    lengths.push_back(v.size());
    traces.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  py::bytes q = PackOptional(c, &SampleResult::quaternion, &has_q);
  py::bytes l = PackOptional(c, &SampleResult::legacy, &has_l);
  py::bytes d = PackOptional(c, &SampleResult::divergence, &has_d);
  std::string grid(2 * sizeof(double), '\0');
  std::memcpy(&grid[0], &c.grid.t0, sizeof(double));
  std::memcpy(&grid[sizeof(double)], &c.grid.interval, sizeof(double));
  return py::make_tuple(c.first, ok, errors, has_q, q, has_l, l, has_d, d,
                        py::make_tuple(py::bytes(grid), c.grid.points), c.columns, lengths,
                        py::bytes(traces));
}

SweepChunk ChunkFromState(const py::tuple& t) {
  if (t.size() != 13) Corrupt();
  SweepChunk c;
  c.first = t[0].cast<std::int64_t>();
  const auto ok = t[1].cast<std::vector<bool>>();
  const auto errors = t[2].cast<std::vector<std::string>>();
  if (errors.size() != ok.size()) Corrupt();
  c.results.resize(ok.size());
  for (std::size_t i = 0; i < ok.size(); ++i) {
    c.results[i].ok = ok[i];
    c.results[i].error = errors[i];
  }
  UnpackOptional(t[4].cast<std::string>(), t[3].cast<std::vector<bool>>(), &SampleResult::quaternion, &c);
  UnpackOptional(t[6].cast<std::string>(), t[5].cast<std::vector<bool>>(), &SampleResult::legacy, &c);
  UnpackOptional(t[8].cast<std::string>(), t[7].cast<std::vector<bool>>(), &SampleResult::divergence, &c);
  const auto grid = t[9].cast<py::tuple>();
  const auto grid_bytes = grid[0].cast<std::string>();
  if (grid_bytes.size() != 2 * sizeof(double)) Corrupt();
  std::memcpy(&c.grid.t0, &grid_bytes[0], sizeof(double));
  std::memcpy(&c.grid.interval, &grid_bytes[sizeof(double)], sizeof(double));
  c.grid.points = grid[1].cast<std::size_t>();
  c.columns = t[10].cast<std::vector<std::size_t>>();
  const auto lengths = t[11].cast<std::vector<std::size_t>>();
  const auto traces = t[12].cast<std::string>();
  if (lengths.size() != c.results.size()) Corrupt();
  std::size_t at = 0;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    if ((at + lengths[i]) * sizeof(double) > traces.size()) Corrupt();
    std::vector<double> v(lengths[i]);
    std::memcpy(v.data(), traces.data() + at * sizeof(double), lengths[i] * sizeof(double));
    at += lengths[i];
    c.results[i].envelope = core::sweep::EnvelopeTrace(c.grid, c.columns, std::move(v));
  }
  if (at * sizeof(double) != traces.size()) Corrupt();
  return c;
}

core::sweep::SweepRunOptions RunOptions(const core::sweep::PreparedSweep& p,
                                        const std::string& model, int threads, bool envelopes) {
  return core::sweep::SweepRunOptionsFor(p, ModelByName(model), threads, envelopes);
}

/// Runs samples [first, last) of the spec (last < 0: to the end) on `threads` threads.
SweepChunk RunChunk(const std::string& spec_path, const std::string& model, int threads,
                    std::int64_t first, std::int64_t last, bool envelopes) {
  core::app::SweepRequest request;  // a bad option before the spec is read, as the CLI does
  request.model = model;
  request.threads = threads;
  core::app::CheckSweepRequest(request, kStyle);
  py::gil_scoped_release release;
  const core::io::SweepSpec spec = core::io::ReadSweepSpec(spec_path);
  const core::sweep::PreparedSweep p = core::sweep::PrepareSweep(spec);
  const core::sweep::SweepRunOptions options = RunOptions(p, model, threads, envelopes);
  SweepChunk c;
  c.first = first;
  c.grid = options.envelope_grid;
  c.columns = options.envelope_columns;
  c.results = core::sweep::RunSweepRange(p.base, p.targets, p.design, first,
                                         last < 0 ? p.design.samples : last, options);
  return c;
}

/// The samples of the spec (to cut it into chunks).
std::int64_t SampleCount(const std::string& spec_path) {
  const core::io::SweepSpec spec = core::io::ReadSweepSpec(spec_path);
  return core::sweep::PrepareSweep(spec).design.samples;
}

/// The outputs of contiguous chunks, as `drogue sweep` writes them: {"samples.csv",
/// "summary.json", "summary.txt", "envelopes.csv" (None without envelopes), "kept" (paths)}.
/// Chunks covering part of the sweep give the outputs of that part (samples.csv's index
/// column then counts from 0; the caller renumbers). With `sensitivities` the derivatives
/// at the base (`--sensitivities`), with `all_samples` at every sample too (`--sensitivities
/// all-samples`: the whole sweep only, on one thread here); with keep > 0 or keep_index (the whole sweep only) the
/// A whole sweep's outputs as Python sees them (envelopes.csv None when not drawn).
py::dict OutputsDict(const core::sweep::SweepTexts& texts, const std::vector<std::string>& kept_paths) {
  py::dict out;
  out["samples.csv"] = texts.samples_csv;
  out["summary.json"] = texts.summary_json;
  out["summary.txt"] = texts.summary_txt;
  out["envelopes.csv"] = texts.envelopes_csv.empty() ? py::object(py::none())
                                                     : py::object(py::str(texts.envelopes_csv));
  out["kept"] = kept_paths;
  return out;
}

/// kept trajectories are rerun into `trajectories_dir` (`--keep`, `--keep-index`).
py::dict Outputs(const std::string& spec_path, const std::string& model,
                 std::vector<const SweepChunk*> chunks, bool sensitivities, std::int64_t keep,
                 const std::vector<std::int64_t>& keep_index, const std::string& trajectories_dir,
                 bool all_samples) {
  const SweepModel m = ModelByName(model);
  core::app::SweepRequest request;
  request.model = model;
  request.keep = keep;
  request.sensitivities_all_samples = all_samples;
  core::app::CheckSweepRequest(request, kStyle);
  std::sort(chunks.begin(), chunks.end(),
            [](const SweepChunk* a, const SweepChunk* b) { return a->first < b->first; });
  core::sweep::SweepTexts texts;
  std::vector<std::string> kept_paths;
  {
    py::gil_scoped_release release;
    const core::io::SweepSpec spec = core::io::ReadSweepSpec(spec_path);
    core::sweep::PreparedSweep p = core::sweep::PrepareSweep(spec);
    std::vector<SampleResult> results;
    const std::int64_t first = chunks.empty() ? 0 : chunks.front()->first;
    const bool envelopes = !chunks.empty() && !chunks.front()->columns.empty();
    for (const SweepChunk* c : chunks) {
      if (c->first != first + static_cast<std::int64_t>(results.size())) {
        throw core::models::InputError("sweep chunks are not contiguous: a chunk starts at sample " +
                               std::to_string(c->first) + ", expected " +
                               std::to_string(first + static_cast<std::int64_t>(results.size())));
      }
      if (c->columns.empty() == envelopes) {
        throw core::models::InputError("sweep chunks mix runs with and without envelopes");
      }
      results.insert(results.end(), c->results.begin(), c->results.end());
    }
    const core::sweep::SweepRunOptions run = RunOptions(p, model, 1, envelopes);
    const auto n = static_cast<std::int64_t>(results.size());
    if (first + n > p.design.samples) throw core::models::InputError("sweep chunks beyond the spec's samples");
    const bool whole = first == 0 && n == p.design.samples;
    if ((keep > 0 || !keep_index.empty()) && !whole) {
      throw core::models::InputError("keep, keep_index: only for the whole sweep (samples 0 to " +
                             std::to_string(p.design.samples - 1) + ")");
    }
    if (!whole) {  // a part: its rows of the design only
      const auto width = static_cast<std::ptrdiff_t>(p.design.parameters);
      p.design.values = std::vector<double>(p.design.values.begin() + first * width,
                                            p.design.values.begin() + (first + n) * width);
      p.design.samples = n;
    }
    if (all_samples && !whole) {
      throw core::models::InputError("sensitivities 'all-samples': only for the whole sweep (samples 0 to " +
                                     std::to_string(p.design.samples - 1) + ")");
    }
    std::optional<core::sweep::Sensitivities> s;
    if (sensitivities || all_samples) s = core::sweep::SpecSensitivities(spec, p);
    std::optional<core::sweep::SampleSensitivities> every;
    if (all_samples) every = core::sweep::CalcSampleSensitivities(spec, p, results, 1);
    core::sweep::SweepOutcome o;
    o.spec = &spec;
    o.prepared = &p;
    o.model = m;
    o.results = &results;
    o.sensitivities = s ? &*s : nullptr;
    o.sample_sensitivities = every ? &*every : nullptr;
    texts = core::sweep::RenderSweepOutputs(o, run);
    const std::vector<std::int64_t> kept = core::sweep::SelectKeptSamples(results, m, keep, keep_index);
    if (!kept.empty()) {
      if (trajectories_dir.empty()) throw core::models::InputError("keep, keep_index: need output_dir");
      kept_paths = core::sweep::WriteKeptTrajectories(p, run, kept, trajectories_dir);
    }
  }
  return OutputsDict(texts, kept_paths);
}

/// A whole sweep of a sequence spec in-process, by the command line's stages
/// (core/app/sweep_request.h): the outputs as Outputs gives them.
py::dict SequenceSweep(const std::string& spec_path, const std::string& model, int threads,
                       bool envelopes,
                       bool sensitivities, std::int64_t keep,
                       const std::vector<std::int64_t>& keep_index,
                       const std::string& trajectories_dir, const std::string& added_mass_terms,
                       bool resolve_risers) {
  core::app::SweepRequest request;
  request.added_mass_terms = added_mass_terms;  // checked where it is applied, as for the CLI
  request.resolve_risers = resolve_risers;
  request.model = model;
  request.threads = threads;
  request.envelopes = envelopes;
  request.sensitivities = sensitivities;
  request.keep = keep;
  request.keep_index = keep_index;
  core::app::CheckSweepRequest(request, kStyle);
  core::sweep::SweepTexts texts;
  std::vector<std::string> kept_paths;
  {
    py::gil_scoped_release release;
    const core::io::SweepSpec spec = core::io::ReadSweepSpec(spec_path);
    const core::app::SequenceSweepPlan plan =
        core::app::PrepareSequenceSweepRequest(spec, request, kStyle);
    const std::vector<core::sweep::SequenceSampleResult> results =
        core::sweep::RunSequenceSweep(plan.prepared, plan.run);
    texts = core::app::RenderSequenceSweepRequest(spec, plan, results, request);
    if (keep > 0 || !keep_index.empty()) {
      if (trajectories_dir.empty()) throw core::models::InputError("keep, keep_index: need output_dir");
      kept_paths = core::app::KeepSequenceTrajectories(plan, results, request, trajectories_dir);
    }
  }
  return OutputsDict(texts, kept_paths);
}

/// Whether a spec's base is a sequence case (drogue.sweep runs it whole, SequenceSweep).
bool IsSequenceSweep(const std::string& spec_path) {
  return core::app::IsSequenceSweep(core::io::ReadSweepSpec(spec_path));
}

}  // namespace

void RegisterSweep(py::module_& m) {
  py::class_<SweepChunk>(m, "SweepChunk", "Results of samples first … first + len − 1")
      .def_readonly("first", &SweepChunk::first)
      .def("__len__", [](const SweepChunk& c) { return c.results.size(); })
      .def("failed", [](const SweepChunk& c) {
        return std::count_if(c.results.begin(), c.results.end(), [](const SampleResult& r) { return !r.ok; });
      })
      .def("state", &ChunkState, "The pickled state (every double as its bytes)")
      .def(py::pickle(&ChunkState, &ChunkFromState));
  m.def("run_sweep_chunk", &RunChunk, py::arg("spec_path"), py::arg("model"), py::arg("threads"),
        py::arg("first"), py::arg("last"), py::arg("envelopes"));
  m.def("sweep_sample_count", &SampleCount, py::arg("spec_path"));
  m.def("is_sequence_sweep", &IsSequenceSweep, py::arg("spec_path"));
  m.def("sequence_sweep", &SequenceSweep, py::arg("spec_path"), py::arg("model"), py::arg("threads"),
        py::arg("envelopes"), py::arg("sensitivities"), py::arg("keep"), py::arg("keep_index"),
        py::arg("trajectories_dir"), py::arg("added_mass_terms") = "listing",
        py::arg("resolve_risers") = false);
  m.def(
      "refuse_pair_sweep_options",
      [](const std::string& spec_path, const std::string& added_mass_terms, bool resolve_risers) {
        core::app::SweepRequest request;
        request.added_mass_terms = added_mass_terms;
        request.resolve_risers = resolve_risers;
        core::app::RefusePairSweepOptions(request, core::io::ReadSweepSpec(spec_path).base_case_path,
                                          kStyle);
      },
      py::arg("spec_path"), py::arg("added_mass_terms"), py::arg("resolve_risers"));
  m.def("sweep_outputs", &Outputs, py::arg("spec_path"), py::arg("model"), py::arg("chunks"),
        py::arg("sensitivities"), py::arg("keep"), py::arg("keep_index"),
        py::arg("trajectories_dir"), py::arg("sensitivities_all_samples") = false);
}

}  // namespace drogue::python
