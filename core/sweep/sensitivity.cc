#include "core/sweep/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <ceres/jet.h>

#include "core/io/case_fields.h"
#include "core/models/error.h"
#include "core/models/euler_kinematics_1974.h"
#include "core/models/rigid_body_dynamics.h"
#include "core/models/units.h"
#include "core/models/work_limits.h"
#include "core/models/scalar_part.h"
#include "core/multibody/multibody_system.h"
#include "core/multibody/tension_only_link.h"
#include "core/numerics/fixed_step_grid.h"
#include "core/numerics/integrators.h"
#include "core/output/output_schema.h"
#include "core/quaternion/quaternion_model.h"
#include "core/quaternion/quaternion_run_state.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/sweep/run_metrics.h"

using drogue::core::multibody::CalcTensionOnlyLink;
using drogue::core::models::BodyLoad;
using drogue::core::models::Case;
using drogue::core::multibody::CaseLoads;
using drogue::core::multibody::DeceleratorEnvironment;
using drogue::core::models::EulerAngles1974;
using drogue::core::models::ExtractEulerAnglesNear1974;
using drogue::core::models::Matrix3;
using drogue::core::multibody::CaseDispersion;
using drogue::core::multibody::CaseParameters;
using drogue::core::quaternion::CaseParametersOf;
using drogue::core::multibody::CaseTetherLaw;
using drogue::core::models::CheckWorkCount;
using drogue::core::multibody::DeceleratorAirVelocity;
using drogue::core::multibody::ForebodyMassDispersion;
using drogue::core::models::FormatCount;
using drogue::core::models::InflationMode;
using drogue::core::models::InflationState;
using drogue::core::models::InflationValues;
using drogue::core::models::InflationValuesOf;
using drogue::core::models::InputError;
using drogue::core::models::LatchInflationState;
using drogue::core::quaternion::MakeCaseMultibodyModel;
using drogue::core::quaternion::MakeQuaternionModel;
using drogue::core::models::OutputIntervalCount;
using drogue::core::output::OutputRow;
using drogue::core::multibody::QuaternionModel;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::QuaternionRunState;
using drogue::core::models::RigidBodyKinematics;
using drogue::core::models::RigidBodyModel;
using drogue::core::models::RigidBodyParameters;
using drogue::core::models::RigidBodyStateIndex;
using drogue::core::models::NormalizeQuaternionAt;
using drogue::core::models::RunError;
using drogue::core::quaternion::RunQuaternion;
using drogue::core::numerics::Rk4Step;
using drogue::core::numerics::RunFixedStepGrid;
using drogue::core::quaternion::TetherPointOnDecelerator;
using drogue::core::quaternion::TetherPointOnForebody;
using drogue::core::multibody::TetherState;
using drogue::core::models::UnpackRigidBody;
using drogue::core::models::Vector3;
namespace inflation_internal = drogue::core::models::inflation_internal;
using drogue::core::multibody::kCaseParameterCount;
using drogue::core::models::kDefaultMaxSteps;
using drogue::core::models::kForebodyTableCount;
using drogue::core::models::kReefingBoundaryCount;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

/// The slots of the parameter block: CaseParameters' two scalars, InflationValues' TR, SPR,
/// PCT0 and POROS, and the 9 + 3 table factors.
constexpr int kJetSlotCount = kCaseParameterCount + 4 + 4 + 3 + 1 + kForebodyTableCount + 3;

/// Central-difference half-step, relative to the parameter's value (or absolute below
/// kMinStepScale). The run's metrics carry ~1e-12 relative noise (rounding, amplified over
/// 500 steps), which a difference divides by h: at 1e-5 of CCRIT = 0.06 that noise was 5e-4
/// of d(peak_TENS)/dCCRIT; at 1e-2 the O(h²) truncation showed (2e-4); at 1e-3 the two
/// methods agree to 5e-6 on the sample (measured at 1e-2, 1e-3, 1e-4).
constexpr double kRelativeStep = 1e-3;
constexpr double kMinStepScale = 1e-2;
/// The inflation keys move the kinks of SP(t) (TINF, TOI, TOIR), where the right-hand side
/// jumps; the fixed-step RK4 map is a sawtooth in them (it jumps whenever a kink crosses an
/// RK4 stage time). At 1e-3 of SPR1 that sawtooth made d(peak_TENS)/dSPR1 479.9 N/ft²
/// where 1e-5 (no crossing) gives the map's own 458.4 and 1e-2, 3e-2, 1e-1 give 459.0,
/// 458.4, 460.5 (the sample, measured, SI per case unit): 1e-2 averages over it, with an O(h²) truncation
/// ~1e-4, and keeps the competing-peak reach (|Δd|·h) below the sample's 10 500 lbf gap.
constexpr double kKinkRelativeStep = 1e-2;

bool MovesKinks(const std::string& key) { return key.compare(0, 10, "inflation.") == 0; }
double RelativeStepOf(const std::string& key) {
  return MovesKinks(key) ? kKinkRelativeStep : kRelativeStep;
}

// The parameter block's slots (CaseParameters, CaseDispersion) under their keys' names.
constexpr std::array<const char*, kForebodyTableCount> kForebodyTables = {
    "CCA", "CCN", "CCLM", "CCY", "CCLL", "CCLN", "CCLLP", "CCLMQ", "CCLNR"};
constexpr std::array<const char*, 3> kDeceleratorTables = {"CCAP", "CCNP", "CCMP"};

template <std::size_t N>
int IndexOf(const std::array<const char*, N>& names, const std::string& name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (name == names[i]) return static_cast<int>(i);
  }
  return -1;
}

