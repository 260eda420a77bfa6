#include "legacy_euler/simulation.h"

#include <cmath>
#include <sstream>

#include "core/models/error.h"
#include "legacy_euler/euler_kinematics.h"

namespace drogue::legacy_euler {
namespace {

using Derivative = std::array<double, 2 * q::kCount>;  // (q̇, q̈)

LegacyState Advance(const LegacyState& y, const Derivative& k, double h) {
  LegacyState out = y;
  for (std::size_t i = 0; i < q::kCount; ++i) {
    out.q[i] += h * k[i];
    out.qd[i] += h * k[q::kCount + i];
  }
  return out;
}

void CheckFinite(const LegacyState& y, double t) {
  static const char* kNames[q::kCount] = {"PSI", "THE", "PHI", "X", "Y", "Z",
                                         "PSIP", "THEP", "XP", "YP", "ZP"};
  for (std::size_t i = 0; i < q::kCount; ++i) {
    if (!std::isfinite(y.q[i]) || !std::isfinite(y.qd[i])) {
      std::ostringstream msg;
      msg << "state became non-finite at T = " << t << " s: " << kNames[i] << " = " << y.q[i]
          << ", its rate = " << y.qd[i];
      throw core::RunError(msg.str());
    }
  }
}

// 1 − |sin θ| with the listing's single-precision sine (the freeze and DT-cut tests).
double DistanceFromVertical(const LegacyState& y, const Trig74& trig) {
  return 1.0 - std::abs(trig.sin(y.q[q::kTheta]));
}

}  // namespace

LegacyState InitialLegacyState(const core::Case& c, const Subr& subr, const Trig74& trig) {
  const core::InitialState& ic = c.initial;
  LegacyState y;
  y.q[q::kPsi] = ic.psi;
  y.q[q::kTheta] = ic.theta;
  y.q[q::kPhi] = ic.phi;
  y.q[q::kX] = ic.p_IBo_I[0];
  y.q[q::kY] = ic.p_IBo_I[1];
  y.q[q::kZ] = ic.p_IBo_I[2];
  // XD = V·CGAM·CCHI, YD = V·CGAM·SCHI, ZD = V·SGAM.
  y.qd[q::kX] = ic.v * std::cos(ic.gam) * std::cos(ic.chi);
  y.qd[q::kY] = ic.v * std::cos(ic.gam) * std::sin(ic.chi);
  y.qd[q::kZ] = ic.v * std::sin(ic.gam);
  const EulerSines s{trig.sin(ic.psi), trig.cos(ic.psi), trig.sin(ic.theta),
                     trig.cos(ic.theta), trig.sin(ic.phi), trig.cos(ic.phi)};
  if (std::abs(s.cthe) < 1e-12) {
    throw core::InputError("item bb: THEE = ±90 deg is the Euler singularity; the 1974 "
                           "formulation cannot start there");
  }
  const Vector3 rates = EulerRatesFromBodyRates(
      s, Vector3(ic.w_IB_B[0], ic.w_IB_B[1], ic.w_IB_B[2]));
  y.qd[q::kPsi] = rates.x();
  y.qd[q::kTheta] = rates.y();
  y.qd[q::kPhi] = rates.z();
  if (c.decelerator) {
    const core::TetherData& tether = c.decelerator->tether;
    y.q[q::kPsiP] = ic.psi_p;
    y.q[q::kThetaP] = ic.theta_p;
    y.qd[q::kPsiP] = ic.psi_p_dot;
    y.qd[q::kThetaP] = ic.theta_p_dot;
    const EulerSinesP sp{trig.sin(ic.psi_p), trig.cos(ic.psi_p), trig.sin(ic.theta_p),
                         trig.cos(ic.theta_p)};
    const Matrix3 cc = CalcC(s);
    const Matrix3 ccp = CalcCp(sp);
    const auto& a = c.forebody.p_BoBt_B;
    const Vector3 p_IBt_I = Vector3(ic.p_IBo_I[0], ic.p_IBo_I[1], ic.p_IBo_I[2]) +
                            cc.transpose() * Vector3(a[0], a[1], a[2]);
    // XP = X + A·CC(1,1) + B·CC(2,1) + C·CC(3,1) − (LTO + DLTO + AP)·CCP(1,1), …
    const Vector3 p_IPo_I =
        p_IBt_I - (tether.lto + tether.dlto + subr.ap()) * ccp.row(0).transpose();
    y.q[q::kXp] = p_IPo_I.x();
    y.q[q::kYp] = p_IPo_I.y();
    y.q[q::kZp] = p_IPo_I.z();
    y.qd[q::kXp] = ic.vp * std::cos(ic.gam_p) * std::cos(ic.chi_p);
    y.qd[q::kYp] = ic.vp * std::cos(ic.gam_p) * std::sin(ic.chi_p);
    y.qd[q::kZp] = ic.vp * std::sin(ic.gam_p);
  }
  return y;
}

RunSummary RunLegacy(const core::Case& c, const LegacyOptions& options, const RowSink& sink) {
  RunSummary summary;
  Subr subr(c, options);
  const Trig74 trig{options.single_precision_trig};
  const core::RunControl& control = c.control;
  const double dt1 = subr.dt1();
  summary.dt1 = dt1;

  double t = control.t0;
  LegacyState y = InitialLegacyState(c, subr, trig);
  double dt = dt1;
  if (DistanceFromVertical(y, trig) < control.eta1) dt = dt1 / 5.0;

  int dtpc = 0;  // integrations since the last output row (DTPC)
  bool first = true;
  core::OutputRow row{};
  bool in_window = false;
  FreezeWindow window;
  double tniny_at_enter = 0;
  std::vector<std::pair<double, double>> true_windows;  // crossings of 1 − |sin θ| = EPSI
  double prev_t = t, prev_w = DistanceFromVertical(y, trig) - control.epsi;

  try {
    while (true) {
      // Label 100: the constraints are tested here but act only after an output row.
      const bool constrained = y.q[q::kZ] < control.hhh || t > control.ttt;
      bool output = first;
      if (!first) {
        ++dtpc;
        if (dtpc >= control.dtp) output = true;
      }
      Derivative k1;
      auto eval = [&](double te, const LegacyState& ye) {
        const double tniny_before = subr.tniny();
        const LegacyAccelerations a = subr.Evaluate(te, ye, dt);
        Derivative k;
        for (std::size_t i = 0; i < q::kCount; ++i) {
          k[i] = ye.qd[i];
          k[q::kCount + i] = a[i];
        }
        // Freeze-window bookkeeping at SUBR resolution.
        if (subr.frozen()) {
          if (!in_window) {
            in_window = true;
            window = FreezeWindow{};
            window.t_enter = te;
            tniny_at_enter = tniny_before;
          }
          ++window.frozen_evaluations;
        } else if (in_window) {
          in_window = false;
          window.t_exit = te;
          window.tniny = subr.tniny() - tniny_at_enter;
          summary.windows.push_back(window);
        }
        return k;
      };
      // Label 101: CALL SUBR and write the row; its evaluation serves RK4's first stage.
      k1 = eval(t, y);
      if (subr.tens() > summary.peak_tens) {
        summary.peak_tens = subr.tens();
        summary.peak_tens_time = t;
      }
      if (subr.frozen()) ++summary.frozen_steps;
      if (output) {
        dtpc = 0;
        first = false;
        subr.FillRow(t, y, row);
        sink(row);
        ++summary.rows;
        if (constrained) {
          summary.reason = y.q[q::kZ] < control.hhh ? EndReason::kAltitude : EndReason::kTime;
          break;
        }
      }
      // Label 103: RK4 (the listing's increments AA, BB are the standard RK4 stages).
      const double h = dt;
      const Derivative k2 = eval(t + 0.5 * h, Advance(y, k1, 0.5 * h));
      const Derivative k3 = eval(t + 0.5 * h, Advance(y, k2, 0.5 * h));
      const Derivative k4 = eval(t + h, Advance(y, k3, h));
      Derivative sum;
      for (std::size_t i = 0; i < sum.size(); ++i) {
        sum[i] = (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0;
      }
      y = Advance(y, sum, h);
      t += h;
      ++summary.steps;
      CheckFinite(y, t);
      // The true window, from the sign of 1 − |sin θ| − EPSI between step ends.
      const double w = DistanceFromVertical(y, trig) - control.epsi;
      if ((prev_w >= 0) != (w >= 0)) {
        const double tc = prev_t + (t - prev_t) * prev_w / (prev_w - w);
        if (w < 0) {
          true_windows.emplace_back(tc, NAN);
        } else if (!true_windows.empty()) {
          true_windows.back().second = tc;
        }
      }
      prev_t = t;
      prev_w = w;
      // Lines 659–660: DT1/5 within ETA1 of the singularity, else DT1.
      dt = DistanceFromVertical(y, trig) < control.eta1 ? dt1 / 5.0 : dt1;
    }
  } catch (const core::RunError& e) {
    summary.reason = EndReason::kError;
    summary.error = e.what();
  }
  if (in_window) {
    window.t_exit = t;
    window.tniny = subr.tniny() - tniny_at_enter;
    summary.windows.push_back(window);
  }
  if (prev_w < 0 && !true_windows.empty() && std::isnan(true_windows.back().second)) {
    true_windows.back().second = t;  // the run ended inside the window
  }
  for (const auto& [enter, exit] : true_windows) summary.true_frozen_time += exit - enter;
  // Pair each SUBR-resolution window with the true window it overlaps.
  for (FreezeWindow& fw : summary.windows) {
    for (const auto& [enter, exit] : true_windows) {
      if (enter <= fw.t_exit && exit >= fw.t_enter) {
        fw.true_enter = enter;
        fw.true_exit = exit;
        break;
      }
    }
  }
  summary.t_end = t;
  summary.tniny = subr.tniny();
  summary.clamping = subr.ClampingReport();
  return summary;
}

}  // namespace drogue::legacy_euler
