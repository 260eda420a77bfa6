// The legacy equations of motion against the report's own energies (NASA-CR-120261 eq. 18–56):
// the kinetic energy T (18), the potential energy V (19, gravity and the tether spring), the
// Rayleigh dissipation F = ½ Cs L̇T² (53) and Lagrange's equations (54), differentiated by
// nested ceres::Jet, give the generalized mass matrix ∂²T/∂q̇² and the right-hand side
// −[d/dt(∂T/∂q̇) − ∂T/∂q + ∂V/∂q + ∂F/∂q̇] at q̈ = 0. Both are compared with the systems
// legacy_euler assembles before PIVERT (AssembleForebody, AssembleDecelerator) at random
// states, for OPOS = 0 and 1 and OPAM = 0 and 1, with the aerodynamic loads zero: what remains
// of the generalized forces is the weight and the tether, which the Lagrangian carries in V
// and F (eq. 105: the tether force is Ks(LT − LTO) + Cs L̇T along the tether).
//
// The energies are written here from the report's definitions, not from the port's
// kinematics: [C] as the product of the three rotations (1)–(3), ω from eq. (7) with the first
// rotation about −Z (eq. 11), LT from the confluence points (20)–(26), L̇T as the time
// derivative of LT along q̇. Masses are constant in the Lagrangian, as in eq. (69)–(116); the
// mass-flux term (QMAXPB) is a generalized force of the listing, not part of T.

#include <array>
#include <cmath>
#include <random>
#include <type_traits>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "legacy_euler/equations_of_motion.h"
#include "legacy_euler/state.h"

namespace drogue::legacy_euler {
namespace {

constexpr std::size_t kN = q::kCount;

// Both sides evaluate the same exact expressions in a different arrangement in double
// precision: the mass matrices agree to 5e-16 of their largest entry, the right-hand sides
// (sums of terms up to ~1e9 that partly cancel) to 7e-13 of theirs. 1e-10 relative is the
// issue's bound; a wrong sign or factor of any term moves these by far more (mutations tried:
// see docs/legacy-reconstruction.md, "Lagrangian check").
constexpr double kRelTol = 1e-10;
// Random states per configuration (the issue asks for at least 1000).
constexpr int kStates = 1000;

/// Everything the energies need, SI.
struct Params {
  double m, ixb, iyb, izb, ixyb, ixzb, iyzb;  // forebody, inertias about O (eq. 18)
  double xbar, ybar, zbar;                    // c.g. offset from O, body axes
  double mp, mpl, mps, ixpb, iypb;            // decelerator: real, apparent masses, inertias
  double g;                                   // gravity
  double a, b, c, ap;                         // confluence points (eq. 22, 25)
  double ks, lto, cs;                         // linear spring, unstretched length, damper
};

// A constant as a (possibly nested) Jet: ceres::Jet<Jet<…>> has no constructor from double.
template <typename S>
S Lift(double x) {
  if constexpr (std::is_same_v<S, double>) {
    return x;
  } else {
    return S(Lift<decltype(S().a)>(x));
  }
}

// √x for a (possibly nested) Jet: ceres' sqrt builds T(1.0), which a nested Jet lacks.
template <typename S>
S Sqrt(const S& x) {
  if constexpr (std::is_same_v<S, double>) {
    return std::sqrt(x);
  } else {
    using T = decltype(S().a);
    S r;
    r.a = Sqrt<T>(x.a);
    const T half_inverse = Lift<T>(0.5) / r.a;
    for (int i = 0; i < x.v.size(); ++i) r.v[i] = x.v[i] * half_inverse;
    return r;
  }
}

// Small vectors and matrices by hand: Eigen's reductions need Scalar(0), which a nested Jet
// does not have.
template <typename S>
using Vec3 = std::array<S, 3>;
template <typename S>
using Mat3 = std::array<Vec3<S>, 3>;  // rows

template <typename S>
Mat3<S> Mul(const Mat3<S>& x, const Mat3<S>& y) {
  Mat3<S> z;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) z[i][j] = x[i][0] * y[0][j] + x[i][1] * y[1][j] + x[i][2] * y[2][j];
  }
  return z;
}