/// The slot of the parameter block `p` that `key` (resolved against the case) sets, or null
/// when the key enters the model elsewhere (then only central differences are taken).
/// `p.dispersion` must be engaged.
template <typename P>
P* SlotOf(const std::string& key, CaseParameters<P>& p) {
  CaseDispersion<P>& d = *p.dispersion;
  if (key == "scale.tether.spring") return &p.tether_stiffness_scale;
  if (key == "tether.CCRIT") return &p.tether_damping_ratio;
  const std::string fore = "scale.forebody.", dec = "scale.decelerator.";
  if (key.compare(0, fore.size(), fore) == 0) {
    const int i = IndexOf(kForebodyTables, key.substr(fore.size()));
    return i < 0 ? nullptr : &d.forebody_table_scale[static_cast<std::size_t>(i)];
  }
  if (key.compare(0, dec.size(), dec) == 0) {
    const int i = IndexOf(kDeceleratorTables, key.substr(dec.size()));
    return i < 0 ? nullptr : &d.decelerator_table_scale[static_cast<std::size_t>(i)];
  }
  if (key.compare(0, 10, "inflation.") != 0) return nullptr;
  const std::string name = key.substr(10);
  // SPR0…3, TR0…3, PCT01…03: a name and a stage digit.
  const auto digit = [&](std::size_t at) { return name.size() == at + 1 ? name[at] - '0' : -1; };
  if (name.compare(0, 3, "SPR") == 0 && digit(3) >= 0 && digit(3) <= 3) {
    return &d.inflation.stage_area[static_cast<std::size_t>(digit(3))];
  }
  if (name.compare(0, 2, "TR") == 0 && digit(2) >= 0 && digit(2) <= 3) {
    return &d.inflation.stage_offset[static_cast<std::size_t>(digit(2))];
  }
  if (name.compare(0, 4, "PCT0") == 0 && digit(4) >= 1 && digit(4) <= 3) {
    return &d.inflation.overinflation[static_cast<std::size_t>(digit(4) - 1)];
  }
  if (name == "POROS") return &d.inflation.porosity;
  return nullptr;
}

/// Whether `key` has a slot in the parameter block.
bool HasSlot(const std::string& key) {
  CaseParameters<double> p;
  p.dispersion.emplace();
  return SlotOf(key, p) != nullptr;
}

/// Whether the model build maps `key` onto the forebody's mass properties and its
/// aerodynamic scale only (ForebodyMassDispersion): WT (M and, by the parallel-axis theorem,
/// I about the c.g.), IXB … IYZB and S. The Jet run's initial state is seeded from the build
/// too (generic: zero for these keys). The initial-state items are not among them: they move
/// the snatch (the tether's slack/taut switch, a state event), and on the sample the Jet's
/// d peak_TENS/d VP (659 lbf per ft/s) disagrees with the converged central difference (1790
/// at 1e-5 … 1e-6 of VP), so they stay central only (docs/design-loads.md).
bool IsModelBuildKey(const std::string& key) {
  if (key.compare(0, 6, "scale.") == 0) return false;
  const io::ScalarField* f = io::FindScalarField(key.substr(key.rfind('.') + 1));
  if (f == nullptr || f->section != io::Section::kForebody) return false;
  for (const char* name : {"WT", "IXB", "IYB", "IZB", "IXYB", "IXZB", "IYZB", "S"}) {
    if (f->name == name) return true;
  }
  return false;
}

/// What the model build gives the right-hand side for a key it maps (IsModelBuildKey), or
/// its derivative with respect to the key.
struct BuildValues {
  double mass = 0;                                   ///< [kg]
  Eigen::Matrix3d I_Bcm_B = Eigen::Matrix3d::Zero();  ///< [kg m²]
  double reference_area = 0;                         ///< [m²] S
  Eigen::VectorXd initial_state;
};

BuildValues BuildValuesOf(const Case& c) {
  const QuaternionModel m = MakeQuaternionModel(c, QuaternionOptions{});
  return {m.forebody_mass, m.I_Bcm_B, m.f_params.reference_area, m.initial_state};
}

/// The model build's step, relative to the key's value (absolute below 1 case unit). The
/// build is algebraic and linear in every key it maps (M = WT/G0, I_cm = I_O − M(|r|²1 −
/// rrᵀ), S), so a central difference is its derivative to rounding (~1e-16 of the value over
/// 1e-4: ~1e-12). That is the only difference taken: the run is then the Jet's.
constexpr double kBuildRelativeStep = 1e-4;

/// d(BuildValues)/d(key in case units) by a central difference of the model build (one-sided
/// where one side is not a valid case, as the metrics' differences).
BuildValues BuildDerivative(const Case& c, const std::string& key) {
  const CaseOverlayTarget target = CaseOverlayTarget::Resolve(key, c);
  const double v0 = target.BaseValue(c);
  const double h = kBuildRelativeStep * std::max(std::abs(v0), 1.0);
  const auto at = [&](double value) -> std::optional<BuildValues> {
    try {
      Case x = c;
      target.Apply(x, value);
      return BuildValuesOf(x);
    } catch (const InputError&) {
      return std::nullopt;
    }
  };
  std::optional<BuildValues> hi = at(v0 + h), lo = at(v0 - h);
  double width = 2 * h;
  if (!hi || !lo) {
    if (!hi && !lo) {
      throw InputError("sensitivities: " + key + " = " + io::FormatNumber(v0) + " ± " +
                       io::FormatNumber(h) + ": neither side is a valid case");
    }
    (hi ? lo : hi) = BuildValuesOf(c);
    width = h;
  }
  return {(hi->mass - lo->mass) / width, (hi->I_Bcm_B - lo->I_Bcm_B) / width,
          (hi->reference_area - lo->reference_area) / width,
          (hi->initial_state - lo->initial_state) / width};
}

