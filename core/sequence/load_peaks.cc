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
  end_tensions_.clear();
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
  // The step's start is the last one's end (the same system, no event between): reused.
  const bool reuse = end_tensions_.size() == name_of_.size() && end_t_ == t0;
  // Every link at once at each sample (each node unpacked once, not once per link).
  thread_local std::vector<LinkState> at_start, at_mid, at_end;
  if (!reuse) system_->CalcLinks(t[0], state_at(t[0]), &at_start);
  system_->CalcLinks(t[1], state_at(t[1]), &at_mid);
  system_->CalcLinks(t[2], state_at(t[2]), &at_end);
  std::vector<double> next_end(name_of_.size(), 0.0);
  for (std::size_t l = 0; l < name_of_.size(); ++l) {
    const int n = name_of_[l];
    if (n < 0) continue;
    const int link = static_cast<int>(l);
    const double tension[3] = {reuse ? end_tensions_[l] : at_start[l].tension_N,
                               at_mid[l].tension_N, at_end[l].tension_N};
    next_end[l] = tension[2];
    int best = 0;
    for (int j = 1; j < 3; ++j) {
      if (tension[j] > tension[best]) best = j;
    }
    const LoadPeak& phase = peaks_.phases.back().links[static_cast<std::size_t>(n)];
    // Refined only where the step may hold a new peak inside it: the best sample at least the
    // phase's peak so far, and the parabola through the three samples concave with its
    // vertex within a quarter step of the step (a load rising or falling through the step,
    // or convex, peaks at a sample, or in the next step, which is refined then).
    const double curvature = 2.0 * (tension[0] - 2.0 * tension[1] + tension[2]);
    const double slope = -3.0 * tension[0] + 4.0 * tension[1] - tension[2];
    const double vertex = curvature < 0.0 ? -slope / (2.0 * curvature) : -1.0;
    const bool refine = tension[best] > 0.0 &&
                        (!phase.seen || tension[best] >= phase.tension_N) &&
                        vertex > -0.25 && vertex < 1.25;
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
  end_tensions_ = std::move(next_end);
  end_t_ = t1;
}

}  // namespace drogue::core::multibody