template <typename S>
Vec3<S> Mul(const Mat3<S>& x, const Vec3<S>& v) {
  Vec3<S> z;
  for (int i = 0; i < 3; ++i) z[i] = x[i][0] * v[0] + x[i][1] * v[1] + x[i][2] * v[2];
  return z;
}

template <typename S>
Vec3<S> MulTransposed(const Mat3<S>& x, const Vec3<S>& v) {
  Vec3<S> z;
  for (int i = 0; i < 3; ++i) z[i] = x[0][i] * v[0] + x[1][i] * v[1] + x[2][i] * v[2];
  return z;
}

template <typename S>
S Dot(const Vec3<S>& x, const Vec3<S>& y) {
  return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
}

template <typename S>
Vec3<S> Cross(const Vec3<S>& x, const Vec3<S>& y) {
  return {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
}

// [C] = (3)·(2)·(1): inertial → body. The decelerator's [Cp] is the same with φ = 0 (eq. 6).
template <typename S>
Mat3<S> RotationC(const S& psi, const S& the, const S& phi) {
  using std::cos;
  using std::sin;
  const S zero = Lift<S>(0.0), one = Lift<S>(1.0);
  const Mat3<S> r1{{{cos(psi), -sin(psi), zero}, {sin(psi), cos(psi), zero}, {zero, zero, one}}};
  const Mat3<S> r2{{{cos(the), zero, sin(the)}, {zero, one, zero}, {-sin(the), zero, cos(the)}}};
  const Mat3<S> r3{{{one, zero, zero}, {zero, cos(phi), sin(phi)}, {zero, -sin(phi), cos(phi)}}};
  return Mul(r3, Mul(r2, r1));
}

// ω in body components: −ψ̇ k − θ̇ N + φ̇ i_b (eq. 7 with the rotations' senses of eq. 11):
// k is the third column of [C], N the line of nodes R3(φ)·(0, 1, 0).
template <typename S>
Vec3<S> BodyRate(const Mat3<S>& c, const S& phi, const S& psid, const S& thed, const S& phid) {
  using std::cos;
  using std::sin;
  const Vec3<S> k{c[0][2], c[1][2], c[2][2]};
  const Vec3<S> n{Lift<S>(0.0), cos(phi), -sin(phi)};
  return {-psid * k[0] - thed * n[0] + phid, -psid * k[1] - thed * n[1],
          -psid * k[2] - thed * n[2]};
}

template <typename S>
Vec3<S> At(const std::array<S, kN>& v, std::size_t i) {
  return {v[i], v[i + 1], v[i + 2]};
}

// Eq. (18).
template <typename S>
S KineticEnergy(const std::array<S, kN>& q, const std::array<S, kN>& qd, const Params& p) {
  const S zero = Lift<S>(0.0);
  const Mat3<S> c = RotationC(q[q::kPsi], q[q::kTheta], q[q::kPhi]);
  const Vec3<S> w = BodyRate(c, q[q::kPhi], qd[q::kPsi], qd[q::kTheta], qd[q::kPhi]);
  const Vec3<S> v_I = At(qd, q::kX);
  const Vec3<S> v_B = Mul(c, v_I);  // (Ẋb, Ẏb, Żb)
  const auto k = [](double x) { return Lift<S>(x); };
  const Vec3<S> r{k(p.xbar), k(p.ybar), k(p.zbar)};
  const S half = k(0.5);
  S t = half * k(p.m) * Dot(v_I, v_I);
  t += half * (k(p.ixb) * w[0] * w[0] + k(p.iyb) * w[1] * w[1] + k(p.izb) * w[2] * w[2]);
  t -= k(p.iyzb) * w[1] * w[2] + k(p.ixzb) * w[0] * w[2] + k(p.ixyb) * w[0] * w[1];
  t += k(p.m) * Dot(v_B, Cross(w, r));
  const Mat3<S> cp = RotationC(q[q::kPsiP], q[q::kThetaP], zero);
  const Vec3<S> wp = BodyRate(cp, zero, qd[q::kPsiP], qd[q::kThetaP], zero);
  const Vec3<S> vp_P = Mul(cp, At(qd, q::kXp));
  t += half * k(p.mpl) * vp_P[0] * vp_P[0] +
       half * k(p.mps) * (vp_P[1] * vp_P[1] + vp_P[2] * vp_P[2]);
  t += half * (k(p.ixpb) * wp[0] * wp[0] + k(p.iypb) * (wp[1] * wp[1] + wp[2] * wp[2]));
  return t;
}

// LT = |P2 − P1| (eq. 20–29).
template <typename S>
S TetherLength(const std::array<S, kN>& q, const Params& p) {
  const S zero = Lift<S>(0.0);
  const Mat3<S> c = RotationC(q[q::kPsi], q[q::kTheta], q[q::kPhi]);
  const Mat3<S> cp = RotationC(q[q::kPsiP], q[q::kThetaP], zero);
  const Vec3<S> r1 = MulTransposed(c, Vec3<S>{Lift<S>(p.a), Lift<S>(p.b), Lift<S>(p.c)});
  const Vec3<S> r2 = MulTransposed(cp, Vec3<S>{Lift<S>(p.ap), zero, zero});
  const Vec3<S> o1 = At(q, q::kX), o2 = At(q, q::kXp);
  Vec3<S> abar;
  for (int i = 0; i < 3; ++i) abar[i] = o2[i] + r2[i] - o1[i] - r1[i];
  return Sqrt(Dot(abar, abar));
}

// L̇T = d/dt LT along q̇ (eq. 30), by a Jet in time.
template <typename S>
S TetherRate(const std::array<S, kN>& q, const std::array<S, kN>& qd, const Params& p) {
  using D = ceres::Jet<S, 1>;
  std::array<D, kN> qt;
  for (std::size_t i = 0; i < kN; ++i) {
    qt[i] = D(q[i]);
    qt[i].v[0] = qd[i];  // D's infinitesimal part is time
  }
  return TetherLength(qt, p).v[0];
}

// Eq. (19).
template <typename S>
S PotentialEnergy(const std::array<S, kN>& q, const Params& p) {
  using std::cos;
  using std::sin;
  const S& the = q[q::kTheta];
  const S& phi = q[q::kPhi];
  const auto k = [](double x) { return Lift<S>(x); };
  const S stretch = TetherLength(q, p) - k(p.lto);
  return k(p.m * p.g) *
             (q[q::kZ] + k(p.xbar) * sin(the) + k(p.ybar) * cos(the) * sin(phi) +
              k(p.zbar) * cos(the) * cos(phi)) +
         k(p.mp * p.g) * q[q::kZp] + k(0.5 * p.ks) * stretch * stretch;
}

// Eq. (53).
template <typename S>
S Dissipation(const std::array<S, kN>& q, const std::array<S, kN>& qd, const Params& p) {
  const S ltd = TetherRate(q, qd, p);
  return Lift<S>(0.5 * p.cs) * ltd * ltd;
}

using Vector11 = Eigen::Matrix<double, kN, 1>;
using Matrix11 = Eigen::Matrix<double, kN, kN>;

// M = ∂²T/∂q̇²: a Jet over q̇ inside a Jet over q̇.
Matrix11 LagrangianMassMatrix(const LegacyState& y, const Params& p) {
  using Inner = ceres::Jet<double, kN>;
  using Outer = ceres::Jet<Inner, kN>;
  std::array<Outer, kN> q, qd;
  for (std::size_t i = 0; i < kN; ++i) {
    q[i] = Outer(Inner(y.q[i]));
    qd[i] = Outer(Inner(y.qd[i], static_cast<int>(i)), static_cast<int>(i));
  }
  const Outer t = KineticEnergy(q, qd, p);
  Matrix11 m;
  for (std::size_t i = 0; i < kN; ++i) {
    for (std::size_t j = 0; j < kN; ++j) m(i, j) = t.v[i].v[j];
  }
  return m;
}

// −[d/dt(∂T/∂q̇) − ∂T/∂q + ∂V/∂q + ∂F/∂q̇] at q̈ = 0: a Jet over (q, q̇) inside a Jet in time
// (q advanced by q̇ dt, q̇ by q̈ dt = 0).
Vector11 LagrangianRightHandSide(const LegacyState& y, const Params& p) {
  using Time = ceres::Jet<double, 1>;
  using Partials = ceres::Jet<Time, 2 * kN>;
  std::array<Partials, kN> q, qd;
  for (std::size_t i = 0; i < kN; ++i) {
    Time qi(y.q[i]), qdi(y.qd[i]);
    qi.v[0] = y.qd[i];
    qdi.v[0] = 0.0;
    q[i] = Partials(qi, static_cast<int>(i));
    qd[i] = Partials(qdi, static_cast<int>(kN + i));
  }
  const Partials t = KineticEnergy(q, qd, p);
  const Partials v = PotentialEnergy(q, p);
  const Partials f = Dissipation(q, qd, p);
  Vector11 b;
  for (std::size_t i = 0; i < kN; ++i) {
    const double ddt_dt_dqd = t.v[kN + i].v[0];
    const double dt_dq = t.v[i].a;
    b(i) = -(ddt_dt_dqd - dt_dq + v.v[i].a + f.v[kN + i].a);
  }
  return b;
}

EulerSines Sines(const LegacyState& y) {
  const double psi = y.q[q::kPsi], the = y.q[q::kTheta], phi = y.q[q::kPhi];
  return {std::sin(psi), std::cos(psi), std::sin(the), std::cos(the), std::sin(phi),
          std::cos(phi)};
}

EulerSinesP SinesP(const LegacyState& y) {
  const double psip = y.q[q::kPsiP], thep = y.q[q::kThetaP];
  return {std::sin(psip), std::cos(psip), std::sin(thep), std::cos(thep)};
}

/// The port's assembled systems in q order: (M, b) with M q̈ = b.
struct Assembled {
  Matrix11 m = Matrix11::Zero();
  Vector11 b = Vector11::Zero();
};

// The port, with the aerodynamics zero: weight, and the tether force TPD·(Ā, B̄, C̄)/LT with
// TPD = Ks(LT − LTO) + Cs L̇T (eq. 105).
Assembled PortSystems(const LegacyState& y, const Params& p, bool general, bool added_mass) {
  const EulerSines s = Sines(y);
  const Matrix3 c = CalcC(s);
  const EulerSinesP sp = SinesP(y);
  const Matrix3 cp = CalcCp(sp);
  const Vector3 p1 = Vector3(y.q[q::kX], y.q[q::kY], y.q[q::kZ]) +
                     c.transpose() * Vector3(p.a, p.b, p.c);
  const Vector3 p2 = Vector3(y.q[q::kXp], y.q[q::kYp], y.q[q::kZp]) +
                     cp.transpose() * Vector3(p.ap, 0.0, 0.0);
  const Vector3 abar = p2 - p1;
  const double lt = abar.norm();
  // TPD is an input of the equations (the tether model is not under test here); it is taken
  // from the report's LT so that the stretch LT − LTO, which cancels to a few digits when LT is
  // near LTO, is the same number on both sides.
  const std::array<double, kN> qv = y.q, qdv = y.qd;
  const double tpd = p.ks * (TetherLength(qv, p) - p.lto) + p.cs * TetherRate(qv, qdv, p);
  const Vector3 f_tether_I = tpd * abar / lt;

  ForebodyMass fm;
  fm.m = p.m;
  fm.inertia_O << p.ixb, -p.ixyb, -p.ixzb, -p.ixyb, p.iyb, -p.iyzb, -p.ixzb, -p.iyzb, p.izb;
  fm.p_BoBcm_B = Vector3(p.xbar, p.ybar, p.zbar);
  fm.general = general;
  ForebodyLoads fl;
  fl.f_I = Vector3(0.0, 0.0, -p.m * p.g);
  fl.tau_aero_B = Vector3::Zero();
  fl.f_tether_I = f_tether_I;
  fl.p_BoBt_B = Vector3(p.a, p.b, p.c);
  fl.g = p.g;
  const ForebodySystem fs =
      AssembleForebody(s, c, Vector3(y.qd[q::kPsi], y.qd[q::kTheta], y.qd[q::kPhi]), fm, fl);

  DeceleratorMass dm;
  dm.mp = p.mp;
  dm.mpl = p.mpl;
  dm.mps = p.mps;
  dm.ixpb = p.ixpb;
  dm.iypb = p.iypb;
  dm.added_mass = added_mass;
  DeceleratorLoads dl;
  dl.f_I = Vector3(0.0, 0.0, -p.mp * p.g);
  dl.f_tether_I = -f_tether_I;
  dl.ap = p.ap;
  const DeceleratorSystem ds =
      AssembleDecelerator(sp, Eigen::Vector2d(y.qd[q::kPsiP], y.qd[q::kThetaP]),
                          Vector3(y.qd[q::kXp], y.qd[q::kYp], y.qd[q::kZp]), dm, dl);

  // The listing's DD/EE rows are ψ, θ, φ, X, Y, Z = q order 0..5; DDP/EEP ψp, θp, Xp, Yp, Zp
  // = q order 6..10.
  Assembled out;
  out.m.topLeftCorner<6, 6>() = fs.dd;
  out.b.head<6>() = fs.ee;
  out.m.bottomRightCorner<5, 5>() = ds.ddp;
  out.b.tail<5>() = ds.eep;
  return out;
}

struct Config {
  bool general;     // OPOS
  bool added_mass;  // OPAM
};

Params RandomParams(std::mt19937_64& rng, const Config& cfg) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  Params p{};
  p.m = in(1e3, 1e5);
  p.ixb = in(1e4, 1e6);
  p.iyb = in(1e5, 1e7);
  p.izb = in(1e5, 1e7);
  if (cfg.general) {  // OPOS = 1: products and offsets; OPOS = 0 needs them zero (deck.cc)
    p.ixyb = in(-0.1, 0.1) * std::sqrt(p.ixb * p.iyb);
    p.ixzb = in(-0.1, 0.1) * std::sqrt(p.ixb * p.izb);
    p.iyzb = in(-0.1, 0.1) * std::sqrt(p.iyb * p.izb);
    p.xbar = in(-2.0, 2.0);
    p.ybar = in(-0.5, 0.5);
    p.zbar = in(-0.5, 0.5);
  }
  p.mp = in(5.0, 100.0);
  // OPAM = 0 is the report's mpl = mps = mp (eq. 123–125).
  p.mpl = cfg.added_mass ? p.mp + in(1.0, 60.0) : p.mp;
  p.mps = cfg.added_mass ? p.mp + in(0.5, 20.0) : p.mp;
  p.ixpb = in(100.0, 5e3);
  p.iypb = in(1e3, 5e4);
  p.g = in(9.7, 9.81);
  p.a = in(5.0, 10.0);
  p.b = in(-0.5, 0.5);
  p.c = in(-0.5, 0.5);
  p.ap = in(3.0, 10.0);
  p.ks = in(1e4, 1e6);
  p.lto = in(5.0, 30.0);
  p.cs = in(0.0, 1e4);
  return p;
}