/// d(slot in SI)/d(key in case units): the unit factor of a scalar key, 1 for a factor.
double SlotUnitFactor(const std::string& key, const Case& c) {
  if (key.compare(0, 6, "scale.") == 0) return 1.0;
  const io::ScalarField* f = io::FindScalarField(key.substr(key.rfind('.') + 1));
  return f == nullptr ? 1.0 : units::ToSiFactor(f->dimension, c.units);
}

/// The case's own values in the parameter block (the plain run's), at P.
template <typename P>
CaseParameters<P> CaseParametersAt(const QuaternionModel& m, const InflationState& latch) {
  const CaseParameters<double> p0 = CaseParametersOf(m);
  CaseParameters<P> p;
  p.tether_stiffness_scale = P(p0.tether_stiffness_scale);
  p.tether_damping_ratio = P(p0.tether_damping_ratio);
  CaseDispersion<P>& d = p.dispersion.emplace();
  const InflationValues<double> v = InflationValuesOf(m.inflation, latch);
  for (int k = 0; k < kReefingBoundaryCount; ++k) {
    const auto i = static_cast<std::size_t>(k);
    d.inflation.stage_offset[i] = P(v.stage_offset[i]);
    d.inflation.stage_area[i] = P(v.stage_area[i]);
  }
  for (std::size_t i = 0; i < 3; ++i) {
    d.inflation.overinflation[i] = P(v.overinflation[i]);
    d.inflation.stage_start_velocity[i] = P(v.stage_start_velocity[i]);
  }
  d.inflation.porosity = P(v.porosity);
  d.forebody_table_scale.fill(P(1.0));
  d.decelerator_table_scale.fill(P(1.0));
  d.forebody.mass = P(m.forebody_mass);
  d.forebody.I_Bcm_B = m.I_Bcm_B.template cast<P>();
  RigidBodyParameters body;  // the inverse as the multibody system forms it (BodyOf)
  body.mass = m.forebody_mass;
  body.I_Bcm_B = m.I_Bcm_B;
  d.forebody.I_Bcm_B_inverse = RigidBodyModel(body).I_Bcm_B_inverse().template cast<P>();
  d.forebody.aero_scale = P(1.0);
  return p;
}

/// Seeds derivative `i` of the Jet run's forebody block and initial state `x0` with the model
/// build's derivative `b` (BuildDerivative).
template <typename J, typename X>
void SeedBuildDerivative(const QuaternionModel& m, const BuildValues& b, int i,
                         ForebodyMassDispersion<J>* f, X* x0) {
  f->mass.v[i] = b.mass;
  const Eigen::Matrix3d inv = f->I_Bcm_B_inverse.unaryExpr([](const J& e) { return e.a; });
  const Eigen::Matrix3d d_inv = -inv * b.I_Bcm_B * inv;  // d(I⁻¹) = −I⁻¹ dI I⁻¹
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      f->I_Bcm_B(r, k).v[i] = b.I_Bcm_B(r, k);
      f->I_Bcm_B_inverse(r, k).v[i] = d_inv(r, k);
    }
  }
  if (m.f_params.reference_area > 0) f->aero_scale.v[i] = b.reference_area / m.f_params.reference_area;
  for (Eigen::Index j = 0; j < x0->size(); ++j) (*x0)[j].v[i] = b.initial_state[j];
}

/// The times within which SP(t)'s history switches phase (TINT, TINF, TOI, TOIR of each
/// latched stage), as Jets: they move with SPR, TR, PCT0, POROS and XPBDI.
template <typename J>
std::vector<J> InflationKinkTimes(const QuaternionModel& m, const InflationState& latch,
                                  const InflationValues<J>& v) {
  std::vector<J> out;
  if (m.inflation.mode != InflationMode::kAutomatic) return out;
  for (int stage = 1; stage <= 3; ++stage) {
    if (!latch.latched[static_cast<std::size_t>(stage - 1)]) continue;
    try {
      const inflation_internal::StageTimingOf<J> st =
          inflation_internal::CalcStageTimingOf(m.inflation, v, latch, stage);
      for (const J& k : {st.tint, st.tinf, st.toi, st.toir}) out.push_back(k);
    } catch (const RunError&) {
      // An empty or ill-timed stage: it throws again where it matters, in the derivative.
    }
  }
  return out;
}

