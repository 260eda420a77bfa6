/// Benchmark: the output path (docs/performance.md, "Output").
///
/// - CSV rows, all writing the sample run's rows to a file, side by side: the writer of
///   core/io/trajectory_csv.h (core/io/decimal_format's FormatG10 into a buffer, 64 KiB
///   blocks); the two writers it replaced (BASELINE ONLY, copied below): the ostream writer
///   (operator<< at precision 10, a flush per row) and the first buffered one (each field by
///   std::to_chars(general, 10), the same blocks).
/// - One value of the sample's rows: FormatG10 against std::to_chars(general, 10) and the
///   shortest std::to_chars(scientific) (the start of the idea docs/performance.md measured
///   and set aside: rounding the shortest digits).
/// - DP5(4) on the sample with rows every 1 ms against one row at the end (counter
///   rhs_evaluations: the rows come from the dense output, so they cost no restarts).
/// - The sample's quaternion RK4 run with rows assembled and discarded against an empty
///   sink (rows not assembled).

#include <benchmark/benchmark.h>

#include <charconv>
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

const core::models::Case& SampleCase() {
  static const core::models::Case c =
      core::io::ReadCases(std::string(DROGUE_DATA_DIR) + "/sample/sample_54ft_drogue.deck").at(0);
  return c;
}

/// The sample run's 501 rows (quaternion RK4), what the writers are fed.
const std::vector<core::output::OutputRow>& SampleRows() {
  static const std::vector<core::output::OutputRow> rows = [] {
    std::vector<core::output::OutputRow> out;
    core::quaternion::RunQuaternion(SampleCase(), core::quaternion::QuaternionOptions{},
                        [&](const core::output::OutputRow& r) { out.push_back(r); });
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
  BaselineOstreamCsvWriter(const std::string& path, core::models::units::UnitSystem system)
      : out_(path), system_(system) {
    out_ << std::setprecision(10);
  }
  void Write(const core::output::OutputRow& row) {
    const core::output::OutputRow r = core::io::ToCaseUnits(row, system_);
    for (std::size_t i = 0; i < core::output::kNumColumns; ++i) {
      if (i) out_ << ',';
      if (!std::isnan(r[i])) out_ << r[i];
    }
    out_ << '\n';
    out_.flush();
  }

 private:
  std::ofstream out_;
  core::models::units::UnitSystem system_;
};

// ---- BASELINE ONLY: core/io/trajectory_csv.cc before core/io/decimal_format: each field by
// std::to_chars(general, 10) into a buffer, written in kCsvBlockBytes blocks to an unbuffered
// FILE (error handling left out: it costs nothing per row).
class BaselineToCharsCsvWriter {
 public:
  BaselineToCharsCsvWriter(const std::string& path, core::models::units::UnitSystem system)
      : file_(std::fopen(path.c_str(), "w")), system_(system), buffer_(core::io::kCsvBlockBytes) {
    std::setvbuf(file_, nullptr, _IONBF, 0);
  }
  ~BaselineToCharsCsvWriter() {
    WriteBlock();
    std::fclose(file_);
  }
  BaselineToCharsCsvWriter(const BaselineToCharsCsvWriter&) = delete;
  BaselineToCharsCsvWriter& operator=(const BaselineToCharsCsvWriter&) = delete;
  void Write(const core::output::OutputRow& row) {
    if (used_ + core::io::kMaxCsvLineChars > buffer_.size()) WriteBlock();
    const core::output::OutputRow r = core::io::ToCaseUnits(row, system_);
    char* out = buffer_.data() + used_;
    char* const end = out + core::io::kMaxCsvLineChars;
    for (std::size_t i = 0; i < core::output::kNumColumns; ++i) {
      if (i) *out++ = ',';
      if (std::isnan(r[i])) continue;
      out = std::to_chars(out, end, r[i], std::chars_format::general, 10).ptr;
    }
    *out++ = '\n';
    used_ = static_cast<std::size_t>(out - buffer_.data());
  }

 private:
  void WriteBlock() {
    std::fwrite(buffer_.data(), 1, used_, file_);
    std::fflush(file_);
    used_ = 0;
  }
  std::FILE* file_;
  core::models::units::UnitSystem system_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};
// ---- end of the baselines.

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

void BM_CsvRowBaselineToChars(benchmark::State& state) {
  WriteRows<BaselineToCharsCsvWriter>(state, "to_chars.csv");
}
BENCHMARK(BM_CsvRowBaselineToChars);

void BM_CsvRowWriter(benchmark::State& state) {
  WriteRows<core::io::TrajectoryCsvWriter>(state, "writer.csv");
}
BENCHMARK(BM_CsvRowWriter);

/// Every non-NaN value of the sample's rows in case units, in row order (what a CSV formats).
const std::vector<double>& SampleValues() {
  static const std::vector<double> values = [] {
    std::vector<double> out;
    for (const core::output::OutputRow& row : SampleRows()) {
      for (const double v : core::io::ToCaseUnits(row, SampleCase().units)) {
        if (!std::isnan(v)) out.push_back(v);
      }
    }
    return out;
  }();
  return values;
}

/// Formats the sample's values one per iteration with `format(value, out)`.
template <class Format>
void FormatValues(benchmark::State& state, Format format) {
  const auto& values = SampleValues();
  char buf[32];
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(format(values[i], buf));
    benchmark::ClobberMemory();
    if (++i == values.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ValueFormatG10(benchmark::State& state) {
  FormatValues(state, [](double v, char* out) { return core::io::FormatG10(v, out); });
}
BENCHMARK(BM_ValueFormatG10);

void BM_ValueToCharsGeneral10(benchmark::State& state) {
  FormatValues(state, [](double v, char* out) {
    return std::to_chars(out, out + 32, v, std::chars_format::general, 10).ptr;
  });
}
BENCHMARK(BM_ValueToCharsGeneral10);

void BM_ValueToCharsShortestScientific(benchmark::State& state) {
  FormatValues(state, [](double v, char* out) {
    return std::to_chars(out, out + 32, v, std::chars_format::scientific).ptr;
  });
}
BENCHMARK(BM_ValueToCharsShortestScientific);

/// DP5(4) on the sample (rtol = atol = arg·1e-9), DT1 = 1 ms, rows every DTP steps.
void RunDp5(benchmark::State& state, double dtp) {
  core::models::Case c = SampleCase();
  c.control.automatic_step = false;
  c.control.dt1 = 0.001;
  c.control.dtp = dtp;
  core::quaternion::QuaternionOptions o;
  o.integrator = core::quaternion::QuaternionIntegrator::kDormandPrince54;
  o.rtol = o.atol = static_cast<double>(state.range(0)) * 1e-9;
  core::quaternion::RunSummary s;
  for (auto _ : state) {
    s = core::quaternion::RunQuaternion(c, o, [](const core::output::OutputRow& r) { benchmark::DoNotOptimize(r); });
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
    benchmark::DoNotOptimize(core::quaternion::RunQuaternion(
        SampleCase(), core::quaternion::QuaternionOptions{},
        [](const core::output::OutputRow& r) { benchmark::DoNotOptimize(r); }));
  }
}
BENCHMARK(BM_QuaternionRunRowsAssembled)->Unit(benchmark::kMillisecond);

void BM_QuaternionRunNoSink(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(core::quaternion::RunQuaternion(
        SampleCase(), core::quaternion::QuaternionOptions{}, core::quaternion::RowSink{}));
  }
}
BENCHMARK(BM_QuaternionRunNoSink)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace drogue

BENCHMARK_MAIN();
