#include "core/io/toml_bodies.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/models/euler_kinematics_1974.h"
#include "core/models/inertia_check.h"
#include "core/models/units.h"

using drogue::core::models::BodyInitialData;
using drogue::core::models::Case;
using drogue::core::models::DirectBodyData;
using drogue::core::models::InertiaTensorFault;
using drogue::core::models::RotationBIFrom1974;
namespace units = drogue::core::models::units;

namespace drogue::core::io {
namespace {

using units::Dimension;

constexpr const char* kDirectKeys[] = {"mass", "inertia", "cg", "attachment"};

double Factor(Dimension d, units::UnitSystem s) { return units::ToSiFactor(d, s); }

}  // namespace

std::array<double, 3> ReadVector3(Table& t, std::string_view key, bool required, Dimension d,
                                  units::UnitSystem c) {
  std::array<double, 3> out{};
  const toml::node* node = required ? &t.Require(key) : t.Get(key);
  if (node == nullptr) return out;
  const std::vector<double> v = t.Numbers(key, *node);
  if (v.size() != 3) {
    t.Fail(key, "has " + std::to_string(v.size()) + " entries, expected 3 (x, y, z)", node);
  }
  for (int i = 0; i < 3; ++i) out[i] = v[i] * Factor(d, c);
  return out;
}

namespace {

std::string ShowMatrix(const std::array<std::array<double, 3>, 3>& m) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    s += i ? ", [" : "[";
    for (int j = 0; j < 3; ++j) s += (j ? ", " : "") + FormatNumber(m[i][j]);
    s += "]";
  }
  return s + "]";
}

}  // namespace

std::array<std::array<double, 3>, 3> ReadBodyInertia(Table& t, units::UnitSystem c) {
  const toml::node& node = t.Require("inertia");
  const toml::array* rows = node.as_array();
  if (rows == nullptr || rows->size() != 3) {
    t.Fail("inertia", "= " + Show(node) + " must be 3 rows of 3 numbers [[Ixx, Ixy, Ixz], …]", &node);
  }
  std::array<std::array<double, 3>, 3> given{};
  double largest = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string key = "inertia[" + std::to_string(i + 1) + "]";
    const std::vector<double> row = t.Numbers(key, (*rows)[i]);
    if (row.size() != 3) {
      t.Fail(key, "has " + std::to_string(row.size()) + " entries, expected 3", &node);
    }
    for (std::size_t j = 0; j < 3; ++j) {
      given[i][j] = row[j];
      largest = std::max(largest, std::abs(row[j]));
    }
  }
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i + 1; j < 3; ++j) {
      if (std::abs(given[i][j] - given[j][i]) > kInertiaSymmetryTolerance * largest) {
        t.Fail("inertia", "= " + ShowMatrix(given) + " is not symmetric: inertia[" +
                              std::to_string(i + 1) + "][" + std::to_string(j + 1) + "] = " +
                              FormatNumber(given[i][j]) + " but inertia[" + std::to_string(j + 1) +
                              "][" + std::to_string(i + 1) + "] = " + FormatNumber(given[j][i]), &node);
      }
    }
  }
  Eigen::Matrix3d I;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) I(i, j) = given[i][j];
  }
  if (const auto fault = InertiaTensorFault(I, FormatNumber)) {
    t.Fail("inertia", "= " + ShowMatrix(given) + " " + *fault, &node);
  }
  const double f = Factor(Dimension::kInertia, c);
  for (auto& row : given) {
    for (double& v : row) v *= f;
  }
  return given;
}

