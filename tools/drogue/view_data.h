#pragma once
/// @file
/// What the browser viewer (tools/viewer/) replays, built from run CSVs: per row the time,
/// each body's position and attitude (a unit quaternion body → inertial, scalar first), the
/// tether's two ends, TENS, SP, THEE and FROZEN, and the freeze windows. Attitudes come from
/// Q0..Q3 / QP0..QP3 when the CSV has them (quaternion runs), else from the 1974 Euler angles
/// (PSIE, THEE, PHIE; PSIPE, THEPE) by the one copy of the 1974 kinematics
/// (core/models/euler_kinematics_1974.h), so both formulations are drawn by the same rule.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/run_table.h"
#include "core/models/case.h"

namespace drogue::tools {

/// How the bodies are drawn, in the CSV's length unit.
struct ViewGeometry {
  /// The 1974 case has no forebody length: the cylinder reaches from the attachment (A) to
  /// as far behind O, at least two diameters long.
  double booster_length = 0;
  double booster_diameter = 0;        ///< D
  std::array<double, 3> p_BoBt_B{};   ///< tether attachment from O (A, B, C)
  double confluence_distance = 0;     ///< decelerator c.g. to confluence along X_pb (AP)
  bool from_case = false;             ///< false: the defaults below (no case given)
};

/// The geometry of `c` in `length_unit` ("ft" or "m"; InputError otherwise).
ViewGeometry GeometryFromCase(const core::models::Case& c, const std::string& length_unit);

/// Without a case: a booster 1/2 of the initial separation long and 1/12 as wide, the tether
/// drawn from O to the decelerator's c.g.
ViewGeometry DefaultGeometry(const core::io::RunTable& run);

/// [t0, t1] of each maximal run of consecutive rows with FROZEN = 1 (first and last frozen
/// row's T); none when the CSV has no FROZEN column.
std::vector<std::pair<double, double>> FreezeWindows(const core::io::RunTable& run);

/// The run as the viewer's JSON (see tools/viewer/viewer.js, `DrogueRun`). Throws InputError
/// naming the file when a needed column is absent.
nlohmann::json ViewRunJson(const core::io::RunTable& run, const ViewGeometry& geometry,
                           const std::string& label);

}  // namespace drogue::tools