/// The derivative's share of a kink of the right-hand side in time that moves with the
/// parameters. At a kink time t*(p) where ẋ jumps from f⁻ to f⁺ (the mass-flux load QMAXPB
/// switches off at TOI, DMD at TOIR), the solution's sensitivity jumps by (f⁻ − f⁺)·dt*/dp.
/// A fixed-step RK4 map is piecewise constant in t* between its stage times (a sawtooth the
/// sweep's samples average over), so its own derivative misses that term: it is added, once,
/// for each kink inside the step (ts, ts + h], with f± at t* ± kKinkSide from the state
/// extrapolated to t* along k1 (the term is first order; its O(h) error is that of the RK4
/// map's own first-order treatment of the jump). Only the derivative parts change: the values
/// stay the plain run's.
template <typename J, typename X>
void CorrectForMovingKinks(const QuaternionModel& m, const multibody::MultibodySystem& system,
                           const InflationState& latch, const InflationValues<J>& v, double ts,
                           double h, const X& k1, X* x) {
  constexpr double kKinkSide = 1e-9;  // [s] ≪ DT1, ≫ the rounding of t (1e-16·TTT)
  for (const J& kink : InflationKinkTimes(m, latch, v)) {
    const double tk = kink.a;
    if (!(tk > ts && tk <= ts + h) || kink.v.isZero()) continue;
    const X xk = *x - (ts + h - tk) * k1;  // near x(t*): the step's end taken back along k1
    const Eigen::VectorXd xd = xk.unaryExpr([](const J& e) { return e.a; });
    Eigen::VectorXd before, after;
    system.CalcDerivative(tk - kKinkSide, xd, &before);
    system.CalcDerivative(tk + kKinkSide, xd, &after);
    for (Eigen::Index j = 0; j < x->size(); ++j) (*x)[j].v += (before[j] - after[j]) * kink.v;
  }
}

/// The pair's right-hand side on a Jet state, as numerics' System concept (Rk4Step): the
/// Jet run's step is Rk4Step's arithmetic itself. Its projection adds the moving kinks'
/// share of the derivative (CorrectForMovingKinks, which needs the step's k1: the evaluation
/// at the step's start, the only one at t = ts since h > 0) before renormalizing each
/// quaternion, as the plain run's Project does.
template <typename J>
struct JetPairSystem {
  using X = multibody::VectorX<J>;
  const QuaternionModel* model = nullptr;
  const multibody::MultibodySystem* system = nullptr;
  const CaseParameters<J>* parameters = nullptr;
  const InflationState* latch = nullptr;  ///< the run's XPBDI latch
  int decelerator = 0;                    ///< its state offset (the forebody's is 0)
  double step_start = 0;                  ///< [s] the present step's (ts, h), set per step
  double step = 0;
  mutable X k1 = X();

  void operator()(double t, const X& x, X& xdot) const {
    system->CalcDerivative(t, x, *parameters, &xdot);
    if (t == step_start) k1 = xdot;
  }
  void Project(X* x) const {
    CorrectForMovingKinks(*model, *system, *latch, parameters->dispersion->inflation, step_start,
                          step, k1, x);
    NormalizeQuaternionAt(x, 0);
    NormalizeQuaternionAt(x, decelerator);
  }
};

/// An extremum's value at a row, with its derivatives.
template <typename J>
struct Tracked {
  J value;
  double time = 0;
  bool set = false;
};

/// The local extrema of a series observed row by row: maxima for sign +1, minima for −1 (a
/// plateau counts once, at its first row; the first and last rows count when the series
/// moves away after or into them), and the global one (its first row, as the metric's).
template <typename J>
struct LocalExtrema {
  int sign = 1;
  std::vector<Tracked<J>> found;
  Tracked<J> last, global;
  bool rising = true;  ///< towards the extremum's side
  void Observe(const J& v, double t) {
    if (!global.set || sign * v.a > sign * global.value.a) global = {v, t, true};
    if (last.set) {
      const double d = sign * (v.a - last.value.a);
      if (d > 0) {
        rising = true;
      } else if (d < 0) {
        if (rising) found.push_back(last);
        rising = false;
      }
      if (!(d > 0) && !(d < 0)) return;  // a plateau keeps its first row
    }
    last = {v, t, true};
  }
  std::vector<Tracked<J>> Finish() {
    if (last.set && rising) found.push_back(last);
    return found;
  }
};

/// The local extrema of `e` within kCompetingFraction of the global one's magnitude, other
/// than it.
template <typename J>
std::vector<CompetingPeak> Competing(LocalExtrema<J>& e, std::size_t parameters) {
  std::vector<CompetingPeak> out;
  const Tracked<J>& global = e.global;
  const double reach = kCompetingFraction * std::abs(global.value.a);
  for (const Tracked<J>& m : e.Finish()) {
    if (m.time == global.time || !(e.sign * m.value.a >= e.sign * global.value.a - reach)) continue;
    CompetingPeak c{m.value.a, m.time, {}};
    for (std::size_t i = 0; i < parameters; ++i) c.exact.push_back(m.value.v[static_cast<int>(i)]);
    out.push_back(c);
  }
  return out;
}

/// The 1974 Euler angles (ψ, θ, φ) of a Jet attitude R_BI: the values the plain row gives
/// (ExtractEulerAnglesNear1974 on the branch nearest `near`, which it advances), with the
/// derivatives of the extraction's formulas on that branch (θ = asin C13, ψ = atan2(−C12, C11),
/// φ = atan2(C23, C33); the second solution (ψ + π, π − θ, φ + π) flips θ's). At gimbal lock
/// ψ and φ are not unique: no derivative (NaN).
template <typename J>
std::array<J, 3> EulerAnglesOf(const Matrix3<J>& R_BI, EulerAngles1974* near) {
  using std::asin;
  using std::atan2;
  const Eigen::Matrix3d R = R_BI.unaryExpr([](const J& e) { return e.a; });
  const EulerAngles1974 e = ExtractEulerAnglesNear1974(R, *near);
  *near = e;
  std::array<J, 3> out{J(e.psi), J(e.theta), J(e.phi)};
  if (std::hypot(R(0, 0), R(0, 1)) < models::kGimbalLockCosine) {
    for (J& a : out) a.v.setConstant(std::numeric_limits<double>::quiet_NaN());
    return out;
  }
  const J theta = asin(R_BI(0, 2));
  const J psi = atan2(J(-R_BI(0, 1)), R_BI(0, 0));
  const J phi = atan2(R_BI(1, 2), R_BI(2, 2));
  // The principal θ, or π − θ (whole turns apart from e.theta): θ's sign on the branch.
  const bool second = std::abs(std::remainder(e.theta - theta.a, 2 * units::kPi)) > 1e-6;
  out[0].v = psi.v;
  out[1].v = second ? Eigen::Matrix<double, J::DIMENSION, 1>(-theta.v) : theta.v;
  out[2].v = phi.v;
  return out;
}

