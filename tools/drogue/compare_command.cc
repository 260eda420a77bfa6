#include "tools/drogue/compare_command.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "core/io/toml_sequence.h"
#include "core/app/compare_request.h"
#include "core/app/option_checks.h"
#include "core/compare/compare_report.h"
#include "core/compare/divergence.h"
#include "core/models/error.h"
#include "core/io/output_paths.h"
#include "core/io/trajectory_csv.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"
#include "tools/drogue/case_loading.h"
#include "tools/drogue/output_directory.h"
#include "core/compare/comparison.h"
#include "tools/drogue/exit_codes.h"
#include "tools/drogue/option_checks.h"
#include "tools/drogue/plotting.h"
#include "tools/drogue/view_command.h"
#include "tools/drogue/view_page.h"


namespace drogue::tools {

namespace fs = std::filesystem;

CLI::App* RegisterCompareCommand(CLI::App& app, CompareOptions& options) {
  CLI::App* sub = app.add_subcommand(
      "compare", "Run legacy and quaternion on one case; divergence and freeze-window report");
  sub->add_option("CASE", options.case_path, "Case file (*.deck or *.toml)")->required();
  AddTablePathFlag(sub, &options.allow_any_table_path);
  sub->add_option("-o,--output", options.output_dir,
                  "Output directory (created): legacy.csv, quaternion.csv, differences.csv, "
                  "report.txt, report.json, compare_*.png")
      ->capture_default_str();
  sub->add_option("--case", options.case_index, "Which case of a stacked deck (1-based)");
  sub->add_option("--t-end", options.request.t_end, "Compare up to T [s] instead of the case's TTT")
      ->check(FiniteNumber());
  sub->add_option("--rtol", options.request.rtol, "Reference DP5(4) relative tolerance")
      ->check(PositiveFinite())
      ->capture_default_str();
  sub->add_option("--atol", options.request.atol, "Reference DP5(4) absolute tolerance (SI state)")
      ->check(PositiveFinite())
      ->capture_default_str();
  sub->add_option("--error-factor", options.request.error_factor,
                  "The reference's error estimate reruns it this much looser")
      ->check(NonNegativeFinite())
      ->capture_default_str();
  sub->add_option("--threshold", options.request.thresholds,
                  "KEY=VALUE agreement threshold (repeatable): attitude, decelerator_axis [deg], "
                  "body_rates [deg/s], position [ft|m], velocity [ft/s|m/s], tension, force, "
                  "moment [% of the reference peak]. Defaults 0.1 deg, 0.1 deg/s, 0.1 ft, "
                  "0.1 ft/s, 1 %");
  sub->add_flag("--no-plots", options.no_plots, "Do not draw the PNG plots nor view.html");
  sub->add_flag("--no-view", options.no_view, "Do not write view.html (the 3-D replay)");
  sub->add_option("--python", options.python,
                  "Python interpreter with matplotlib for the plots (default: $DROGUE_PYTHON, "
                  "/usr/bin/python3, python3)");
  sub->add_flag("--double-trig", options.request.double_trig,
                "Legacy trigonometry in double instead of the 1974 single precision");
  sub->add_option("--dt1", options.request.dt1,
                  "Legacy step DT1 [s] instead of the case's (to tell its step error from the "
                  "formulation's)")
      ->check(PositiveFinite());
  sub->add_flag("-q,--quiet", options.quiet, "Do not print the text report");
  sub->add_option("--euler", options.request.euler,
                  "Reference rows' Euler angles: continuous (nearest the previous row's) or "
                  "principal (theta in [-90, 90] deg)")
      ->check(CLI::IsMember(core::app::EulerChoices()));
  sub->add_option("--epsi", options.request.epsi,
                  "Legacy freeze window EPSI (1 - |sin THEE| < EPSI) instead of the case's");
  sub->add_option("--exact", options.exact_path,
                  "Exact attitude/body-rate history (time_s, p_rad_s q_rad_s r_rad_s, "
                  "quat0_body_to_inertial quat1..3): report both formulations' errors against it");
  sub->add_option("--exact-frame", options.exact_frame,
                  "Axes of the --exact file: nesc (NESC/JSBSim, mapped by T = diag(1,-1,-1)) or "
                  "1974")
      ->capture_default_str();
  sub->add_option("--decelerator-damping", options.request.decelerator_damping,
                  "Reference decelerator damping: listing (default, as legacy) or roll-invariant")
      ->check(CLI::IsMember(core::app::DeceleratorDampingChoices()));
  sub->add_option("--exact-interp", options.exact_interp,
                  "Between the --exact samples: torque-free (propagate with the case's inertia) "
                  "or slerp (slerp / linear rates)")
      ->capture_default_str();
  AddWorkLimitOptions(sub, &options.request.limits);
  return sub;
}

int RunCompareCommand(const CompareOptions& options) {
  try {
    std::string left_out;
    const std::vector<core::models::Case> cases = core::app::LoadComparedCases(
        options.case_path, options.allow_any_table_path, &left_out);
    if (!left_out.empty()) std::cout << "note: " << left_out << "\n";
    core::models::Case c = PickCase(cases, options.case_path, options.case_index);
    if (cases.size() > 1) {  // compare takes one case: say which, so no case is missed unseen
      std::cout << "note: " << options.case_path << " stacks " << cases.size()
                << " cases; comparing case " << options.case_index << " (--case N picks another)\n";
    }
    core::compare::CheckConvertible(c);
    const core::app::CompareRequest& request = options.request;
    core::app::ApplyCompareOverrides(request, &c, core::app::OptionStyle::kCommandLine);
    std::optional<core::compare::ExactReference> exact;
    const std::optional<core::compare::ExactFrame> frame =
        core::compare::ExactFrameByName(options.exact_frame);
    const std::optional<core::compare::ExactInterpolation> interp =
        core::compare::ExactInterpolationByName(options.exact_interp);
    if (!frame) {
      throw core::models::InputError("--exact-frame '" + options.exact_frame + "': expected nesc or 1974");
    }
    if (!interp) {
      throw core::models::InputError("--exact-interp '" + options.exact_interp +
                             "': expected torque-free or slerp");
    }
    if (!options.exact_path.empty()) {
      exact = core::compare::ReadExactReference(options.exact_path, *frame);
    }
    core::compare::ComparisonSettings settings =
        core::app::ComparisonSettingsOf(request, c, core::app::OptionStyle::kCommandLine);
    settings.exact = exact ? &*exact : nullptr;
    settings.exact_interpolation = *interp;
    // Before any output exists and before the legacy run (RunComparison checks it again).
    core::compare::CheckReferenceRows(c, settings);
    const fs::path dir(options.output_dir);
    std::vector<std::string> inputs{options.case_path};
    if (!options.exact_path.empty()) inputs.push_back(options.exact_path);
    std::vector<std::string> names{"legacy.csv", "legacy.csv.units", "quaternion.csv",
                                   "quaternion.csv.units", "report.txt", "report.json",
                                   "differences.csv"};
    if (!options.no_plots && !options.no_view) names.push_back("view.html");
    CreateOutputDirectory(options.output_dir, names, inputs);

    core::io::TrajectoryCsvWriter legacy_csv((dir / "legacy.csv").string(), c.units);
    core::io::TrajectoryCsvWriter ref_csv((dir / "quaternion.csv").string(), c.units);
    const core::compare::Comparison cmp = RunComparison(c, settings, &legacy_csv, &ref_csv);
    // Every row so far, also of a run that failed part-way; a write error is a RunError.
    legacy_csv.Close();
    ref_csv.Close();
    const core::compare::Divergence& d = cmp.divergence;
    const core::compare::CompareContext ctx =
        core::compare::MakeCompareContext(c, options.case_path, settings, cmp);

    std::ostringstream text;
    const core::compare::ExactErrors* exact_errors = cmp.exact ? &*cmp.exact : nullptr;
    const core::compare::Attribution* attribution = cmp.attribution ? &*cmp.attribution : nullptr;
    core::compare::WriteTextReport(text, ctx, d, exact_errors, attribution);
    {
      std::ofstream f(dir / "report.txt");
      f << text.str();
      std::ofstream j(dir / "report.json");
      core::compare::WriteJsonReport(j, ctx, d, exact_errors, attribution);
      std::ofstream csv(dir / "differences.csv");
      core::compare::WriteDifferencesCsv(csv, c.units, d, exact_errors);
      core::io::CheckWritten(f, (dir / "report.txt").string());
      core::io::CheckWritten(j, (dir / "report.json").string());
      core::io::CheckWritten(csv, (dir / "differences.csv").string());
    }
    if (!options.quiet) std::cout << text.str();
    std::cout << "wrote " << (dir / "report.txt").string() << ", report.json, differences.csv, "
              << "legacy.csv, quaternion.csv\n";

    if (cmp.failed()) {
      std::cerr << "drogue compare: a run failed part-way (legacy: " << ctx.legacy_end
                << "; reference: " << ctx.reference_end << ")\n";
      return 3;
    }
    if (options.no_plots) {
      std::cout << "plots: skipped (--no-plots)\n";
      return 0;
    }
    bool view_written = true;
    if (options.no_view) {
      std::cout << "view: skipped (--no-view)\n";
    } else {
      const std::string view_path = (dir / "view.html").string();  // checked with the others
      try {
        // A sequence case's pair: the page's default geometry (the view reads pair cases).
        const std::string geometry_case =
            core::io::IsSequenceCaseFile(options.case_path) ? "" : options.case_path;
        WriteViewHtml(ViewDataForRuns({(dir / "legacy.csv").string(),
                                       (dir / "quaternion.csv").string()},
                                      geometry_case, options.case_index,
                                      options.allow_any_table_path),
                      view_path);
        std::cout << "wrote " << view_path << "\n";
      } catch (const ViewerMissingError& e) {
        std::cerr << "drogue compare: " << e.what() << "; the reports and plots are written.\n";
        view_written = false;
      }
    }
    std::string cmd;
    const PlotOutcome plots = DrawPlots(options.python, "plot_compare.py", dir.string(), &cmd);
    if (plots == PlotOutcome::kNoBackend) {
      std::cerr << "drogue compare: no plotting backend: "
                << (options.python.empty() ? std::string("python3") : options.python)
                << " with matplotlib was not found (install python3-matplotlib, or pass "
                   "--python PY or set DROGUE_PYTHON; --no-plots skips the plots). The text and "
                   "JSON reports are written.\n";
      return 4;
    }
    if (plots == PlotOutcome::kFailed) {
      std::cerr << "drogue compare: the plot script failed (" << cmd
                << "); the text and JSON reports are written.\n";
      return 4;
    }
    return view_written ? 0 : 4;
  } catch (...) {
    return ReportFailure("drogue compare");
  }
}

}  // namespace drogue::tools
