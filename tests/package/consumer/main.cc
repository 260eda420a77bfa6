/// A program outside the drogue tree, built against an installed drogue through
/// find_package(drogue): reads the report's sample deck through core/io/read_case.h, runs it
/// with both formulations and checks the tether tension at T = 0.47 s against the value the
/// 1974 report printed there (data/sample/printed_output_t0.42-0.47.csv); and evaluates a
/// two-mass drogue::multibody system.
///
/// Usage: drogue_consumer SAMPLE.deck PRINTED.csv   (exit 0: every check passed)

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/read_case.h"
#include "core/models/units.h"
#include "core/multibody/multibody_system.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"

namespace {

using drogue::core::output::OutputRow;
namespace col = drogue::core::output::col;

/// The printed time the consumer checks: the last row of the report's printed block.
constexpr double kCheckTime = 0.47;  // [s]
/// Output rows lie on DT1·DTP multiples up to the rounding of t += DT.
constexpr double kTimeMatch = 1e-9;  // [s]
/// TENS against the printed value: 1 %, the parachute-property class (tighter than
/// its 3 % for loads); both formulations are measured well inside it (docs/validation.md).
constexpr double kTensRelTol = 0.01;

/// TENS [lbf] printed at T = kCheckTime in the report's block.
double PrintedTensLbf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    double t = NAN, tens = NAN;
    for (std::size_t i = 0; i < names.size() && i < cells.size(); ++i) {
      if (names[i] == "T") t = std::stod(cells[i]);
      if (names[i] == "TENS") tens = std::stod(cells[i]);
    }
    if (std::abs(t - kCheckTime) < kTimeMatch) return tens;
  }
  throw std::runtime_error("no T = 0.47 row in " + path);
}

/// TENS [lbf] of the row at kCheckTime, NaN if there is none.
double TensAtCheckTimeLbf(const std::vector<OutputRow>& rows) {
  for (const OutputRow& r : rows) {
    if (std::abs(r[col::T] - kCheckTime) < kTimeMatch) {
      return r[col::TENS] / drogue::core::models::units::kNewtonPerPoundForce;
    }
  }
  return NAN;
}

/// Prints one formulation's result; true if it ended at TTT and TENS is within tolerance.
bool Check(const char* name, bool ended_at_time, std::size_t rows, double peak_tens_n,
           double peak_time, double tens_lbf, double printed_lbf) {
  const double rel = std::abs(tens_lbf / printed_lbf - 1.0);
  const bool ok = ended_at_time && rows > 0 && rel < kTensRelTol;
  std::printf("%-10s %5zu rows, peak TENS %.0f lbf at %.3f s; TENS(0.47 s) %.0f lbf, "
              "printed %.0f lbf, difference %.3f %% (limit %.1f %%): %s\n",
              name, rows, peak_tens_n / drogue::core::models::units::kNewtonPerPoundForce, peak_time,
              tens_lbf, printed_lbf, 100.0 * rel, 100.0 * kTensRelTol, ok ? "ok" : "FAILED");
  return ok;
}

/// drogue::multibody links: two point masses on a stretched linear link pull together with
/// the tension k·(L − L0) over each mass (no gravity).
bool CheckMultibody() {
  namespace mb = drogue::core::multibody;
  mb::Model m;
  mb::Node n;
  n.kind = mb::Node::Kind::kPointMass;
  n.mass_kg = 2.0;
  n.name = "a";
  m.nodes.push_back(n);
  n.name = "b";
  m.nodes.push_back(n);
  mb::Link l;
  l.name = "link";
  l.a.node = 0;
  l.b.node = 1;
  l.law.form = mb::LinkLaw::Form::kLinear;
  l.law.stiffness_N_per_m = 100.0;
  l.law.rest_length_m = 1.0;
  m.links.push_back(l);
  m.gravity.law = drogue::core::models::GravityData::Law::kConstant;
  m.gravity.g = 0.0;
  const mb::MultibodySystem system(m);
  std::vector<mb::NodeInitialState> s(2);
  s[1].p_IBcm_I = Eigen::Vector3d(1.5, 0.0, 0.0);
  Eigen::VectorXd xdot;
  system(0.0, system.PackState(s), xdot);
  const bool ok = xdot(3) == 25.0 && xdot(9) == -25.0;  // 100·0.5/2 toward each other
  std::printf("multibody  a_x = %.1f, %.1f m/s2 (expected 25, -25): %s\n", xdot(3), xdot(9),
              ok ? "ok" : "FAILED");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s SAMPLE.deck PRINTED.csv\n", argv[0]);
    return 2;
  }
  try {
    const drogue::core::models::Case c = drogue::core::io::ReadCase(argv[1]);
    const double printed = PrintedTensLbf(argv[2]);

    std::vector<OutputRow> legacy_rows;
    const drogue::legacy_euler::RunSummary l = drogue::legacy_euler::RunLegacy(
        c, drogue::legacy_euler::LegacyOptions{},
        [&](const OutputRow& r) { legacy_rows.push_back(r); });

    std::vector<OutputRow> quaternion_rows;
    const drogue::core::quaternion::RunSummary q = drogue::core::quaternion::RunQuaternion(
        c, drogue::core::quaternion::QuaternionOptions{},
        [&](const OutputRow& r) { quaternion_rows.push_back(r); });

    const bool legacy_ok =
        Check("legacy", l.reason == drogue::legacy_euler::EndReason::kTime, legacy_rows.size(),
              l.peak_tens, l.peak_tens_time, TensAtCheckTimeLbf(legacy_rows), printed);
    const bool quaternion_ok =
        Check("quaternion", q.reason == drogue::core::quaternion::EndReason::kTime,
              quaternion_rows.size(), q.peak_tens, q.peak_tens_time,
              TensAtCheckTimeLbf(quaternion_rows), printed);
    const bool multibody_ok = CheckMultibody();
    return legacy_ok && quaternion_ok && multibody_ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "drogue_consumer: %s\n", e.what());
    return 1;
  }
}