bool ReadAttitude(Table& t, units::UnitSystem c, bool required, BodyInitialData* out) {
  const bool has_q = t.Has("quaternion"), has_euler = t.Has("euler");
  if (has_q && has_euler) {
    t.context().Fail(t.Key("quaternion"), "and " + t.Key("euler") + " are both given; give one attitude", t.Get("euler"));
  }
  if (!has_q && !has_euler) {
    if (required) t.context().Fail(t.Key("quaternion"), "or " + t.Key("euler") + " is missing (the initial attitude)");
    return false;
  }
  if (has_euler) {
    const std::array<double, 3> e = ReadVector3(t, "euler", true, Dimension::kAngle, c);
    out->euler = e;
    // R_IB = [C]ᵀ of the 1974 sequence (eq. 2), as the 1974 forebody's initial attitude.
    const Eigen::Quaterniond q(Eigen::Matrix3d(RotationBIFrom1974({e[0], e[1], e[2]}).transpose()));
    out->q_IB = {q.w(), q.x(), q.y(), q.z()};
  } else {
    const toml::node& node = t.Require("quaternion");
    const std::vector<double> q = t.Numbers("quaternion", node);
    if (q.size() != 4) t.Fail("quaternion", "has " + std::to_string(q.size()) + " entries, expected 4 (w, x, y, z)", &node);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::abs(norm - 1.0) <= kQuaternionUnitTolerance)) {
      t.Fail("quaternion", "= [" + FormatNumber(q[0]) + ", " + FormatNumber(q[1]) + ", " + FormatNumber(q[2]) +
                               ", " + FormatNumber(q[3]) + "] has norm " + FormatNumber(norm) +
                               "; a unit quaternion is needed (to " + FormatNumber(kQuaternionUnitTolerance) + ")",
             &node);
    }
    for (int i = 0; i < 4; ++i) out->q_IB[i] = q[i] / norm;
  }
  return true;
}

BodyInitialData ReadBodyInitial(Table& body, units::UnitSystem c, bool attitude) {
  Table t = body.Sub("initial");
  if (!t.present()) t.context().Fail(t.path(), "is missing (a body given directly has its own initial state)");
  BodyInitialData out;
  out.p_IBcm_I = ReadVector3(t, "position", true, Dimension::kLength, c);
  out.v_IBcm_I = ReadVector3(t, "velocity", true, Dimension::kVelocity, c);
  if (!attitude) {
    for (const char* key : {"rates", "quaternion", "euler"}) t.Forbid(key, "for a point mass (it has no attitude)");
    t.Finish();
    return out;
  }
  out.w_IB_B = ReadVector3(t, "rates", true, Dimension::kAngularRate, c);
  ReadAttitude(t, c, true, &out);
  t.Finish();
  return out;
}

namespace {

/// A 1974 key of the same body beside a direct one: the error names both.
void RefuseMixing(Table& body, std::initializer_list<std::string_view> legacy_keys) {
  std::string direct;
  for (const char* k : kDirectKeys) {
    if (body.Has(k)) { direct = k; break; }
  }
  for (std::string_view k : legacy_keys) {
    if (body.Has(k)) {
      body.Fail(k, "and " + body.Key(direct) + " are both given: a body is given either directly "
                   "(mass, inertia, cg, attachment) or by its 1974 items, not both", body.Get(k));
    }
  }
}

}  // namespace

double ReadBodyMass(Table& t, units::UnitSystem c) {
  const toml::node& node = t.Require("mass");
  const double m = t.ToNumber("mass", node);
  if (!(m > 0)) t.Fail("mass", "= " + FormatNumber(m) + " must be positive", &node);
  return m * Factor(Dimension::kMass, c);
}

namespace {

std::string Line(std::string_view key, const std::string& value, Dimension d, units::UnitSystem s) {
  std::string out = std::string(key) + " = " + value;
  const std::string_view unit = units::UnitSymbol(d, s);
  if (!unit.empty()) out += "  # [" + std::string(unit) + "]";
  return out + "\n";
}

std::string Numbers(const std::array<double, 3>& v, double factor) {
  return TomlNumbers({v[0] / factor, v[1] / factor, v[2] / factor});
}

}  // namespace

bool GivesBodyDirectly(const Table& body) {
  return std::any_of(std::begin(kDirectKeys), std::end(kDirectKeys),
                     [&](const char* k) { return body.Has(k); });
}