LegacyState RandomState(std::mt19937_64& rng, const Params& p) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  LegacyState y;
  y.q[q::kPsi] = in(-3.1, 3.1);
  y.q[q::kTheta] = in(-1.4, 1.4);  // away from the θ = ±90° singularity
  y.q[q::kPhi] = in(-3.1, 3.1);
  y.q[q::kX] = in(-100.0, 100.0);
  y.q[q::kY] = in(-100.0, 100.0);
  y.q[q::kZ] = in(1e3, 1e4);
  y.q[q::kPsiP] = in(-3.1, 3.1);
  y.q[q::kThetaP] = in(-1.5, 1.5);
  // The decelerator behind the forebody at about the tether's length.
  for (std::size_t i = 0; i < 3; ++i) {
    y.q[q::kXp + i] = y.q[q::kX + i] + in(-1.0, 1.0) * (p.lto + 10.0);
  }
  for (std::size_t i : {q::kPsi, q::kTheta, q::kPhi, q::kPsiP, q::kThetaP}) {
    y.qd[i] = in(-3.0, 3.0);
  }
  for (std::size_t i : {q::kX, q::kY, q::kZ, q::kXp, q::kYp, q::kZp}) {
    y.qd[i] = in(-200.0, 200.0);
  }
  return y;
}

