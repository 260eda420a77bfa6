/// Benchmark: the output path (docs/performance.md, "Output").
///
/// - CSV rows: the writer of core/io/trajectory_csv.h (std::to_chars into a buffer, 64 KiB
///   blocks) against the ostream writer it replaced (BASELINE ONLY, copied below: operator<<
///   at precision 10 and a flush per row), both writing the sample run's rows to a file.
/// - DP5(4) on the sample with rows every 1 ms against one row at the end (counter
///   rhs_evaluations: the rows come from the dense output, so they cost no restarts).
/// - The sample's quaternion RK4 run with rows assembled and discarded against an empty
///   sink (rows not assembled).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

#include "core/io/read_case.h"
#include "core/io/trajectory_csv.h"
#include "core/quaternion/quaternion_simulation.h"

namespace drogue {
namespace {

const core::Case& SampleCase() {
  static const core::Case c =
      core::io::ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck").at(0);
  return c;
}

/// The sample run's 501 rows (quaternion RK4), what the writers are fed.
const std::vector<core::OutputRow>& SampleRows() {
  static const std::vector<core::OutputRow> rows = [] {
    std::vector<core::OutputRow> out;
    core::RunQuaternion(SampleCase(), core::QuaternionOptions{},
                        [&](const core::OutputRow& r) { out.push_back(r); });
    return out;
  }();
  return rows;
}

std::string TempCsv(const char* name) { return std::string("/tmp/drogue_output_bench_") + name; }

// ---- BASELINE ONLY: the row formatting of core/io/trajectory_csv.cc before the to_chars
// writer (ostream at precision 10, a flush per row). Kept here to measure against; not used
// anywhere else.
class BaselineOstreamCsvWriter {
 public:
  BaselineOstreamCsvWriter(const std::string& path, core::units::UnitSystem system)
      : out_(path), system_(system) {
    out_ << std::setprecision(10);
  }
  void Write(const core::OutputRow& row) {
    const core::OutputRow r = core::io::ToCaseUnits(row, system_);
    for (std::size_t i = 0; i < core::kNumColumns; ++i) {
      if (i) out_ << ',';
      if (!std::isnan(r[i])) out_ << r[i];
    }
    out_ << '\n';
    out_.flush();
  }

 private:
  std::ofstream out_;
  core::units::UnitSystem system_;
};
// ---- end of the baseline.

template <class Writer>
void WriteRows(benchmark::State& state, const char* file) {
  const auto& rows = SampleRows();
  const std::string path = TempCsv(file);
  {
    Writer w(path, SampleCase().units);
    std::size_t i = 0;
    for (auto _ : state) {
      w.Write(rows[i]);
      if (++i == rows.size()) i = 0;
    }
  }
  std::remove(path.c_str());
  std::remove((path + ".units").c_str());
  state.SetItemsProcessed(state.iterations());  // items/s = rows per second
}

void BM_CsvRowBaselineOstream(benchmark::State& state) {
  WriteRows<BaselineOstreamCsvWriter>(state, "baseline.csv");
}
BENCHMARK(BM_CsvRowBaselineOstream);

void BM_CsvRowToChars(benchmark::State& state) {
  WriteRows<core::io::TrajectoryCsvWriter>(state, "to_chars.csv");
}
BENCHMARK(BM_CsvRowToChars);

/// DP5(4) on the sample (rtol = atol = arg·1e-9), DT1 = 1 ms, rows every DTP steps.
void RunDp5(benchmark::State& state, double dtp) {
  core::Case c = SampleCase();
  c.control.automatic_step = false;
  c.control.dt1 = 0.001;
  c.control.dtp = dtp;
  core::QuaternionOptions o;
  o.integrator = core::QuaternionIntegrator::kDormandPrince54;
  o.rtol = o.atol = static_cast<double>(state.range(0)) * 1e-9;
  core::QuaternionRunSummary s;
  for (auto _ : state) {
    s = core::RunQuaternion(c, o, [](const core::OutputRow& r) { benchmark::DoNotOptimize(r); });
  }
  state.counters["rhs_evaluations"] = static_cast<double>(s.rhs_evaluations);
  state.counters["rows"] = static_cast<double>(s.rows);
}

void BM_Dp5RowsEvery1ms(benchmark::State& state) { RunDp5(state, 1); }
BENCHMARK(BM_Dp5RowsEvery1ms)->Arg(1000)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_Dp5OneRowAtEnd(benchmark::State& state) { RunDp5(state, 5000); }
BENCHMARK(BM_Dp5OneRowAtEnd)->Arg(1000)->Arg(10)->Unit(benchmark::kMillisecond);

/// The sample's 5 s quaternion RK4 run with rows assembled (and discarded) or not at all.
void BM_QuaternionRunRowsAssembled(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(core::RunQuaternion(
        SampleCase(), core::QuaternionOptions{},
        [](const core::OutputRow& r) { benchmark::DoNotOptimize(r); }));
  }
}
BENCHMARK(BM_QuaternionRunRowsAssembled)->Unit(benchmark::kMillisecond);

void BM_QuaternionRunNoSink(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        core::RunQuaternion(SampleCase(), core::QuaternionOptions{}, core::QuaternionRowSink{}));
  }
}
BENCHMARK(BM_QuaternionRunNoSink)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace drogue

BENCHMARK_MAIN();
