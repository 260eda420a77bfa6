#include "core/models/case_models.h"

namespace drogue::core::models {

InflationParams MakeInflationParams(const Case& c) {
  const InflationData& d = c.decelerator->inflation;
  InflationParams p;
  p.mode = d.automatic ? InflationMode::kAutomatic : InflationMode::kTable;
  if (!d.automatic) {
    for (std::size_t i = 0; i < d.ttip.size(); ++i) {
      if (i > 0 && !(d.ttip[i] > d.ttip[i - 1])) break;  // the rest is padding
      p.table_time.push_back(d.ttip[i]);
      p.table_area.push_back(d.ssp[i]);
    }
  }
  p.start_time = c.control.t0;
  p.stage_offset = d.tr;
  p.stage_area = d.spr;
  p.overinflation = d.pct0;
  p.porosity = d.poros;
  ValidateInflationParams(p);
  return p;
}

DeceleratorMassParams MakeDeceleratorMassParams(const Case& c) {
  const DeceleratorData& b = c.decelerator->body;
  DeceleratorMassParams p;
  p.added_mass = b.added_mass;
  p.amax1 = b.amax1;
  p.amax2 = b.amax2;
  p.dsx1 = b.dsx1;
  p.dsx2 = b.dsx2;
  p.amay1 = b.amay1;
  p.amay2 = b.amay2;
  p.dsy1 = b.dsy1;
  p.dsy2 = b.dsy2;
  p.canopy_mass = b.wtc / kListingG0;
  p.line_mass = b.wtl / kListingG0;
  p.line_length = b.ls;
  p.nominal_diameter = b.dp;
  return p;
}

QuasilinearTetherParams MakeQuasilinearTetherParams(const Case& c) {
  const Case::Decelerator& d = *c.decelerator;
  QuasilinearTetherParams p;
  p.line_load.assign(d.tether.ps.begin(), d.tether.ps.end());
  p.line_strain.assign(d.tether.epl.begin(), d.tether.epl.end());
  p.tether_load.assign(d.tether.pt.begin(), d.tether.pt.end());
  p.tether_strain.assign(d.tether.ept.begin(), d.tether.ept.end());
  p.suspension_line_count = static_cast<int>(d.body.ns);
  p.tether_line_count = static_cast<int>(d.tether.nt);
  p.line_length = d.body.ls;
  p.tether_rest_length = d.tether.lto;
  p.damping_ratio = d.tether.ccrit;
  ValidateQuasilinearTetherParams(p);
  return p;
}

LinearTetherParams MakeLinearTetherParams(const Case& c) {
  LinearTetherParams p;
  p.stiffness = c.decelerator->tether.constant->stiffness;
  p.damping = c.decelerator->tether.constant->damping;
  p.rest_length = c.decelerator->tether.lto;
  ValidateLinearTetherParams(p);
  return p;
}

AutomaticStepParams MakeAutomaticStepParams(const Case& c) {
  AutomaticStepParams sp;
  sp.line_length = c.decelerator->body.ls;
  sp.decelerator_weight = c.decelerator->body.wtc + c.decelerator->body.wtl;
  sp.forebody_weight = c.forebody.weight;
  sp.limit_load_factor = c.control.gload;
  sp.ultimate_safety_factor = c.control.fsult;
  sp.line_ae_ratio = c.control.aerato;
  return sp;
}

double CaseStep(const Case& c) {
  if (!(c.decelerator && c.control.automatic_step)) return c.control.dt1;
  return CalcAutomaticStep(MakeAutomaticStepParams(c)).dt1;
}

}  // namespace drogue::core::models