// Worst relative differences over kStates random states of one configuration.
struct Worst {
  double mass = 0.0;  // |ΔM| / max|M| of the block
  double rhs = 0.0;   // |Δb| / max|b| of the block
};

Worst Compare(const Config& cfg, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Worst worst;
  for (int n = 0; n < kStates; ++n) {
    const Params p = RandomParams(rng, cfg);
    const LegacyState y = RandomState(rng, p);
    const Matrix11 m_l = LagrangianMassMatrix(y, p);
    const Vector11 b_l = LagrangianRightHandSide(y, p);
    const Assembled port = PortSystems(y, p, cfg.general, cfg.added_mass);
    // T has no forebody–decelerator cross terms; the blocks are compared each on its scale.
    for (const auto& [first, size] : {std::pair<int, int>{0, 6}, std::pair<int, int>{6, 5}}) {
      const auto ml = m_l.block(first, first, size, size);
      const auto bl = b_l.segment(first, size);
      const double dm = (port.m.block(first, first, size, size) - ml).cwiseAbs().maxCoeff();
      const double db = (port.b.segment(first, size) - bl).cwiseAbs().maxCoeff();
      worst.mass = std::max(worst.mass, dm / ml.cwiseAbs().maxCoeff());
      worst.rhs = std::max(worst.rhs, db / bl.cwiseAbs().maxCoeff());
    }
    // No coupling of the two bodies in the mass matrix, on either side.
    const double port_coupling = port.m.block<6, 5>(0, 6).cwiseAbs().maxCoeff();
    const double lagrangian_coupling = m_l.block<6, 5>(0, 6).cwiseAbs().maxCoeff();
    EXPECT_EQ(port_coupling, 0.0);
    EXPECT_EQ(lagrangian_coupling, 0.0);
  }
  return worst;
}

