#include "tools/drogue/view_data.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/io/input_file.h"
#include "core/models/added_mass.h"
#include "core/models/case_models.h"
#include "core/models/error.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/models/units.h"

namespace drogue::tools {
namespace {

using core::io::RunTable;

double MetresPer(const std::string& length_unit) {
  if (length_unit == "ft") return core::models::units::kMetrePerFoot;
  if (length_unit == "m") return 1.0;
  throw core::models::InputError("unit of X is '" + core::io::Excerpt(length_unit) + "': expected ft or m");
}

bool HasAll(const RunTable& run, std::initializer_list<const char*> names) {
  return std::all_of(names.begin(), names.end(), [&](const char* n) { return run.Has(n); });
}

/// The quaternion of columns `names` (scalar first) at row `i`, normalized.
Eigen::Quaterniond QuaternionOfRow(const RunTable& run, std::size_t i,
                                   const std::array<const char*, 4>& names) {
  return Eigen::Quaterniond(run.Column(names[0])[i], run.Column(names[1])[i],
                            run.Column(names[2])[i], run.Column(names[3])[i])
      .normalized();
}

/// R_IB per row: from Q0..Q3 when present (and not empty), else from PSIE, THEE, PHIE.
Eigen::Quaterniond BoosterAttitude(const RunTable& run, std::size_t i, bool quaternion) {
  if (quaternion) return QuaternionOfRow(run, i, {"Q0", "Q1", "Q2", "Q3"});
  const double k = core::models::units::kRadianPerDegree;
  const core::models::EulerAngles1974 a{run.Column("PSIE")[i] * k, run.Column("THEE")[i] * k,
                                run.Column("PHIE")[i] * k};
  return Eigen::Quaterniond(core::models::RotationBIFrom1974(a).transpose()).normalized();
}

/// R_IP per row: from QP0..QP3, else from PSIPE, THEPE ([Cp] of eq. 6, no roll).
Eigen::Quaterniond DrogueAttitude(const RunTable& run, std::size_t i, bool quaternion) {
  if (quaternion) return QuaternionOfRow(run, i, {"QP0", "QP1", "QP2", "QP3"});
  const double k = core::models::units::kRadianPerDegree;
  const Eigen::Matrix3d R_PI = core::models::CalcCp(
      core::models::SinesOfP1974(run.Column("PSIPE")[i] * k, run.Column("THEPE")[i] * k));
  return Eigen::Quaterniond(Eigen::Matrix3d(R_PI.transpose())).normalized();
}

bool UsableQuaternions(const RunTable& run, std::initializer_list<const char*> names) {
  if (!HasAll(run, names)) return false;
  for (const char* n : names) {
    const std::vector<double>& c = run.Column(n);
    if (std::any_of(c.begin(), c.end(), [](double v) { return !std::isfinite(v); })) return false;
  }
  return true;
}

void Push(nlohmann::json& flat, const Eigen::Vector3d& v) {
  flat.push_back(v.x());
  flat.push_back(v.y());
  flat.push_back(v.z());
}

void Push(nlohmann::json& flat, const Eigen::Quaterniond& q) {
  flat.push_back(q.w());
  flat.push_back(q.x());
  flat.push_back(q.y());
  flat.push_back(q.z());
}

}  // namespace

ViewGeometry GeometryFromCase(const core::models::Case& c, const std::string& length_unit) {
  const double per = 1.0 / MetresPer(length_unit);
  ViewGeometry g;
  g.from_case = true;
  g.booster_diameter = c.forebody.ref_length * per;
  for (int k = 0; k < 3; ++k) g.p_BoBt_B[k] = c.forebody.p_BoBt_B[k] * per;
  g.booster_length = std::max(2.0 * std::abs(g.p_BoBt_B[0]), 2.0 * g.booster_diameter);
  if (c.decelerator) {
    g.confluence_distance =
        core::models::ConfluenceDistance(core::models::MakeDeceleratorMassParams(c)) * per;
  }
  return g;
}

ViewGeometry DefaultGeometry(const RunTable& run) {
  const double dx = run.Column("XP")[0] - run.Column("X")[0];
  const double dy = run.Column("YP")[0] - run.Column("Y")[0];
  const double dz = run.Column("ZP")[0] - run.Column("Z")[0];
  const double separation = std::sqrt(dx * dx + dy * dy + dz * dz);
  ViewGeometry g;
  g.booster_length = separation > 0 && std::isfinite(separation) ? 0.5 * separation : 1.0;
  g.booster_diameter = g.booster_length / 12.0;
  return g;
}

std::vector<std::pair<double, double>> FreezeWindows(const RunTable& run) {
  std::vector<std::pair<double, double>> windows;
  if (!run.Has("FROZEN")) return windows;
  const std::vector<double>& t = run.Column("T");
  const std::vector<double>& frozen = run.Column("FROZEN");
  bool open = false;
  for (std::size_t i = 0; i < frozen.size(); ++i) {
    if (frozen[i] == 1.0) {
      if (!open) windows.emplace_back(t[i], t[i]);
      windows.back().second = t[i];
      open = true;
    } else {
      open = false;
    }
  }
  return windows;
}

nlohmann::json ViewRunJson(const RunTable& run, const ViewGeometry& geometry,
                           const std::string& label) {
  for (const char* name : {"T", "X", "Y", "Z", "XP", "YP", "ZP", "TENS", "SP", "THEE"}) {
    run.Column(name);  // InputError naming the file and the column
  }
  const bool q_booster = UsableQuaternions(run, {"Q0", "Q1", "Q2", "Q3"});
  const bool q_drogue = UsableQuaternions(run, {"QP0", "QP1", "QP2", "QP3"});
  if (!q_booster) {
    for (const char* name : {"PSIE", "PHIE"}) run.Column(name);
  }
  if (!q_drogue) {
    for (const char* name : {"PSIPE", "THEPE"}) run.Column(name);
  }
  nlohmann::json booster_p = nlohmann::json::array(), booster_q = nlohmann::json::array();
  nlohmann::json drogue_p = nlohmann::json::array(), drogue_q = nlohmann::json::array();
  nlohmann::json attach = nlohmann::json::array(), confluence = nlohmann::json::array();
  const Eigen::Vector3d p_BoBt_B(geometry.p_BoBt_B[0], geometry.p_BoBt_B[1],
                                 geometry.p_BoBt_B[2]);
  const Eigen::Vector3d p_PoPc_P(geometry.confluence_distance, 0.0, 0.0);
  for (std::size_t i = 0; i < run.rows(); ++i) {
    const Eigen::Vector3d p_IBo_I(run.Column("X")[i], run.Column("Y")[i], run.Column("Z")[i]);
    const Eigen::Vector3d p_IPo_I(run.Column("XP")[i], run.Column("YP")[i], run.Column("ZP")[i]);
    const Eigen::Quaterniond q_IB = BoosterAttitude(run, i, q_booster);
    const Eigen::Quaterniond q_IP = DrogueAttitude(run, i, q_drogue);
    Push(booster_p, p_IBo_I);
    Push(booster_q, q_IB);
    Push(drogue_p, p_IPo_I);
    Push(drogue_q, q_IP);
    Push(attach, Eigen::Vector3d(p_IBo_I + q_IB * p_BoBt_B));
    Push(confluence, Eigen::Vector3d(p_IPo_I + q_IP * p_PoPc_P));
  }
  nlohmann::json windows = nlohmann::json::array();
  for (const auto& [t0, t1] : FreezeWindows(run)) windows.push_back({t0, t1});
  const std::vector<double> zeros(run.rows(), 0.0);
  return {
      {"label", label},
      {"path", run.path},
      {"lengthUnit", run.Unit("X")},
      {"tensionUnit", run.Unit("TENS")},
      {"attitudeFrom", q_booster ? "Q0..Q3" : "PSIE, THEE, PHIE (1974 sequence)"},
      {"geometry",
       {{"boosterLength", geometry.booster_length},
        {"boosterDiameter", geometry.booster_diameter},
        {"fromCase", geometry.from_case}}},
      {"t", run.Column("T")},
      {"booster", {{"p", booster_p}, {"q", booster_q}}},
      {"drogue", {{"p", drogue_p}, {"q", drogue_q}}},
      {"attach", attach},
      {"confluence", confluence},
      {"tens", run.Column("TENS")},
      {"sp", run.Column("SP")},
      {"thee", run.Column("THEE")},
      {"frozen", run.Has("FROZEN") ? run.Column("FROZEN") : zeros},
      {"freezeWindows", windows},
  };
}

}  // namespace drogue::tools