/// The Jet run: `keys` (each with a slot) seeded in order, at Jet size N ≥ keys.size().
template <int N>
std::vector<MetricSensitivity> Differentiate(const Case& c, const std::vector<std::string>& keys) {
  using J = ceres::Jet<double, N>;
  const QuaternionModel m = MakeQuaternionModel(c, QuaternionOptions{});
  if (!m.has_decelerator) throw InputError("sensitivities: the case has no decelerator");
  QuaternionRunState run;
  CaseParameters<J> p = CaseParametersAt<J>(m, run.inflation);
  using X = multibody::VectorX<J>;
  X x = m.initial_state.template cast<J>();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (J* slot = SlotOf(keys[i], p)) {
      slot->v[static_cast<int>(i)] = SlotUnitFactor(keys[i], c);
    } else {  // IsModelBuildKey: through the model build's derivative
      SeedBuildDerivative(m, BuildDerivative(c, keys[i]), static_cast<int>(i),
                          &p.dispersion->forebody, &x);
    }
  }
  const multibody::MultibodySystem system(MakeCaseMultibodyModel(m, run));
  constexpr int kForebody = 0, kDecelerator = RigidBodyStateIndex::kSize;  // state offsets
  const Eigen::Vector3d p_BcmBt_B = TetherPointOnForebody(m);
  const Eigen::Vector3d p_PoPc_P = TetherPointOnDecelerator(m);

  const long per_row = std::lround(m.output_steps);  // RK4 at DT1: DTP steps per row
  const double h = m.step;
  const double interval = h * static_cast<double>(per_row);
  const double t0 = m.t0;
  // As RunQuaternion's row count and its limit (the default: the sweep's runs are checked).
  const double rows_needed = OutputIntervalCount(t0, m.t_final, interval);
  CheckWorkCount(rows_needed * static_cast<double>(per_row), kDefaultMaxSteps,
                 "sensitivity RK4 steps", "TTT = " + FormatCount(m.t_final) + " s, DT1 = " +
                                              FormatCount(h) + " s",
                 "a shorter TTT");
  const long n_rows = static_cast<long>(rows_needed);

  // The metrics' own definition on a Jet row of the columns they read (the plain row's
  // quantities from the derivative's laws), and each extremum's local extrema.
  using Row = typename BasicMetricsAccumulator<J>::Row;
  BasicMetricsAccumulator<J> acc;
  std::array<LocalExtrema<J>, kNumMetrics> extrema;
  for (std::size_t k = 0; k < kNumMetrics; ++k) extrema[k].sign = ExtremumSign(static_cast<Metric>(k));
  EulerAngles1974 row_euler = m.initial_euler;  // the rows' branch (QuaternionOptions{})
  const Vector3<J> p_BcmBo_B = (-m.p_BoBcm_B).template cast<J>();
  const CaseLoads loads{&m, &run.inflation, nullptr};
  const J nan(std::numeric_limits<double>::quiet_NaN());
  Row row;
  const auto observe = [&](double t) -> bool {
    namespace c = output::col;
    const RigidBodyKinematics<J> fb = UnpackRigidBody<J>(x, kForebody);
    const RigidBodyKinematics<J> dc = UnpackRigidBody<J>(x, kDecelerator);
    const CaseTetherLaw<J> law{&m, &run.inflation, p};  // with the latched XPBDI so far
    const DeceleratorEnvironment<J> env = loads.CalcEnvironment(t, fb, dc, &*p.dispersion);
    // The tether the derivative sees (the engine's kCase1974 link).
    const Vector3<J> p_Bt = fb.PointPosition(p_BcmBt_B.cast<J>());
    const Vector3<J> p_Pc = dc.PointPosition(p_PoPc_P.cast<J>());
    const TetherState<J> tether = CalcTensionOnlyLink<J>(
        Vector3<J>(p_Pc - p_Bt), law.unstretched_length(),
        [&] {
          return Vector3<J>(dc.PointVelocity(p_PoPc_P.cast<J>()) -
                            fb.PointVelocity(p_BcmBt_B.cast<J>()));
        },
        [&](const J& length, const J& length_rate) {
          return law.CalcTension(t, fb, dc, length, length_rate, env);
        });
    row.fill(nan);
    row[c::T] = J(t);
    // As the row's TENS: the spring part of a taut tether (FillRow), 0 when slack.
    row[c::TENS] = tether.slack
                       ? J(0.0)
                       : law.CalcLoad(t, fb, dc, tether.length, tether.length_rate, env).tension;
    const Matrix3<J> R_BI = fb.R_IB.transpose();
    // What acts on the forebody: TPD along the tether (TPDXB, TPDRB: body axes).
    using std::sqrt;
    const J lt = sqrt(tether.length_squared);
    const Vector3<J> f_tether_B =
        lt.a > 0 ? Vector3<J>(R_BI * (tether.tension / lt * tether.p_BtPc_I)) : Vector3<J>::Zero();
    row[c::TPDXB] = f_tether_B.x();
    row[c::TPDRB] = hypot(f_tether_B.y(), f_tether_B.z());
    // The bodies' loads (CaseLoads, as the derivative): the forebody's aerodynamic force and
    // weight (FX … FZ) and aerodynamic torque about O (TXB … TZB: its total less the
    // weight's couple), the decelerator's force with its weight (FXP … FZP) and aerodynamic
    // torque (TYPB, TZPB; a direct decelerator has none of these columns).
    BodyLoad<J> fl, dl;
    loads.CalcLoads(t, fb, &dc, &fl, &dl, env);
    const J mass = p.dispersion->forebody.mass;
    const Vector3<J> w_B = R_BI * Vector3<J>(J(0.0), J(0.0), -mass * env.air.g);
    const Vector3<J> f_I = fb.R_IB * fl.f_B;
    const Vector3<J> t_aero_B = fl.tau_B - m.p_BoBcm_B.template cast<J>().cross(w_B);
    // The columns of each axis (not adjacent in the row).
    constexpr std::array<std::size_t, 3> kF = {c::FX, c::FY, c::FZ}, kTB = {c::TXB, c::TYB, c::TZB},
                                         kOm = {c::OMXBE, c::OMYBE, c::OMZBE},
                                         kFP = {c::FXP, c::FYP, c::FZP};
    for (int i = 0; i < 3; ++i) {
      const std::size_t a = static_cast<std::size_t>(i);
      row[kF[a]] = f_I[i];
      row[kTB[a]] = t_aero_B[i];
      row[kOm[a]] = fb.w_IB_B[i];
    }
    if (!m.direct_decelerator) {
      const Vector3<J> fp_I = dc.R_IB * dl.f_B;
      for (int i = 0; i < 3; ++i) row[kFP[static_cast<std::size_t>(i)]] = fp_I[i];
      row[c::TYPB] = dl.tau_B.y();
      row[c::TZPB] = dl.tau_B.z();
    }
    const J z = fb.PointPosition(p_BcmBo_B).z();
    row[c::Z] = z;
    const std::array<J, 3> e = EulerAnglesOf(R_BI, &row_euler);
    row[c::PSIE] = e[0];
    row[c::THEE] = e[1];
    row[c::PHIE] = e[2];
    row[c::TNINY] = J(0.0);
    acc.Observe(row);
    for (std::size_t k = 0; k < kNumMetrics; ++k) {
      if (extrema[k].sign != 0) extrema[k].Observe(acc.row_series()[k], t);
    }
    return z.a < m.min_altitude;  // the run stops at the listing's altitude, as RunQuaternion
  };
  JetPairSystem<J> rhs{&m, &system, &p, &run.inflation, kDecelerator, 0.0, 0.0, X()};
  RunFixedStepGrid(
      t0, h, interval, per_row, n_rows,
      [&](double ts, double step) {
        // XPBDI at step starts: the latch's step is a decision (from the value), the latched
        // velocity a Jet, so the fill time TFI carries its derivative
        const RigidBodyKinematics<J> dc = UnpackRigidBody<J>(x, kDecelerator);
        const J xpbd = DeceleratorAirVelocity(m, dc).x();
        const InflationState before = run.inflation;
        LatchInflationState(m.inflation, ts, step, xpbd.a, &run.inflation);
        for (std::size_t stage = 0; stage < 3; ++stage) {
          if (run.inflation.latched[stage] != before.latched[stage] ||
              run.inflation.stage_start_velocity[stage] != before.stage_start_velocity[stage]) {
            p.dispersion->inflation.stage_start_velocity[stage] = xpbd;
          }
        }
      },
      [&](double ts, double step) {
        rhs.step_start = ts;
        rhs.step = step;
        Rk4Step(rhs, ts, step, &x);
      },
      [&](long, double t_row) { return observe(t_row); });
  std::vector<MetricSensitivity> out(kNumMetrics);
  const BasicMetricValues<J>& v = acc.values();
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    MetricSensitivity& s = out[k];
    s.value = v[k].a;
    for (std::size_t i = 0; i < keys.size(); ++i) s.exact.push_back(v[k].v[static_cast<int>(i)]);
    if (extrema[k].sign != 0) {
      s.time = extrema[k].global.time;
      s.competing = Competing(extrema[k], keys.size());
    }
  }
  for (std::size_t k : {kPeakTheta, kPeakPsi, kPeakPhi}) out[k].time = v[kPeakTensTime].a;
  for (std::size_t k : {kStretchTheta, kStretchPsi, kStretchPhi}) out[k].time = v[kStretchTime].a;
  for (std::size_t k : {kPeakTensTime, kStretchTime, kEndTime}) out[k].time = v[k].a;
  if (m.direct_decelerator) {
    for (std::size_t k : {kPeakDecelForce, kPeakDecelMoment}) {
      out[k].no_derivative = "a direct decelerator has no such columns";
    }
  }
  return out;
}

