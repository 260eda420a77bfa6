#pragma once
/// @file
/// Filling the output columns that come straight from a shared model's result, so both
/// formulations write them the same way.

#include "core/models/added_mass.h"
#include "core/models/aero_loads.h"
#include "core/output/output_schema.h"
#include "core/models/parachute_inflation.h"

namespace drogue::core::output {

/// CA, CN, CY, CLM, CLL, CLN, CLLP, CLMQ, CLNR, ALPE, PHIIE, PHIAE.
inline void WriteForebodyAeroColumns(const models::ForebodyAeroLoads<double>& fl, OutputRow& r) {
  r[col::CA] = fl.ca;
  r[col::CN] = fl.cn;
  r[col::CY] = fl.cy;
  r[col::CLM] = fl.clm;
  r[col::CLL] = fl.cll;
  r[col::CLN] = fl.cln;
  r[col::CLLP] = fl.cllp;
  r[col::CLMQ] = fl.clmq;
  r[col::CLNR] = fl.clnr;
  r[col::ALPE] = fl.alpha;
  r[col::PHIIE] = fl.roll;
  r[col::PHIAE] = fl.roll_folded;
}

/// SP, SPD, SPRU, SPRL, TINT, TFI, XPBDI.
inline void WriteInflationColumns(const models::InflationOutput<double>& in, OutputRow& r) {
  r[col::SP] = in.area;
  r[col::SPD] = in.area_rate;
  r[col::SPRU] = in.upper_area;
  r[col::SPRL] = in.lower_area;
  r[col::TINT] = in.stage_start_time;
  r[col::TFI] = in.fill_time;
  r[col::XPBDI] = in.stage_start_velocity;
}

/// MPAL, MPAS, DMD, QMAXPB, IXPB, IYPB.
inline void WriteDeceleratorMassColumns(const models::DeceleratorMassProperties<double>& mp,
                                        OutputRow& r) {
  r[col::MPAL] = mp.mpal;
  r[col::MPAS] = mp.mpas;
  r[col::DMD] = mp.dmd;
  r[col::QMAXPB] = mp.qmaxpb;
  r[col::IXPB] = mp.ixpb;
  r[col::IYPB] = mp.iypb;
}

}  // namespace drogue::core::output
