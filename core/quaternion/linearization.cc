#include "core/quaternion/linearization.h"

#include <sstream>
#include <string>

#include "core/models/error.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;
using drogue::core::output::OutputRow;
using drogue::core::models::RunError;

namespace drogue::core::quaternion {

Linearization LinearizeAt(const Case& c, double at) {
  const double t0 = c.control.t0, ttt = c.control.ttt;
  if (!(at >= t0 && at <= ttt)) {
    std::ostringstream m;
    m << "--at " << at << ": T must lie in [T0, TTT] = [" << t0 << ", " << ttt
      << "] s of the case";
    throw InputError(m.str());
  }
  QuaternionOptions qo;
  qo.t_end = at;
  Linearization out{MakeQuaternionModel(c, qo), {}, {}, {}, {}, {}};
  out.run = RunQuaternion(out.model, qo, [&out](const OutputRow& r) { out.last_row = r; });
  const RunSummary& s = out.run;
  if (s.reason != EndReason::kTime) {
    std::ostringstream m;
    m << "the run stopped at T = " << s.t_end << " s before --at " << at << " s"
      << (s.error.empty() ? std::string(" (altitude HHH reached)") : ": " + s.error);
    throw RunError(m.str());
  }
  QuaternionRunState at_end;  // the run's latch at t_end; its own clamping log
  at_end.inflation = s.final_inflation_state;
  out.jacobian = CalcTangentJacobian(out.model, at_end, s.t_end, s.final_state);
  if (out.model.has_decelerator) out.tether = CalcTetherLineJacobian(out.model, s.final_state);
  out.modes = CalcModes(out.jacobian, out.tether ? &*out.tether : nullptr);
  return out;
}

}  // namespace drogue::core::quaternion