void ReadDirectForebody(Table& forebody, bool tethered, Case& c) {
  RefuseMixing(forebody, {"WT", "IXB", "IYB", "IZB", "IXYB", "IXZB", "IYZB", "XBAR", "YBAR", "ZBAR",
                          "A", "B", "C", "OPOS"});
  DirectBodyData& b = c.bodies.forebody.emplace();
  b.mass = ReadBodyMass(forebody, c.units);
  b.I_Bcm_B = ReadBodyInertia(forebody, c.units);
  b.p_BoBcm_B = ReadVector3(forebody, "cg", false, Dimension::kLength, c.units);
  if (!tethered) forebody.Forbid("attachment", "without a [decelerator]");
  b.p_BoBt_B = ReadVector3(forebody, "attachment", tethered, Dimension::kLength, c.units);
  b.initial = ReadBodyInitial(forebody, c.units);
}

void ReadDirectDecelerator(Table& decelerator, Case& c) {
  RefuseMixing(decelerator, {"LS", "NS", "DP", "WTC", "WTL", "OPAM", "AMAX1", "AMAX2", "DSX1", "DSX2",
                             "AMAY1", "AMAY2", "DSY1", "DSY2", "aero"});
  DirectBodyData& b = c.bodies.decelerator.emplace();
  b.mass = ReadBodyMass(decelerator, c.units);
  b.I_Bcm_B = ReadBodyInertia(decelerator, c.units);
  decelerator.Forbid("cg", "for the decelerator (its reference point is its c.g.)");
  b.p_BoBt_B = ReadVector3(decelerator, "attachment", true, Dimension::kLength, c.units);
  if (const toml::node* node = decelerator.Get("drag_area")) {
    const double s = decelerator.ToNumber("drag_area", *node);
    if (!(s >= 0)) decelerator.Fail("drag_area", "= " + FormatNumber(s) + " must not be negative", node);
    c.bodies.decelerator_drag_area = s * Factor(Dimension::kArea, c.units);
  }
  b.initial = ReadBodyInitial(decelerator, c.units);
}

std::string WriteDirectBodyLines(const DirectBodyData& body, bool forebody, units::UnitSystem s) {
  const double length = units::ToSiFactor(Dimension::kLength, s);
  const double inertia = units::ToSiFactor(Dimension::kInertia, s);
  std::string rows = "[";
  for (int i = 0; i < 3; ++i) {
    rows += (i ? ", " : "") +
            TomlNumbers({body.I_Bcm_B[i][0] / inertia, body.I_Bcm_B[i][1] / inertia, body.I_Bcm_B[i][2] / inertia});
  }
  rows += "]";
  std::string out = Line("mass", TomlNumber(body.mass / units::ToSiFactor(Dimension::kMass, s)), Dimension::kMass, s);
  out += Line("inertia", rows, Dimension::kInertia, s);
  if (forebody) out += Line("cg", Numbers(body.p_BoBcm_B, length), Dimension::kLength, s);
  out += Line("attachment", Numbers(body.p_BoBt_B, length), Dimension::kLength, s);
  return out;
}

std::string WriteBodyInitialLines(const BodyInitialData& in, units::UnitSystem s) {
  std::string out = Line("position", Numbers(in.p_IBcm_I, units::ToSiFactor(Dimension::kLength, s)),
                         Dimension::kLength, s);
  if (in.euler) {
    out += Line("euler", Numbers(*in.euler, units::ToSiFactor(Dimension::kAngle, s)), Dimension::kAngle, s);
  } else {
    out += Line("quaternion", TomlNumbers({in.q_IB[0], in.q_IB[1], in.q_IB[2], in.q_IB[3]}), Dimension::kNone, s);
  }
  out += Line("velocity", Numbers(in.v_IBcm_I, units::ToSiFactor(Dimension::kVelocity, s)), Dimension::kVelocity, s);
  out += Line("rates", Numbers(in.w_IB_B, units::ToSiFactor(Dimension::kAngularRate, s)),
              Dimension::kAngularRate, s);
  return out;
}

}  // namespace drogue::core::io
