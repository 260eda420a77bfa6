#include "core/compare/freeze_study.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/models/units.h"

namespace drogue::core::compare {
namespace {

using core::compare::Quantity;
using core::models::units::Dimension;
using core::models::units::FromSi;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t Index(Quantity q) { return static_cast<std::size_t>(q); }

// The reference row nearest t (rows are on a regular grid, so a linear scan is enough here).
const core::output::OutputRow* NearestRow(const std::vector<core::output::OutputRow>& rows, double t) {
  const core::output::OutputRow* best = nullptr;
  for (const auto& r : rows) {
    if (best == nullptr || std::abs(r[core::output::col::T] - t) < std::abs((*best)[core::output::col::T] - t)) {
      best = &r;
    }
  }
  return best;
}

template <typename T>
std::vector<T> OrDefault(const std::vector<T>& values, T fallback) {
  return values.empty() ? std::vector<T>{fallback} : values;
}

}  // namespace

std::vector<FreezeStudyRow> RunFreezeStudy(const core::models::Case& c, const FreezeStudySweep& sweep,
                                           const ComparisonSettings& settings) {
  std::vector<FreezeStudyRow> out;
  // θ̇ = −ωy cφ + ωz sφ; with φ = ωz = 0 at the start, ωy = −θ̇.
  const double case_rate = -c.initial.w_IB_B[1];
  for (double rate : OrDefault(sweep.pitch_rates, case_rate)) {
    for (double epsi : OrDefault(sweep.epsi, c.control.epsi)) {
      for (double dt1 : OrDefault(sweep.dt1, 0.0)) {
        core::models::Case sc = c;
        sc.initial.w_IB_B[1] = -rate;
        sc.control.epsi = epsi;
        ComparisonSettings s = settings;
        if (dt1 > 0) s.legacy.dt1_override = dt1;
        s.attribute = false;  // the study reports window errors, not causes
        const Comparison cmp = RunComparison(sc, s);
        FreezeStudyRow base;
        base.initial_pitch_rate = rate;
        base.epsi = epsi;
        base.dt1 = cmp.legacy.dt1;
        base.peak_tension_effect =
            cmp.reference.peak_tens > 0
                ? (cmp.legacy.peak_tens - cmp.reference.peak_tens) / cmp.reference.peak_tens
                : kNaN;
        if (cmp.divergence.windows.empty()) {
          FreezeStudyRow row = base;
          row.passage_rate = row.true_duration = row.tniny = kNaN;
          row.attitude_after = row.attitude_growth = row.rates_growth = kNaN;
          row.position_growth = row.velocity_growth = kNaN;
          out.push_back(row);
          continue;
        }
        int k = 0;
        for (const auto& w : cmp.divergence.windows) {
          FreezeStudyRow row = base;
          row.window = ++k;
          const core::output::OutputRow* at = NearestRow(cmp.reference_rows, w.window.true_enter);
          row.passage_rate =
              at ? std::hypot((*at)[core::output::col::OMYBE], (*at)[core::output::col::OMZBE]) : kNaN;
          row.true_duration = w.window.true_exit - w.window.true_enter;
          row.tniny = w.window.tniny;
          row.attitude_after = w.errors[Index(Quantity::kAttitude)].at_exit;
          row.attitude_growth = w.errors[Index(Quantity::kAttitude)].growth;
          row.rates_growth = w.errors[Index(Quantity::kBodyRates)].growth;
          row.position_growth = w.errors[Index(Quantity::kPosition)].growth;
          row.velocity_growth = w.errors[Index(Quantity::kVelocity)].growth;
          out.push_back(row);
        }
      }
    }
  }
  return out;
}

namespace {

struct Column {
  const char* name;
  Dimension dimension;
  double FreezeStudyRow::*field;
};

const Column kColumns[] = {
    {"initial_pitch_rate", Dimension::kAngularRate, &FreezeStudyRow::initial_pitch_rate},
    {"EPSI", Dimension::kNone, &FreezeStudyRow::epsi},
    {"DT1", Dimension::kTime, &FreezeStudyRow::dt1},
    {"passage_rate", Dimension::kAngularRate, &FreezeStudyRow::passage_rate},
    {"true_duration", Dimension::kTime, &FreezeStudyRow::true_duration},
    {"TNINY", Dimension::kTime, &FreezeStudyRow::tniny},
    {"attitude_after", Dimension::kAngle, &FreezeStudyRow::attitude_after},
    {"attitude_growth", Dimension::kAngle, &FreezeStudyRow::attitude_growth},
    {"rates_growth", Dimension::kAngularRate, &FreezeStudyRow::rates_growth},
    {"position_growth", Dimension::kLength, &FreezeStudyRow::position_growth},
    {"velocity_growth", Dimension::kVelocity, &FreezeStudyRow::velocity_growth},
    {"peak_tension_effect", Dimension::kNone, &FreezeStudyRow::peak_tension_effect},
};

}  // namespace

void WriteFreezeStudyCsv(std::ostream& out, const std::vector<FreezeStudyRow>& rows,
                         core::models::units::UnitSystem system) {
  out << "window";
  for (const Column& col : kColumns) {
    out << ',' << col.name;
    const auto unit = core::models::units::UnitSymbol(col.dimension, system);
    if (!unit.empty()) out << '[' << unit << ']';
  }
  out << '\n';
  for (const FreezeStudyRow& r : rows) {
    out << r.window;
    for (const Column& col : kColumns) {
      const double v = FromSi(r.*col.field, col.dimension, system);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.6g", v);
      out << ',' << (std::isnan(v) ? "" : buf);
    }
    out << '\n';
  }
}

void WriteFreezeStudyTable(std::ostream& out, const std::vector<FreezeStudyRow>& rows,
                           core::models::units::UnitSystem system) {
  char buf[256];
  const auto len = core::models::units::UnitSymbol(Dimension::kLength, system);
  const auto vel = core::models::units::UnitSymbol(Dimension::kVelocity, system);
  std::snprintf(buf, sizeof buf,
                "%9s %9s %7s %3s %9s %9s %8s %11s %11s %11s %11s %11s %9s\n", "rate0", "EPSI",
                "DT1", "win", "passage", "duration", "TNINY", "att_after", "att_growth",
                "rate_growth", "pos_growth", "vel_growth", "TENS_pk");
  out << buf;
  std::snprintf(buf, sizeof buf,
                "%9s %9s %7s %3s %9s %9s %8s %11s %11s %11s %11s %11s %9s\n", "[deg/s]", "",
                "[s]", "", "[deg/s]", "[s]", "[s]", "[deg]", "[deg]", "[deg/s]",
                ("[" + std::string(len) + "]").c_str(), ("[" + std::string(vel) + "]").c_str(),
                "[%]");
  out << buf;
  for (const FreezeStudyRow& r : rows) {
    auto f = [&](double v, Dimension d) { return FromSi(v, d, system); };
    if (r.window == 0) {
      std::snprintf(buf, sizeof buf, "%9.3f %9.2e %7.4f %3s  (no freeze window)\n",
                    f(r.initial_pitch_rate, Dimension::kAngularRate), r.epsi, r.dt1, "-");
      out << buf;
      continue;
    }
    std::snprintf(buf, sizeof buf,
                  "%9.3f %9.2e %7.4f %3d %9.3f %9.5f %8.4f %11.3e %11.3e %11.3e %11.3e %11.3e "
                  "%9.3f\n",
                  f(r.initial_pitch_rate, Dimension::kAngularRate), r.epsi, r.dt1, r.window,
                  f(r.passage_rate, Dimension::kAngularRate), r.true_duration, r.tniny,
                  f(r.attitude_after, Dimension::kAngle), f(r.attitude_growth, Dimension::kAngle),
                  f(r.rates_growth, Dimension::kAngularRate),
                  f(r.position_growth, Dimension::kLength),
                  f(r.velocity_growth, Dimension::kVelocity), 100.0 * r.peak_tension_effect);
    out << buf;
  }
}

}  // namespace drogue::core::compare