/// Differentiate for any number of keys: in runs of at most kJetSlotCount keys, each at the
/// smallest of a few Jet sizes that holds its keys (a 2-key call is not charged for 26: the
/// run's cost grows with N, each Jet operation carrying N derivatives). The runs' values and
/// competing maxima are the same plain run's; their derivatives are concatenated.
std::vector<MetricSensitivity> DifferentiateInRuns(const Case& c,
                                                   const std::vector<std::string>& keys) {
  static_assert(kJetSlotCount == 26, "the Jet sizes below end at the slot count");
  std::vector<MetricSensitivity> out;
  for (std::size_t first = 0; first < keys.size() || first == 0; first += kJetSlotCount) {
    const std::vector<std::string> run(
        keys.begin() + static_cast<std::ptrdiff_t>(first),
        keys.begin() + static_cast<std::ptrdiff_t>(std::min(keys.size(), first + kJetSlotCount)));
    const std::size_t n = run.size();
    std::vector<MetricSensitivity> part = n <= 1   ? Differentiate<1>(c, run)
                                          : n <= 2 ? Differentiate<2>(c, run)
                                          : n <= 4 ? Differentiate<4>(c, run)
                                          : n <= 8 ? Differentiate<8>(c, run)
                                                   : Differentiate<kJetSlotCount>(c, run);
    if (out.empty()) {
      out = std::move(part);
      if (keys.empty()) break;
      continue;
    }
    for (std::size_t k = 0; k < out.size(); ++k) {
      MetricSensitivity& m = out[k];
      m.exact.insert(m.exact.end(), part[k].exact.begin(), part[k].exact.end());
      for (std::size_t q = 0; q < m.competing.size(); ++q) {
        const std::vector<double>& more = part[k].competing[q].exact;
        m.competing[q].exact.insert(m.competing[q].exact.end(), more.begin(), more.end());
      }
    }
  }
  return out;
}

