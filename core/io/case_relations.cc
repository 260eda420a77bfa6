#include "core/io/case_relations.h"

#include <cmath>
#include <utility>

#include "core/io/case_fields.h"
#include "core/models/error.h"
#include "core/models/inertia_check.h"
#include "core/models/rigid_body_dynamics.h"

using drogue::core::models::Case;
using drogue::core::models::DeceleratorData;
using drogue::core::models::ForebodyData;
using drogue::core::models::InertiaTensorFault;
using drogue::core::models::InertiaTensorFrom1974;
using drogue::core::models::InputError;
using drogue::core::models::RunControl;

namespace drogue::core::io {
namespace {

/// The listing's LSCLO = SQRT(LS*LS − .10176*DP*DP) (line 2180) needs LS² > 0.10176 DP².
constexpr double kLsclCoefficient = 0.10176;

}  // namespace

std::optional<BrokenRelation> CheckRunInterval(const RunControl& control) {
  if (control.ttt > control.t0) return std::nullopt;
  return BrokenRelation{"TTT", "= " + FormatNumber(control.ttt) + " must be greater than TO = " +
                                   FormatNumber(control.t0)};
}

std::optional<BrokenRelation> CheckSimplifiedForebody(const ForebodyData& forebody,
                                                      OptionSpelling spelling) {
  if (forebody.general) return std::nullopt;
  const std::pair<const char*, double> offsets[] = {
      {"XBAR", forebody.p_BoBcm_B[0]}, {"YBAR", forebody.p_BoBcm_B[1]},
      {"ZBAR", forebody.p_BoBcm_B[2]}, {"IXYB", forebody.ixyb},
      {"IXZB", forebody.ixzb},         {"IYZB", forebody.iyzb}};
  for (const auto& offset : offsets) {
    if (offset.second == 0.0) continue;
    const std::string off(spelling.off);
    return BrokenRelation{"OPOS", "= " + off + " but " + offset.first + " = " +
                                      FormatNumber(offset.second) + "; the simplified equations (OPOS = " +
                                      off + ") need zero c.g. offsets and products of inertia"};
  }
  return std::nullopt;
}

std::optional<BrokenRelation> CheckForebodyInertia(const ForebodyData& f) {
  const Eigen::Matrix3d I = InertiaTensorFrom1974(f.ixb, f.iyb, f.izb, f.ixyb, f.ixzb, f.iyzb);
  const auto fault = InertiaTensorFault(I, FormatNumber);
  if (!fault) return std::nullopt;
  const std::pair<const char*, double> items[] = {{"IXB", f.ixb},   {"IYB", f.iyb},
                                                  {"IZB", f.izb},   {"IXYB", f.ixyb},
                                                  {"IXZB", f.ixzb}, {"IYZB", f.iyzb}};
  // The culprit: the largest moment (triangle) or the largest product (not definite).
  const bool definite = fault->rfind("has principal moments", 0) == 0;
  std::size_t pick = definite ? 0 : 3;
  for (std::size_t i = pick; i < pick + 3; ++i) {
    if (std::abs(items[i].second) > std::abs(items[pick].second)) pick = i;
  }
  std::string what = "= " + FormatNumber(items[pick].second) + ": the forebody's inertia (";
  for (std::size_t i = 0; i < 6; ++i) {
    what += std::string(i ? ", " : "") + items[i].first + " = " + FormatNumber(items[i].second);
  }
  return BrokenRelation{items[pick].first, what + ") " + *fault};
}

std::optional<BrokenRelation> CheckLineLength(const DeceleratorData& body) {
  if (body.ls * body.ls > kLsclCoefficient * body.dp * body.dp) return std::nullopt;
  return BrokenRelation{"LS", "= " + FormatNumber(body.ls) + " is too short for DP = " +
                                  FormatNumber(body.dp) +
                                  " (the listing's LSCLO = sqrt(LS² − 0.10176 DP²))"};
}

std::optional<BrokenRelation> CheckAddedMassFit(const DeceleratorData& body,
                                                OptionSpelling spelling) {
  if (!body.added_mass) return std::nullopt;
  const std::string on(spelling.on);
  const std::pair<const char*, double> points[] = {
      {"AMAX1", body.amax1}, {"AMAX2", body.amax2}, {"DSX1", body.dsx1}, {"DSX2", body.dsx2},
      {"AMAY1", body.amay1}, {"AMAY2", body.amay2}, {"DSY1", body.dsy1}, {"DSY2", body.dsy2}};
  for (const auto& point : points) {
    if (point.second > 0) continue;
    return BrokenRelation{point.first, "= " + FormatNumber(point.second) +
                                           " must be positive with OPAM = " + on +
                                           " (log–log added-mass fit)"};
  }
  if (body.dsx1 == body.dsx2 || body.dsy1 == body.dsy2) {
    return BrokenRelation{"DSX1", "and DSX2 (DSY1 and DSY2) must differ with OPAM = " + on +
                                      " (log–log added-mass fit)"};
  }
  return std::nullopt;
}

std::optional<BrokenRelation> FirstBrokenRelation(const Case& c, OptionSpelling spelling) {
  if (!c.bodies.forebody) {
    if (auto broken = CheckForebodyInertia(c.forebody)) return broken;
    if (auto broken = CheckSimplifiedForebody(c.forebody, spelling)) return broken;
  }
  if (c.decelerator && !c.bodies.decelerator) {
    if (auto broken = CheckLineLength(c.decelerator->body)) return broken;
    if (auto broken = CheckAddedMassFit(c.decelerator->body, spelling)) return broken;
  }
  return CheckRunInterval(c.control);
}

void CheckRelationsOfSiCase(const Case& si_case) {
  Case boundary = si_case;
  ConvertCase(boundary, boundary.units, Direction::kFromSi);
  if (const auto broken = FirstBrokenRelation(boundary, {"true", "false"})) {
    throw InputError(broken->field + " " + broken->what);
  }
}

}  // namespace drogue::core::io
