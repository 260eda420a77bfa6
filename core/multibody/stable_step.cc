#include "core/multibody/stable_step.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

namespace drogue::core::multibody {

double LinkLawMaxStiffness(const LinkLaw& law) {
  if (law.form == LinkLaw::Form::kLinear) return law.stiffness_N_per_m;
  if (law.form == LinkLaw::Form::kCase1974) return 0.0;  // the pair's RK4 step is the case's
  double ea = 0.0;  // [N] the steepest dF/dε (the last slope also continues past the table)
  for (std::size_t i = 1; i < law.strain.size() && i < law.load_N.size(); ++i) {
    ea = std::max(ea, (law.load_N[i] - law.load_N[i - 1]) / (law.strain[i] - law.strain[i - 1]));
  }
  return ea / law.rest_length_m;
}

double CalcModeRate(double omega_rad_s, double gamma_per_s) {
  // ω while underdamped (complex pair of modulus ω), the fast real root once overdamped.
  if (gamma_per_s <= 2.0 * omega_rad_s) return omega_rad_s;
  return 0.5 * (gamma_per_s + std::sqrt(gamma_per_s * gamma_per_s - 4.0 * omega_rad_s * omega_rad_s));
}

FastestLinkMode FindFastestLinkMode(const Model& model) {
  const std::size_t n = model.nodes.size();
  std::vector<double> k_sum(n, 0.0), c_sum(n, 0.0), r2_max(n, 0.0);
  for (const Link& l : model.links) {
    const double k = LinkLawMaxStiffness(l.law);
    for (const LinkEnd* end : {&l.a, &l.b}) {
      const auto i = static_cast<std::size_t>(end->node);
      k_sum[i] += k;
      c_sum[i] += l.law.damping_Ns_per_m;
      r2_max[i] = std::max(r2_max[i], end->p_BcmQ_B.squaredNorm());
    }
  }
  FastestLinkMode fastest;
  for (std::size_t i = 0; i < n; ++i) {
    if (k_sum[i] == 0.0 && c_sum[i] == 0.0) continue;
    const Node& node = model.nodes[i];
    double inverse_mass = 1.0 / node.mass_kg;  // [1/kg] at the farthest attachment point
    if (node.kind == Node::Kind::kRigidBody && r2_max[i] > 0.0) {
      const double i_min =
          Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(node.I_Bcm_B, Eigen::EigenvaluesOnly)
              .eigenvalues()
              .minCoeff();
      inverse_mass += r2_max[i] / i_min;
    }
    const double omega = std::sqrt(2.0 * k_sum[i] * inverse_mass);
    const double gamma = 2.0 * c_sum[i] * inverse_mass;
    const double rate = CalcModeRate(omega, gamma);
    if (rate > fastest.rate_per_s) fastest = {rate, omega, gamma, static_cast<int>(i)};
  }
  return fastest;
}

}  // namespace drogue::core::multibody