/// The metrics of a plain run (the sweep's own path: RunQuaternion and its rows).
MetricValues RunMetrics(const Case& c) {
  MetricsAccumulator acc;
  RunQuaternion(c, QuaternionOptions{}, [&](const OutputRow& r) { acc.Observe(r); });
  return acc.values();
}

/// A metric's difference between two runs: an angle defined modulo 2π (MetricInfo::circular)
/// by the shorter way round, so that ±180° across the two is a small change.
double MetricDifference(std::size_t k, double plus, double minus) {
  const double d = plus - minus;
  return Metrics()[k].circular ? std::remainder(d, 2 * units::kPi) : d;
}

/// The metrics' magnitude scale: per metric, the largest |value| among the metrics of its
/// dimension (the scale BelowResolution of sweep_report.cc compares a spread with).
std::array<double, kNumMetrics> MagnitudeScales(const std::vector<MetricSensitivity>& metrics) {
  std::array<double, kNumMetrics> out{};
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    for (std::size_t j = 0; j < kNumMetrics; ++j) {
      if (Metrics()[j].dimension == Metrics()[k].dimension && std::isfinite(metrics[j].value)) {
        out[k] = std::max(out[k], std::abs(metrics[j].value));
      }
    }
  }
  return out;
}

/// Why metric k of a run with these values (Jet) has no derivative, or "".
std::string NoDerivativeOf(std::size_t k, const std::vector<MetricSensitivity>& metrics,
                           const std::array<double, kNumMetrics>& scale) {
  const MetricSensitivity& m = metrics[k];
  if (!m.no_derivative.empty()) return m.no_derivative;
  if (k == kPeakTensTime || k == kStretchTime || k == kEndTime) {
    return "a row time: piecewise constant in the parameters on the output grid";
  }
  if (k == kFreezeWindows || k == kTniny) return "the legacy model's (none in the quaternion run)";
  if (!std::isfinite(m.value)) return "undefined in this run";
  for (double e : m.exact) {
    if (std::isnan(e)) return "not differentiable here (the attitude at gimbal lock)";
  }
  // Rounding noise (as max_OMZBE or PSIE_peak of a planar case, ~1e-18 rad/s, 1e-41 °): its
  // derivative is noise.
  // An altitude is an offset quantity, never noise.
  if (std::abs(m.value) < kRoundingResolution * scale[k] && k != kMinZ) {
    return "below its resolution (rounding noise)";
  }
  return "";
}

/// Sets `m`'s disagree, within_reach and near_switch (keys and steps: the parameters and
/// the central differences' half-steps).
void FlagSwitch(const std::vector<std::string>& keys, const std::vector<double>& steps,
                double scale, MetricSensitivity* m) {
  for (std::size_t i = 0; i < m->exact.size(); ++i) {
    const double e = m->exact[i], c = m->central[i];
    if (std::isnan(e)) {  // central only: nothing to compare, no competing slope known
      m->disagree.push_back(false);
      m->within_reach.push_back(-1);
      continue;
    }
    // Below this the difference is the run's rounding (~1e-12 of the metric's magnitude
    // scale, MagnitudeScales) divided by 2h.
    const double noise = kRoundingResolution * scale / steps[i];
    const bool disagree = std::abs(e - c) > DerivativeAgreementOf(keys[i]) *
                                                std::max(std::abs(e), std::abs(c)) &&
                          std::abs(e - c) > noise;
    int reach = -1;
    for (std::size_t j = 0; j < m->competing.size() && reach < 0; ++j) {
      const double gap = std::abs(m->value - m->competing[j].value);
      if (gap <= std::abs(e - m->competing[j].exact[i]) * steps[i]) reach = static_cast<int>(j);
    }
    m->disagree.push_back(disagree);
    m->within_reach.push_back(reach);
    m->near_switch = m->near_switch || disagree || reach >= 0;
  }
}

}  // namespace

const std::vector<std::string>& SensitivityKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"scale.tether.spring", "tether.CCRIT"};
    for (int i = 0; i <= 3; ++i) k.push_back("inflation.SPR" + std::to_string(i));
    for (int i = 0; i <= 3; ++i) k.push_back("inflation.TR" + std::to_string(i));
    for (int i = 1; i <= 3; ++i) k.push_back("inflation.PCT0" + std::to_string(i));
    k.push_back("inflation.POROS");
    for (const char* t : kForebodyTables) k.push_back(std::string("scale.forebody.") + t);
    for (const char* t : kDeceleratorTables) k.push_back(std::string("scale.decelerator.") + t);
    return k;
  }();
  return keys;
}

