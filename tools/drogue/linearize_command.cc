#include "tools/drogue/linearize_command.h"

#include "core/app/linearize_request.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "core/io/output_paths.h"
#include "core/models/automatic_step.h"
#include "core/models/case_models.h"
#include "core/models/error.h"
#include "tools/drogue/exit_codes.h"
#include "tools/drogue/option_checks.h"
#include "core/quaternion/linearization.h"
#include "core/quaternion/quaternion_jacobian.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_simulation.h"
#include "tools/drogue/case_loading.h"

namespace drogue::tools {
namespace {

/// Names of the tangent coordinates, per body (forebody B, decelerator P).
std::string TangentName(int i) {
  static const char* kPart[] = {"dpx_I", "dpy_I", "dpz_I", "dvx_I", "dvy_I", "dvz_I",
                                "dthx",  "dthy",  "dthz",  "dwx",   "dwy",   "dwz"};
  return std::string(i < core::quaternion::kTangentPerBody ? "B." : "P.") + kPart[i % core::quaternion::kTangentPerBody];
}

void WriteJacobian(std::ostream& out, const Eigen::MatrixXd& A, const char* sep) {
  out << "row";
  for (Eigen::Index j = 0; j < A.cols(); ++j) out << sep << TangentName(static_cast<int>(j));
  out << '\n';
  char buf[32];
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    out << TangentName(static_cast<int>(i));
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
      std::snprintf(buf, sizeof buf, "%.10g", A(i, j));
      out << sep << buf;
    }
    out << '\n';
  }
}

}  // namespace

CLI::App* RegisterLinearizeCommand(CLI::App& app, LinearizeOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "linearize", "Tangent-space Jacobian and modes of the full-physics quaternion model at T");
  sub->add_option("CASE", options.case_path, "Case file (*.deck or *.toml)")->required();
  AddTablePathFlag(sub, &options.allow_any_table_path);
  sub->add_option("--at", options.at, "Time T [s] in [T0, TTT] (the last output row <= T)")
      ->required()
      ->check(FiniteNumber());
  sub->add_option("--model", options.model, "Formulation (only quaternion has a Jacobian)")
      ->check(CLI::IsMember({"quaternion"}));
  sub->add_option("-o,--output", options.csv_path, "Write the Jacobian as CSV (SI, tangent space)");
  sub->add_option("--case", options.case_index, "Which case of a stacked deck (1-based)");
  return sub;
}

int RunLinearizeCommand(const LinearizeOptions& options) {
  try {
    const core::models::Case c = LoadCase(options.case_path, options.case_index, options.allow_any_table_path);
    if (!options.csv_path.empty()) {
      core::io::CheckOutputPaths({{options.csv_path, "-o"}}, {options.case_path});
    }
    const core::quaternion::Linearization lin =
        core::app::LinearizeCase(c, options.at, core::app::OptionStyle::kCommandLine);
    const core::multibody::QuaternionModel& model = lin.model;
    const core::quaternion::RunSummary& s = lin.run;
    const core::output::OutputRow& last = lin.last_row;
    const Eigen::MatrixXd& A = lin.jacobian;
    std::cout << "case: " << c.title << '\n'
              << "model: quaternion, RK4 (h = " << s.dt << " s) to t = " << s.t_end
              << " s (the last output row at or before --at " << options.at << " s)\n"
              << "Jacobian: tangent space " << A.rows() << " x " << A.cols()
              << " (per body dp_I [m], dv_I [m/s], dth_B [rad], dw_B [rad/s]; SI)\n";
    if (model.has_decelerator) {
      namespace col = core::output::col;
      std::cout << "tether (SI, from the output row): LT = " << last[col::LT]
                << " m, TENS = " << last[col::TENS] << " N, KS = TENS/DLT = " << last[col::KS]
                << " N/m (secant)\n"
                << "masses: forebody M = " << model.forebody_mass
                << " kg, decelerator MP = " << model.mass_model.real_mass
                << " kg, MPAL = " << last[col::MPAL] << " kg, MPAS = " << last[col::MPAS]
                << " kg\n";
    }
    // The 1974 program's estimate of the system frequency (OPDT = 1 inputs).
    if (c.decelerator && c.control.gload > 0 && c.control.fsult > 0 && c.control.aerato > 0) {
      const core::models::AutomaticStep st = core::models::CalcAutomaticStep(core::models::MakeAutomaticStepParams(c));
      std::cout << "legacy estimate: FREQP = 1/(12 DTT) = " << st.frequency
                << " Hz (DTT = " << st.dtt << " s)\n";
    } else {
      std::cout << "legacy estimate: FREQP not defined (needs a decelerator and GLOAD, FSULT, "
                   "AERATO > 0)\n";
    }
    const std::vector<core::quaternion::Mode>& modes = lin.modes;
    std::cout << "\noscillatory modes (eigenvalue pairs, by frequency):\n"
              << "  freq [Hz]   natural [Hz]   damping ratio   Re(lambda) [1/s]   tether stretch\n";
    char buf[160];
    for (const core::quaternion::Mode& m : modes) {
      if (!m.oscillatory) continue;
      std::snprintf(buf, sizeof buf, "  %9.4f   %12.4f   %13.5f   %16.6g   %14.3f\n",
                    m.frequency, m.natural_frequency, m.damping_ratio, m.real,
                    m.tether_stretch_share);
      std::cout << buf;
    }
    std::cout << "real eigenvalues [1/s]:";
    for (const core::quaternion::Mode& m : modes) {
      if (m.oscillatory) continue;
      std::snprintf(buf, sizeof buf, " %.6g", m.real);
      std::cout << buf;
    }
    std::cout << '\n';
    if (options.csv_path.empty()) {
      std::cout << "\nJacobian (rows d/dt of, columns w.r.t.):\n";
      WriteJacobian(std::cout, A, " ");
    } else {
      std::ofstream csv(options.csv_path);
      if (!csv) throw core::models::InputError("-o " + options.csv_path + ": cannot write the file");
      WriteJacobian(csv, A, ",");
      std::cout << "Jacobian written to " << options.csv_path << '\n';
    }
    return 0;
  } catch (...) {
    return ReportFailure("drogue linearize");
  }
}

}  // namespace drogue::tools
