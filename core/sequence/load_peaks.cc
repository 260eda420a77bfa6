#include "core/sequence/load_peaks.h"

#include <limits>
#include <map>
#include <utility>

#include <boost/math/tools/minima.hpp>

using drogue::core::multibody::Link;
using drogue::core::multibody::LinkState;
using drogue::core::multibody::MultibodySystem;
using drogue::core::multibody::Node;
using drogue::core::multibody::NodeLoads;

namespace drogue::core::sequence {
namespace {

/// Brent's bracket is resolved to 2^(1 − 26) ≈ 3e-8 of the step (half the double's digits,
/// the best a minimizer of a smooth function can do), so the peak value is as exact as the
/// dense output.
constexpr int kBrentBits = std::numeric_limits<double>::digits / 2;
constexpr std::uintmax_t kBrentIterations = 60;

}  // namespace

PeakTracker::PeakTracker(std::vector<std::string> links, std::vector<std::string> bodies) {
  peaks_.links = std::move(links);
  peaks_.overall.resize(peaks_.links.size());
  peaks_.bodies = std::move(bodies);
  peaks_.overall_aero.resize(peaks_.bodies.size());
  peaks_.overall_body_load.resize(peaks_.bodies.size());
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
  phase.aero.resize(peaks_.bodies.size());
  phase.body_load.resize(peaks_.bodies.size());
  peaks_.phases.push_back(std::move(phase));
  phase_began_by_event_ = !event.empty();
}

void PeakTracker::SetSystem(const MultibodySystem& system) {
  system_ = &system;
  end_loads_.clear();
  const auto lookup = [](const std::vector<std::string>& names) {
    std::map<std::string, int> index;
    for (std::size_t i = 0; i < names.size(); ++i) index[names[i]] = static_cast<int>(i);
    return index;
  };
  const std::map<std::string, int> links = lookup(peaks_.links), bodies = lookup(peaks_.bodies);
  name_of_.clear();
  for (const Link& l : system.model().links) {
    const auto it = links.find(l.name);
    name_of_.push_back(it == links.end() ? -1 : it->second);
  }
  link_count_ = static_cast<int>(name_of_.size());
  for (const Node& n : system.model().nodes) {
    const auto it = bodies.find(n.name);
    const int b = it == bodies.end() ? -1 : it->second;
    name_of_.push_back(b);
    name_of_.push_back(b);
  }
}

void PeakTracker::Update(int channel, double load_N, double t) {
  const int n = name_of_[static_cast<std::size_t>(channel)];
  PhasePeaks& phase = peaks_.phases.back();
  LoadPeak* overall = nullptr;
  LoadPeak* in_phase = nullptr;
  const auto k = static_cast<std::size_t>(n);
  if (channel < link_count_) {
    overall = &peaks_.overall[k];
    in_phase = &phase.links[k];
  } else if ((channel - link_count_) % 2 == 0) {
    overall = &peaks_.overall_aero[k];
    in_phase = &phase.aero[k];
  } else {
    overall = &peaks_.overall_body_load[k];
    in_phase = &phase.body_load[k];
  }
  for (LoadPeak* p : {overall, in_phase}) {
    if (!p->seen || load_N > p->tension_N) {  // strictly: the first of a plateau
      p->tension_N = load_N;
      p->t_s = t;
    }
    p->seen = true;
  }
}

void PeakTracker::Sample(double t, const Eigen::VectorXd& x, std::vector<double>* loads) const {
  loads->assign(name_of_.size(), 0.0);
  // The links and the bodies' loads from one evaluation (the body loads need all of it; the
  // links alone: every link at once, each node unpacked once).
  thread_local std::vector<LinkState> links;
  const bool bodies = static_cast<int>(name_of_.size()) > link_count_;
  if (bodies) {
    system_->CalcNodeLoads(t, x, &node_loads_, &links);
  } else {
    system_->CalcLinks(t, x, &links);
  }
  for (int l = 0; l < link_count_; ++l) {
    const auto i = static_cast<std::size_t>(l);
    if (name_of_[i] >= 0) (*loads)[i] = links[i].tension_N;
  }
  if (!bodies) return;
  for (std::size_t i = 0; i < node_loads_.size(); ++i) {
    const std::size_t c = static_cast<std::size_t>(link_count_) + 2 * i;
    (*loads)[c] = node_loads_[i].aero_N;
    (*loads)[c + 1] = node_loads_[i].body_load_N;
  }
}

double PeakTracker::SampleOne(int channel, double t, const Eigen::VectorXd& x) const {
  if (channel < link_count_) return system_->CalcLink(t, x, channel).tension_N;
  system_->CalcNodeLoads(t, x, &node_loads_);
  const int i = (channel - link_count_) / 2;
  const NodeLoads& n = node_loads_[static_cast<std::size_t>(i)];
  return (channel - link_count_) % 2 == 0 ? n.aero_N : n.body_load_N;
}

void PeakTracker::ObserveLinks(double t, const std::vector<LinkState>& links,
                               const Eigen::VectorXd& x) {
  for (std::size_t l = 0; l < links.size() && static_cast<int>(l) < link_count_; ++l) {
    if (name_of_[l] >= 0) Update(static_cast<int>(l), links[l].tension_N, t);
  }
  if (system_ == nullptr || static_cast<int>(name_of_.size()) == link_count_) return;
  system_->CalcNodeLoads(t, x, &node_loads_);
  for (std::size_t i = 0; i < node_loads_.size(); ++i) {
    const int c = link_count_ + 2 * static_cast<int>(i);
    if (name_of_[static_cast<std::size_t>(c)] < 0) continue;
    Update(c, node_loads_[i].aero_N, t);
    Update(c + 1, node_loads_[i].body_load_N, t);
  }
}

void PeakTracker::ObserveStep(double t0, double t1,
                              const std::function<Eigen::VectorXd(double)>& state_at) {
  if (system_ == nullptr || !(t1 > t0) || peaks_.phases.empty()) return;
  const double h = t1 - t0;
  const double t[3] = {t0, t0 + 0.5 * h, t1};
  // The step's start is the last one's end (the same system, no event between): reused.
  const bool reuse = end_loads_.size() == name_of_.size() && end_t_ == t0;
  std::vector<double> samples[3];
  if (reuse) {
    samples[0] = end_loads_;
  } else {
    Sample(t[0], state_at(t[0]), &samples[0]);
  }
  Sample(t[1], state_at(t[1]), &samples[1]);
  Sample(t[2], state_at(t[2]), &samples[2]);
  for (std::size_t c = 0; c < name_of_.size(); ++c) {
    if (name_of_[c] < 0) continue;
    const int channel = static_cast<int>(c);
    const double load[3] = {samples[0][c], samples[1][c], samples[2][c]};
    int best = 0;
    for (int j = 1; j < 3; ++j) {
      if (load[j] > load[best]) best = j;
    }
    const PhasePeaks& ph = peaks_.phases.back();
    const auto k = static_cast<std::size_t>(name_of_[c]);
    const LoadPeak& phase = channel < link_count_ ? ph.links[k]
                            : (channel - link_count_) % 2 == 0 ? ph.aero[k]
                                                               : ph.body_load[k];
    // Refined only where the step may hold a new peak inside it: the best sample at least the
    // phase's peak so far, and the parabola through the three samples concave with its
    // vertex within a quarter step of the step (a load rising or falling through the step,
    // or convex, peaks at a sample, or in the next step, which is refined then).
    const double curvature = 2.0 * (load[0] - 2.0 * load[1] + load[2]);
    const double slope = -3.0 * load[0] + 4.0 * load[1] - load[2];
    const double vertex = curvature < 0.0 ? -slope / (2.0 * curvature) : -1.0;
    const bool refine = load[best] > 0.0 &&
                        (!phase.seen || load[best] >= phase.tension_N) &&
                        vertex > -0.25 && vertex < 1.25;
    for (int j = 0; j < 3; ++j) Update(channel, load[j], t[j]);
    if (!refine) continue;
    // The maximum lies within half a step of the best sample (one maximum per step).
    const double lo = best == 2 ? 0.5 : 0.0;
    const double hi = best == 0 ? 0.5 : 1.0;
    const auto minus_load = [&](double sv) {
      const double tv = t0 + sv * h;
      return -SampleOne(channel, tv, state_at(tv));
    };
    std::uintmax_t iterations = kBrentIterations;
    const std::pair<double, double> m =
        boost::math::tools::brent_find_minima(minus_load, lo, hi, kBrentBits, iterations);
    Update(channel, -m.second, t0 + m.first * h);
  }
  end_loads_ = std::move(samples[2]);
  end_t_ = t1;
}

}  // namespace drogue::core::sequence