bool IsJetKey(const std::string& key) { return HasSlot(key) || IsModelBuildKey(key); }

void CheckSensitivityKeys(const std::vector<std::string>& keys, const Case& base) {
  for (const std::string& k : keys) {
    try {
      CaseOverlayTarget::Resolve(k, base);
    } catch (const InputError& e) {
      throw InputError("sensitivities: " + k + ": not differentiable (" + e.what() + ")");
    }
    if (std::count(keys.begin(), keys.end(), k) > 1) throw InputError("sensitivities: " + k + " twice");
  }
}

std::vector<MetricSensitivity> CalcExactSensitivities(const Case& c,
                                                      const std::vector<std::string>& keys) {
  std::vector<MetricSensitivity> jet = DifferentiateInRuns(c, keys);
  const std::array<double, kNumMetrics> scale = MagnitudeScales(jet);
  for (std::size_t k = 0; k < kNumMetrics; ++k) jet[k].no_derivative = NoDerivativeOf(k, jet, scale);
  for (MetricSensitivity& m : jet) {
    if (m.no_derivative.empty()) continue;
    m.exact.assign(m.exact.size(), std::numeric_limits<double>::quiet_NaN());
    m.competing.clear();
  }
  return jet;
}

Sensitivities CalcSensitivities(const Case& c, const std::vector<std::string>& keys) {
  Sensitivities s;
  s.keys = keys;
  CheckSensitivityKeys(keys, c);
  if (keys.empty()) return s;
  std::vector<std::string> jet_keys;
  for (const std::string& k : keys) {
    s.jet.push_back(IsJetKey(k));
    if (s.jet.back()) jet_keys.push_back(k);
  }
  const std::vector<MetricSensitivity> jet = CalcExactSensitivities(c, jet_keys);
  // Back in the keys' order; a key without a slot has no exact derivative (NaN), nor any
  // key a metric without one.
  const double none = std::numeric_limits<double>::quiet_NaN();
  for (const MetricSensitivity& j : jet) {
    MetricSensitivity m;
    m.value = j.value;
    m.time = j.time;
    m.no_derivative = j.no_derivative;
    const bool differentiated = m.no_derivative.empty();
    if (differentiated) {
      for (const CompetingPeak& cp : j.competing) m.competing.push_back({cp.value, cp.time, {}});
    }
    std::size_t next = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const bool has = s.jet[i] && differentiated;
      m.exact.push_back(has ? j.exact[next] : none);
      for (std::size_t q = 0; q < m.competing.size(); ++q) {
        m.competing[q].exact.push_back(has ? j.competing[q].exact[next] : none);
      }
      if (s.jet[i]) ++next;
    }
    s.metrics.push_back(m);
  }
  // Central differences through the sweep's own overlay and run: an independent path (the
  // key's scaling of the case, RunQuaternion's integration and rows).
  std::optional<MetricValues> f0;  // for one-sided ones
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const CaseOverlayTarget target = CaseOverlayTarget::Resolve(keys[i], c);
    const double v0 = target.BaseValue(c);
    const double step = RelativeStepOf(keys[i]) * std::max(std::abs(v0), kMinStepScale);
    s.base_values.push_back(v0);
    s.steps.push_back(step);
    // A side whose case is invalid (the base on a bound: TR0 = 0, SPR3 = 0, TR2 = TR3)
    // leaves the one-sided difference from the base.
    const auto side = [&](double value) -> std::optional<MetricValues> {
      try {
        Case x = c;
        target.Apply(x, value);
        return RunMetrics(x);
      } catch (const InputError&) {
        return std::nullopt;
      }
    };
    std::optional<MetricValues> fp = side(v0 + step);
    std::optional<MetricValues> fm = side(v0 - step);
    double width = 2 * step;
    s.forward.push_back(false);
    if (!fp || !fm) {
      if (!fp && !fm) {
        throw InputError("sensitivities: " + keys[i] + " = " + io::FormatNumber(v0) + " ± " +
                         io::FormatNumber(step) + ": neither side is a valid case");
      }
      if (!f0) f0 = RunMetrics(c);
      width = step;
      if (!fp) fp = f0; else fm = f0;
      s.forward.back() = true;
    }
    for (std::size_t k = 0; k < kNumMetrics; ++k) {
      MetricSensitivity& m = s.metrics[k];
      m.central.push_back(m.no_derivative.empty()
                              ? MetricDifference(k, (*fp)[k], (*fm)[k]) / width
                              : std::numeric_limits<double>::quiet_NaN());
    }
  }
  const std::array<double, kNumMetrics> scale = MagnitudeScales(s.metrics);
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    MetricSensitivity& m = s.metrics[k];
    if (!m.no_derivative.empty()) {
      m.disagree.assign(keys.size(), false);
      m.within_reach.assign(keys.size(), -1);
      continue;
    }
    FlagSwitch(s.keys, s.steps, scale[k], &m);
  }
  // The attitude at the peak row moves with the peak: near a switch when peak_TENS is.
  for (std::size_t k : {kPeakTheta, kPeakPsi, kPeakPhi}) {
    s.metrics[k].near_switch = s.metrics[k].near_switch || s.metrics[kPeakTens].near_switch;
  }
  return s;
}

double DerivativeAgreementOf(const std::string& key) {
  return MovesKinks(key) ? kKinkDerivativeAgreement : kDerivativeAgreement;
}

}  // namespace drogue::core::sweep
