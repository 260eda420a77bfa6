// The per-sample cost of a sweep beyond the run itself: the sample's 5-s run through
// RunQuaternion directly (the base Case, an empty sink) against the same run as a sweep
// sample (RunSample: a copy of the base Case, the overlay of one parameter, the metrics
// accumulated from every row). The difference is the sweep's overhead per sample.
#include <benchmark/benchmark.h>

#include "core/io/read_case.h"
#include "core/io/sweep_spec.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

using drogue::core::models::Case;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RunQuaternion;

namespace {

using namespace drogue::core;

const char* kSpec = R"(
[sweep]
base = "sample_54ft_drogue.toml"
samples = 64
seed = 1
[[sweep.parameters]]
key = "inflation.PCT01"
distribution = "uniform"
min = 0.05
max = 0.15
)";

const sweep::PreparedSweep& Prepared() {
  static const sweep::PreparedSweep p = sweep::PrepareSweep(
      io::ParseSweepSpec(kSpec, std::string(DROGUE_DATA_DIR) + "/sample"));
  return p;
}

void BM_RunQuaternionDirect(benchmark::State& state) {
  const sweep::PreparedSweep& p = Prepared();
  const Case c = sweep::SampleCase(p.base, p.targets, p.design, 0);
  for (auto _ : state) {
    quaternion::RunSummary s = RunQuaternion(c, QuaternionOptions{}, [](const OutputRow&) {});
    benchmark::DoNotOptimize(s.peak_tens);
  }
}
BENCHMARK(BM_RunQuaternionDirect)->Unit(benchmark::kMillisecond);

void BM_RunSweepSample(benchmark::State& state) {
  const sweep::PreparedSweep& p = Prepared();
  sweep::SweepRunOptions options;
  for (auto _ : state) {
    sweep::SampleResult r = sweep::RunSample(p.base, p.targets, p.design, 0, options);
    benchmark::DoNotOptimize(r.ok);
  }
}
BENCHMARK(BM_RunSweepSample)->Unit(benchmark::kMillisecond);

void BM_SampleCaseOnly(benchmark::State& state) {
  const sweep::PreparedSweep& p = Prepared();
  for (auto _ : state) {
    Case c = sweep::SampleCase(p.base, p.targets, p.design, 0);
    benchmark::DoNotOptimize(c.forebody.weight);
  }
}
BENCHMARK(BM_SampleCaseOnly)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
