#pragma once
/// @file
/// The automatic integration step of NASA-CR-120261 (OPDT = 1, main program lines
/// 1930–2020): an estimate of the parachute-system period from the suspension lines' design
/// strength, DTT = period/12, the frequency FREQP = 1/(12·DTT), and DT1 = DTT truncated to
/// one significant digit.
///
/// The estimate is an empirical formula in English units: DTT = C·√(LS·WTP/(GLOAD·WT·FSULT·
/// AERATO)) with LS in feet, the weights in any one unit and C in s/√ft. It is evaluated in
/// the units it was fitted in (LS converted to ft here); the equivalent SI constant would be
/// C/√0.3048. The constant is the OCR's .04735: with the sample's forebody weight
/// reconstructed as WT = 163,300 lb it gives the printed FREQP = 7.234 exactly
/// (docs/legacy-reconstruction.md, "Sample forebody weight").

namespace drogue::core::models {

/// C of DTT = C·√(LS[ft]·WTP/(GLOAD·WT·FSULT·AERATO)) [s/√ft] (the listing's .04735).
inline constexpr double kListingPeriodConstant = 0.04735;

/// Inputs of the estimate (SI; weights in N).
struct AutomaticStepParams {
  double line_length = 0;         ///< [m] suspension line length (1974: LS)
  double decelerator_weight = 0;  ///< [N] canopy + lines (1974: WTP = WTC + WTL)
  double forebody_weight = 0;     ///< [N] (1974: WT)
  double limit_load_factor = 0;   ///< [-] (1974: GLOAD)
  double ultimate_safety_factor = 0;  ///< [-] (1974: FSULT)
  double line_ae_ratio = 0;       ///< [-] AE/AE_nylon of the lines (1974: AERATO)
};

/// The derived step (1974 names in brackets).
struct AutomaticStep {
  double dtt = 0;        ///< [s] estimated system period / 12 (DTT)
  double frequency = 0;  ///< [1/s] estimated system frequency 1/(12·DTT) (FREQP)
  double dt1 = 0;        ///< [s] DTT truncated to one significant digit (DT1)
};

/// Computes DTT, FREQP and DT1. Throws InputError naming the field unless all inputs are
/// positive and finite.
AutomaticStep CalcAutomaticStep(const AutomaticStepParams& params);

/// DT1 from DTT as the listing's loop does it: multiply by 10 until the integer part is at
/// least 1, keep that integer part, divide back (0.0115 → 0.01; 2.7 → 2; 23.7 → 23).
double TruncateToOneSignificantDigit(double dtt);

}  // namespace drogue::core::models
