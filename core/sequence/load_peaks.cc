#include "core/sequence/load_peaks.h"

#include <limits>
#include <map>
#include <utility>

#include <boost/math/tools/minima.hpp>

namespace drogue::core::multibody {
namespace {

/// Brent's bracket is resolved to 2^(1 − 26) ≈ 3e-8 of the step (half the double's digits,
/// the best a minimizer of a smooth function can do), so the peak value is as exact as the
/// dense output.
constexpr int kBrentBits = std::numeric_limits<double>::digits / 2;
constexpr std::uintmax_t kBrentIterations = 60;

}  // namespace

PeakTracker::PeakTracker(std::vector<std::string> links) {
  peaks_.links = std::move(links);
  peaks_.overall.resize(peaks_.links.size());
}

void PeakTracker::BeginPhase(const std::string& event, double t) {
  if (!event.empty() && phase_began_by_event_ && peaks_.phases.back().t_begin_s == t) {
    peaks_.phases.back().name += "+" + event;
    return;
  }
  PhasePeaks phase;
  phase.name = event.empty() ? "start" : event;
  phase.t_begin_s = t;
  phase.links.resize(peaks_.links.size());
  peaks_.phases.push_back(std::move(phase));
  phase_began_by_event_ = !event.empty();
}

void PeakTracker::SetSystem(const MultibodySystem& system) {
  system_ = &system;
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < peaks_.links.size(); ++i) index[peaks_.links[i]] = static_cast<int>(i);
  name_of_.clear();
  for (const Link& l : system.model().links) {
    const auto it = index.find(l.name);
    name_of_.push_back(it == index.end() ? -1 : it->second);
  }
}

void PeakTracker::Update(int link, double tension_N, double t) {
  for (LoadPeak* p : {&peaks_.overall[static_cast<std::size_t>(link)],
                      &peaks_.phases.back().links[static_cast<std::size_t>(link)]}) {
    if (!p->seen || tension_N > p->tension_N) {  // strictly: the first of a plateau
      p->tension_N = tension_N;
      p->t_s = t;
    }
    p->seen = true;
  }
}

void PeakTracker::ObserveLinks(double t, const std::vector<LinkState>& links) {
  for (std::size_t l = 0; l < links.size() && l < name_of_.size(); ++l) {
    if (name_of_[l] >= 0) Update(name_of_[l], links[l].tension_N, t);
  }
}

void PeakTracker::ObserveStep(double t0, double t1,
                              const std::function<Eigen::VectorXd(double)>& state_at) {
  if (system_ == nullptr || !(t1 > t0) || peaks_.phases.empty()) return;
  const double h = t1 - t0;
  const double t[3] = {t0, t0 + 0.5 * h, t1};
  const Eigen::VectorXd x[3] = {state_at(t[0]), state_at(t[1]), state_at(t[2])};
  for (std::size_t l = 0; l < name_of_.size(); ++l) {
    const int n = name_of_[l];
    if (n < 0) continue;
    const int link = static_cast<int>(l);
    double tension[3];
    int best = 0;
    for (int j = 0; j < 3; ++j) {
      tension[j] = system_->CalcLink(t[j], x[j], link).tension_N;
      if (tension[j] > tension[best]) best = j;
    }
    const LoadPeak& phase = peaks_.phases.back().links[static_cast<std::size_t>(n)];
    // Only a step that may hold a new peak is refined (so the cost is a few steps per peak).
    const bool refine = tension[best] > 0.0 && (!phase.seen || tension[best] >= phase.tension_N);
    for (int j = 0; j < 3; ++j) Update(n, tension[j], t[j]);
    if (!refine) continue;
    // The maximum lies within half a step of the best sample (one maximum per step).
    const double lo = best == 2 ? 0.5 : 0.0;
    const double hi = best == 0 ? 0.5 : 1.0;
    const auto minus_tension = [&](double sv) {
      const double tv = t0 + sv * h;
      return -system_->CalcLink(tv, state_at(tv), link).tension_N;
    };
    std::uintmax_t iterations = kBrentIterations;
    const std::pair<double, double> m =
        boost::math::tools::brent_find_minima(minus_tension, lo, hi, kBrentBits, iterations);
    Update(n, -m.second, t0 + m.first * h);
  }
}

}  // namespace drogue::core::multibody
