#include "core/models/aero_loads.h"

#include "core/models/error.h"

namespace drogue::core::models {

ForebodyAeroTables MakeForebodyAeroTables(const ForebodyAeroData& data) {
  ForebodyAeroTables t{AeroTable3("CA", data.ca), AeroTable3("CN", data.cn),
                       AeroTable3("CLM", data.clm), std::nullopt, std::nullopt, std::nullopt,
                       std::nullopt, std::nullopt, std::nullopt, ForebodySharedAxes{}};
  if (!data.symmetric) {
    t.cy.emplace("CY", data.cy);
    t.cll.emplace("CLL", data.cll);
    t.cln.emplace("CLN", data.cln);
  }
  if (data.tabulated_damping) {
    t.cllp.emplace("CLLP", data.cllp_table);
    t.clmq.emplace("CLMQ", data.clmq_table);
    t.clnr.emplace("CLNR", data.clnr_table);
  }
  const auto shares = [&t](const std::optional<AeroTable3>& table) {
    return table.has_value() && table->SameAxesAs(t.ca);
  };
  ForebodySharedAxes& s = t.shares_ca_axes;
  s.cn = t.cn.SameAxesAs(t.ca);
  s.clm = t.clm.SameAxesAs(t.ca);
  s.cy = shares(t.cy);
  s.cll = shares(t.cll);
  s.cln = shares(t.cln);
  s.cllp = shares(t.cllp);
  s.clmq = shares(t.clmq);
  s.clnr = shares(t.clnr);
  return t;
}

ForebodyAeroParams MakeForebodyAeroParams(const ForebodyAeroData& data, double reference_area,
                                          double reference_length) {
  if (!(reference_area > 0) || !(reference_length > 0)) {
    throw InputError("forebody aerodynamics: reference area S and length D must be > 0");
  }
  ForebodyAeroParams p;
  p.reference_area = reference_area;
  p.reference_length = reference_length;
  p.symmetric = data.symmetric;
  p.tabulated_damping = data.tabulated_damping;
  p.cllp = data.cllp;
  p.clmq = data.clmq;
  p.clnr = data.clnr;
  return p;
}

DeceleratorAeroTables MakeDeceleratorAeroTables(const DeceleratorAeroData& data) {
  DeceleratorAeroTables t{AeroTable2("CAP", data.cap), AeroTable2("CNP", data.cnp),
                          AeroTable2("CMP", data.cmp), false, false};
  t.cnp_shares_cap_axes = t.cnp.SameAxesAs(t.cap);
  t.cmp_shares_cap_axes = t.cmp.SameAxesAs(t.cap);
  return t;
}

}  // namespace drogue::core::models
