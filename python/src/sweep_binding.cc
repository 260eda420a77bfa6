// Sweeps: the C++ sweep engine on a range of sample indices (a chunk: what one Dask task
// runs), chunks that pickle bit-exactly (metrics as raw doubles), and the outputs of
// `drogue sweep` (samples.csv, summary.json, summary.txt) from gathered chunks. The GIL is
// released while samples run.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "core/io/sweep_spec.h"
#include "core/models/error.h"
#include "core/sweep/sweep_report.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace drogue::python {
namespace {

using core::sweep::MetricValues;
using core::sweep::SampleResult;
using core::sweep::SweepModel;

SweepModel ModelByName(const std::string& name) {
  for (SweepModel m : {SweepModel::kQuaternion, SweepModel::kLegacy, SweepModel::kBoth}) {
    if (core::sweep::ModelName(m) == name) return m;
  }
  throw core::InputError("model '" + name + "': expected quaternion, legacy or both");
}

/// Samples first … first + results.size() − 1 of a sweep.
struct SweepChunk {
  std::int64_t first = 0;
  std::vector<SampleResult> results;
};

/// The metrics of one model over a chunk as raw bytes (NaN for absent) and the presence flags.
py::bytes PackMetrics(const SweepChunk& c, std::optional<MetricValues> SampleResult::*values,
                      std::vector<bool>* present) {
  std::string bytes(c.results.size() * sizeof(MetricValues), '\0');
  for (std::size_t i = 0; i < c.results.size(); ++i) {
    const std::optional<MetricValues>& v = c.results[i].*values;
    present->push_back(v.has_value());
    if (v) std::memcpy(&bytes[i * sizeof(MetricValues)], v->data(), sizeof(MetricValues));
  }
  return py::bytes(bytes);
}

void UnpackMetrics(const std::string& bytes, const std::vector<bool>& present,
                   std::optional<MetricValues> SampleResult::*values, SweepChunk* c) {
  if (bytes.size() != c->results.size() * sizeof(MetricValues) || present.size() != c->results.size()) {
    throw std::runtime_error("SweepChunk: corrupt pickled state");
  }
  for (std::size_t i = 0; i < c->results.size(); ++i) {
    if (!present[i]) continue;
    MetricValues v;
    std::memcpy(v.data(), &bytes[i * sizeof(MetricValues)], sizeof(MetricValues));
    c->results[i].*values = v;
  }
}

py::tuple ChunkState(const SweepChunk& c) {
  std::vector<bool> ok, has_q, has_l;
  std::vector<std::string> errors;
  for (const SampleResult& r : c.results) {
    ok.push_back(r.ok);
    errors.push_back(r.error);
  }
  py::bytes q = PackMetrics(c, &SampleResult::quaternion, &has_q);
  py::bytes l = PackMetrics(c, &SampleResult::legacy, &has_l);
  return py::make_tuple(c.first, ok, errors, has_q, q, has_l, l);
}

SweepChunk ChunkFromState(const py::tuple& t) {
  if (t.size() != 7) throw std::runtime_error("SweepChunk: corrupt pickled state");
  SweepChunk c;
  c.first = t[0].cast<std::int64_t>();
  const auto ok = t[1].cast<std::vector<bool>>();
  const auto errors = t[2].cast<std::vector<std::string>>();
  c.results.resize(ok.size());
  for (std::size_t i = 0; i < ok.size(); ++i) {
    c.results[i].ok = ok[i];
    c.results[i].error = errors.at(i);
  }
  UnpackMetrics(t[4].cast<std::string>(), t[3].cast<std::vector<bool>>(), &SampleResult::quaternion, &c);
  UnpackMetrics(t[6].cast<std::string>(), t[5].cast<std::vector<bool>>(), &SampleResult::legacy, &c);
  return c;
}

/// Runs samples [first, last) of the spec (last < 0: to the end) on `threads` threads.
SweepChunk RunChunk(const std::string& spec_path, const std::string& model, int threads,
                    std::int64_t first, std::int64_t last) {
  if (threads < 1) throw core::InputError("threads " + std::to_string(threads) + ": must be at least 1");
  core::sweep::SweepRunOptions options;
  options.model = ModelByName(model);
  options.threads = threads;
  py::gil_scoped_release release;
  const core::io::SweepSpec spec = core::io::ReadSweepSpec(spec_path);
  const core::sweep::PreparedSweep p = core::sweep::PrepareSweep(spec);
  SweepChunk c;
  c.first = first;
  c.results = core::sweep::RunSweepRange(p.base, p.targets, p.design, first,
                                         last < 0 ? p.design.samples : last, options);
  return c;
}

/// The samples of the spec (to cut it into chunks).
std::int64_t SampleCount(const std::string& spec_path) {
  const core::io::SweepSpec spec = core::io::ReadSweepSpec(spec_path);
  return core::sweep::PrepareSweep(spec).design.samples;
}

/// (samples.csv, summary.json, summary.txt) of contiguous chunks, as `drogue sweep` writes
/// them. Chunks covering part of the sweep give the outputs of that part (samples.csv's
/// index column then counts from 0; the caller renumbers).
py::tuple Outputs(const std::string& spec_path, const std::string& model,
                  std::vector<const SweepChunk*> chunks) {
  const SweepModel m = ModelByName(model);
  std::sort(chunks.begin(), chunks.end(),
            [](const SweepChunk* a, const SweepChunk* b) { return a->first < b->first; });
  std::ostringstream csv, json, txt;
  {
    py::gil_scoped_release release;
    const core::io::SweepSpec spec = core::io::ReadSweepSpec(spec_path);
    core::sweep::PreparedSweep p = core::sweep::PrepareSweep(spec);
    std::vector<SampleResult> results;
    const std::int64_t first = chunks.empty() ? 0 : chunks.front()->first;
    for (const SweepChunk* c : chunks) {
      if (c->first != first + static_cast<std::int64_t>(results.size())) {
        throw core::InputError("sweep chunks are not contiguous: a chunk starts at sample " +
                               std::to_string(c->first) + ", expected " +
                               std::to_string(first + static_cast<std::int64_t>(results.size())));
      }
      results.insert(results.end(), c->results.begin(), c->results.end());
    }
    const auto n = static_cast<std::int64_t>(results.size());
    if (first + n > p.design.samples) throw core::InputError("sweep chunks beyond the spec's samples");
    if (first != 0 || n != p.design.samples) {  // a part: its rows of the design only
      const auto width = static_cast<std::ptrdiff_t>(p.design.parameters);
      p.design.values = std::vector<double>(p.design.values.begin() + first * width,
                                            p.design.values.begin() + (first + n) * width);
      p.design.samples = n;
    }
    core::sweep::SweepOutcome o;
    o.spec = &spec;
    o.prepared = &p;
    o.model = m;
    o.results = &results;
    core::sweep::WriteSamplesCsv(csv, o);
    core::sweep::WriteSummaryJson(json, o);
    core::sweep::WriteSummaryText(txt, o);
  }
  return py::make_tuple(csv.str(), json.str(), txt.str());
}

}  // namespace

void RegisterSweep(py::module_& m) {
  py::class_<SweepChunk>(m, "SweepChunk", "Results of samples first … first + len − 1")
      .def_readonly("first", &SweepChunk::first)
      .def("__len__", [](const SweepChunk& c) { return c.results.size(); })
      .def("failed", [](const SweepChunk& c) {
        return std::count_if(c.results.begin(), c.results.end(), [](const SampleResult& r) { return !r.ok; });
      })
      .def("state", &ChunkState, "(first, ok, errors, has_q, q bytes, has_l, l bytes)")
      .def(py::pickle(&ChunkState, &ChunkFromState));
  m.def("run_sweep_chunk", &RunChunk, py::arg("spec_path"), py::arg("model"), py::arg("threads"),
        py::arg("first"), py::arg("last"));
  m.def("sweep_sample_count", &SampleCount, py::arg("spec_path"));
  m.def("sweep_outputs", &Outputs, py::arg("spec_path"), py::arg("model"), py::arg("chunks"));
}

}  // namespace drogue::python