class LagrangianCheckTest : public ::testing::TestWithParam<Config> {};

TEST_P(LagrangianCheckTest, AssembledSystemsEqualTheReportsLagrangian) {
  const Config cfg = GetParam();
  const Worst worst = Compare(cfg, 19740261u + 2u * cfg.general + cfg.added_mass);
  EXPECT_LE(worst.mass, kRelTol) << "mass matrix (OPOS = " << cfg.general
                                 << ", OPAM = " << cfg.added_mass << ")";
  EXPECT_LE(worst.rhs, kRelTol) << "right-hand side (OPOS = " << cfg.general
                                << ", OPAM = " << cfg.added_mass << ")";
  std::cout << "[ lagrangian ] OPOS = " << cfg.general << ", OPAM = " << cfg.added_mass
            << ": worst relative difference, mass matrix " << worst.mass << ", right-hand side "
            << worst.rhs << " (" << kStates << " states)\n";
}

INSTANTIATE_TEST_SUITE_P(AllBranches, LagrangianCheckTest,
                         ::testing::Values(Config{false, false}, Config{false, true},
                                           Config{true, false}, Config{true, true}),
                         [](const ::testing::TestParamInfo<Config>& param_info) {
                           return std::string(param_info.param.general ? "Opos1" : "Opos0") +
                                  (param_info.param.added_mass ? "Opam1" : "Opam0");
                         });

}  // namespace
}  // namespace drogue::legacy_euler
